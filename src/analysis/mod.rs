//! What a run's [`Recording`] says: errors from the reference stance, the
//! steady-state figures of section 5.3.3 and the spectra of Remark 5.1.

pub mod integrator_check;
pub mod metrics;
pub mod sweeps;
pub mod transmissibility;

use crate::analysis::metrics::{control_swing, integral_of_square, power_at, rms};
use crate::master::cosim::{Recording, Result};
use nalgebra::{Matrix3, Vector3};
use stewart_core::math::{quat_from_euler, rotation};

/// Error series of one run, one entry per communication point.
#[derive(Clone, Debug, Default)]
pub struct Errors {
    pub time: Vec<f64>,
    /// `p - p_ref` in the world frame, m.
    pub position: Vec<[f64; 3]>,
    /// Roll, pitch, yaw of the top platform minus those of the reference
    /// (2.13), rad.
    pub attitude: Vec<[f64; 3]>,
    /// The controller's commanded leg forces, N.
    pub force: Vec<[f64; 6]>,
}

impl Errors {
    /// Errors against the reference stance (`p_ref`, `rpy_ref`).
    pub fn of(rec: &Recording, (p_ref, rpy_ref): ([f64; 3], [f64; 3])) -> Result<Self> {
        let minus = |a: [f64; 3], b: [f64; 3]| std::array::from_fn(|i| a[i] - b[i]);
        Ok(Self {
            time: rec.column("time")?,
            position: rec
                .array::<3>("p")?
                .into_iter()
                .map(|p| minus(p, p_ref))
                .collect(),
            attitude: rec
                .array::<3>("rpy")?
                .into_iter()
                .map(|a| minus(a, rpy_ref))
                .collect(),
            force: rec.array::<6>("leg_force")?,
        })
    }

    /// The samples with `from <= t < to`.
    pub fn window(&self, from: f64, to: f64) -> Self {
        let keep: Vec<usize> = (0..self.time.len())
            .filter(|&k| self.time[k] >= from - 1e-9 && self.time[k] < to - 1e-9)
            .collect();
        Self {
            time: keep.iter().map(|&k| self.time[k]).collect(),
            position: keep.iter().map(|&k| self.position[k]).collect(),
            attitude: keep.iter().map(|&k| self.attitude[k]).collect(),
            force: keep.iter().map(|&k| self.force[k]).collect(),
        }
    }

    /// Sample period, s.
    pub fn dt(&self) -> f64 {
        match self.time.as_slice() {
            [a, b, ..] => b - a,
            _ => 1.0,
        }
    }

    /// Component `i` of a vector series.
    pub fn component<const N: usize>(xs: &[[f64; N]], i: usize) -> Vec<f64> {
        xs.iter().map(|x| x[i]).collect()
    }
}

/// Table 6-7 figures over a window (docs/dissertation.md, notes 12-13).
#[derive(Clone, Debug)]
pub struct Figures {
    /// integral of |e_p|^2 dt, m^2 s.
    pub position: f64,
    /// integral of |rpy|^2 dt, rad^2 s.
    pub attitude: f64,
    /// integral of |f|^2 dt, N^2 s.
    pub effort: f64,
    /// Largest max - min over 25 samples, per actuator, N.
    pub swing: [f64; 6],
}

impl Figures {
    pub fn of(e: &Errors) -> Self {
        let dt = e.dt();
        Self {
            position: integral_of_square(&e.position, dt),
            attitude: integral_of_square(&e.attitude, dt),
            effort: integral_of_square(&e.force, dt),
            swing: control_swing(&e.force, 25),
        }
    }

    pub fn largest_swing(&self) -> f64 {
        self.swing.iter().fold(0.0f64, |m, x| m.max(*x))
    }
}

/// Steady-state summary of one run: the second half of the run.
#[derive(Clone, Debug)]
pub struct Summary {
    /// RMS of |e_p| (m) and of |rpy| (rad) over the steady-state window.
    pub position_rms: f64,
    pub attitude_rms: f64,
    /// Largest |commanded leg force| over the whole run, N.
    pub max_force: f64,
    pub figures: Figures,
    pub steady: Errors,
}

impl Summary {
    pub fn of(e: &Errors) -> Self {
        let t1 = e.time.last().copied().unwrap_or(0.0);
        let steady = e.window(0.5 * t1, t1);
        Self {
            position_rms: rms(&steady.position),
            attitude_rms: rms(&steady.attitude),
            max_force: e.force.iter().flatten().fold(0.0f64, |m, f| m.max(f.abs())),
            figures: Figures::of(&steady),
            steady,
        }
    }

    /// Steady-state power at `f` Hz (both sides) of each position and
    /// attitude component: `([x, y, z] in m^2, [roll, pitch, yaw] in rad^2)`.
    pub fn power_at(&self, f: f64) -> ([f64; 3], [f64; 3]) {
        let fs = 1.0 / self.steady.dt();
        let of =
            |xs: &[[f64; 3]]| std::array::from_fn(|i| power_at(&Errors::component(xs, i), fs, f));
        (of(&self.steady.position), of(&self.steady.attitude))
    }
}

/// What a ship-in-the-loop run used and left over its steady-state window
/// (the second half): the deck's motion at the mount, the platform's
/// residual, and the stroke and force used against their limits.
#[derive(Clone, Debug, PartialEq)]
pub struct SeaFigures {
    /// RMS of |base_p| (m) and of |base_rpy| (rad): what the deck does.
    pub deck_position_rms: f64,
    pub deck_attitude_rms: f64,
    /// Largest |e_p| (m) and |rpy error| (rad): what the platform leaves.
    pub residual_position_max: f64,
    pub residual_attitude_max: f64,
    /// Largest |leg length - mid-stroke| / half the stroke (1: an end stop).
    pub stroke_used: f64,
    /// Largest |commanded leg force| / the force limit.
    pub force_used: f64,
    /// The Froude scale of the run (1 = full scale): model lengths are
    /// full-scale lengths divided by it.
    pub froude_scale: f64,
    /// The steady-state window (s).
    pub window: (f64, f64),
    /// The sensing floor: RMS position (m) and attitude (rad) residual of
    /// the same run on a still sea with the same sensors; none when the
    /// sensors are ideal.
    pub floor: Option<(f64, f64)>,
    /// Per degree of freedom (surge, sway, heave, roll, pitch, yaw), the
    /// largest share of its compensation the reference governor gave up
    /// over the window (1 - its smallest `dof_share`; 0 when it held, or
    /// when the record has no governor).
    pub given_way: [f64; 6],
}

impl SeaFigures {
    /// `stroke` = (shortest, longest) leg length, `force_limit` in N.
    pub fn of(
        rec: &Recording,
        summary: &Summary,
        stroke: (f64, f64),
        force_limit: f64,
        froude_scale: f64,
    ) -> Result<Self> {
        let time = rec.column("time")?;
        let t1 = time.last().copied().unwrap_or(0.0);
        let late: Vec<usize> = (0..time.len())
            .filter(|&k| time[k] >= 0.5 * t1 - 1e-9)
            .collect();
        let norms = |xs: &[[f64; 3]]| -> Vec<[f64; 1]> {
            late.iter()
                .map(|&k| [Vector3::from(xs[k]).norm()])
                .collect()
        };
        let (bp, brpy) = (rec.array::<3>("base_p")?, rec.array::<3>("base_rpy")?);
        let legs = rec.array::<6>("leg_length")?;
        let (mid, half) = (0.5 * (stroke.0 + stroke.1), 0.5 * (stroke.1 - stroke.0));
        let largest = |xs: &mut dyn Iterator<Item = f64>| xs.fold(0.0f64, f64::max);
        let steady = &summary.steady;
        let given_way = match rec.array::<6>("dof_share") {
            Ok(shares) => {
                std::array::from_fn(|d| largest(&mut late.iter().map(|&k| 1.0 - shares[k][d])))
            }
            Err(_) => [0.0; 6],
        };
        Ok(Self {
            froude_scale,
            floor: None,
            given_way,
            window: (0.5 * t1, t1),
            deck_position_rms: rms(&norms(&bp)),
            deck_attitude_rms: rms(&norms(&brpy)),
            residual_position_max: largest(
                &mut steady.position.iter().map(|e| Vector3::from(*e).norm()),
            ),
            residual_attitude_max: largest(
                &mut steady.attitude.iter().map(|e| Vector3::from(*e).norm()),
            ),
            stroke_used: largest(
                &mut late
                    .iter()
                    .flat_map(|&k| legs[k].map(|l| (l - mid).abs() / half)),
            ),
            force_used: largest(
                &mut steady
                    .force
                    .iter()
                    .flat_map(|f| f.map(|x| x.abs() / force_limit)),
            ),
        })
    }
}

/// The pose of the top platform had its legs been locked at their t = 0
/// lengths (docs/dissertation.md, note 18): the initial relative pose carried by the deck.
/// Returns the largest (position m, angle rad) deviation from that ride.
pub fn deviation_from_locked_ride(rec: &Recording) -> Result<(f64, f64)> {
    let (p, rpy) = (rec.array::<3>("p")?, rec.array::<3>("rpy")?);
    let (bp, brpy) = (rec.array::<3>("base_p")?, rec.array::<3>("base_rpy")?);
    let pose = |p: &[f64; 3], rpy: &[f64; 3]| -> (Vector3<f64>, Matrix3<f64>) {
        (
            Vector3::from(*p),
            rotation(&quat_from_euler(&Vector3::from(*rpy))),
        )
    };
    let (top0, deck0) = (pose(&p[0], &rpy[0]), pose(&bp[0], &brpy[0]));
    let r_rel = deck0.1.transpose() * top0.1;
    let p_rel = deck0.1.transpose() * (top0.0 - deck0.0);
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..p.len() {
        let (top, deck) = (pose(&p[k], &rpy[k]), pose(&bp[k], &brpy[k]));
        let p_ride = deck.0 + deck.1 * p_rel;
        let r_err = (deck.1 * r_rel).transpose() * top.1;
        let angle = ((r_err.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        worst = (worst.0.max((top.0 - p_ride).norm()), worst.1.max(angle));
    }
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn recording(f: impl Fn(f64) -> [f64; 6]) -> Recording {
        let mut names = vec!["time".to_string()];
        for (b, n) in [
            ("p", 3),
            ("rpy", 3),
            ("leg_force", 6),
            ("base_p", 3),
            ("base_rpy", 3),
        ] {
            names.extend((1..=n).map(|k| format!("{b}[{k}]")));
        }
        let rows = (0..=2000)
            .map(|k| {
                let t = k as f64 * 1e-3;
                let [x, y, z, r, pi, ya] = f(t);
                let mut row = vec![t, x, y, z, r, pi, ya];
                row.extend([10.0 * t.sin(); 6]);
                row.extend([x, y, z - 0.18, r, pi, ya]);
                row
            })
            .collect();
        Recording {
            names,
            columns: Vec::new(),
            rows,
        }
    }

    #[test]
    fn errors_window_and_figures() {
        let rec = recording(|t| {
            [
                0.001,
                0.0,
                0.18 + 0.002 * (t > 0.5) as u8 as f64,
                0.01,
                0.0,
                0.0,
            ]
        });
        let e = Errors::of(&rec, ([0.0, 0.0, 0.18], [0.0; 3])).unwrap();
        let s = Summary::of(&e);
        assert_eq!(s.steady.time.len(), 1000);
        let expected = (0.001f64.powi(2) + 0.002f64.powi(2)).sqrt();
        assert!((s.position_rms - expected).abs() < 1e-12);
        assert!((s.attitude_rms - 0.01).abs() < 1e-12);
        assert!((s.figures.position - expected * expected * 1.0).abs() < 1e-12);
        assert!(s.max_force > 9.0 && s.max_force <= 10.0);
    }

    #[test]
    fn a_platform_carried_rigidly_by_the_deck_does_not_leave_the_locked_ride() {
        // Top platform = deck + 0.18 m, same translation and attitude: the
        // deviation is only the rotation of the offset, so use pure heave.
        let rec = recording(|t| [0.0, 0.0, 0.18 + 0.05 * t.sin(), 0.0, 0.0, 0.0]);
        let (dp, da) = deviation_from_locked_ride(&rec).unwrap();
        assert!(dp < 1e-12 && da < 1e-7, "{dp} {da}");
        let drifting = recording(|t| [0.01 * t, 0.0, 0.18, 0.0, 0.0, 0.0]);
        let mut rec2 = drifting.clone();
        for row in &mut rec2.rows {
            row[13] = 0.0; // the deck stays put while the top drifts 20 mm
        }
        let (dp, _) = deviation_from_locked_ride(&rec2).unwrap();
        assert!((dp - 0.02).abs() < 1e-9, "{dp}");
    }
}
