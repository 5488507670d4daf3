//! The report's sweep section: the workability map (residual over Hs x Tp
//! per heading, controlled and uncontrolled) and the robustness map
//! (friction x payload x lag per controller), from the results of
//! scripts/sweep.py, as tables and PNG maps.

use super::plots::{write_map, MapPanel, Verdict};
use super::prose;
use std::path::{Path, PathBuf};
use stewart::analysis::sweeps::{find, read, values, SweepCase};

const DEG: f64 = 180.0 / std::f64::consts::PI;
/// Workable: largest residual within 0.1 m (full scale) and 1 deg.
const WORK_POSITION: f64 = 0.1;
const WORK_ATTITUDE: f64 = 1.0 / DEG;
/// The robustness map's yardstick: RMS within 1 mm and 1 deg (the nominal
/// 5.3.1 figures are 0.049 mm and 0.031 deg).
const HOLD_POSITION: f64 = 1e-3;
const HOLD_ATTITUDE: f64 = 1.0 / DEG;

/// An end stop reached, or the commanded forces at the force limit (the
/// controller bounds them there: `force_used` is then 1).
fn lost(c: &SweepCase) -> bool {
    c.figure("stroke_used") >= 1.0 || c.figure("force_used") >= 1.0 - 1e-9
}

/// The degrees of freedom of the reference governor's shares, with the
/// figure of each.
const GIVE_WAY: [(&str, &str); 6] = [
    ("surge", "gave_way_surge"),
    ("sway", "gave_way_sway"),
    ("heave", "gave_way_heave"),
    ("roll", "gave_way_roll"),
    ("pitch", "gave_way_pitch"),
    ("yaw", "gave_way_yaw"),
];

/// A share given up below this is not reported (the bisection's and
/// recovery's last digits).
const GAVE_WAY: f64 = 0.01;

/// The degrees of freedom that gave way in `c` (a share of at least
/// [`GAVE_WAY`] given up), as "yaw surge sway" (empty when all held).
fn given_way(c: &SweepCase) -> String {
    GIVE_WAY
        .iter()
        .filter(|(_, figure)| c.figure(figure) >= GAVE_WAY)
        .map(|(dof, _)| *dof)
        .collect::<Vec<_>>()
        .join(" ")
}

fn workability(c: &SweepCase) -> Verdict {
    let limit = WORK_POSITION / c.figure("froude_scale");
    if !c.ok() {
        Verdict::Failed
    } else if lost(c) {
        Verdict::Lost
    } else if c.figure("position_max") <= limit && c.figure("attitude_max") <= WORK_ATTITUDE {
        Verdict::Within
    } else if !given_way(c).is_empty() {
        Verdict::Partial
    } else {
        Verdict::Beyond
    }
}

fn robustness(c: &SweepCase) -> Verdict {
    if !c.ok() {
        Verdict::Failed
    } else if lost(c) {
        Verdict::Lost
    } else if c.figure("position_rms") <= HOLD_POSITION && c.figure("attitude_rms") <= HOLD_ATTITUDE
    {
        Verdict::Within
    } else {
        Verdict::Beyond
    }
}

/// Legs beyond an end stop by at most this share of half the stroke (1.3
/// mm on the lab platform) brush the stop rather than lose the platform:
/// the amplitude map's reference governor keeps the legs there when the
/// deck moves more than the stroke compensates.
const BRUSH: f64 = 0.02;

/// The amplitude map's verdict: as the robustness map's, but a leg that
/// brushes its stop (within [`BRUSH`]) with the forces below the limit is
/// not a lost platform.
fn amplitude(c: &SweepCase) -> Verdict {
    if !c.ok() {
        Verdict::Failed
    } else if c.figure("force_used") >= 1.0 - 1e-9 || c.figure("stroke_used") > 1.0 + BRUSH {
        Verdict::Lost
    } else if c.figure("position_rms") <= HOLD_POSITION && c.figure("attitude_rms") <= HOLD_ATTITUDE
    {
        Verdict::Within
    } else if !given_way(c).is_empty() {
        Verdict::Partial
    } else {
        Verdict::Beyond
    }
}

fn mark(v: Verdict) -> &'static str {
    match v {
        Verdict::Within => "within",
        Verdict::Partial => "partial",
        Verdict::Beyond => "beyond",
        Verdict::Lost => "LOST",
        Verdict::Failed => "failed",
    }
}

fn cell(c: Option<&SweepCase>, verdict: fn(&SweepCase) -> Verdict, rms: bool) -> (Verdict, String) {
    let Some(c) = c else {
        return (Verdict::Failed, "not run".into());
    };
    if !c.ok() {
        return (Verdict::Failed, "failed".into());
    }
    let (p, a) = if rms {
        (c.figure("position_rms"), c.figure("attitude_rms"))
    } else {
        (c.figure("position_max"), c.figure("attitude_max"))
    };
    let mut text = format!("{:.3} mm\n{:.3} deg", p * 1e3, a * DEG);
    let gave = given_way(c);
    if !gave.is_empty() {
        text += &format!("\ngave: {gave}");
    }
    (verdict(c), text)
}

fn md_cell((v, text): &(Verdict, String)) -> String {
    format!("{} ({})", text.replace('\n', ", "), mark(*v))
}

fn md_table(p: &MapPanel) -> String {
    let mut r = format!(
        "| {} \\ {} | {} |\n|---|{}\n",
        p.row_label,
        p.column_label,
        p.columns.join(" | "),
        "---|".repeat(p.columns.len())
    );
    for (label, row) in p.rows.iter().zip(&p.cells).rev() {
        let cells: Vec<String> = row.iter().map(md_cell).collect();
        r += &format!("| {label} | {} |\n", cells.join(" | "));
    }
    r
}

/// One map of the report: its PNG and its subsection.
struct Map {
    file: PathBuf,
    heading: String,
    title: String,
    legend: &'static str,
}

impl Map {
    /// Draws the panels into the PNG (added to `plots`); the subsection
    /// with the image and each panel's table.
    fn write(&self, panels: &[MapPanel], plots: &mut Vec<PathBuf>) -> Result<String, String> {
        plots.push(write_map(&self.file, &self.title, panels, self.legend)?);
        let name = self.file.file_name().unwrap_or_default().to_string_lossy();
        let mut r = format!("\n### {}\n\n![{}]({name})\n\n", self.heading, self.title);
        for p in panels {
            r += &format!("{}:\n\n{}\n", p.title, md_table(p));
        }
        Ok(r)
    }
}

fn failures(cases: &[SweepCase]) -> String {
    let failed: Vec<&SweepCase> = cases.iter().filter(|c| !c.ok()).collect();
    if failed.is_empty() {
        return String::new();
    }
    let mut r = format!(
        "\n{} case(s) failed, with the FMU's reason:\n\n",
        failed.len()
    );
    for c in failed {
        let at: Vec<String> = c
            .settings
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect();
        let why: String = c
            .reason
            .chars()
            .rev()
            .take(240)
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        r += &format!("- {} {}: ...{why}\n", c.variant, at.join(", "));
    }
    r
}

fn workability_section(
    results: &Path,
    dir: &Path,
    sweep: &Path,
    cases: &[SweepCase],
) -> Result<(String, Vec<PathBuf>), String> {
    let (hs, tp) = (values(cases, "ship.hs"), values(cases, "ship.tp"));
    let scale = cases
        .iter()
        .map(|c| c.figure("froude_scale"))
        .find(|s| s.is_finite())
        .unwrap_or(1.0);
    let mut r = prose::fill(
        "workability_map",
        &[
            ("sweep", sweep.display().to_string()),
            ("scale", scale.to_string()),
            ("cases", cases.len().to_string()),
            ("limit_mm", format!("{:.1}", WORK_POSITION / scale * 1e3)),
            ("records", dir.display().to_string()),
        ],
    );
    let mut plots = Vec::new();
    for heading in values(cases, "ship.wave_heading") {
        let deg = (heading * DEG).round();
        let panel = |variant: &str| MapPanel {
            title: format!("{variant}, heading {deg} deg"),
            row_label: "Hs (m)".into(),
            column_label: "Tp (s)".into(),
            rows: hs.iter().map(|h| format!("{h}")).collect(),
            columns: tp.iter().map(|t| format!("{t}")).collect(),
            cells: hs
                .iter()
                .map(|h| {
                    tp.iter()
                        .map(|t| {
                            let at = [
                                ("ship.hs", *h),
                                ("ship.tp", *t),
                                ("ship.wave_heading", heading),
                            ];
                            cell(find(cases, variant, &at), workability, false)
                        })
                        .collect()
                })
                .collect(),
        };
        let panels = [panel("controlled"), panel("uncontrolled")];
        let map = Map {
            file: results.join(format!("workability_{deg}.png")),
            heading: format!("Heading {deg} deg"),
            title: format!("Largest residual, heading {deg} deg, Froude 1:{scale}"),
            legend: "green: within 0.1 m (full scale) and 1 deg; blue: partial, beyond with degrees of freedom given way (gave: ...); amber: beyond; red: end stop or force limit; grey: failed",
        };
        r += &map.write(&panels, &mut plots)?;
    }
    r += &failures(cases);
    Ok((r, plots))
}

/// The controllers the robustness and amplitude maps compare: (mode,
/// design, name, file stem).
const CONTROLLERS: [(f64, f64, &str, &str); 3] = [
    (
        0.0,
        0.0,
        "robust design (mode 0, design 0, the default)",
        "robust",
    ),
    (
        0.0,
        1.0,
        "friction-aware design (mode 0, design 1)",
        "friction_aware",
    ),
    (1.0, 0.0, "inverse dynamics, Table 4 (mode 1)", "idc"),
];

/// How many of `cells` each verdict has, as a sentence.
fn tally(cells: &[(Verdict, String)]) -> String {
    let n = |v: Verdict| cells.iter().filter(|c| c.0 == v).count();
    format!(
        "{} of {} cells within, {} partial (beyond, with degrees of freedom given way to keep the legs off their stops), {} beyond, {} LOST, {} failed or not run.\n",
        n(Verdict::Within),
        cells.len(),
        n(Verdict::Partial),
        n(Verdict::Beyond),
        n(Verdict::Lost),
        n(Verdict::Failed)
    )
}

/// A cell of the robustness and amplitude maps: RMS errors and the peak
/// commanded leg force.
fn force_cell(c: Option<&SweepCase>, verdict: fn(&SweepCase) -> Verdict) -> (Verdict, String) {
    let (v, text) = cell(c, verdict, true);
    match c {
        Some(c) if c.ok() => (v, format!("{text}\n{:.0} N", c.figure("max_force"))),
        _ => (v, text),
    }
}

fn robustness_section(
    results: &Path,
    dir: &Path,
    sweep: &Path,
    cases: &[SweepCase],
) -> Result<(String, Vec<PathBuf>), String> {
    let friction = values(cases, "plant.leg_friction");
    let payload = values(cases, "plant.payload_m");
    let mut r = prose::fill(
        "robustness_map",
        &[
            ("sweep", sweep.display().to_string()),
            ("cases", cases.len().to_string()),
            ("records", dir.display().to_string()),
        ],
    );
    let mut plots = Vec::new();
    for (mode, design, name, stem) in CONTROLLERS {
        let of = |c: &&SweepCase| {
            c.setting("controller.mode") == Some(mode)
                && c.setting("controller.design") == Some(design)
        };
        if !cases.iter().any(|c| of(&c)) {
            continue;
        }
        let panels: Vec<MapPanel> = values(cases, "plant.actuator_lag")
            .into_iter()
            .map(|lag| MapPanel {
                title: format!("lag {} ms", lag * 1e3),
                row_label: "payload (kg)".into(),
                column_label: "leg friction (N s/m)".into(),
                rows: payload.iter().map(|m| format!("{m}")).collect(),
                columns: friction.iter().map(|c| format!("{c}")).collect(),
                cells: payload
                    .iter()
                    .map(|m| {
                        friction
                            .iter()
                            .map(|c| {
                                let at = [
                                    ("controller.mode", mode),
                                    ("controller.design", design),
                                    ("plant.leg_friction", *c),
                                    ("plant.payload_m", *m),
                                    ("plant.actuator_lag", lag),
                                ];
                                force_cell(find(cases, "controlled", &at), robustness)
                            })
                            .collect()
                    })
                    .collect(),
            })
            .collect();
        let map = Map {
            file: results.join(format!("robustness_{stem}.png")),
            heading: name.to_string(),
            title: format!("RMS error and peak leg force, {name}"),
            legend: "green: within 1 mm and 1 deg RMS; amber: beyond; red: end stop or force limit; grey: failed",
        };
        r += &map.write(&panels, &mut plots)?;
        let all: Vec<(Verdict, String)> = panels
            .iter()
            .flat_map(|p| p.cells.iter().flatten().cloned())
            .collect();
        r += &format!("\n{name}: {}", tally(&all));
    }
    r += &failures(cases);
    Ok((r, plots))
}

/// (5.4)'s heave amplitude (m): the amplitude map's factor is a case's
/// `amplitude_p[3]` over it.
const HEAVE_5_4: f64 = 0.015;

/// A case's amplitude factor from its heave amplitude, to two decimals.
fn factor(heave: f64) -> String {
    format!("{}", (heave / HEAVE_5_4 * 100.0).round() / 100.0)
}

fn amplitude_section(
    results: &Path,
    dir: &Path,
    sweep: &Path,
    cases: &[SweepCase],
) -> Result<(String, Vec<PathBuf>), String> {
    let friction = values(cases, "plant.leg_friction");
    let heave = values(cases, "deck.amplitude_p[3]");
    let factors: Vec<String> = heave.iter().map(|h| factor(*h)).collect();
    let mut r = prose::fill(
        "amplitude_map",
        &[
            ("sweep", sweep.display().to_string()),
            ("factors", factors.join(", ")),
            ("cases", cases.len().to_string()),
            ("records", dir.display().to_string()),
        ],
    );
    let mut plots = Vec::new();
    let mut panels = Vec::new();
    for (mode, design, name, _) in CONTROLLERS {
        let at = |c: f64, h: f64| {
            find(
                cases,
                "controlled",
                &[
                    ("controller.mode", mode),
                    ("controller.design", design),
                    ("plant.leg_friction", c),
                    ("deck.amplitude_p[3]", h),
                ],
            )
        };
        if !friction
            .iter()
            .any(|c| heave.iter().any(|h| at(*c, *h).is_some()))
        {
            continue;
        }
        panels.push(MapPanel {
            title: name.to_string(),
            row_label: "leg friction (N s/m)".into(),
            column_label: "amplitude x (5.4)".into(),
            rows: friction.iter().map(|c| format!("{c}")).collect(),
            columns: heave.iter().map(|h| factor(*h)).collect(),
            cells: friction
                .iter()
                .map(|c| {
                    heave
                        .iter()
                        .map(|h| force_cell(at(*c, *h), amplitude))
                        .collect()
                })
                .collect(),
        });
    }
    let map = Map {
        file: results.join("amplitude.png"),
        heading: "Every controller".to_string(),
        title: "RMS error and peak leg force against the deck amplitude".to_string(),
        legend: "green: within 1 mm and 1 deg RMS; blue: partial, beyond with degrees of freedom given way; amber: beyond (or brushing a stop); red: past a stop or at the force limit; grey: failed",
    };
    r += &map.write(&panels, &mut plots)?;
    r += &failures(cases);
    Ok((r, plots))
}

/// The sweep sections of the report, for the sweeps that have results
/// under `results/sweeps/` (`quick`: their `_quick` runs).
pub fn section(results: &Path, quick: bool) -> Result<(String, Vec<PathBuf>), String> {
    let suffix = if quick { "_quick" } else { "" };
    let mut text = String::new();
    let mut plots = Vec::new();
    type Section = fn(&Path, &Path, &Path, &[SweepCase]) -> Result<(String, Vec<PathBuf>), String>;
    let sections: [(&str, Section); 3] = [
        ("workability", workability_section),
        ("robustness", robustness_section),
        ("amplitude", amplitude_section),
    ];
    for (name, write) in sections {
        let dir = results.join("sweeps").join(format!("{name}{suffix}"));
        if let Some(cases) = read(&dir)? {
            let sweep = PathBuf::from(format!(
                "sweeps/{name}.toml{}",
                if quick { " --quick" } else { "" }
            ));
            let (t, p) = write(results, &dir, &sweep, &cases)?;
            text += &t;
            plots.extend(p);
        }
    }
    Ok((text, plots))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_maps_are_drawn_from_a_sweeps_results_with_their_verdicts() {
        let results = std::env::temp_dir().join(format!("sweep_maps_{}", std::process::id()));
        let dir = results.join("sweeps").join("workability");
        std::fs::create_dir_all(&dir).unwrap();
        let header = "id,variant,sample,ship.hs,ship.tp,ship.wave_heading,status,position_rms,attitude_rms,position_max,attitude_max,max_force,force_used,stroke_used,deck_position_rms,deck_attitude_rms,froude_scale,gave_way_surge,gave_way_sway,gave_way_heave,gave_way_roll,gave_way_pitch,gave_way_yaw,wall_time,reason\n";
        // Within (2 mm, 0.5 deg at 1:25), beyond (6 mm), partial (6 mm
        // with sway and yaw given way), lost (an end stop), failed.
        let rows = [
            "a,controlled,,1.0,8.0,2.618,ok,1e-3,0.005,0.002,0.0087,5,0.01,0.5,0.01,0.01,25.0,0,0,0,0,0,0,1,",
            "b,controlled,,2.0,8.0,2.618,ok,3e-3,0.005,0.006,0.0087,5,0.01,0.5,0.01,0.01,25.0,0,0,0,0,0,0.005,1,",
            "e,controlled,,3.0,8.0,2.618,ok,3e-3,0.005,0.006,0.0087,5,0.01,0.9,0.01,0.01,25.0,0,0.4,0,0,0,1,1,",
            "c,uncontrolled,,1.0,8.0,2.618,ok,1e-2,0.02,0.02,0.03,5,0.01,1.2,0.01,0.01,25.0,0,0,0,0,0,0,1,",
            "d,uncontrolled,,2.0,8.0,2.618,failed,,,,,,,,,,,,,,,,,1,plant: stopped",
        ];
        std::fs::write(
            dir.join("results.csv"),
            header.to_string() + &rows.join("\n") + "\n",
        )
        .unwrap();
        let (text, plots) = section(&results, false).unwrap();
        assert!(text.contains("## Workability map (sweep)"));
        assert!(
            !text.contains("## Robustness map"),
            "no robustness results, no section"
        );
        assert!(text.contains("2.000 mm, 0.498 deg (within)"), "{text}");
        assert!(text.contains("6.000 mm, 0.498 deg (beyond)"), "{text}");
        assert!(
            text.contains("6.000 mm, 0.498 deg, gave: sway yaw (partial)"),
            "{text}"
        );
        assert!(text.contains("(LOST)") && text.contains("failed"));
        assert!(
            text.contains("plant: stopped"),
            "the failure's reason is listed"
        );
        assert_eq!(plots.len(), 1);
        assert!(std::fs::metadata(&plots[0]).unwrap().len() > 1000);
        std::fs::remove_dir_all(&results).unwrap();
    }
}
