//! Response amplitude operators: a vessel's first-order motion per metre of
//! wave amplitude, per wave frequency and heading, read from a CSV table.
//!
//! Format (docs/ship.md, "RAO tables"): lines starting with '#' are comments; a
//! header row `omega_rad_s, heading_deg`, then for each degree of freedom
//! `<dof>_amp_<unit>, <dof>_phase_deg` for surge, sway, heave (m per m) and
//! roll, pitch, yaw (rad per m), in that order; one row per frequency and
//! heading, every combination present. Ship axes (Fossen): x forward,
//! y starboard, z down, about the centre of gravity. Heading: the direction
//! the waves travel toward, from the bow toward starboard (0 following seas,
//! 180 head seas). Response x_j(t) = amp_j a cos(w t + phi + phase_j) for the
//! wave elevation a cos(w t + phi) at the centre of gravity. A table whose
//! headings stop at 180 is mirrored for a hull symmetric port-starboard.

use nalgebra::Complex;
use std::path::Path;

pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
const UNITS: [&str; 6] = [
    "m_per_m",
    "m_per_m",
    "m_per_m",
    "rad_per_m",
    "rad_per_m",
    "rad_per_m",
];
/// Sign of each degree of freedom in the port-starboard mirror image.
const MIRROR: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];

/// The default table: the generic offshore vessel of scripts/rao_capytaine.py.
pub const GENERIC_VESSEL: &str = include_str!("../../../data/rao/generic_vessel.csv");

pub type Response = [Complex<f64>; 6];

/// Largest RAO file read (a table of 1000 frequencies x 360 headings is 50 MB).
pub const MAX_FILE_BYTES: u64 = 64 << 20;

#[derive(Clone, Debug, PartialEq)]
pub struct RaoTable {
    /// Wave frequencies (rad/s), ascending.
    pub omegas: Vec<f64>,
    /// Headings (deg), ascending within [0, 360).
    pub headings: Vec<f64>,
    /// values[ih * omegas.len() + iw].
    values: Vec<Response>,
}

/// The column names of the header, in order.
pub fn header() -> Vec<String> {
    let mut h = vec!["omega_rad_s".to_string(), "heading_deg".to_string()];
    for (d, u) in DOF_NAMES.iter().zip(UNITS) {
        h.push(format!("{d}_amp_{u}"));
        h.push(format!("{d}_phase_deg"));
    }
    h
}

fn sorted_unique(mut x: Vec<f64>) -> Vec<f64> {
    x.sort_by(f64::total_cmp);
    x.dedup();
    x
}

impl RaoTable {
    /// The shipped generic offshore vessel.
    pub fn generic_vessel() -> Self {
        Self::parse(GENERIC_VESSEL).expect("the shipped RAO table parses")
    }

    /// Reads a table from a regular file of at most [`MAX_FILE_BYTES`].
    pub fn from_file(path: &Path) -> Result<Self, String> {
        let meta =
            std::fs::metadata(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        if !meta.is_file() || meta.len() > MAX_FILE_BYTES {
            return Err(format!(
                "{} is not a regular file of at most {MAX_FILE_BYTES} bytes",
                path.display()
            ));
        }
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses a table; an error names the row and column at fault.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let found: Vec<String> = reader
            .headers()
            .map_err(|e| format!("header: {e}"))?
            .iter()
            .map(str::to_string)
            .collect();
        if found != header() {
            return Err(format!(
                "the header must be '{}', got '{}'",
                header().join(","),
                found.join(",")
            ));
        }
        let mut rows = Vec::new();
        for (k, record) in reader.records().enumerate() {
            let record = record.map_err(|e| format!("row {}: {e}", k + 1))?;
            rows.push(parse_row(&record, k + 1)?);
        }
        Self::from_rows(&rows)
    }

    /// A table from (omega, heading, response) rows.
    pub fn from_rows(rows: &[(f64, f64, Response)]) -> Result<Self, String> {
        let omegas = sorted_unique(rows.iter().map(|r| r.0).collect());
        let given = sorted_unique(rows.iter().map(|r| r.1).collect());
        if omegas.len() < 2 || omegas[0] <= 0.0 {
            return Err("needs at least two positive frequencies".into());
        }
        if given.first() != Some(&0.0) || given.iter().any(|h| *h >= 360.0) {
            return Err(format!(
                "headings must start at 0 and stay below 360 deg, got {given:?}"
            ));
        }
        let nw = omegas.len();
        if rows.len() != nw * given.len() {
            return Err(format!(
                "{} rows for {} frequencies x {} headings: every combination must appear once",
                rows.len(),
                nw,
                given.len()
            ));
        }
        let mut values = vec![[Complex::new(f64::NAN, 0.0); 6]; rows.len()];
        for (w, h, x) in rows {
            let iw = omegas.partition_point(|o| o < w);
            let ih = given.partition_point(|o| o < h);
            values[ih * nw + iw] = *x;
        }
        if values.iter().any(|x| x[0].re.is_nan()) {
            return Err("a frequency-heading combination appears twice".into());
        }
        let mut table = Self {
            omegas,
            headings: given,
            values,
        };
        if *table.headings.last().unwrap() == 180.0 {
            table.mirror();
        }
        Ok(table)
    }

    /// Adds the headings (180, 360) as mirror images of (0, 180).
    fn mirror(&mut self) {
        let nw = self.omegas.len();
        let n = self.headings.len();
        for ih in (1..n - 1).rev() {
            self.headings.push(360.0 - self.headings[ih]);
            for iw in 0..nw {
                let x = self.values[ih * nw + iw];
                self.values.push(std::array::from_fn(|j| x[j] * MIRROR[j]));
            }
        }
    }

    fn at_heading_index(&self, ih: usize, omega: f64) -> Response {
        let nw = self.omegas.len();
        let row = &self.values[ih * nw..(ih + 1) * nw];
        if omega > self.omegas[nw - 1] {
            return [Complex::new(0.0, 0.0); 6];
        }
        let iw = self.omegas.partition_point(|o| *o < omega);
        if iw == 0 {
            return row[0];
        }
        let (w0, w1) = (self.omegas[iw - 1], self.omegas[iw]);
        let s = (omega - w0) / (w1 - w0);
        std::array::from_fn(|j| row[iw - 1][j] * (1.0 - s) + row[iw][j] * s)
    }

    /// The complex response per metre of wave amplitude at `omega` (rad/s)
    /// and `heading_deg`: linear in frequency and in heading (periodic);
    /// below the lowest frequency the lowest row, above the highest zero
    /// (short waves do not move the vessel).
    pub fn at(&self, omega: f64, heading_deg: f64) -> Response {
        let h = heading_deg.rem_euclid(360.0);
        let n = self.headings.len();
        let ih = self.headings.partition_point(|x| *x <= h) - 1;
        let (h0, h1, next) = if ih + 1 < n {
            (self.headings[ih], self.headings[ih + 1], ih + 1)
        } else {
            (self.headings[ih], 360.0, 0)
        };
        let s = (h - h0) / (h1 - h0);
        let (a, b) = (
            self.at_heading_index(ih, omega),
            self.at_heading_index(next, omega),
        );
        std::array::from_fn(|j| a[j] * (1.0 - s) + b[j] * s)
    }
}

/// Highest wave frequency a table may hold (rad/s): a period of 0.31 s,
/// shorter than any wave a vessel's first-order motion answers.
pub const MAX_OMEGA: f64 = 20.0;
/// Largest translational response (m per metre of wave amplitude): five
/// times the heave resonance of a lightly damped hull.
pub const MAX_TRANSLATION_RAO: f64 = 10.0;
/// Largest rotational response (rad per metre of wave amplitude): 115 deg
/// per metre, twenty times the shipped vessel's roll peak.
pub const MAX_ROTATION_RAO: f64 = 2.0;
/// Phases are accepted in either convention, [-180, 180] or [0, 360).
pub const PHASE_RANGE_DEG: (f64, f64) = (-360.0, 360.0);

/// A number as a person reads it: scientific notation when huge or tiny.
fn readable(v: f64) -> String {
    if v != 0.0 && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The physical range of column `c` of a row, and what bounds it.
fn cell_bounds(c: usize) -> (f64, f64, &'static str) {
    match c {
        0 => (0.0, MAX_OMEGA, "wave frequency in rad/s"),
        1 => (0.0, 359.999_999, "heading in deg, below 360"),
        2 | 4 | 6 => (0.0, MAX_TRANSLATION_RAO, "translation in m per m of wave"),
        8 | 10 | 12 => (0.0, MAX_ROTATION_RAO, "rotation in rad per m of wave"),
        _ => (PHASE_RANGE_DEG.0, PHASE_RANGE_DEG.1, "phase in deg"),
    }
}

fn parse_row(record: &csv::StringRecord, row: usize) -> Result<(f64, f64, Response), String> {
    let names = header();
    let mut x = [0.0; 14];
    for (c, v) in x.iter_mut().enumerate() {
        let field = record.get(c).unwrap_or("");
        *v = field
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                format!(
                    "row {row}, column '{}': '{field}' is not a finite number",
                    names[c]
                )
            })?;
    }
    for (c, v) in x.iter().enumerate() {
        let (lo, hi, what) = cell_bounds(c);
        if !(lo..=hi).contains(v) {
            return Err(format!(
                "row {row}, column '{}': {} is outside {lo} to {hi} ({what})",
                names[c],
                readable(*v)
            ));
        }
    }
    if x[0] == 0.0 {
        return Err(format!(
            "row {row}, column 'omega_rad_s': a wave frequency must be positive"
        ));
    }
    let response =
        std::array::from_fn(|j| Complex::from_polar(x[2 + 2 * j], x[3 + 2 * j].to_radians()));
    Ok((x[0], x[1], response))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny() -> String {
        let mut s = header().join(",") + "\n";
        for h in [0.0, 90.0, 180.0] {
            for w in [0.5, 1.0] {
                let sway = if h == 90.0 { 1.0 } else { 0.0 };
                s += &format!("{w},{h},1,0,{sway},-90,{w},0,0,0,0,0,0,0\n");
            }
        }
        s
    }

    #[test]
    fn a_table_interpolates_in_frequency_and_heading_and_mirrors_to_port() {
        let t = RaoTable::parse(&tiny()).unwrap();
        assert_eq!(t.headings, vec![0.0, 90.0, 180.0, 270.0]);
        assert!((t.at(0.75, 0.0)[2].re - 0.75).abs() < 1e-12);
        assert!((t.at(0.5, 45.0)[1] - Complex::new(0.0, -0.5)).norm() < 1e-12);
        // Waves toward port move the vessel to port: the sway sign flips.
        assert!((t.at(0.5, 270.0)[1] - Complex::new(0.0, 1.0)).norm() < 1e-12);
        assert!((t.at(0.5, -90.0)[1] - Complex::new(0.0, 1.0)).norm() < 1e-12);
        assert_eq!(t.at(0.1, 0.0)[2], t.at(0.5, 0.0)[2]);
        assert_eq!(t.at(1.5, 0.0)[2], Complex::new(0.0, 0.0));
    }

    #[test]
    fn bad_tables_name_the_row_and_the_column() {
        let bad = tiny().replace("1,0,0,-90,1,0", "1,0,0,-90,x,0");
        let e = RaoTable::parse(&bad).unwrap_err();
        assert!(
            e.contains("column 'heave_amp_m_per_m'") && e.contains("'x'"),
            "{e}"
        );
        let short: String = tiny().lines().take(6).collect::<Vec<_>>().join("\n");
        assert!(RaoTable::parse(&short)
            .unwrap_err()
            .contains("every combination"));
        let e = RaoTable::parse("omega,heading\n").unwrap_err();
        assert!(e.contains("the header must be"), "{e}");
        // Every cell has physical bounds, refused by row and column: a
        // response of 1e300 m per m once came out as 4.5e299 m behind OK.
        for (from, to, column) in [
            ("1,0,0,-90,1,0", "1,0,0,-90,1e300,0", "heave_amp_m_per_m"),
            ("1,0,0,-90,1,0", "1,0,0,-90,-1,0", "heave_amp_m_per_m"),
            ("1,0,0,-90,1,0", "1,0,0,-90,1,400", "heave_phase_deg"),
            ("1,0,0,-90,1,0,0", "1,0,0,-90,1,0,3", "roll_amp_rad_per_m"),
        ] {
            let e = RaoTable::parse(&tiny().replacen(from, to, 1)).unwrap_err();
            assert!(
                e.contains(&format!("row 2, column '{column}'")) && e.contains("outside"),
                "{e}"
            );
        }
        let e = RaoTable::parse(&tiny().replacen("0.5,0,", "25,0,", 1)).unwrap_err();
        assert!(e.contains("column 'omega_rad_s': 25 is outside"), "{e}");
        let e = RaoTable::parse(&tiny().replacen("0.5,0,", "0,0,", 1)).unwrap_err();
        assert!(e.contains("must be positive"), "{e}");
        let e = RaoTable::parse(&tiny().replacen("0.5,180,", "0.5,360,", 1)).unwrap_err();
        assert!(e.contains("column 'heading_deg': 360 is outside"), "{e}");
        let e = RaoTable::from_file(Path::new("/dev/zero")).unwrap_err();
        assert!(e.contains("not a regular file"), "{e}");
    }

    #[test]
    fn the_generic_vessel_parses_over_all_headings() {
        let t = RaoTable::generic_vessel();
        assert!(t.omegas.len() > 20 && t.headings.len() >= 24);
        assert_eq!(t.headings[0], 0.0);
    }
}
