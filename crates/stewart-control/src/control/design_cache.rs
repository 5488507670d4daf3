//! The design cache: a synthesis is a pure function of its inputs, so the
//! gains of every design solved in this process are kept, keyed by the exact
//! bits of every input the synthesis reads. Instances that share a design
//! (a sweep over plant parameters, a master that re-initializes, a restored
//! FMU state, 64 instances initialized at once in threads) then solve it
//! once. `Gains::solve_time` stays what the solve cost when it ran. The cache
//! lives as long as the library is loaded.

use super::controller::{ControllerParams, Gains};
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// Every input of [`ControllerParams::synthesize`], as the bits of its
/// numbers in a fixed order: equal keys give equal designs.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct DesignKey(Vec<u64>);

impl DesignKey {
    pub fn of(p: &ControllerParams) -> Self {
        let mut x: Vec<f64> = vec![p.mass, p.design_friction];
        x.extend(p.inertia.iter());
        for joint in p.geometry.top.iter().chain(p.geometry.base.iter()) {
            x.extend(joint.iter());
        }
        x.push(p.harmonics.len() as f64);
        x.extend(&p.harmonics);
        for r in [p.region_translation, p.region_rotation] {
            x.extend([r.radius, r.centre, r.xi]);
        }
        let l2 = p.l2;
        x.extend([l2.rho, l2.a, l2.b1, l2.b2, l2.nu, l2.rho1, l2.rho2]);
        x.extend(p.p_ref.iter());
        x.extend(p.q_ref.iter());
        Self(x.iter().map(|v| v.to_bits()).collect())
    }
}

/// One design: solved once, by the first caller; callers asking for the
/// same design meanwhile wait for it, callers for other designs do not.
type Slot = Arc<OnceLock<Result<Gains, String>>>;

fn slot(key: DesignKey) -> Slot {
    static CACHE: OnceLock<Mutex<HashMap<DesignKey, Slot>>> = OnceLock::new();
    let map = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let mut map = map.lock().unwrap_or_else(|e| e.into_inner());
    map.entry(key).or_default().clone()
}

static HITS: AtomicU64 = AtomicU64::new(0);
static SOLVES: AtomicU64 = AtomicU64::new(0);

/// How many designs this process took from the cache and how many it solved.
pub fn stats() -> (u64, u64) {
    (HITS.load(Ordering::Relaxed), SOLVES.load(Ordering::Relaxed))
}

/// Where a design came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    Cache,
    Solved,
}

/// The gains of `p`: from the cache, or synthesized and then kept. The
/// synthesis is deterministic, so a failure is kept too and reported again.
pub fn gains(p: &ControllerParams) -> Result<(Gains, Source), String> {
    let slot = slot(DesignKey::of(p));
    let mut source = Source::Cache;
    let result = slot.get_or_init(|| {
        source = Source::Solved;
        SOLVES.fetch_add(1, Ordering::Relaxed);
        p.synthesize()
    });
    if source == Source::Cache {
        HITS.fetch_add(1, Ordering::Relaxed);
    }
    result.clone().map(|g| (g, source))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_design_is_solved_once_and_any_input_change_is_a_new_design() {
        // A design no other test asks for.
        let p = ControllerParams {
            design_friction: 47.0,
            ..ControllerParams::default()
        };
        let (a, first) = gains(&p).unwrap();
        let (b, second) = gains(&p).unwrap();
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
            ..ControllerParams::default()
        };
        let sources: Vec<Source> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..6).map(|_| s.spawn(|| gains(&p).unwrap().1)).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let solved = sources.iter().filter(|s| **s == Source::Solved).count();
        assert_eq!(solved, 1, "{sources:?}");
    }
}
