//! Timing shared by the benchmarks: medians over repeated runs.

use std::time::Instant;

pub fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// Median seconds of `f` over `reps` runs, and the last run's result.
pub fn time<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut last = None;
    let times = (0..reps)
        .map(|_| {
            let t = Instant::now();
            last = Some(f());
            t.elapsed().as_secs_f64()
        })
        .collect();
    (median(times), last.expect("at least one run"))
}

/// As [`time`] after one untimed warm-up run.
pub fn time_warm<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    f();
    time(reps, f)
}
