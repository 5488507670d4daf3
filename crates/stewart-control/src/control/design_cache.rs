//! The design cache: a synthesis is a pure function of its inputs, so the
//! gains of every design solved in this process are kept, keyed by the exact
//! bits of every input the synthesis reads. Instances that share a design
//! (a sweep over plant parameters, a master that re-initializes, a restored
//! FMU state, 64 instances initialized at once in threads) then solve it
//! once. `Gains::solve_time` stays what the solve cost when it ran. The cache
//! lives as long as the library is loaded.

use super::params::{ControllerParams, Mode};
use super::synthesis::{DesignKey, Gains};
use std::collections::HashMap;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// One design: solved once, by the first caller; callers asking for the
/// same design meanwhile wait for it, callers for other designs do not.
type Slot = Arc<OnceLock<Result<Gains, String>>>;

fn slots() -> std::sync::MutexGuard<'static, HashMap<DesignKey, Slot>> {
    static CACHE: OnceLock<Mutex<HashMap<DesignKey, Slot>>> = OnceLock::new();
    let map = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    map.lock().unwrap_or_else(|e| e.into_inner())
}

fn slot(key: DesignKey) -> Slot {
    slots().entry(key).or_default().clone()
}

static HITS: AtomicU64 = AtomicU64::new(0);
static SOLVES: AtomicU64 = AtomicU64::new(0);

/// How many designs this process took from the cache and how many it solved.
pub fn stats() -> (u64, u64) {
    (HITS.load(Ordering::Relaxed), SOLVES.load(Ordering::Relaxed))
}

/// Where a design came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// This process's memory.
    Cache,
    /// The design directory (the controller's `design_cache_dir`).
    Disk,
    Solved,
    /// The design a restored FMU state carried.
    State,
    /// Solved because the directory's file for it could not be used (why);
    /// the file was replaced.
    Replaced(String),
}

impl Source {
    /// `design_source`'s code: 0 solved, 1 from memory, 2 from the
    /// directory, 3 from a restored FMU state.
    pub fn code(&self) -> i32 {
        match self {
            Source::Solved | Source::Replaced(_) => 0,
            Source::Cache => 1,
            Source::Disk => 2,
            Source::State => 3,
        }
    }
}

/// Solves `p`, or with a design directory `dir` first looks there and
/// saves what it solves.
fn solve_or_load(
    p: &ControllerParams,
    dir: Option<&Path>,
    key: &DesignKey,
) -> (Result<Gains, String>, Source) {
    use super::design_store::{load, save, Stored};
    let n_gains = 2 * p.harmonics.len() + 3;
    let mut source = Source::Solved;
    if let Some(dir) = dir {
        match load(dir, key, n_gains) {
            Stored::Found(g) => return (Ok(*g), Source::Disk),
            Stored::Absent => {}
            Stored::Unusable(why) => source = Source::Replaced(why),
        }
    }
    SOLVES.fetch_add(1, Ordering::Relaxed);
    let solved = p.synthesize();
    if let (Some(dir), Ok(g)) = (dir, &solved) {
        if let Err(e) = save(dir, key, g) {
            return (
                Err(format!(
                    "parameter 'design_cache_dir': cannot save the design: {e}"
                )),
                source,
            );
        }
    }
    (solved, source)
}

/// Solves `p` again, whatever this process or its design directory holds,
/// and keeps the result in place of it (saved in the directory): for a
/// stored design that does not hold up (its loop is not certified, `why`).
/// The source is [`Source::Replaced`].
pub fn solve_again(
    p: &ControllerParams,
    dir: Option<&Path>,
    why: &str,
) -> Result<(Gains, Source), String> {
    SOLVES.fetch_add(1, Ordering::Relaxed);
    let solved = p.synthesize()?;
    let key = DesignKey::of(p);
    if let Some(dir) = dir {
        super::design_store::save(dir, &key, &solved)
            .map_err(|e| format!("parameter 'design_cache_dir': cannot save the design: {e}"))?;
    }
    let fresh: Slot = Arc::new(OnceLock::from(Ok(solved.clone())));
    slots().insert(key, fresh);
    Ok((solved, Source::Replaced(why.to_string())))
}

/// Keeps `gains` as the design of `p` unless this process has one for it
/// already (a restored FMU state hands in the design it carries, so the
/// restore solves nothing); true when they were taken.
pub fn offer(p: &ControllerParams, gains: Gains) -> bool {
    slot(DesignKey::of(p)).set(Ok(gains)).is_ok()
}

/// The gains of `p`: from the cache, from the design directory `dir`, or
/// synthesized and then kept. The synthesis is deterministic, so a failure
/// is kept too and reported again.
pub fn gains(p: &ControllerParams, dir: Option<&Path>) -> Result<(Gains, Source), String> {
    let key = DesignKey::of(p);
    let slot = slot(key.clone());
    let mut source = Source::Cache;
    let result = slot.get_or_init(|| {
        let (result, from) = solve_or_load(p, dir, &key);
        source = from;
        result
    });
    if source == Source::Cache {
        HITS.fetch_add(1, Ordering::Relaxed);
    }
    result.clone().map(|g| (g, source))
}

/// The design the loop of `p` runs: the proposed mode's gains with where
/// they came from ([`gains`]); none for the modes without a design.
/// Parameters that do not validate are refused by name before anything is
/// solved.
pub fn design(p: &ControllerParams, dir: Option<&Path>) -> Result<Option<(Gains, Source)>, String> {
    p.validate().map_err(|e| e.to_string())?;
    match p.mode {
        Mode::Proposed => gains(p, dir).map(Some),
        Mode::InverseDynamics | Mode::GravityOnly => Ok(None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_design_is_solved_once_and_any_input_change_is_a_new_design() {
        // A design no other test asks for.
        let p = ControllerParams {
            design_friction: 47.0,
            ..ControllerParams::reference()
        };
        let (a, first) = gains(&p, None).unwrap();
        let (b, second) = gains(&p, None).unwrap();
        assert_eq!((first, second), (Source::Solved, Source::Cache));
        assert_eq!(a.translation[0].k, b.translation[0].k);
        assert_eq!(a.rotation[2].k, b.rotation[2].k);
        assert_eq!(a.solve_time, b.solve_time);
        let mut q = p.clone();
        q.mass *= 1.0 + f64::EPSILON;
        assert_ne!(DesignKey::of(&p), DesignKey::of(&q));
        let mut r = p.clone();
        r.kp += 1.0; // not a design input: the inverse dynamics gains
        assert_eq!(DesignKey::of(&p), DesignKey::of(&r));
    }

    #[test]
    fn threads_asking_for_one_new_design_share_one_solve() {
        let p = ControllerParams {
            design_friction: 45.0,
            ..ControllerParams::reference()
        };
        let sources: Vec<Source> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..6)
                .map(|_| s.spawn(|| gains(&p, None).unwrap().1))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let solved = sources.iter().filter(|s| **s == Source::Solved).count();
        assert_eq!(solved, 1, "{sources:?}");
    }

    /// A design saved in a directory comes back bit-exact in another
    /// process (here: straight from the store), a file of another design or
    /// a corrupt one is not used, and a fresh directory is filled on solve.
    #[test]
    fn a_design_directory_gives_designs_back_bit_exact_and_refuses_bad_files() {
        use super::super::design_store::{load, path, save, Stored};
        let dir = std::env::temp_dir().join(format!("design_store_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = ControllerParams {
            design_friction: 43.0,
            ..ControllerParams::reference()
        };
        let key = DesignKey::of(&p);
        let (g, source) = gains(&p, Some(&dir)).unwrap();
        assert_eq!(source, Source::Solved);
        assert!(path(&dir, &key).exists(), "solved and saved");
        let back = match load(&dir, &key, 7) {
            Stored::Found(g) => g,
            Stored::Absent => panic!("absent"),
            Stored::Unusable(why) => panic!("{why}"),
        };
        for (a, b) in g
            .translation
            .iter()
            .chain(&g.rotation)
            .zip(back.translation.iter().chain(&back.rotation))
        {
            assert!(a
                .k
                .iter()
                .zip(b.k.iter())
                .all(|(x, y)| x.to_bits() == y.to_bits()));
            assert_eq!(a.poles, b.poles);
        }
        assert_eq!(g.solve_time.to_bits(), back.solve_time.to_bits());
        // Another design's key in the same file name is refused.
        let other = DesignKey::of(&ControllerParams::reference());
        save(&dir, &other, &g).unwrap();
        std::fs::rename(path(&dir, &other), path(&dir, &key)).unwrap();
        assert!(
            matches!(load(&dir, &key, 7), Stored::Unusable(why) if why.contains("another design"))
        );
        // A truncated file is refused, wrong gain rows too.
        save(&dir, &key, &g).unwrap();
        let text = std::fs::read_to_string(path(&dir, &key)).unwrap();
        std::fs::write(path(&dir, &key), &text[..text.len() / 2]).unwrap();
        assert!(matches!(load(&dir, &key, 7), Stored::Unusable(_)));
        save(&dir, &key, &g).unwrap();
        assert!(matches!(load(&dir, &key, 9), Stored::Unusable(why) if why.contains("gain row")));
        // One mantissa bit of one gain, or of the key, changed in the file:
        // the checksum refuses it.
        for field in ["gain", "key"] {
            save(&dir, &key, &g).unwrap();
            let mut file: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(path(&dir, &key)).unwrap()).unwrap();
            let word = match field {
                "gain" => &mut file["rotation"][1]["k"][2],
                _ => &mut file["key"][0],
            };
            *word = (word.as_u64().unwrap() ^ 1).into();
            std::fs::write(path(&dir, &key), file.to_string()).unwrap();
            let refused = match load(&dir, &key, 7) {
                Stored::Unusable(why) => why,
                _ => String::new(),
            };
            let expected = if field == "gain" {
                "checksum"
            } else {
                "another design"
            };
            assert!(refused.contains(expected), "{field}: {refused}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_design_as_words_comes_back_bit_exact_and_is_offered_once() {
        use super::super::design_store::{from_words, to_words};
        let p = ControllerParams {
            design_friction: 41.5,
            ..ControllerParams::reference()
        };
        let (g, _) = gains(&p, None).unwrap();
        let words = to_words(&g);
        let back = from_words(&words, 7).unwrap();
        assert_eq!(to_words(&back), words, "every number to the bit");
        assert!(from_words(&words[1..], 7).is_err());
        assert!(from_words(&words[..words.len() - 1], 7).is_err());
        let mut longer = words.clone();
        longer.push(0);
        assert!(from_words(&longer, 7).is_err());
        assert!(from_words(&words, 9).is_err());
        let mut bad = words.clone();
        bad[0] = f64::NAN.to_bits();
        assert!(from_words(&bad, 7).is_err(), "a non-finite gain is refused");
        // The process has this design: an offered copy is not taken.
        assert!(!offer(&p, back.clone()));
        let fresh = ControllerParams {
            design_friction: 41.25,
            ..p
        };
        assert!(offer(&fresh, back));
        assert_eq!(gains(&fresh, None).unwrap().1, Source::Cache);
    }

    /// A scheduled design's gain slopes travel with it, to the bit, in
    /// words and in a design file; a slope of the wrong length is refused;
    /// the range is part of the key.
    #[test]
    fn a_scheduled_design_keeps_its_slopes() {
        use super::super::design_store::{from_words, load, save, to_words, Stored};
        let p = ControllerParams {
            resonator_range: 1.5,
            ..ControllerParams::reference()
        };
        assert_ne!(
            DesignKey::of(&p),
            DesignKey::of(&ControllerParams::reference())
        );
        let (g, _) = gains(&p, None).unwrap();
        assert!(g
            .translation
            .iter()
            .chain(&g.rotation)
            .all(|a| a.k_schedule.is_some()));
        let words = to_words(&g);
        let back = from_words(&words, 7).unwrap();
        assert_eq!(to_words(&back), words);
        assert_eq!(back.rotation[2].k_schedule, g.rotation[2].k_schedule);
        let dir = std::env::temp_dir().join(format!("scheduled-design-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let key = DesignKey::of(&p);
        save(&dir, &key, &g).unwrap();
        match load(&dir, &key, 7) {
            Stored::Found(d) => assert_eq!(to_words(&d), words),
            _ => panic!("not found"),
        }
        let mut short = g.clone();
        short.translation[0].k_schedule = Some(nalgebra::DVector::zeros(3));
        save(&dir, &key, &short).unwrap();
        assert!(matches!(load(&dir, &key, 7), Stored::Unusable(why) if why.contains("slope")));
        assert!(from_words(&to_words(&short), 7).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
