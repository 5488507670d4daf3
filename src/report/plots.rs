//! The main job's figures as PNG (plotters, bitmap backend): for one run,
//! transient and steady-state errors, their two-sided power spectra and the
//! six commanded leg forces, after Figures 12-21 of the dissertation.

use plotters::prelude::*;
use std::path::{Path, PathBuf};
use stewart::analysis::metrics::two_sided_power_spectrum;
use stewart::analysis::{Errors, Summary};

/// The one font the figures use (Debian's fonts-dejavu-core, installed by
/// scripts/setup.sh); `STEWART_FONT` overrides the path.
const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const FAMILY: &str = "sans-serif";
const COLOURS: [RGBColor; 6] = [
    RGBColor(200, 30, 30),
    RGBColor(30, 140, 30),
    RGBColor(30, 60, 200),
    RGBColor(230, 140, 0),
    RGBColor(140, 40, 160),
    RGBColor(0, 150, 160),
];
/// The spectra are drawn on |f| <= this, Hz: every deck frequency of (5.4)
/// and (5.5) and their second harmonics lie below it.
pub const SPECTRUM_LIMIT: f64 = 1.0;

/// Registers the font once per process.
pub fn init_font() -> Result<(), String> {
    use std::sync::OnceLock;
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let path = std::env::var("STEWART_FONT").unwrap_or_else(|_| FONT.to_string());
        let bytes = std::fs::read(&path).map_err(|e| {
            format!("plots need the font {path} ({e}); scripts/setup.sh installs fonts-dejavu-core")
        })?;
        plotters::style::register_font(FAMILY, FontStyle::Normal, bytes.leak())
            .map_err(|_| format!("{path} is not a font plotters can read"))
    })
    .clone()
}

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("plot: {e:?}")
}

struct Series<'a> {
    label: &'a str,
    points: Vec<(f64, f64)>,
}

struct Panel<'a> {
    title: String,
    x_label: &'a str,
    y_label: &'a str,
    series: Vec<Series<'a>>,
}

/// `(lo, hi)` of the values, padded by 5 % (a flat series gets +-1).
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    (lo - pad, hi + pad)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    p: &Panel,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let all = || p.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = range(all().map(|q| q.0));
    let (y0, y1) = range(all().map(|q| q.1));
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FAMILY, 18))
        .margin(12)
        .x_label_area_size(38)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(p.x_label)
        .y_desc(p.y_label)
        .label_style((FAMILY, 13))
        .draw()
        .map_err(err)?;
    for (s, colour) in p.series.iter().zip(COLOURS.iter().cycle()) {
        let colour = *colour;
        chart
            .draw_series(LineSeries::new(
                s.points.iter().copied(),
                colour.stroke_width(2),
            ))
            .map_err(err)?
            .label(s.label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .label_font((FAMILY, 13))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(err)
}

fn figure(path: &Path, title: &str, grid: (usize, usize), panels: &[Panel]) -> Result<(), String> {
    let size = (640 * grid.1 as u32, 420 * grid.0 as u32 + 40);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, (FAMILY, 22)).map_err(err)?;
    for (area, panel) in root.split_evenly(grid).iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    root.present().map_err(err)
}

/// Component series of a vector signal against time, scaled.
fn components<'a, const N: usize>(
    time: &[f64],
    xs: &[[f64; N]],
    scale: f64,
    labels: [&'a str; N],
    pick: std::ops::Range<usize>,
) -> Vec<Series<'a>> {
    pick.map(|i| Series {
        label: labels[i],
        points: time
            .iter()
            .zip(xs)
            .map(|(t, x)| (*t, scale * x[i]))
            .collect(),
    })
    .collect()
}

const AXES: [&str; 3] = ["x", "y", "z"];
const ANGLES: [&str; 3] = ["roll", "pitch", "yaw"];

/// Writes `<stem>_errors.png`, `<stem>_spectra.png`, `<stem>_forces.png` in
/// `dir`; returns their paths.
pub fn write(
    dir: &Path,
    stem: &str,
    title: &str,
    errors: &Errors,
    summary: &Summary,
) -> Result<Vec<PathBuf>, String> {
    init_font()?;
    let deg = 180.0 / std::f64::consts::PI;
    let t1 = errors.time.last().copied().unwrap_or(0.0);
    let transient = errors.window(0.0, (0.25 * t1).max(errors.dt()));
    let steady = &summary.steady;
    let span = |e: &Errors| {
        format!(
            "{:.0}-{:.0} s",
            e.time.first().copied().unwrap_or(0.0),
            e.time.last().copied().unwrap_or(0.0).ceil()
        )
    };
    let error_panels = |e: &Errors, what: &str| {
        [
            Panel {
                title: format!("{what} position error, {}", span(e)),
                x_label: "t (s)",
                y_label: "mm",
                series: components(&e.time, &e.position, 1e3, AXES, 0..3),
            },
            Panel {
                title: format!("{what} attitude error (roll, pitch, yaw), {}", span(e)),
                x_label: "t (s)",
                y_label: "deg",
                series: components(&e.time, &e.attitude, deg, ANGLES, 0..3),
            },
        ]
    };
    let mut out = Vec::new();
    let path = dir.join(format!("{stem}_errors.png"));
    let panels: Vec<Panel> = error_panels(&transient, "transient")
        .into_iter()
        .chain(error_panels(steady, "steady-state"))
        .collect();
    figure(&path, title, (2, 2), &panels)?;
    out.push(path);

    let fs = 1.0 / steady.dt();
    let spectrum =
        |xs: &[[f64; 3]], scale: f64, labels: [&'static str; 3]| -> Vec<Series<'static>> {
            (0..3)
                .map(|i| {
                    let x: Vec<f64> = xs.iter().map(|v| scale * v[i]).collect();
                    Series {
                        label: labels[i],
                        points: two_sided_power_spectrum(&x, fs, SPECTRUM_LIMIT)
                            .iter()
                            .map(|b| (b.frequency, 10.0 * b.power.max(1e-30).log10()))
                            .collect(),
                    }
                })
                .collect()
        };
    let path = dir.join(format!("{stem}_spectra.png"));
    figure(
        &path,
        title,
        (1, 2),
        &[
            Panel {
                title: format!("2SPS of the position error, {}", span(steady)),
                x_label: "f (Hz), bins of 1/T",
                y_label: "dB re 1 mm^2",
                series: spectrum(&steady.position, 1e3, AXES),
            },
            Panel {
                title: format!("2SPS of the attitude error, {}", span(steady)),
                x_label: "f (Hz), bins of 1/T",
                y_label: "dB re 1 deg^2",
                series: spectrum(&steady.attitude, deg, ANGLES),
            },
        ],
    )?;
    out.push(path);

    let legs = ["f1", "f2", "f3", "f4", "f5", "f6"];
    let path = dir.join(format!("{stem}_forces.png"));
    figure(
        &path,
        title,
        (1, 2),
        &[
            Panel {
                title: "commanded leg forces 1-3".into(),
                x_label: "t (s)",
                y_label: "N",
                series: components(&errors.time, &errors.force, 1.0, legs, 0..3),
            },
            Panel {
                title: "commanded leg forces 4-6".into(),
                x_label: "t (s)",
                y_label: "N",
                series: components(&errors.time, &errors.force, 1.0, legs, 3..6),
            },
        ],
    )?;
    out.push(path);
    Ok(out)
}

/// Writes `<stem>_sea.png` for a ship-in-the-loop run: one-sided power
/// spectra, over the steady-state window, of the deck's motion at the mount
/// against what the platform leaves (heave, roll, pitch), up to `f_max` Hz.
pub fn write_sea(
    dir: &Path,
    stem: &str,
    title: &str,
    rec: &stewart::master::cosim::Recording,
    summary: &Summary,
    f_max: f64,
) -> Result<PathBuf, String> {
    init_font()?;
    let deg = 180.0 / std::f64::consts::PI;
    let steady = &summary.steady;
    let t0 = steady.time.first().copied().unwrap_or(0.0);
    let time = rec.column("time")?;
    let from = time.iter().position(|t| *t >= t0 - 1e-9).unwrap_or(0);
    let fs = 1.0 / steady.dt();
    let one_sided = |x: &[f64]| -> Vec<(f64, f64)> {
        two_sided_power_spectrum(x, fs, f_max)
            .iter()
            .filter(|b| b.frequency > 0.0)
            .map(|b| (b.frequency, 10.0 * (2.0 * b.power).max(1e-30).log10()))
            .collect()
    };
    let deck = |name: &str, scale: f64| -> Result<Vec<f64>, String> {
        Ok(rec.column(name)?[from..]
            .iter()
            .map(|x| scale * x)
            .collect())
    };
    let platform = |xs: &[[f64; 3]], i: usize, scale: f64| -> Vec<f64> {
        xs.iter().map(|v| scale * v[i]).collect()
    };
    let panel = |what: &str, unit: &'static str, d: Vec<f64>, p: Vec<f64>| Panel {
        title: format!("{what}: deck at the mount and platform residual"),
        x_label: "f (Hz)",
        y_label: unit,
        series: vec![
            Series {
                label: "deck",
                points: one_sided(&d),
            },
            Series {
                label: "platform",
                points: one_sided(&p),
            },
        ],
    };
    let path = dir.join(format!("{stem}_sea.png"));
    figure(
        &path,
        title,
        (1, 3),
        &[
            panel(
                "heave",
                "dB re 1 mm^2",
                deck("base_p[3]", 1e3)?,
                platform(&steady.position, 2, 1e3),
            ),
            panel(
                "roll",
                "dB re 1 deg^2",
                deck("base_rpy[1]", deg)?,
                platform(&steady.attitude, 0, deg),
            ),
            panel(
                "pitch",
                "dB re 1 deg^2",
                deck("base_rpy[2]", deg)?,
                platform(&steady.attitude, 1, deg),
            ),
        ],
    )?;
    Ok(path)
}

/// How a map cell is drawn: within its limit, beyond it, lost (an end stop
/// or the force limit reached) or failed (no figures).
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Verdict {
    Within,
    /// Beyond, with degrees of freedom given way to keep the legs off
    /// their stops: what the platform could still compensate.
    Partial,
    Beyond,
    Lost,
    Failed,
}

impl Verdict {
    fn colour(self) -> RGBColor {
        match self {
            Verdict::Within => RGBColor(120, 200, 120),
            Verdict::Partial => RGBColor(140, 180, 230),
            Verdict::Beyond => RGBColor(245, 190, 90),
            Verdict::Lost => RGBColor(220, 90, 80),
            Verdict::Failed => RGBColor(170, 170, 170),
        }
    }
}

/// One panel of a map: rows (top to bottom) by columns of (verdict, text).
pub struct MapPanel {
    pub title: String,
    pub row_label: String,
    pub column_label: String,
    pub rows: Vec<String>,
    pub columns: Vec<String>,
    pub cells: Vec<Vec<(Verdict, String)>>,
}

fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    p: &MapPanel,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (n_rows, n_cols) = (p.rows.len(), p.columns.len());
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FAMILY, 17))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..n_cols as f64, 0.0..n_rows as f64)
        .map_err(err)?;
    let (rows, columns) = (p.rows.clone(), p.columns.clone());
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&p.column_label)
        .y_desc(&p.row_label)
        .x_labels(n_cols * 2 + 1)
        .y_labels(n_rows * 2 + 1)
        .x_label_formatter(&|x| label_at(&columns, *x))
        .y_label_formatter(&|y| label_at(&rows, *y))
        .label_style((FAMILY, 13))
        .draw()
        .map_err(err)?;
    for (i, row) in p.cells.iter().enumerate() {
        for (j, (verdict, text)) in row.iter().enumerate() {
            let (x, y) = (j as f64, i as f64);
            chart
                .draw_series([Rectangle::new(
                    [(x + 0.02, y + 0.02), (x + 0.98, y + 0.98)],
                    verdict.colour().filled(),
                )])
                .map_err(err)?;
            for (k, line) in text.lines().enumerate() {
                chart
                    .draw_series([Text::new(
                        line.to_string(),
                        (x + 0.08, y + 0.75 - 0.3 * k as f64),
                        (FAMILY, 12),
                    )])
                    .map_err(err)?;
            }
        }
    }
    Ok(())
}

/// The label of the cell whose centre is at `x` (none between cells).
fn label_at(labels: &[String], x: f64) -> String {
    let k = x - 0.5;
    if k >= 0.0 && (k - k.round()).abs() < 1e-6 {
        labels.get(k.round() as usize).cloned().unwrap_or_default()
    } else {
        String::new()
    }
}

/// A PNG of map panels side by side, with a legend of the verdicts.
pub fn write_map(
    path: &Path,
    title: &str,
    panels: &[MapPanel],
    legend: &str,
) -> Result<PathBuf, String> {
    init_font()?;
    let cols = panels.len().max(1);
    let size = (520 * cols as u32, 480);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, (FAMILY, 20)).map_err(err)?;
    let (maps, key) = root.split_vertically(420);
    for (area, panel) in maps.split_evenly((1, cols)).iter().zip(panels) {
        draw_map(area, panel)?;
    }
    key.draw(&Text::new(legend.to_string(), (12, 4), (FAMILY, 13)))
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(path.to_path_buf())
}

/// One curve of the transmissibility section: position and attitude
/// attenuation against frequency, both as log10.
pub struct Curve<'a> {
    pub variant: &'a str,
    pub dof: &'a str,
    pub position: Vec<(f64, f64)>,
    pub attitude: Vec<(f64, f64)>,
}

/// A motion spectrum drawn on the transmissibility axes: its peak at the
/// top of each panel, the decades below it down to 1e-3 of the peak.
pub struct SeaOverlay<'a> {
    pub label: &'a str,
    /// (log10 f, density over its peak), translations and rotations.
    pub position: Vec<(f64, f64)>,
    pub attitude: Vec<(f64, f64)>,
}

/// Decades of the sea's spectrum drawn below its peak.
pub const SEA_DECADES: f64 = 3.0;

/// `sea`'s points on a panel whose curves reach `top` (log10): `top +
/// log10(S / S_peak)`, the decades below [`SEA_DECADES`] left out.
fn sea_series<'a>(label: &'a str, sea: &[(f64, f64)], top: f64) -> Series<'a> {
    Series {
        label,
        points: sea
            .iter()
            .map(|(x, s)| (*x, top + s.log10()))
            .filter(|(_, y)| y.is_finite() && *y >= top - SEA_DECADES)
            .collect(),
    }
}

/// The transmissibility curves, one panel per variant and quantity, into
/// `dir/file`, with the sea's spectrum on the same axes.
pub fn write_transmissibility(
    dir: &Path,
    file: &str,
    lines: &[Curve],
    sea: &SeaOverlay,
) -> Result<PathBuf, String> {
    init_font()?;
    let mut variants: Vec<&str> = lines.iter().map(|l| l.variant).collect();
    variants.dedup();
    let mut panels = Vec::new();
    for v in &variants {
        for (what, attitude) in [("position", false), ("attitude", true)] {
            let mut series: Vec<Series> = lines
                .iter()
                .filter(|l| l.variant == *v)
                .map(|l| Series {
                    label: l.dof,
                    points: if attitude {
                        l.attitude.clone()
                    } else {
                        l.position.clone()
                    },
                })
                .collect();
            let top = series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
                .fold(1.0, f64::max);
            let spectrum = if attitude {
                &sea.attitude
            } else {
                &sea.position
            };
            series.push(sea_series(sea.label, spectrum, top));
            panels.push(Panel {
                title: format!("{what}: {v}"),
                x_label: "log10 f (Hz)",
                y_label: "log10 attenuation",
                series,
            });
        }
    }
    let path = dir.join(file);
    figure(
        &path,
        "Transmissibility: uncontrolled / controlled RMS error, deck moving in one DOF",
        (variants.len(), 2),
        &panels,
    )?;
    Ok(path)
}
