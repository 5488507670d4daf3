//! The report's transmissibility section (issue 13): attenuation against
//! frequency per degree of freedom, feedforward off and on, as a table and a
//! PNG (`results/transmissibility.png`).

use crate::plots;
use std::path::Path;
use stewart::scenario::Exchange;
use stewart::transmissibility::{Point, Points, SeaSpectrum, DOF_NAMES, FREQUENCIES, SEA};

/// The curves: label, settings (`[controller]` and `[plant]` tables). The
/// design and the feedforward's prior are 50 N s/m throughout.
const VARIANTS: [(&str, &str); 4] = [
    (
        "feedback only (feedforward = 0)",
        "[controller]\nmode = 0\nfeedforward = 0",
    ),
    (
        "feedforward on the friction estimate (the default)",
        "[controller]\nmode = 0",
    ),
    (
        "the same, plant friction 25 N s/m (-50 %)",
        "[controller]\nmode = 0\n[plant]\nleg_friction = 25.0",
    ),
    (
        "the same, plant friction 75 N s/m (+50 %)",
        "[controller]\nmode = 0\n[plant]\nleg_friction = 75.0",
    ),
];

/// Every point of both curves: for each variant, per DOF, per frequency.
/// `quick`: three frequencies of surge and roll.
fn measure(quick: bool) -> Result<Vec<Vec<Point>>, String> {
    let (dofs, freqs): (Vec<usize>, Vec<f64>) = if quick {
        (vec![0, 3], vec![0.1, 0.5, 2.0])
    } else {
        ((0..6).collect(), FREQUENCIES.to_vec())
    };
    let mut points = Points::default();
    VARIANTS
        .iter()
        .map(|(_, settings)| {
            let mut out = Vec::new();
            for &dof in &dofs {
                for &f in &freqs {
                    out.push(points.point(dof, f, settings, Exchange::Ordered)?);
                }
            }
            Ok(out)
        })
        .collect()
}

/// The section: a table per variant (rows: the deck's DOF; columns: the
/// frequency; cells: position / attitude attenuation) and the figure.
pub fn section(dir: &Path, quick: bool) -> Result<String, String> {
    let curves = measure(quick)?;
    let mut r = String::from("\n## Transmissibility (issue 13)\n\nThe deck moving in one degree of freedom at one frequency ((5.5)'s amplitude up to 0.2 Hz, falling as 1/f above it), the three models in-process under ordered exchange, leg friction 50 N s/m (the design's) unless a curve says otherwise: attenuation = uncontrolled RMS / controlled RMS of |position error| and |attitude error| after 10 s (`src/transmissibility.rs`). Cells: position / attitude; - where the deck's motion in that DOF does not drive the quantity (uncontrolled below 1 um or 1e-6: yaw moves no position).\n");
    let mut lines = Vec::new();
    for ((label, _), points) in VARIANTS.iter().zip(&curves) {
        let freqs: Vec<f64> = {
            let mut f: Vec<f64> = points.iter().map(|p| p.frequency).collect();
            f.sort_by(f64::total_cmp);
            f.dedup();
            f
        };
        r += &format!(
            "\n{label}:\n\n| deck DOF | {} |\n|---|{}\n",
            freqs
                .iter()
                .map(|f| format!("{f} Hz"))
                .collect::<Vec<_>>()
                .join(" | "),
            "---|".repeat(freqs.len())
        );
        let mut dofs: Vec<usize> = points.iter().map(|p| p.dof).collect();
        dofs.dedup();
        for dof in dofs {
            let row: Vec<&Point> = points.iter().filter(|p| p.dof == dof).collect();
            let cells: Vec<String> = row
                .iter()
                .map(|p| {
                    let (a, b) = p.attenuation();
                    let show = |x: f64| {
                        if x.is_nan() {
                            "-".to_string()
                        } else {
                            format!("{x:.3e}")
                        }
                    };
                    format!("{} / {}", show(a), show(b))
                })
                .collect();
            r += &format!("| {} | {} |\n", DOF_NAMES[dof], cells.join(" | "));
            let series = |pick: fn((f64, f64)) -> f64| -> Vec<(f64, f64)> {
                row.iter()
                    .map(|p| (p.frequency.log10(), pick(p.attenuation()).log10()))
                    .filter(|q| q.1.is_finite())
                    .collect()
            };
            lines.push(plots::Curve {
                variant: label,
                dof: DOF_NAMES[dof],
                position: series(|a| a.0),
                attitude: series(|a| a.1),
            });
        }
        let worst = |pick: fn((f64, f64)) -> f64, lo: f64, hi: f64| {
            points
                .iter()
                .filter(|p| p.frequency >= lo && p.frequency <= hi)
                .map(|p| pick(p.attenuation()))
                .filter(|x| !x.is_nan())
                .fold(f64::INFINITY, f64::min)
        };
        r += &format!(
            "\nSmallest attenuation from 0.05 to 1 Hz: {:.3e} position, {:.3e} attitude; over every frequency: {:.3e}, {:.3e} (below 1 would be amplification).\n",
            worst(|a| a.0, 0.05, 1.0),
            worst(|a| a.1, 0.05, 1.0),
            worst(|a| a.0, 0.0, 1e9),
            worst(|a| a.1, 0.0, 1e9)
        );
    }
    let sea = SEA.spectrum(120)?;
    let log_f = |v: &[(f64, f64)]| v.iter().map(|(f, s)| (f.log10(), *s)).collect();
    let overlay = plots::SeaOverlay {
        label: "sea",
        position: log_f(&sea.position),
        attitude: log_f(&sea.attitude),
    };
    let file = plots::write_transmissibility(dir, &lines, &overlay)?;
    r += &sea_note(&sea);
    r += &format!(
        "\n![transmissibility]({})\n\nThe friction estimate starts at the design's 50 N s/m in every run and converges within its first seconds (memory 1 s; README, The friction estimate). The motion reference unit is ideal here; README (The motion reference unit) gives the sensor floor its noise sets. Not yet here (the rest of issue 13): a disturbance observer and the full-scale platform's curve.\n",
        file.file_name().unwrap_or_default().to_string_lossy()
    );
    Ok(r)
}

/// Where the report's sea puts its energy against the curve: the band
/// holding the spectrum above 1 % of its peak.
fn sea_note(sea: &SeaSpectrum) -> String {
    let band = |v: &[(f64, f64)]| {
        let above: Vec<f64> = v.iter().filter(|p| p.1 >= 0.01).map(|p| p.0).collect();
        let peak = v
            .iter()
            .copied()
            .fold((0.0, 0.0), |a, p| if p.1 > a.1 { p } else { a });
        (
            above.first().copied().unwrap_or(f64::NAN),
            above.last().copied().unwrap_or(f64::NAN),
            peak.0,
        )
    };
    let (p0, p1, pp) = band(&sea.position);
    let (a0, a1, ap) = band(&sea.attitude);
    format!(
        "\nThe curve marked sea in every panel is the ship's motion spectrum in the report's sea state (Hs {} m, Tp {} s, gamma {}, wave_heading {} deg on the generic vessel, at its centre of gravity, Froude 1:{}: the frequencies of `scenarios/sea_hs1_tp8_scale25.toml`), translations in the position panels and rotations in the attitude panels, drawn with its peak at the top of the panel and {} decades below it. It holds 1 % of its peak or more from {p0:.2} to {p1:.2} Hz (translations, peak {pp:.2} Hz) and {a0:.2} to {a1:.2} Hz (rotations, peak {ap:.2} Hz).\n",
        SEA.hs, SEA.tp, SEA.gamma, SEA.heading, SEA.froude_scale, plots::SEA_DECADES
    )
}
