//! Designs on disk: a directory (the controller's `design_cache_dir`) that
//! keeps every design solved with it, so that processes which share a
//! design (the runs of a sweep on many workers) solve it once. One JSON file
//! per design, named by a 64-bit FNV-1a hash of its [`DesignKey`]; the file
//! holds the whole key (a file whose key differs is not used) and every
//! number as the bits of its f64, so a design comes back bit-exact, and a
//! checksum (FNV-1a, 64 bits) over the key's words and the design's
//! ([`to_words`]), so a file changed by anything but this library (one bit
//! of one gain is enough) is not used. Files are written to a temporary
//! name and renamed, so a reader never sees half a file; a file that does
//! not parse or check is replaced.

use super::region::Region;
use super::synthesis::{DesignKey, Gains};
use super::translational::AxisDesign;
use nalgebra::{Complex, DVector};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The file layout's version.
const FORMAT: u32 = 3;

#[derive(Serialize, Deserialize)]
struct AxisFile {
    k: Vec<u64>,
    mu: u64,
    poles: Vec<(u64, u64)>,
    solve_time: u64,
    region: [u64; 3],
    /// A scheduled design's gain slope; empty for a fixed design.
    k_schedule: Vec<u64>,
}

#[derive(Serialize, Deserialize)]
struct DesignFile {
    format: u32,
    key: Vec<u64>,
    translation: Vec<AxisFile>,
    rotation: Vec<AxisFile>,
    mu: u64,
    slowest_pole: u64,
    solve_time: u64,
    /// [`checksum`] of the key and the design.
    checksum: u64,
}

fn bits(x: f64) -> u64 {
    x.to_bits()
}

fn finite(b: u64) -> Result<f64, String> {
    let x = f64::from_bits(b);
    if x.is_finite() {
        Ok(x)
    } else {
        Err("a number is not finite".into())
    }
}

fn axis_file(d: &AxisDesign) -> AxisFile {
    AxisFile {
        k: d.k.iter().copied().map(bits).collect(),
        mu: bits(d.mu),
        poles: d.poles.iter().map(|p| (bits(p.re), bits(p.im))).collect(),
        solve_time: bits(d.solve_time),
        region: [d.region.radius, d.region.centre, d.region.xi].map(bits),
        k_schedule: d
            .k_schedule
            .iter()
            .flat_map(|k| k.iter().copied().map(bits))
            .collect(),
    }
}

fn axis(f: &AxisFile) -> Result<AxisDesign, String> {
    let numbers = |words: &[u64]| {
        words
            .iter()
            .map(|b| finite(*b))
            .collect::<Result<Vec<_>, _>>()
    };
    let k = numbers(&f.k)?;
    let k_schedule = match f.k_schedule.len() {
        0 => None,
        n if n == k.len() => Some(DVector::from_vec(numbers(&f.k_schedule)?)),
        n => {
            return Err(format!(
                "a gain slope is {n} long, its gain row {}",
                k.len()
            ))
        }
    };
    let poles = f
        .poles
        .iter()
        .map(|(re, im)| Ok(Complex::new(finite(*re)?, finite(*im)?)))
        .collect::<Result<Vec<_>, String>>()?;
    // The gains and poles are checked; mu (infinite for a gain-bound
    // design) and the rest are carried as they were.
    Ok(AxisDesign {
        k: DVector::from_vec(k),
        mu: f64::from_bits(f.mu),
        poles,
        solve_time: f64::from_bits(f.solve_time),
        region: Region {
            radius: f64::from_bits(f.region[0]),
            centre: f64::from_bits(f.region[1]),
            xi: f64::from_bits(f.region[2]),
        },
        k_schedule,
    })
}

fn three(files: &[AxisFile], n_gains: usize) -> Result<[AxisDesign; 3], String> {
    if files.len() != 3 {
        return Err(format!("{} axes, expected 3", files.len()));
    }
    let a = [axis(&files[0])?, axis(&files[1])?, axis(&files[2])?];
    if a.iter().any(|d| d.k.len() != n_gains) {
        return Err(format!("a gain row is not {n_gains} long"));
    }
    Ok(a)
}

/// An axis as words: the gain row, mu, the number of poles, the poles
/// (re, im), the solve time, the region, the gain slope's length and the
/// slope.
fn axis_words(f: AxisFile) -> impl Iterator<Item = u64> {
    let count = f.poles.len() as u64;
    let poles = f.poles.into_iter().flat_map(|(re, im)| [re, im]);
    let slope = f.k_schedule.len() as u64;
    f.k.into_iter()
        .chain([f.mu, count])
        .chain(poles)
        .chain([f.solve_time])
        .chain(f.region)
        .chain([slope])
        .chain(f.k_schedule)
}

/// Reads one axis [`axis_words`] wrote from the front of `w`; the rest.
fn words_axis(w: &[u64], n_gains: usize) -> Result<(AxisFile, &[u64]), String> {
    let short = || "the design's words end early".to_string();
    let head = w.get(..n_gains + 2).ok_or_else(short)?;
    let count = usize::try_from(head[n_gains + 1])
        .ok()
        .filter(|c| *c <= 4 * n_gains)
        .ok_or("a pole count out of range")?;
    let poles = w
        .get(n_gains + 2..n_gains + 2 + 2 * count)
        .ok_or_else(short)?;
    let rest = &w[n_gains + 2 + 2 * count..];
    let tail = rest.get(..5).ok_or_else(short)?;
    let slope = match tail[4] {
        0 => 0,
        n if n == n_gains as u64 => n_gains,
        _ => return Err("a gain slope's length out of range".into()),
    };
    let k_schedule = rest.get(5..5 + slope).ok_or_else(short)?.to_vec();
    let file = AxisFile {
        k: head[..n_gains].to_vec(),
        mu: head[n_gains],
        poles: poles.chunks(2).map(|c| (c[0], c[1])).collect(),
        solve_time: tail[0],
        region: [tail[1], tail[2], tail[3]],
        k_schedule,
    };
    Ok((file, &rest[5 + slope..]))
}

/// A design as the bits of its numbers, for an FMU state to carry: the six
/// axes (translation x, y, z, rotation x, y, z), then mu, the slowest pole
/// and the solve time.
pub fn to_words(g: &Gains) -> Vec<u64> {
    g.translation
        .iter()
        .chain(g.rotation.iter())
        .flat_map(|d| axis_words(axis_file(d)))
        .chain([g.mu, g.slowest_pole, g.solve_time].map(bits))
        .collect()
}

/// The design [`to_words`] wrote (gain rows `n_gains` long), checked as a
/// design file is; every word must be used.
pub fn from_words(w: &[u64], n_gains: usize) -> Result<Gains, String> {
    let mut files = Vec::with_capacity(6);
    let mut rest = w;
    for _ in 0..6 {
        let (file, after) = words_axis(rest, n_gains)?;
        files.push(file);
        rest = after;
    }
    let [mu, slowest_pole, solve_time] = rest else {
        return Err(format!("{} words after the axes, expected 3", rest.len()));
    };
    Ok(Gains {
        translation: three(&files[..3], n_gains)?,
        rotation: three(&files[3..], n_gains)?,
        mu: f64::from_bits(*mu),
        slowest_pole: finite(*slowest_pole)?,
        solve_time: f64::from_bits(*solve_time),
    })
}

/// FNV-1a (64 bits) over the bytes of `words`.
fn fnv1a<'a>(words: impl IntoIterator<Item = &'a u64>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for word in words {
        for byte in word.to_le_bytes() {
            h ^= u64::from(byte);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// The checksum a design file and an FMU state carry: FNV-1a over the
/// key's words, then the design's ([`to_words`]). It finds corruption, not
/// intent: anyone can compute it.
pub fn checksum(key: &DesignKey, design: &[u64]) -> u64 {
    fnv1a(key.words().iter().chain(design))
}

/// [`to_words`] followed by the [`checksum`] with `key`: what an FMU state
/// carries, so that a restore takes the design only for the parameters it
/// was solved for and only as it was solved.
pub fn to_sealed_words(key: &DesignKey, g: &Gains) -> Vec<u64> {
    let mut words = to_words(g);
    words.push(checksum(key, &words));
    words
}

/// The design [`to_sealed_words`] wrote for `key`; refused when its
/// checksum does not match (another design's parameters, or altered).
pub fn from_sealed_words(key: &DesignKey, w: &[u64], n_gains: usize) -> Result<Gains, String> {
    let Some((stored, design)) = w.split_last() else {
        return Err("the design's words are missing".into());
    };
    let actual = checksum(key, design);
    if actual != *stored {
        return Err(format!(
            "its checksum {actual:016x} does not match the stored {stored:016x}: it was solved for other design parameters or altered"
        ));
    }
    from_words(design, n_gains)
}

/// FNV-1a over the key's bits: the file name.
fn file_name(key: &DesignKey) -> String {
    format!("design-{:016x}.json", fnv1a(key.words()))
}

/// Where `key`'s design lives in `dir`.
pub fn path(dir: &Path, key: &DesignKey) -> PathBuf {
    dir.join(file_name(key))
}

/// Outcome of looking a design up on disk.
pub enum Stored {
    /// The design, bit-exact as saved.
    Found(Box<Gains>),
    Absent,
    /// A file is there but cannot be used (why): it will be replaced.
    Unusable(String),
}

/// The design of `key` in `dir`, if a usable file holds it; `n_gains` is
/// the length of every gain row the design must have.
pub fn load(dir: &Path, key: &DesignKey, n_gains: usize) -> Stored {
    let file = path(dir, key);
    let text = match std::fs::read_to_string(&file) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Stored::Absent,
        Err(e) => return Stored::Unusable(format!("{}: {e}", file.display())),
    };
    let parsed = serde_json::from_str::<DesignFile>(&text)
        .map_err(|e| e.to_string())
        .and_then(|f| {
            if f.format != FORMAT {
                return Err(format!("format {} (expected {FORMAT})", f.format));
            }
            if f.key != key.words() {
                return Err("it holds another design (hash collision)".into());
            }
            let g = Gains {
                translation: three(&f.translation, n_gains)?,
                rotation: three(&f.rotation, n_gains)?,
                mu: f64::from_bits(f.mu),
                slowest_pole: finite(f.slowest_pole)?,
                solve_time: f64::from_bits(f.solve_time),
            };
            let actual = checksum(key, &to_words(&g));
            if actual != f.checksum {
                return Err(format!(
                    "its checksum {actual:016x} does not match the stored {:016x}: the file was altered or corrupted",
                    f.checksum
                ));
            }
            Ok(g)
        });
    match parsed {
        Ok(g) => Stored::Found(Box::new(g)),
        Err(e) => Stored::Unusable(format!("{}: {e}", file.display())),
    }
}

/// Saves `gains` as `key`'s design in `dir` (write, then rename).
pub fn save(dir: &Path, key: &DesignKey, gains: &Gains) -> Result<(), String> {
    let file = DesignFile {
        format: FORMAT,
        key: key.words().to_vec(),
        translation: gains.translation.iter().map(axis_file).collect(),
        rotation: gains.rotation.iter().map(axis_file).collect(),
        mu: bits(gains.mu),
        slowest_pole: bits(gains.slowest_pole),
        solve_time: bits(gains.solve_time),
        checksum: checksum(key, &to_words(gains)),
    };
    let text = serde_json::to_string(&file).map_err(|e| e.to_string())?;
    let target = path(dir, key);
    let tmp = target.with_extension(format!("tmp{}", std::process::id()));
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, &target))
        .map_err(|e| format!("{}: {e}", target.display()))
}
