//! The plant's two integrators against each other on a scenario: the same
//! co-simulation, in-process, with the exponential method (the default,
//! `integrator` 0) and with RK4 (`integrator` 1, today's substeps), and how
//! far apart their trajectories and figures lie (`stewart integrator-check`).

use crate::master::case::CaseFigures;
use crate::master::cosim::{run_direct, Recording};
use crate::master::scenario::{Scenario, Value};

/// How far the two integrators' runs of one scenario lie apart.
#[derive(Clone, Debug, PartialEq)]
pub struct IntegratorError {
    pub scenario: String,
    /// Largest |p_exponential - p_rk4| over the run (m).
    pub position_max: f64,
    /// Largest angle between the two attitudes over the run (rad).
    pub attitude_max: f64,
    /// Steady-state RMS figures of each run: (exponential, RK4).
    pub position_rms: (f64, f64),
    pub attitude_rms: (f64, f64),
}

fn run_with(sc: &Scenario, integrator: i32) -> Result<Recording, String> {
    let mut sc = sc.clone();
    sc.plant
        .push(("integrator".to_string(), Value::Integer(integrator)));
    run_direct(&sc)
}

/// Angle of the rotation between unit quaternions `a` and `b`: of `a^* b`,
/// by the arctangent, which keeps small angles exact.
fn angle_between(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let qa = stewart_core::math::quat_conj(&nalgebra::Vector4::from(*a));
    let r = stewart_core::math::quat_mul(&qa, &nalgebra::Vector4::from(*b));
    2.0 * nalgebra::Vector3::new(r[1], r[2], r[3])
        .norm()
        .atan2(r[0].abs())
}

/// Largest position distance and attitude angle between two recordings,
/// row by row.
pub fn distance(a: &Recording, b: &Recording) -> Result<(f64, f64), String> {
    if a.rows.len() != b.rows.len() {
        return Err(format!(
            "the runs recorded {} and {} points",
            a.rows.len(),
            b.rows.len()
        ));
    }
    let (pa, pb) = (a.array::<3>("p")?, b.array::<3>("p")?);
    let (qa, qb) = (a.array::<4>("q")?, b.array::<4>("q")?);
    let position = pa
        .iter()
        .zip(&pb)
        .map(|(x, y)| {
            x.iter()
                .zip(y)
                .map(|(u, v)| (u - v).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max);
    let attitude = qa
        .iter()
        .zip(&qb)
        .map(|(x, y)| angle_between(x, y))
        .fold(0.0, f64::max);
    Ok((position, attitude))
}

/// Runs `sc` with both integrators and compares them.
pub fn compare(sc: &Scenario) -> Result<IntegratorError, String> {
    let exp = run_with(sc, 0)?;
    let rk4 = run_with(sc, 1)?;
    let (position_max, attitude_max) = distance(&exp, &rk4)?;
    let (fe, fr) = (CaseFigures::of(sc, &exp)?, CaseFigures::of(sc, &rk4)?);
    Ok(IntegratorError {
        scenario: sc.name.clone(),
        position_max,
        attitude_max,
        position_rms: (fe.position_rms, fr.position_rms),
        attitude_rms: (fe.attitude_rms, fr.attitude_rms),
    })
}

/// One Markdown row of [`table`].
fn row(e: &IntegratorError) -> String {
    format!(
        "| {} | {:.2e} | {:.2e} | {:.5} / {:.5} | {:.5} / {:.5} |",
        e.scenario,
        e.position_max,
        e.attitude_max,
        e.position_rms.0 * 1e3,
        e.position_rms.1 * 1e3,
        e.attitude_rms.0.to_degrees(),
        e.attitude_rms.1.to_degrees(),
    )
}

/// The comparison as a Markdown table; a scenario that could not run both
/// ways shows its reason.
pub fn table(results: &[(String, Result<IntegratorError, String>)]) -> String {
    let mut out = String::from(
        "| scenario | max distance, position (m) | max angle, attitude (rad) | RMS position error (mm), exponential / RK4 | RMS attitude error (deg), exponential / RK4 |\n|---|---|---|---|---|\n",
    );
    for (name, r) in results {
        match r {
            Ok(e) => out.push_str(&row(e)),
            Err(reason) => out.push_str(&format!("| {name} | not compared: {reason} | | | |")),
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_angle_between_attitudes_is_the_rotation_angle() {
        let half = 0.3f64 / 2.0;
        let a = [1.0, 0.0, 0.0, 0.0];
        let b = [half.cos(), 0.0, half.sin(), 0.0];
        assert!((angle_between(&a, &b) - 0.3).abs() < 1e-12);
        // q and -q are the same attitude.
        let c = b.map(|x| -x);
        assert!((angle_between(&a, &c) - 0.3).abs() < 1e-12);
        assert_eq!(angle_between(&b, &b), 0.0);
    }
}
