//! The report's transmissibility section (issue 13): attenuation against
//! frequency per degree of freedom, feedforward off and on, as a table and a
//! PNG (`results/transmissibility.png`).

use crate::plots;
use std::path::Path;
use stewart::scenario::Exchange;
use stewart::transmissibility::{point, Point, DOF_NAMES, FREQUENCIES};

/// The controllers of the curve: label, `[controller]` settings.
const VARIANTS: [(&str, &str); 2] = [
    (
        "feedback only (feedforward = 0)",
        "mode = 0\nfeedforward = 0",
    ),
    (
        "with the deck-motion feedforward (the default)",
        "mode = 0\nfeedforward = 1",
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
    VARIANTS
        .iter()
        .map(|(_, settings)| {
            let mut out = Vec::new();
            for &dof in &dofs {
                for &f in &freqs {
                    out.push(point(dof, f, settings, Exchange::Ordered)?);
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
    let mut r = String::from("\n## Transmissibility (issue 13)\n\nThe deck moving in one degree of freedom at one frequency ((5.5)'s amplitude up to 0.2 Hz, falling as 1/f above it), the three models in-process under ordered exchange, leg friction 50 N s/m (the design's): attenuation = uncontrolled RMS / controlled RMS of |position error| and |attitude error| after 10 s (`src/transmissibility.rs`). Cells: position / attitude; - where the deck's motion in that DOF does not drive the quantity (uncontrolled below 1 um or 1e-6: yaw moves no position).\n");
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
    let file = plots::write_transmissibility(dir, &lines)?;
    r += &format!(
        "\n![transmissibility]({})\n\nNot yet here (the rest of issue 13): the friction off its design value with an online estimate, the motion sensor's noise, bias and latency, a disturbance observer, the sea spectrum on the same axes and the full-scale platform's curve.\n",
        file.file_name().unwrap_or_default().to_string_lossy()
    );
    Ok(r)
}
