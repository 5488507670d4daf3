//! `results/report.md`: every table is filled from the run that writes it;
//! the dissertation's published figures stand beside ours. The prose is
//! `prose.md` beside this file, filled with the run's numbers.

pub mod plots;
mod prose;
pub mod sweep;
pub mod transmissibility;

use std::path::PathBuf;
use stewart::analysis::metrics::relative_to;
use stewart::analysis::{Figures, SeaFigures, Summary};

/// One scenario run by the main job.
pub struct Case {
    pub stem: String,
    pub name: String,
    /// The run's summary, or why it stopped.
    pub outcome: Result<Outcome, String>,
    /// Index of its uncontrolled twin among the twins, if it has one.
    pub twin: Option<usize>,
}

pub struct Outcome {
    pub summary: Summary,
    pub plots: Vec<PathBuf>,
    /// Largest (m, rad) deviation from the locked-leg ride (docs/dissertation.md, note 18).
    pub off_ride: (f64, f64),
    /// Deck, residual, stroke and force figures of a ship-in-the-loop run.
    pub sea: Option<SeaFigures>,
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

fn ok(c: &Case) -> Option<&Summary> {
    c.outcome.as_ref().ok().map(|o| &o.summary)
}

pub fn write(
    cases: &[Case],
    twins: &[Case],
    trio: [&str; 3],
    remark: &str,
    stop_time: f64,
    maps: &str,
) -> String {
    let mut r = prose::fill(
        "intro",
        &[
            ("stop_time", stop_time.to_string()),
            ("window_start", (stop_time / 2.0).to_string()),
            ("window_samples", (stop_time * 500.0).round().to_string()),
        ],
    );
    r += &overview(cases, twins);
    if let Some(c) = cases.iter().find(|c| c.stem == remark) {
        let four = cases
            .iter()
            .find(|o| o.stem == format!("{remark}_four_harmonics"));
        r += &remark_5_1(c, four, c.twin.map(|i| &twins[i]));
    }
    let rows: Vec<(&str, &Figures)> = trio
        .iter()
        .filter_map(|stem| cases.iter().find(|c| c.stem == *stem))
        .filter_map(|c| ok(c).map(|s| (c.name.as_str(), &s.figures)))
        .collect();
    if let [a, b, c] = rows.as_slice() {
        r += &tables_6_to_8([*a, *b, *c]);
    }
    r += &prose::text("why_the_figures_differ");
    r += &sea_states(cases, twins);
    r += maps;
    r += &figures(cases.iter().chain(twins));
    r
}

/// `x` in decimal notation with `digits` significant digits (at most 9
/// decimals): micrometre figures keep their digits beside millimetre ones.
fn significant(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let decimals = (digits - 1 - x.abs().log10().floor() as i32).clamp(0, 9);
    format!("{x:.*}", decimals as usize)
}

fn overview(cases: &[Case], twins: &[Case]) -> String {
    let mut r = prose::text("overview");
    for c in cases {
        let twin = c.twin.map(|i| &twins[i]).and_then(ok);
        let (tp, ta) = twin.map_or(("-".into(), "-".into()), |t| {
            (
                format!("{:.3} mm", t.position_rms * 1e3),
                format!("{:.3} deg", t.attitude_rms * DEG),
            )
        });
        match &c.outcome {
            Ok(o) => {
                let s = &o.summary;
                let att = twin.map_or("-".into(), |t| {
                    format!(
                        "{:.0} x, {:.0} x",
                        t.position_rms / s.position_rms,
                        t.attitude_rms / s.attitude_rms
                    )
                });
                r += &format!(
                    "| {} | {} mm | {} deg | {tp} | {ta} | {att} | {:.1} N |\n",
                    c.name,
                    significant(s.position_rms * 1e3, 4),
                    significant(s.attitude_rms * DEG, 4),
                    s.max_force
                );
            }
            Err(e) => {
                r += &format!(
                    "| {} | stopped: {} | | {tp} | {ta} | | |\n",
                    c.name,
                    e.replace('|', "/")
                );
            }
        }
    }
    r += &prose::text("ride");
    for t in twins {
        if let Ok(o) = &t.outcome {
            r += &format!(
                "- {}: {:.2} mm, {:.3} deg\n",
                t.name,
                o.off_ride.0 * 1e3,
                o.off_ride.1 * DEG
            );
        }
    }
    r + "\n"
}

/// Remark 5.1: (5.5) puts every deck motion on the resonant frequency; the
/// internal model principle promises asymptotic rejection there.
fn remark_5_1(case: &Case, four: Option<&Case>, twin: Option<&Case>) -> String {
    let mut r = prose::text("remark_5_1");
    let (Some(s), Some(u)) = (ok(case), twin.and_then(ok)) else {
        return r + "\n(one of the two runs stopped; see the table above)\n\n";
    };
    let four = four.and_then(ok);
    let components = ["x", "y", "z", "roll", "pitch", "yaw"];
    for f in [0.2, 0.4, 0.6, 0.8] {
        let power = |s: &Summary| {
            let (p, a) = s.power_at(f);
            [p[0], p[1], p[2], a[0], a[1], a[2]]
        };
        let (sc, uc, fc) = (power(s), power(u), four.map(power));
        for (i, name) in components.iter().enumerate() {
            let (unit, k) = if i < 3 {
                ("mm^2", 1e6)
            } else {
                ("deg^2", DEG * DEG)
            };
            let extra = fc.map_or("| - | - ".to_string(), |fc| {
                format!("| {:.3e} {unit} | {:.3e} ", fc[i] * k, uc[i] / fc[i])
            });
            r += &format!(
                "| {name} | {f} | {:.3e} {unit} | {:.3e} {unit} | {:.3e} {extra}|\n",
                sc[i] * k,
                uc[i] * k,
                uc[i] / sc[i]
            );
        }
    }
    r + "\n"
}

fn tables_6_to_8(rows: [(&str, &Figures); 3]) -> String {
    let mut r = prose::text("payload_and_noise");
    r += &prose::text("table_6");
    for (name, f) in rows {
        let cells: Vec<String> = f.swing.iter().map(|x| format!("{x:.4}")).collect();
        r += &format!("| {name} | {} |\n", cells.join(" | "));
    }
    r += &prose::text("published_swing");
    r += &prose::text("table_7");
    for (name, f) in rows {
        let (p, a) = (f.position * 1e6, f.attitude * DEG * DEG);
        r += &format!(
            "| {name} | {p:.4} | {:.4} | {a:.4} | {:.4} | {:.2} | {:.2} | {:.4} |\n",
            p.sqrt(),
            a.sqrt(),
            f.effort,
            f.effort.sqrt(),
            f.largest_swing()
        );
    }
    r += &prose::text("published_table_7");
    let [(_, s), (_, i4), (_, i5)] = rows;
    r += &prose::text("table_8");
    for (name, o) in [("IDC, Table 4", i4), ("IDC, Table 5", i5)] {
        r += &format!(
            "| {name} | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % |\n",
            100.0 * relative_to(s.position.sqrt(), o.position.sqrt()),
            100.0 * relative_to(s.attitude.sqrt(), o.attitude.sqrt()),
            100.0 * relative_to(s.effort.sqrt(), o.effort.sqrt()),
            100.0 * relative_to(s.largest_swing(), o.largest_swing())
        );
    }
    r += &prose::text("published_table_8");
    r += &prose::fill(
        "highlighted_ratios",
        &[
            (
                "idc_position_ratio",
                format!("{:.1}", (i4.position / s.position).sqrt()),
            ),
            (
                "idc_swing_ratio",
                format!("{:.1}", i5.largest_swing() / s.largest_swing()),
            ),
        ],
    );
    r
}

fn figures<'a>(cases: impl Iterator<Item = &'a Case>) -> String {
    let mut r = prose::text("figures");
    for c in cases {
        let Ok(o) = &c.outcome else { continue };
        r += &format!("### {}\n\n", c.name);
        for p in &o.plots {
            let file = p.file_name().and_then(|f| f.to_str()).unwrap_or_default();
            r += &format!("![{file}]({file})\n");
        }
        r += "\n";
    }
    r
}

/// Residual motion limits of the workability verdict at full scale: 0.1 m
/// and 1 deg, a walk-to-work gangway's usual tolerance (the position limit
/// divided by the Froude scale at model scale).
const WORKABLE_POSITION: f64 = 0.1;
const WORKABLE_ATTITUDE_DEG: f64 = 1.0;

fn sea_row(s: &Summary, f: &SeaFigures) -> String {
    let floor = match f.floor {
        Some((p, a)) => format!(
            "{:.2} mm, {:.3} deg | {:.2}, {:.2}",
            p * 1e3,
            a * DEG,
            s.position_rms / p,
            s.attitude_rms / a
        ),
        None => "- (ideal sensors) | -".into(),
    };
    format!(
        "{:.2} mm, {:.3} deg | {:.2} mm, {:.3} deg | {floor} | {:.1} cm | {:.2} mm, {:.3} deg",
        f.deck_position_rms * 1e3,
        f.deck_attitude_rms * DEG,
        s.position_rms * 1e3,
        s.attitude_rms * DEG,
        s.position_rms * f.froude_scale * 100.0,
        f.residual_position_max * 1e3,
        f.residual_attitude_max * DEG
    )
}

/// Residual over its sensing floor below which the platform is taken to
/// compensate the sea down to what it can measure.
const AT_THE_FLOOR: f64 = 1.5;

fn verdict(s: &Summary, f: &SeaFigures) -> String {
    let mut why = Vec::new();
    if f.residual_position_max > WORKABLE_POSITION / f.froude_scale {
        let at_floor = f
            .floor
            .is_some_and(|(p, _)| s.position_rms < AT_THE_FLOOR * p);
        why.push(if at_floor {
            "position, at the sensing floor"
        } else {
            "position"
        });
    }
    if f.residual_attitude_max * DEG > WORKABLE_ATTITUDE_DEG {
        why.push("attitude");
    }
    if f.stroke_used >= 1.0 {
        why.push("stroke");
    }
    if f.force_used >= 1.0 {
        why.push("force");
    }
    if why.is_empty() {
        "yes".into()
    } else {
        format!("no ({})", why.join(", "))
    }
}

/// The ship-in-the-loop cases: the deck's motion at the mount, what the
/// platform leaves, the stroke and force it uses, and a workability verdict.
fn sea_states(cases: &[Case], twins: &[Case]) -> String {
    let sea: Vec<(&Case, &Outcome, &SeaFigures)> = cases
        .iter()
        .filter_map(|c| {
            c.outcome
                .as_ref()
                .ok()
                .and_then(|o| o.sea.as_ref().map(|f| (c, o, f)))
        })
        .collect();
    if sea.is_empty() {
        return String::new();
    }
    let mut r = prose::text("sea_states");
    for (c, o, f) in sea {
        let twin = c
            .twin
            .and_then(|i| twins[i].outcome.as_ref().ok())
            .and_then(|t| {
                t.sea.as_ref().map(|tf| {
                    format!(
                        "{:.2} mm, {:.3} deg",
                        tf.residual_position_max * 1e3,
                        tf.residual_attitude_max * DEG
                    )
                })
            })
            .unwrap_or_else(|| "-".into());
        r += &format!(
            "| {} | 1:{:.0} | {} | {twin} | {:.0} % | {:.1} % | {} |\n",
            c.name,
            f.froude_scale,
            sea_row(&o.summary, f),
            f.stroke_used * 100.0,
            f.force_used * 100.0,
            verdict(&o.summary, f)
        );
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_keep_small_figures() {
        assert_eq!(significant(0.04912, 4), "0.04912");
        assert_eq!(significant(1.234e-5, 3), "0.0000123");
        assert_eq!(significant(15.62, 4), "15.62");
        assert_eq!(significant(1234.4, 4), "1234");
        assert_eq!(significant(0.0, 4), "0");
        assert_eq!(significant(1e-12, 4), "0.000000000");
    }
}
