//! ShipDeck FMU: maps modelDescription/ShipDeck.xml to [`seakeeping::mount`].

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, ShipDeckModel::default);

use fmi2_export::Values;
use fmi2_export::{Model, StepError, VarType};
use model_description::vr;
use nalgebra::{Vector3, Vector6};
use seakeeping::mount::{angle_difference, deck_state, load_at_cog, mount_point};
use seakeeping::vessel::nu_from_eta_rate;
use seakeeping::{Mount, ShipState, SlowMotion};
use stewart_core::physics::watch::{twist_gap, SPEED_FLOOR};

/// Where the velocities come from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum VelocitySource {
    Inputs,
    Pose,
}

/// The ship inputs one communication point ago.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Previous {
    eta: Vector6<f64>,
    /// The velocity used then (input or derived).
    nu: Vector6<f64>,
    /// The acceleration used then.
    nu_dot: Vector6<f64>,
    h: f64,
}

/// Numbers in the slow-motion filter's saved state.
const FILTER_STATE: usize = 13;

pub struct ShipDeckModel {
    mount: Option<Mount>,
    filter: Option<SlowMotion>,
    source: VelocitySource,
    previous: Option<Previous>,
    /// A velocity-pose disagreement is being reported (once per episode).
    disagreeing: bool,
    /// No pose input has been set since the last step: the outputs a
    /// master reads now (a Jacobi master reads them right after the step)
    /// keep the velocity derived at that step, not a difference of the pose
    /// with itself.
    pose_since_step: bool,
    warnings: Vec<String>,
}

impl Default for ShipDeckModel {
    fn default() -> Self {
        Self {
            mount: None,
            filter: None,
            source: VelocitySource::Inputs,
            previous: None,
            disagreeing: false,
            pose_since_step: false,
            warnings: Vec::new(),
        }
    }
}

fn six(a: Vector3<f64>, b: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// The pose inputs, eta = (NED position, roll, pitch, yaw).
fn pose(v: &Values) -> Vector6<f64> {
    six(v.vec3(vr::COG_POSITION_NED), v.vec3(vr::COG_RPY))
}

/// eta_now - eta_before, the angles wrapped so a yaw through +-pi is a small step.
fn pose_change(now: &Vector6<f64>, before: &Vector6<f64>) -> Vector6<f64> {
    let mut d = now - before;
    for k in 3..6 {
        d[k] = angle_difference(now[k], before[k]);
    }
    d
}

impl ShipDeckModel {
    /// The ship's state now: velocities from the inputs, or from the pose
    /// by backward differences over the last step (zero at the start);
    /// with `after_step` and no pose set since the step, the velocities
    /// derived at the step.
    fn ship(&self, v: &Values, after_step: bool) -> ShipState {
        let eta = pose(v);
        let (nu, nu_dot) = match (self.source, self.previous) {
            (VelocitySource::Pose, Some(p)) if after_step && self.pose_since_step => {
                (p.nu, p.nu_dot)
            }
            (VelocitySource::Inputs, _) => (
                six(
                    v.vec3(vr::COG_VELOCITY_BODY),
                    v.vec3(vr::COG_ANGULAR_VELOCITY_BODY),
                ),
                six(
                    v.vec3(vr::COG_ACCELERATION_BODY),
                    v.vec3(vr::COG_ANGULAR_ACCELERATION_BODY),
                ),
            ),
            (VelocitySource::Pose, Some(p)) => {
                let nu = nu_from_eta_rate(&eta, &(pose_change(&eta, &p.eta) / p.h));
                (nu, (nu - p.nu) / p.h)
            }
            (VelocitySource::Pose, None) => (Vector6::zeros(), Vector6::zeros()),
        };
        ShipState {
            eta,
            nu,
            nu_dot,
            elevation: 0.0,
        }
    }

    fn write_outputs(&mut self, v: &mut Values) {
        let ship = self.ship(v, true);
        let (Some(mount), Some(filter)) = (self.mount, self.filter.as_mut()) else {
            return;
        };
        filter.observe_heading(ship.eta[5]);
        let [p_m, _, _] = mount_point(&ship, &mount);
        let reference = filter.reference(&p_m);
        let d = deck_state(&ship, &mount, &reference);
        v.set_array(vr::BASE_P, &d.p);
        v.set_array(vr::BASE_RPY, &d.rpy);
        v.set_array(vr::BASE_V, &d.v);
        v.set_array(vr::BASE_W, &d.w);
        v.set_array(vr::BASE_Q, &d.q);
        v.set_array(vr::BASE_RPY_RATE, &d.rpy_rate);
        v.set_array(vr::BASE_A, &d.a);
        v.set_array(vr::REFERENCE_POSITION_NED, &reference.position[0]);
        v.set_real(vr::REFERENCE_HEADING, reference.heading[0]);
        let (force, moment) = load_at_cog(
            &ship,
            &mount,
            &reference,
            &v.vec3(vr::DECK_FORCE),
            &v.vec3(vr::DECK_TORQUE),
        );
        v.set_array(vr::LOAD_FORCE_BODY, &force);
        v.set_array(vr::LOAD_MOMENT_BODY, &moment);
    }

    /// Warns, once per episode, when the velocity inputs disagree with the
    /// change of the pose inputs over the step that just ended.
    fn check_velocity(&mut self, now: &ShipState, mount: &Mount) {
        let Some(p) = self
            .previous
            .filter(|_| self.source == VelocitySource::Inputs)
        else {
            return;
        };
        let before = ShipState {
            eta: p.eta,
            nu: p.nu,
            nu_dot: Vector6::zeros(),
            elevation: 0.0,
        };
        let [x0, v0, _] = mount_point(&before, mount);
        let [x1, v1, _] = mount_point(now, mount);
        let moved = (x1 - x0) / p.h;
        let mean = (v0 + v1) / 2.0;
        // The plant's rule (stewart_core::physics::watch): the same
        // tolerance, and an episode ends only on evidence of agreement.
        let gap = twist_gap(moved, mean, SPEED_FLOOR);
        if let (Some((a, b)), false) = (gap, self.disagreeing) {
            self.warnings.push(format!(
                "the velocity inputs disagree with the pose inputs: over the last step the mount moved at {a:.4} m/s (NED) while the velocities give {b:.4} m/s; if the ship model gives only a pose, set velocity_source = 1"
            ));
        }
        if gap.is_some() || moved.norm() > 10.0 * SPEED_FLOOR {
            self.disagreeing = gap.is_some();
        }
    }
}

fn read_mount(v: &Values) -> Result<Mount, String> {
    Mount::new(v.vec3(vr::MOUNT_POSITION_BODY), v.vec3(vr::MOUNT_RPY)).map_err(|e| e.to_string())
}

fn read_source(v: &Values) -> Result<VelocitySource, String> {
    match v.integer(vr::VELOCITY_SOURCE) {
        0 => Ok(VelocitySource::Inputs),
        1 => Ok(VelocitySource::Pose),
        k => Err(format!(
            "parameter 'velocity_source': {k} is not 0 (inputs) or 1 (pose)"
        )),
    }
}

impl Model for ShipDeckModel {
    fn initialize(&mut self, _t: f64, v: &mut Values) -> Result<(), String> {
        let mount = read_mount(v)?;
        self.source = read_source(v)?;
        self.previous = None;
        self.disagreeing = false;
        self.pose_since_step = false;
        let ship = self.ship(v, false);
        let [p_m, _, _] = mount_point(&ship, &mount);
        let filter = SlowMotion::new(v.real(vr::SLOW_MOTION_PERIOD), p_m, ship.eta[5])
            .map_err(|e| e.to_string())?;
        self.mount = Some(mount);
        self.filter = Some(filter);
        self.write_outputs(v);
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64, v: &mut Values) {
        self.write_outputs(v);
    }

    fn values_set(&mut self, ty: VarType, vrs: &[u32]) {
        let pose = |r: u32| {
            (vr::COG_POSITION_NED.0..vr::COG_POSITION_NED.0 + 3).contains(&r)
                || (vr::COG_RPY.0..vr::COG_RPY.0 + 3).contains(&r)
        };
        if ty == VarType::Real && vrs.iter().copied().any(pose) {
            self.pose_since_step = false;
        }
    }

    /// Advances the filter over the step; a step whose outputs would not be
    /// finite (a derived velocity over a vanishing step, say) is refused
    /// with nothing changed.
    fn do_step(&mut self, _t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        let mount = self.mount.ok_or("the deck adapter is not initialized")?;
        let ship = self.ship(v, false);
        let [p_m, _, _] = mount_point(&ship, &mount);
        let mut filter = self.filter.ok_or("the deck adapter is not initialized")?;
        if h > filter.largest_step() {
            return Err(StepError::Refused(format!(
                "a step of {h:e} s is longer than the slow-motion filter integrates at its accuracy ({:e} s at most: {} substeps of slow_motion_period / 50); the step was not taken",
                filter.largest_step(),
                seakeeping::mount::MAX_SUBSTEPS
            )));
        }
        filter.observe_heading(ship.eta[5]);
        filter.step(h, &p_m);
        let mut next = Self {
            filter: Some(filter),
            previous: Some(Previous {
                eta: ship.eta,
                nu: ship.nu,
                nu_dot: ship.nu_dot,
                h,
            }),
            pose_since_step: true,
            warnings: Vec::new(),
            ..*self
        };
        let mut out = v.clone();
        next.write_outputs(&mut out);
        if let Some(bad) = out.real.iter().position(|x| !x.is_finite()) {
            let name = INFO
                .variable(fmi2_export::description::VarType::Real, bad as u32)
                .map_or("?", |x| x.name);
            return Err(StepError::Refused(format!(
                "a step of {h} s from these inputs makes '{name}' non-finite; the step was not taken"
            )));
        }
        self.check_velocity(&ship, &mount);
        self.filter = next.filter;
        self.previous = next.previous;
        self.pose_since_step = true;
        *v = out;
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn save_state(&self) -> Vec<f64> {
        let Some(filter) = &self.filter else {
            return Vec::new();
        };
        let mut s = filter.state();
        s.push(self.disagreeing as u8 as f64);
        if let Some(p) = &self.previous {
            s.extend(p.eta.iter().chain(p.nu.iter()).chain(p.nu_dot.iter()));
            s.push(p.h);
            s.push(self.pose_since_step as u8 as f64);
        }
        s
    }

    fn restore_state(&mut self, _t: f64, saved: &[f64], v: &mut Values) -> Result<(), String> {
        // The filter's states, the disagreement flag, then the last step's
        // pose, velocities, accelerations and size, and whether no pose was
        // set since, when there was a step.
        let n = FILTER_STATE;
        if (saved.len() != n + 1 && saved.len() != n + 21) || saved.iter().any(|x| !x.is_finite()) {
            return Err(format!(
                "the saved deck-adapter state must be {} or {} finite numbers, got {}",
                n + 1,
                n + 21,
                saved.len()
            ));
        }
        let mount = read_mount(v)?;
        self.source = read_source(v)?;
        let filter = SlowMotion::new(v.real(vr::SLOW_MOTION_PERIOD), Vector3::zeros(), 0.0)
            .map_err(|e| e.to_string())?
            .with_state(&saved[..n])?;
        self.disagreeing = saved[n] != 0.0;
        self.previous = (saved.len() == n + 21).then(|| Previous {
            eta: Vector6::from_column_slice(&saved[n + 1..n + 7]),
            nu: Vector6::from_column_slice(&saved[n + 7..n + 13]),
            nu_dot: Vector6::from_column_slice(&saved[n + 13..n + 19]),
            h: saved[n + 19],
        });
        self.pose_since_step = saved.len() == n + 21 && saved[n + 20] != 0.0;
        if self.previous.is_some_and(|p| p.h <= 0.0) {
            return Err("the saved deck-adapter state has a step that is not positive".into());
        }
        self.mount = Some(mount);
        self.filter = Some(filter);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn started(set: impl Fn(&mut Values)) -> (ShipDeckModel, Values) {
        let mut v = Values::from_start(&INFO);
        set(&mut v);
        let mut m = ShipDeckModel::default();
        m.initialize(0.0, &mut v).unwrap();
        (m, v)
    }

    /// The heaving, pitching ship below at `t`: its pose and, with
    /// `with_velocity`, its velocities, set as the FMI layer sets them
    /// (telling the model which values were set).
    fn set_ship(m: &mut ShipDeckModel, v: &mut Values, t: f64, with_velocity: bool) {
        let w = std::f64::consts::TAU / 10.0;
        v.set_real(vr::COG_POSITION_NED.element(3), -(w * t).sin());
        v.set_real(vr::COG_RPY.element(2), 0.02 * (w * t).cos());
        m.values_set(
            VarType::Real,
            &[vr::COG_POSITION_NED.element(3).0, vr::COG_RPY.element(2).0],
        );
        if with_velocity {
            // nu_1 = Ry(pitch)^T (0, 0, d'), d' = -w cos(w t).
            let (pitch, down_rate) = (0.02 * (w * t).cos(), -w * (w * t).cos());
            v.set_real(vr::COG_VELOCITY_BODY.element(1), -pitch.sin() * down_rate);
            v.set_real(vr::COG_VELOCITY_BODY.element(3), pitch.cos() * down_rate);
            v.set_real(
                vr::COG_ANGULAR_VELOCITY_BODY.element(2),
                -0.02 * w * (w * t).sin(),
            );
        }
    }

    /// A ship heaving (up) at 1 m amplitude and 10 s: fed with its pose and
    /// velocity, or with its pose alone; the deck moves alike within the
    /// error of the one-step backward difference (w h / 2 of the velocity)
    /// whether the outputs are read before the step with the new inputs
    /// (ordered exchange) or right after the step before any new input
    /// (Jacobi exchange: libcosim, Ecos, simulate_ssp), where the derived
    /// velocity once read 0. A missing velocity warns once.
    #[test]
    fn pose_only_and_pose_plus_velocity_wiring_agree_under_both_exchanges() {
        let h = 0.01;
        let mount =
            |v: &mut Values| v.set_array(vr::MOUNT_POSITION_BODY, &Vector3::new(20.0, 0.0, -5.0));
        for jacobi in [false, true] {
            let (mut full, mut v1) = started(mount);
            let (mut pose_only, mut v2) = started(|v| {
                mount(v);
                v.integer[vr::VELOCITY_SOURCE.0 as usize] = 1;
            });
            let (mut unwired, mut v3) = started(mount);
            let mut worst = 0.0f64;
            let mut warned = 0;
            for k in 0..2000 {
                let t = k as f64 * h;
                set_ship(&mut full, &mut v1, t, true);
                set_ship(&mut pose_only, &mut v2, t, false);
                set_ship(&mut unwired, &mut v3, t, false);
                if !jacobi {
                    full.update_outputs(t, &mut v1);
                    pose_only.update_outputs(t, &mut v2);
                }
                let read =
                    |v1: &Values, v2: &Values| (v1.vec3(vr::BASE_V) - v2.vec3(vr::BASE_V)).norm();
                if !jacobi && t > 0.5 {
                    worst = worst.max(read(&v1, &v2));
                }
                full.do_step(t, h, &mut v1).unwrap();
                pose_only.do_step(t, h, &mut v2).unwrap();
                unwired.do_step(t, h, &mut v3).unwrap();
                if jacobi && t > 0.5 {
                    // What a Jacobi master reads: the outputs after the step.
                    full.update_outputs(t + h, &mut v1);
                    pose_only.update_outputs(t + h, &mut v2);
                    worst = worst.max(read(&v1, &v2));
                }
                assert!(full.take_warnings().is_empty() && pose_only.take_warnings().is_empty());
                warned += unwired.take_warnings().len();
            }
            // Mount speed up to w (1 + 20 * 0.02) = 0.88 m/s; w h / 2 of it is 0.0028.
            assert!(worst < 0.003, "jacobi {jacobi}: {worst}");
            assert_eq!(
                warned, 1,
                "one warning for the one episode of missing velocities"
            );
        }
    }

    /// A step longer than the slow-motion filter integrates at its accuracy
    /// is refused, naming the longest it takes, and changes nothing.
    #[test]
    fn a_step_beyond_the_filters_reach_is_refused_and_changes_nothing() {
        let (mut m, mut v) = started(|_| {});
        let longest = m.filter.unwrap().largest_step();
        assert!(longest.is_finite() && longest > 1e3, "{longest}");
        let before = (m.save_state(), v.clone());
        match m.do_step(0.0, 2.0 * longest, &mut v) {
            Err(StepError::Refused(e)) => assert!(e.contains(&format!("{longest:e}")), "{e}"),
            other => panic!("not refused: {:?}", other.err().map(|_| ())),
        }
        assert_eq!((m.save_state(), v.clone()), before);
        m.do_step(0.0, longest, &mut v).unwrap();
    }

    #[test]
    fn the_state_restores_exactly_and_bad_parameters_are_named() {
        let (mut m, mut v) = started(|_| {});
        v.set_real(vr::COG_POSITION_NED.element(1), 3.0);
        m.do_step(0.0, 0.1, &mut v).unwrap();
        let saved = m.save_state();
        let mut r = ShipDeckModel::default();
        r.restore_state(0.1, &saved, &mut v).unwrap();
        assert_eq!(r.save_state(), saved);
        let mut v = Values::from_start(&INFO);
        v.integer[vr::VELOCITY_SOURCE.0 as usize] = 3;
        let e = ShipDeckModel::default()
            .initialize(0.0, &mut v)
            .unwrap_err();
        assert!(e.starts_with("parameter 'velocity_source'"), "{e}");
        let mut v = Values::from_start(&INFO);
        v.set_real(vr::SLOW_MOTION_PERIOD, -1.0);
        let e = ShipDeckModel::default()
            .initialize(0.0, &mut v)
            .unwrap_err();
        assert!(e.starts_with("parameter 'slow_motion_period'"), "{e}");
    }
}
