//! ShipDeck FMU: maps modelDescription/ShipDeck.xml to [`seakeeping::mount`].

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{Parameters, GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, ShipDeckModel::default);

mod saved;

use fmi2_export::saved::{from_bytes, to_bytes};
use fmi2_export::Values;
use fmi2_export::{Model, StepError, VarType};
use model_description::vr;
use nalgebra::{Vector3, Vector6};
use saved::{SavedDeck, SavedPoint, SavedStart};
use seakeeping::mount::{angle_difference, deck_state, load_at_cog, mount_point};
use seakeeping::vessel::{eta_rate_from_nu, nu_from_eta_rate};
use seakeeping::{Mount, ShipState, SlowMotion};
use stewart_core::physics::watch::{twist_gap, Episode, SPEED_FLOOR};

/// Where the velocities come from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum VelocitySource {
    /// The velocity and acceleration inputs, checked against the pose.
    Inputs,
    /// Derived from the pose inputs.
    Pose,
    /// The inputs while a master sets them and they agree with the pose's
    /// rate of change; derived from the pose otherwise.
    Auto,
}

/// How W is taken at the first step.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Start {
    /// No step yet: W follows the pose a master shows (a ship model's
    /// outputs may be valid only after its own initialization).
    Fresh,
    /// W is fixed at the first step's pose; its filter is set moving at the
    /// ship's rates at the next step, when a derived velocity exists.
    Pending,
    /// W's filter runs on its own.
    Settled,
}

/// The ship inputs at one communication point and what was made of them.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Point {
    eta: Vector6<f64>,
    /// The velocity derived from the pose up to this point.
    derived: Vector6<f64>,
    /// The velocity inputs at this point.
    given: Vector6<f64>,
    /// The velocity and acceleration used at this point.
    nu: Vector6<f64>,
    nu_dot: Vector6<f64>,
    /// The step taken from this point.
    h: f64,
}

impl Point {
    fn saved(&self) -> SavedPoint {
        SavedPoint {
            eta: self.eta.into(),
            derived: self.derived.into(),
            given: self.given.into(),
            nu: self.nu.into(),
            nu_dot: self.nu_dot.into(),
            step: self.h,
        }
    }

    fn restored(s: &SavedPoint) -> Result<Self, String> {
        let numbers = [s.eta, s.derived, s.given, s.nu, s.nu_dot];
        if numbers.iter().flatten().any(|x| !x.is_finite()) {
            return Err("the saved deck-adapter state has a point with a non-finite number".into());
        }
        if !(s.step > 0.0 && s.step.is_finite()) {
            return Err("the saved deck-adapter state has a step that is not positive".into());
        }
        Ok(Self {
            eta: s.eta.into(),
            derived: s.derived.into(),
            given: s.given.into(),
            nu: s.nu.into(),
            nu_dot: s.nu_dot.into(),
            h: s.step,
        })
    }
}

pub struct ShipDeckModel {
    mount: Option<Mount>,
    filter: Option<SlowMotion>,
    source: VelocitySource,
    /// The filter starts at the ship's horizontal velocity and turn rate
    /// (`slow_motion_start = 1`) rather than at rest.
    moving_start: bool,
    start: Start,
    /// The last communication point and the one before it.
    last: Option<Point>,
    before: Option<Point>,
    /// The velocity inputs disagree with the pose.
    episode: Episode,
    /// A velocity input (an acceleration input) was set since the last step.
    velocity_set: bool,
    acceleration_set: bool,
    /// No pose input has been set since the last step: the outputs a
    /// master reads now (a Jacobi master reads them right after the step)
    /// keep the velocity used at that step, not a difference of the pose
    /// with itself.
    pose_unchanged: bool,
    warnings: Vec<String>,
}

impl Default for ShipDeckModel {
    fn default() -> Self {
        Self {
            mount: None,
            filter: None,
            source: VelocitySource::Auto,
            moving_start: true,
            start: Start::Fresh,
            last: None,
            before: None,
            episode: Episode::default(),
            velocity_set: false,
            acceleration_set: false,
            pose_unchanged: false,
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

fn given_velocity(v: &Values) -> Vector6<f64> {
    six(
        v.vec3(vr::COG_VELOCITY_BODY),
        v.vec3(vr::COG_ANGULAR_VELOCITY_BODY),
    )
}

fn given_acceleration(v: &Values) -> Vector6<f64> {
    six(
        v.vec3(vr::COG_ACCELERATION_BODY),
        v.vec3(vr::COG_ANGULAR_ACCELERATION_BODY),
    )
}

/// eta_now - eta_before, the angles wrapped so a yaw through +-pi is a small step.
fn pose_change(now: &Vector6<f64>, before: &Vector6<f64>) -> Vector6<f64> {
    let mut d = now - before;
    for k in 3..6 {
        d[k] = angle_difference(now[k], before[k]);
    }
    d
}

/// The rate of change at the newest of three points from their changes
/// `d1` over the last step `h1` and `d2` over the step `h2` before it: the
/// second-order backward difference (exact for a quadratic, for uneven
/// steps too); with one change only, the first-order one.
fn backward_rate(d1: Vector6<f64>, h1: f64, earlier: Option<(Vector6<f64>, f64)>) -> Vector6<f64> {
    match earlier {
        Some((d2, h2)) => {
            let (r1, r2) = (d1 / h1, d2 / h2);
            r1 + (r1 - r2) * (h1 / (h1 + h2))
        }
        None => d1 / h1,
    }
}

impl ShipDeckModel {
    /// The velocity derived from the pose `eta` now and the points before.
    fn derived(&self, eta: &Vector6<f64>) -> Vector6<f64> {
        let Some(last) = self.last else {
            return Vector6::zeros();
        };
        let earlier = self.before.map(|b| (pose_change(&last.eta, &b.eta), b.h));
        let rate = backward_rate(pose_change(eta, &last.eta), last.h, earlier);
        nu_from_eta_rate(eta, &rate)
    }

    /// The rate of change of a velocity history ending at `now`.
    fn velocity_rate(&self, now: Vector6<f64>, of: fn(&Point) -> Vector6<f64>) -> Vector6<f64> {
        let Some(last) = self.last else {
            return Vector6::zeros();
        };
        let earlier = self.before.map(|b| (of(&last) - of(&b), b.h));
        backward_rate(now - of(&last), last.h, earlier)
    }

    /// Whether the velocity inputs are used now.
    fn uses_inputs(&self) -> bool {
        match self.source {
            VelocitySource::Inputs => true,
            VelocitySource::Pose => false,
            VelocitySource::Auto => self.velocity_set && !self.episode.active,
        }
    }

    /// The ship's state now and the velocity derived from its pose: the
    /// velocities from the inputs or from the pose (second-order backward
    /// differences over the last two steps; zero before the first); with
    /// `after_step` and no pose set since the step, those used at the step.
    fn ship(&self, v: &Values, after_step: bool) -> (ShipState, Vector6<f64>) {
        let eta = pose(v);
        let derived = self.derived(&eta);
        let (nu, nu_dot) = match self.last {
            Some(p) if after_step && self.pose_unchanged => (p.nu, p.nu_dot),
            _ if self.uses_inputs() => {
                let given = given_velocity(v);
                let nu_dot = if self.acceleration_set || self.source == VelocitySource::Inputs {
                    given_acceleration(v)
                } else {
                    self.velocity_rate(given, |p| p.given)
                };
                (given, nu_dot)
            }
            _ => (derived, self.velocity_rate(derived, |p| p.derived)),
        };
        let ship = ShipState {
            eta,
            nu,
            nu_dot,
            elevation: 0.0,
        };
        (ship, derived)
    }

    /// Before the first step W follows the pose shown: a filter at rest at
    /// the mount and heading now.
    fn follow_before_first_step(&mut self, ship: &ShipState) -> Result<(), String> {
        let (Some(mount), Some(filter)) = (self.mount, self.filter) else {
            return Ok(());
        };
        if self.start == Start::Fresh {
            let [p_m, _, _] = mount_point(ship, &mount);
            self.filter =
                Some(SlowMotion::new(filter.period, p_m, ship.eta[5]).map_err(|e| e.to_string())?);
        }
        Ok(())
    }

    fn write_outputs(&mut self, v: &mut Values) {
        let (ship, _) = self.ship(v, true);
        // The period was checked at initialization: this cannot fail.
        let _ = self.follow_before_first_step(&ship);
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

    /// Compares the velocity inputs with the change of the pose inputs over
    /// the step that just ended, when a master set them at both ends (or
    /// they are the source): a disagreement is warned at its start and
    /// again every [`stewart_core::physics::watch::REPEAT_INTERVAL`] while
    /// it lasts, with the ratio measured.
    fn check_velocity(&mut self, eta: &Vector6<f64>, given: &Vector6<f64>, mount: &Mount) {
        let Some(p) = self.last else {
            return;
        };
        let watched = match self.source {
            VelocitySource::Inputs => true,
            VelocitySource::Pose => false,
            VelocitySource::Auto => self.velocity_set,
        };
        if !watched {
            return;
        }
        let at = |eta: Vector6<f64>, nu: Vector6<f64>| {
            mount_point(
                &ShipState {
                    eta,
                    nu,
                    nu_dot: Vector6::zeros(),
                    elevation: 0.0,
                },
                mount,
            )
        };
        let [x0, v0, _] = at(p.eta, p.given);
        let [x1, v1, _] = at(*eta, *given);
        let moved = (x1 - x0) / p.h;
        let mean = (v0 + v1) / 2.0;
        // The plant's rule (stewart_core::physics::watch): the same
        // tolerance, and an episode ends only on evidence of agreement.
        let gap = twist_gap(moved, mean, SPEED_FLOOR);
        let telling = moved.norm() > 10.0 * SPEED_FLOOR;
        if !self.episode.step(gap.is_some(), telling, p.h) {
            return;
        }
        let Some((a, b)) = gap else { return };
        let what = if self.source == VelocitySource::Auto {
            "ShipDeck uses the velocity derived from the pose until they agree again"
        } else {
            "if the ship model gives only a pose, or only its low-frequency velocity, set velocity_source = 2 (auto) or 1 (pose)"
        };
        self.warnings.push(format!(
            "the velocity inputs disagree with the pose inputs: over the last step the mount moved at {a:.4} m/s (NED) while the velocities give {b:.4} m/s ({:.3} of the pose's rate); {what}",
            b / a.max(f64::MIN_POSITIVE)
        ));
    }

    /// At the first step W is taken at the step's pose; with a moving start
    /// its filter is set moving at the ship's horizontal velocity and turn
    /// rate as soon as a velocity is known (the inputs at once, a velocity
    /// derived from the pose at the second step).
    fn take_w(
        &mut self,
        filter: &mut SlowMotion,
        ship: &ShipState,
        mount: &Mount,
    ) -> Result<(), String> {
        let [p_m, v_m, _] = mount_point(ship, mount);
        if self.start == Start::Fresh {
            *filter =
                SlowMotion::new(filter.period, p_m, ship.eta[5]).map_err(|e| e.to_string())?;
            self.start = if self.moving_start {
                Start::Pending
            } else {
                Start::Settled
            };
        }
        let known = self.uses_inputs() || self.last.is_some();
        if self.start == Start::Pending && known {
            let heading_rate = eta_rate_from_nu(&ship.eta, &ship.nu)[5];
            filter.set_rates(&Vector3::new(v_m.x, v_m.y, 0.0), heading_rate);
            self.start = Start::Settled;
        }
        Ok(())
    }
}

fn read_mount(p: &Parameters) -> Result<Mount, String> {
    Mount::new(p.mount_position_body, p.mount_rpy).map_err(|e| e.to_string())
}

fn read_source(p: &Parameters) -> Result<VelocitySource, String> {
    match p.velocity_source {
        0 => Ok(VelocitySource::Inputs),
        1 => Ok(VelocitySource::Pose),
        2 => Ok(VelocitySource::Auto),
        k => Err(format!(
            "parameter 'velocity_source': {k} is not 0 (inputs), 1 (pose) or 2 (auto)"
        )),
    }
}

fn read_moving_start(p: &Parameters) -> Result<bool, String> {
    match p.slow_motion_start {
        0 => Ok(false),
        1 => Ok(true),
        k => Err(format!(
            "parameter 'slow_motion_start': {k} is not 0 (at rest) or 1 (at the ship's velocity)"
        )),
    }
}

/// The model's state by name ([`saved::SavedDeck`]).
impl ShipDeckModel {
    fn saved(&self) -> Option<SavedDeck> {
        let (filter, heading) = self.filter.as_ref()?.memory();
        Some(SavedDeck {
            filter,
            heading,
            start: match self.start {
                Start::Fresh => SavedStart::Fresh,
                Start::Pending => SavedStart::Pending,
                Start::Settled => SavedStart::Settled,
            },
            episode_active: self.episode.active,
            since_report: self.episode.since_report,
            velocity_set: self.velocity_set,
            acceleration_set: self.acceleration_set,
            pose_unchanged: self.pose_unchanged,
            last: self.last.as_ref().map(Point::saved),
            before: self.before.as_ref().map(Point::saved),
        })
    }

    /// Restores the state of [`Self::saved`].
    fn restore_saved(&mut self, saved: &SavedDeck, v: &mut Values) -> Result<(), String> {
        if saved.last.is_none() && saved.before.is_some() {
            return Err(
                "the saved deck-adapter state has a point before the last without a last one"
                    .into(),
            );
        }
        let p = Parameters::from_values(v);
        let mount = read_mount(&p)?;
        let source = read_source(&p)?;
        let moving_start = read_moving_start(&p)?;
        let filter = SlowMotion::new(p.slow_motion_period, Vector3::zeros(), 0.0)
            .map_err(|e| e.to_string())?
            .with_memory(saved.filter, saved.heading)?;
        let point = |s: &Option<SavedPoint>| s.as_ref().map(Point::restored).transpose();
        *self = Self {
            mount: Some(mount),
            filter: Some(filter),
            source,
            moving_start,
            start: match saved.start {
                SavedStart::Fresh => Start::Fresh,
                SavedStart::Pending => Start::Pending,
                SavedStart::Settled => Start::Settled,
            },
            last: point(&saved.last)?,
            before: point(&saved.before)?,
            episode: Episode::resumed(saved.episode_active, saved.since_report)?,
            velocity_set: saved.velocity_set,
            acceleration_set: saved.acceleration_set,
            pose_unchanged: saved.pose_unchanged,
            warnings: Vec::new(),
        };
        Ok(())
    }
}

impl Model for ShipDeckModel {
    fn initialize(&mut self, _t: f64, v: &mut Values) -> Result<(), String> {
        let p = Parameters::from_values(v);
        let mount = read_mount(&p)?;
        self.source = read_source(&p)?;
        self.moving_start = read_moving_start(&p)?;
        self.start = Start::Fresh;
        self.last = None;
        self.before = None;
        self.episode = Episode::default();
        self.pose_unchanged = false;
        let (ship, _) = self.ship(v, false);
        let [p_m, _, _] = mount_point(&ship, &mount);
        let filter =
            SlowMotion::new(p.slow_motion_period, p_m, ship.eta[5]).map_err(|e| e.to_string())?;
        self.mount = Some(mount);
        self.filter = Some(filter);
        self.write_outputs(v);
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64, v: &mut Values) {
        self.write_outputs(v);
    }

    fn values_set(&mut self, ty: VarType, vrs: &[u32]) {
        if ty != VarType::Real {
            return;
        }
        let within =
            |r: u32, a: fmi2_export::description::RealArray<3>| (a.0..a.0 + 3).contains(&r);
        for &r in vrs {
            if within(r, vr::COG_POSITION_NED) || within(r, vr::COG_RPY) {
                self.pose_unchanged = false;
            }
            if within(r, vr::COG_VELOCITY_BODY) || within(r, vr::COG_ANGULAR_VELOCITY_BODY) {
                self.velocity_set = true;
            }
            if within(r, vr::COG_ACCELERATION_BODY) || within(r, vr::COG_ANGULAR_ACCELERATION_BODY)
            {
                self.acceleration_set = true;
            }
        }
    }

    /// Advances the filter over the step; a step whose outputs would not be
    /// finite (a derived velocity over a vanishing step, say) is refused
    /// with nothing changed.
    fn do_step(&mut self, _t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        let mount = self.mount.ok_or("the deck adapter is not initialized")?;
        let mut filter = self.filter.ok_or("the deck adapter is not initialized")?;
        if h > filter.largest_step() {
            return Err(StepError::Refused(format!(
                "a step of {h:e} s is longer than the slow-motion filter integrates at its accuracy ({:e} s at most: {} substeps of slow_motion_period / 50); the step was not taken",
                filter.largest_step(),
                seakeeping::mount::MAX_SUBSTEPS
            )));
        }
        let mut next = Self {
            warnings: Vec::new(),
            ..*self
        };
        let (eta, given) = (pose(v), given_velocity(v));
        next.check_velocity(&eta, &given, &mount);
        let (ship, derived) = next.ship(v, false);
        next.take_w(&mut filter, &ship, &mount)?;
        let [p_m, _, _] = mount_point(&ship, &mount);
        filter.observe_heading(ship.eta[5]);
        filter.step(h, &p_m);
        next.filter = Some(filter);
        next.before = self.last;
        next.last = Some(Point {
            eta,
            derived,
            given,
            nu: ship.nu,
            nu_dot: ship.nu_dot,
            h,
        });
        next.pose_unchanged = true;
        next.velocity_set = false;
        next.acceleration_set = false;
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
        let warnings = std::mem::take(&mut next.warnings);
        *self = next;
        self.warnings = warnings;
        *v = out;
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn save_state(&self) -> Vec<u8> {
        self.saved().map(|s| to_bytes(&s)).unwrap_or_default()
    }

    fn restore_state(&mut self, _t: f64, saved: &[u8], v: &mut Values) -> Result<(), String> {
        self.restore_saved(&from_bytes(saved, "the saved deck-adapter state")?, v)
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
            m.values_set(
                VarType::Real,
                &[
                    vr::COG_VELOCITY_BODY.element(1).0,
                    vr::COG_VELOCITY_BODY.element(3).0,
                    vr::COG_ANGULAR_VELOCITY_BODY.element(2).0,
                ],
            );
        }
    }

    fn mount(v: &mut Values) {
        v.set_array(vr::MOUNT_POSITION_BODY, &Vector3::new(20.0, 0.0, -5.0));
    }

    fn with_source(k: i32) -> impl Fn(&mut Values) {
        move |v: &mut Values| {
            mount(v);
            v.integer[vr::VELOCITY_SOURCE.0 as usize] = k;
        }
    }

    /// With W started at rest: the velocities compared alone.
    fn at_rest_with_source(k: i32) -> impl Fn(&mut Values) {
        move |v: &mut Values| {
            with_source(k)(v);
            v.integer[vr::SLOW_MOTION_START.0 as usize] = 0;
        }
    }

    /// The deck's velocity and position.
    fn deck(v: &Values) -> (Vector3<f64>, Vector3<f64>) {
        (v.vec3(vr::BASE_V), v.vec3(vr::BASE_P))
    }

    /// A ship heaving (up) at 1 m amplitude and 10 s: fed with its pose and
    /// velocity (auto), with its pose alone (pose, and auto with the
    /// velocity inputs never set), or with its pose alone into a deck told
    /// to use the inputs. The derived velocity is a second-order backward
    /// difference, so the deck moves alike to (w h)^2 / 3 of the velocity
    /// whether the outputs are read before the step with the new inputs
    /// (ordered exchange) or right after the step before any new input
    /// (Jacobi exchange: libcosim, Ecos, simulate_ssp), where the derived
    /// velocity once read 0; and the plant's own check (the deck's base_p
    /// change over a step against the mean of base_v) never fires on it,
    /// where the first-order difference lagged by half a step. Only the
    /// deck told to use absent inputs warns, once in these 20 s.
    #[test]
    fn pose_only_and_pose_plus_velocity_wiring_agree_under_both_exchanges() {
        let h = 0.01;
        for jacobi in [false, true] {
            let (mut full, mut v1) = started(at_rest_with_source(2));
            let (mut pose_only, mut v2) = started(at_rest_with_source(1));
            let (mut auto, mut v3) = started(at_rest_with_source(2));
            let (mut told, mut v4) = started(at_rest_with_source(0));
            let mut worst = 0.0f64;
            let mut plant_rule = 0;
            let mut last: Option<(Vector3<f64>, Vector3<f64>)> = None;
            let mut told_warned = 0;
            for k in 0..2000 {
                let t = k as f64 * h;
                set_ship(&mut full, &mut v1, t, true);
                for (m, v) in [
                    (&mut pose_only, &mut v2),
                    (&mut auto, &mut v3),
                    (&mut told, &mut v4),
                ] {
                    set_ship(m, v, t, false);
                }
                if !jacobi {
                    for (m, v) in [
                        (&mut full, &mut v1),
                        (&mut pose_only, &mut v2),
                        (&mut auto, &mut v3),
                    ] {
                        m.update_outputs(t, v);
                    }
                }
                let mut compare = |v1: &Values, v2: &Values, v3: &Values| {
                    if t > 0.5 {
                        worst = worst.max((deck(v1).0 - deck(v2).0).norm());
                        worst = worst.max((deck(v1).0 - deck(v3).0).norm());
                    }
                    let (vel, pos) = deck(v2);
                    if let Some((v0, p0)) = last.filter(|_| t > 0.05) {
                        let moved: Vector3<f64> = (pos - p0) / h;
                        plant_rule +=
                            usize::from(twist_gap(moved, (vel + v0) / 2.0, SPEED_FLOOR).is_some());
                    }
                    last = Some((vel, pos));
                };
                if !jacobi {
                    compare(&v1, &v2, &v3);
                }
                for (m, v) in [
                    (&mut full, &mut v1),
                    (&mut pose_only, &mut v2),
                    (&mut auto, &mut v3),
                    (&mut told, &mut v4),
                ] {
                    m.do_step(t, h, v).unwrap();
                }
                if jacobi {
                    // What a Jacobi master reads: the outputs after the step.
                    for (m, v) in [
                        (&mut full, &mut v1),
                        (&mut pose_only, &mut v2),
                        (&mut auto, &mut v3),
                    ] {
                        m.update_outputs(t + h, v);
                    }
                    compare(&v1, &v2, &v3);
                }
                for m in [&mut full, &mut pose_only, &mut auto] {
                    assert!(m.take_warnings().is_empty(), "t = {t}");
                }
                told_warned += told.take_warnings().len();
            }
            println!("jacobi {jacobi}: deck velocities within {worst:.2e} m/s");
            // Mount speed up to w (1 + 20 * 0.02) = 0.88 m/s; (w h)^2 / 3 of it is 1.2e-5.
            assert!(worst < 2e-5, "jacobi {jacobi}: {worst}");
            assert_eq!(plant_rule, 0, "jacobi {jacobi}");
            assert_eq!(
                told_warned, 1,
                "one warning for the one episode of missing velocities"
            );
        }
    }

    /// A vessel in the style of the public DP models: its pose, and body
    /// velocities of its low-frequency motion only (0 here), set at every
    /// step. Auto sees them disagree with the pose from the second step,
    /// warns with the measured ratio, again every 60 s while it lasts, and
    /// uses the derived velocity: the deck moves as with full wiring.
    #[test]
    fn auto_replaces_velocity_inputs_that_disagree_with_the_pose_and_says_so_again_each_minute() {
        let h = 0.01;
        let (mut full, mut v1) = started(with_source(2));
        let (mut dp, mut v2) = started(with_source(2));
        let mut warnings = Vec::new();
        let mut worst = 0.0f64;
        for k in 0..13_000 {
            let t = k as f64 * h;
            set_ship(&mut full, &mut v1, t, true);
            set_ship(&mut dp, &mut v2, t, false);
            v2.set_array(vr::COG_VELOCITY_BODY, &Vector3::zeros());
            dp.values_set(VarType::Real, &[vr::COG_VELOCITY_BODY.0]);
            full.update_outputs(t, &mut v1);
            dp.update_outputs(t, &mut v2);
            if t > 0.5 {
                worst = worst.max((deck(&v1).0 - deck(&v2).0).norm());
            }
            full.do_step(t, h, &mut v1).unwrap();
            dp.do_step(t, h, &mut v2).unwrap();
            assert!(full.take_warnings().is_empty());
            warnings.extend(dp.take_warnings().into_iter().map(|w| (t, w)));
        }
        println!("deck velocities within {worst:.2e} m/s; {warnings:?}");
        assert!(worst < 2e-5, "{worst}");
        let times: Vec<f64> = warnings.iter().map(|(t, _)| *t).collect();
        assert_eq!(times.len(), 3, "{times:?}");
        assert!(
            times[0] < 0.05 && (times[1] - times[0] - 60.0).abs() < 0.02,
            "{times:?}"
        );
        assert!(
            warnings[0].1.contains("0.000 of the pose's rate") && warnings[0].1.contains("derived")
        );
    }

    /// A ship model whose outputs are valid only after its own
    /// initialization shows heading 0 at the origin there; at the first
    /// step it is 100 m away heading 0.5 rad. W is taken at the first
    /// step's pose: the deck starts at W's origin with no jump.
    #[test]
    fn w_is_taken_at_the_first_steps_pose() {
        let (mut m, mut v) = started(mount);
        let h = 0.01;
        let mut largest = 0.0f64;
        for k in 0..500 {
            let t = k as f64 * h;
            v.set_array(vr::COG_POSITION_NED, &Vector3::new(100.0, 50.0, 0.0));
            v.set_array(vr::COG_RPY, &Vector3::new(0.0, 0.0, 0.5));
            m.values_set(
                VarType::Real,
                &[vr::COG_POSITION_NED.0, vr::COG_RPY.element(3).0],
            );
            m.update_outputs(t, &mut v);
            largest = largest.max(deck(&v).1.norm()).max(deck(&v).0.norm());
            m.do_step(t, h, &mut v).unwrap();
        }
        assert!(largest < 1e-9, "{largest}");
        assert!((v.real(vr::REFERENCE_HEADING) - 0.5).abs() < 1e-12);
    }

    /// A ship under way at 0.5 m/s on a straight course heading 30 deg,
    /// crabbing at 0.1 m/s, wired fully or with its pose alone: started at
    /// the ship's velocity (the default) the deck stays within the half
    /// held step its filter's input lags by (u h / 2, 2.5 mm at 10 ms, with
    /// the filter's overshoot as that lag builds up) of W's origin over 60 s;
    /// with its pose alone the velocity is known a step later, and the
    /// offset of that step (u h) is what W starts with, fading with the
    /// filter's corner; started at rest it runs metres off. (A ship
    /// on a circle accelerates, and the type-2 filter lags that by
    /// 3 u r / wc^2: 1.3 m at 0.5 m/s turning 0.2 deg/s with a 100 s period.)
    #[test]
    fn a_ship_under_way_is_followed_from_the_start() {
        let h = 0.01;
        let (speed, sway) = (0.5, 0.1);
        let psi = 30f64.to_radians();
        let course = Vector3::new(
            speed * psi.cos() - sway * psi.sin(),
            speed * psi.sin() + sway * psi.cos(),
            0.0,
        );
        let run = |source: i32, moving: i32, with_velocity: bool| {
            let (mut m, mut v) = started(|v| {
                with_source(source)(v);
                v.integer[vr::SLOW_MOTION_START.0 as usize] = moving;
            });
            let mut largest = 0.0f64;
            for k in 0..6000 {
                let t = k as f64 * h;
                v.set_array(vr::COG_POSITION_NED, &(course * t));
                v.set_array(vr::COG_RPY, &Vector3::new(0.0, 0.0, psi));
                let mut set = vec![vr::COG_POSITION_NED.0, vr::COG_RPY.element(3).0];
                if with_velocity {
                    v.set_array(vr::COG_VELOCITY_BODY, &Vector3::new(speed, sway, 0.0));
                    set.extend([vr::COG_VELOCITY_BODY.0, vr::COG_VELOCITY_BODY.element(2).0]);
                }
                m.values_set(VarType::Real, &set);
                m.update_outputs(t, &mut v);
                largest = largest.max(deck(&v).1.norm());
                m.do_step(t, h, &mut v).unwrap();
                assert!(m.take_warnings().is_empty());
            }
            largest
        };
        for (source, with_velocity) in [(2, true), (2, false), (1, false), (0, true)] {
            let moving = run(source, 1, with_velocity);
            println!("velocity_source {source}, velocities wired {with_velocity}: {moving:.2e} m");
            let bound = if with_velocity { 0.75 } else { 1.1 } * course.norm() * h;
            assert!(moving < bound, "{source} {with_velocity}: {moving}");
        }
        let at_rest = run(2, 0, true);
        println!("started at rest: {at_rest:.2} m");
        assert!(at_rest > 1.0, "{at_rest}");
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
        for k in 0..3 {
            v.set_real(vr::COG_POSITION_NED.element(1), 3.0 * k as f64);
            m.values_set(VarType::Real, &[vr::COG_POSITION_NED.0]);
            m.do_step(0.1 * k as f64, 0.1, &mut v).unwrap();
            let saved = m.save_state();
            let mut r = ShipDeckModel::default();
            r.restore_state(0.1, &saved, &mut v).unwrap();
            assert_eq!(r.save_state(), saved);
            // Stepped on from the restore, both go the same way.
            let (mut a, mut b) = (v.clone(), v.clone());
            m.do_step(0.3, 0.1, &mut a).unwrap();
            r.do_step(0.3, 0.1, &mut b).unwrap();
            assert_eq!((m.save_state(), a.real), (r.save_state(), b.real));
            let mut bad: SavedDeck = from_bytes(&saved, "state").unwrap();
            bad.last.as_mut().unwrap().step = -0.1;
            let e = ShipDeckModel::default()
                .restore_state(0.1, &to_bytes(&bad), &mut v)
                .unwrap_err();
            assert!(e.contains("step that is not positive"), "{e}");
            let mut bad: SavedDeck = from_bytes(&saved, "state").unwrap();
            bad.since_report = -1.0;
            let e = ShipDeckModel::default()
                .restore_state(0.1, &to_bytes(&bad), &mut v)
                .unwrap_err();
            assert!(e.contains("not negative"), "{e}");
            let e = ShipDeckModel::default()
                .restore_state(0.1, &saved[..saved.len() - 8], &mut v)
                .unwrap_err();
            assert!(e.contains("does not read back"), "{e}");
        }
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
