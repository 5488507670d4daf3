//! The report's transmissibility section: attenuation against
//! frequency per degree of freedom, as tables and PNGs, for the lab
//! platform (feedback only, the feedforward on the friction estimate, the
//! plant's friction 50 % off the design's, and the disturbance observer on
//! a 5 ms envelope) and for the full-scale
//! platform in its own band, each with a sea's motion spectrum drawn on the
//! same axes.

use super::{plots, prose};
use std::path::Path;
use stewart::analysis::transmissibility::{
    Platform, Point, Points, Sea, SeaSpectrum, DOF_NAMES, FREQUENCIES, FULL_SCALE_SCENARIO, SEA,
};
use stewart::master::scenario::Exchange;

/// The lab's curves: label, settings (`[controller]` and `[plant]`
/// tables). The design and the feedforward's prior are 50 N s/m throughout.
const LAB_VARIANTS: [(&str, &str); 5] = [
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
    (
        "with the disturbance observer (50 rad/s, 5 ms envelope)",
        "[controller]\nmode = 0\nobserver_bandwidth = 50.0\nenvelope_lag = 0.005",
    ),
];

/// The full-scale curve: the default controller of the full-scale scenario.
const FULL_SCALE_VARIANTS: [(&str, &str); 1] = [(
    "full scale, feedforward on the friction estimate",
    "[controller]\nmode = 0",
)];

/// The full-scale scenario's sea, at full scale.
const FULL_SCALE_SEA: Sea = Sea {
    hs: 2.5,
    froude_scale: 1.0,
    ..SEA
};

/// One platform's curves: where they run, which controllers, which sea.
struct Curves<'a> {
    platform: Platform,
    variants: &'a [(&'a str, &'a str)],
    sea: Sea,
    file: &'a str,
}

impl Curves<'_> {
    /// The frequencies of this platform's band (the lab's Froude-scaled).
    fn frequencies(&self, quick: bool) -> Vec<f64> {
        let lab = if quick {
            vec![0.1, 0.5, 2.0]
        } else {
            FREQUENCIES.to_vec()
        };
        lab.into_iter()
            .map(|f| f / self.platform.time_scale())
            .collect()
    }

    /// Every point: for each variant, per DOF, per frequency. `quick`:
    /// three frequencies of surge and roll.
    fn measure(&self, quick: bool) -> Result<Vec<Vec<Point>>, String> {
        let dofs: Vec<usize> = if quick { vec![0, 3] } else { (0..6).collect() };
        let freqs = self.frequencies(quick);
        let mut points = Points::default();
        self.variants
            .iter()
            .map(|(_, settings)| {
                let mut out = Vec::new();
                for &dof in &dofs {
                    for &f in &freqs {
                        out.push(points.point_on(
                            &self.platform,
                            dof,
                            f,
                            settings,
                            Exchange::Ordered,
                        )?);
                    }
                }
                Ok(out)
            })
            .collect()
    }

    /// The tables and the figure of this platform's curves.
    fn write(&self, dir: &Path, quick: bool) -> Result<String, String> {
        let curves = self.measure(quick)?;
        let scaled = |f: f64| f / self.platform.time_scale();
        let band = (scaled(0.05), scaled(1.0));
        let mut r = String::new();
        let mut lines = Vec::new();
        for ((label, _), points) in self.variants.iter().zip(&curves) {
            r += &table(label, points, band, &mut lines);
        }
        let sea = self.sea.spectrum(120, (scaled(0.02), scaled(5.0)))?;
        let log_f = |v: &[(f64, f64)]| v.iter().map(|(f, s)| (f.log10(), *s)).collect();
        let overlay = plots::SeaOverlay {
            label: "sea",
            position: log_f(&sea.position),
            attitude: log_f(&sea.attitude),
        };
        let file = plots::write_transmissibility(dir, self.file, &lines, &overlay)?;
        r += &sea_note(&self.sea, &sea);
        r += &format!(
            "\n![transmissibility]({})\n",
            file.file_name().unwrap_or_default().to_string_lossy()
        );
        Ok(r)
    }
}

/// One variant's table (rows: the deck's DOF; columns: the frequency;
/// cells: position / attitude attenuation) with its smallest figures
/// within `band` and overall; its curves pushed onto `lines`.
fn table<'a>(
    label: &'a str,
    points: &[Point],
    band: (f64, f64),
    lines: &mut Vec<plots::Curve<'a>>,
) -> String {
    let mut freqs: Vec<f64> = points.iter().map(|p| p.frequency).collect();
    freqs.sort_by(f64::total_cmp);
    freqs.dedup();
    let mut r = format!(
        "\n{label}:\n\n| deck DOF | {} |\n|---|{}\n",
        freqs
            .iter()
            .map(|f| format!("{f:.4} Hz"))
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(freqs.len())
    );
    let mut dofs: Vec<usize> = points.iter().map(|p| p.dof).collect();
    dofs.dedup();
    let show = |x: f64| {
        if x.is_nan() {
            "-".to_string()
        } else {
            format!("{x:.3e}")
        }
    };
    for dof in dofs {
        let row: Vec<&Point> = points.iter().filter(|p| p.dof == dof).collect();
        let cells: Vec<String> = row
            .iter()
            .map(|p| {
                let (a, b) = p.attenuation();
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
            .filter(|p| p.frequency >= lo * (1.0 - 1e-9) && p.frequency <= hi * (1.0 + 1e-9))
            .map(|p| pick(p.attenuation()))
            .filter(|x| !x.is_nan())
            .fold(f64::INFINITY, f64::min)
    };
    r + &format!(
        "\nSmallest attenuation from {:.3} to {:.3} Hz: {:.3e} position, {:.3e} attitude; over every frequency: {:.3e}, {:.3e} (below 1 would be amplification).\n",
        band.0,
        band.1,
        worst(|a| a.0, band.0, band.1),
        worst(|a| a.1, band.0, band.1),
        worst(|a| a.0, 0.0, 1e9),
        worst(|a| a.1, 0.0, 1e9)
    )
}

/// The section: the lab's curves, then the full-scale platform's.
pub fn section(dir: &Path, quick: bool) -> Result<String, String> {
    let lab = Curves {
        platform: Platform::lab(),
        variants: &LAB_VARIANTS,
        sea: SEA,
        file: "transmissibility.png",
    };
    let full = Curves {
        platform: Platform::full_scale()?,
        variants: &FULL_SCALE_VARIANTS,
        sea: FULL_SCALE_SEA,
        file: "transmissibility_full_scale.png",
    };
    let mut r = prose::text("transmissibility");
    r += &lab.write(dir, quick)?;
    r += &prose::text("friction_estimate_note");
    r += &prose::fill(
        "full_scale_band",
        &[("scenario", FULL_SCALE_SCENARIO.to_string())],
    );
    r += &full.write(dir, quick)?;
    r += &prose::text("observer_note");
    Ok(r)
}

/// Where a sea puts its energy against the curve: the band holding the
/// spectrum above 1 % of its peak.
fn sea_note(sea: &Sea, spectrum: &SeaSpectrum) -> String {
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
    let (p0, p1, pp) = band(&spectrum.position);
    let (a0, a1, ap) = band(&spectrum.attitude);
    let hz = |f: f64| format!("{f:.3}");
    prose::fill(
        "sea_spectrum_note",
        &[
            ("hs", sea.hs.to_string()),
            ("tp", sea.tp.to_string()),
            ("gamma", sea.gamma.to_string()),
            ("heading", sea.heading.to_string()),
            ("froude_scale", sea.froude_scale.to_string()),
            ("decades", plots::SEA_DECADES.to_string()),
            ("p0", hz(p0)),
            ("p1", hz(p1)),
            ("pp", hz(pp)),
            ("a0", hz(a0)),
            ("a1", hz(a1)),
            ("ap", hz(ap)),
        ],
    )
}
