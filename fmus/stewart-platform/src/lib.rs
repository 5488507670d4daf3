//! StewartPlatform FMU: maps modelDescription/StewartPlatform.xml to
//! [`stewart_core::physics::plant`].

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{Parameters, GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, PlantModel::default);

mod saved;

use fmi2_export::saved::{from_bytes, to_bytes};
use fmi2_export::Values;
use fmi2_export::{Model, StepError};
use model_description::vr;
use nalgebra::{Matrix3, Matrix6};
use saved::{SavedBody, SavedPlant, SavedPose, SavedSensor, SavedTwistWatch};
use stewart_core::math::quat_from_euler;
use stewart_core::physics::actuator::ActuatorParams;
use stewart_core::physics::exponential::ExponentialCache;
use stewart_core::physics::geometry::JointLayout;
use stewart_core::physics::kinematics::{singular_values, Pose, Twist};
use stewart_core::physics::plant::PlantOutputs;
use stewart_core::physics::plant::{
    BaseState, Integrator, PlantConfig, PlantInputs, PlantParams, PlantState,
};
use stewart_core::physics::sensor::{SensorNoise, CHANNELS};
use stewart_core::physics::watch::{DeckTwistWatch, StanceWatch};

#[derive(Default)]
pub struct PlantModel {
    sim: Option<Simulation>,
}

struct Simulation {
    config: PlantConfig,
    state: PlantState,
    /// The sensor model, when `sensor_noise` = 1, and the noise held now.
    sensor: Option<SensorNoise>,
    noise: [f64; CHANNELS],
    /// End stops and near-singular stances, each warned once per episode.
    watch: StanceWatch,
    /// Deck velocity inputs that do not go with the deck pose inputs.
    twist_watch: DeckTwistWatch,
    warnings: Vec<String>,
    /// The exponential integrator's frozen damping operator.
    integration: ExponentialCache,
    /// The top Jacobian whose singular values `jacobian_sigma_min` and
    /// `jacobian_condition` have not been computed yet: only on a read.
    singular_pending: Option<Matrix6<f64>>,
}

/// The sensor model the parameters describe (None when switched off).
fn read_sensor(p: &Parameters) -> Result<Option<SensorNoise>, String> {
    if p.sensor_noise == 0 {
        return Ok(None);
    }
    if !p.snr_db.is_finite() {
        return Err(format!(
            "parameter 'snr_db': must be finite, got {}",
            p.snr_db
        ));
    }
    let mut rms = [0.0; CHANNELS];
    let groups = [
        p.signal_rms_p.as_slice(),
        p.signal_rms_q.as_slice(),
        p.signal_rms_v.as_slice(),
        p.signal_rms_w.as_slice(),
    ];
    for (r, x) in rms.iter_mut().zip(groups.concat()) {
        *r = x;
    }
    Ok(Some(SensorNoise::new(p.snr_db, rms, p.noise_seed as u64)))
}

/// The plant's parameters from the FMU's: the codes decoded, the inertia
/// tensors assembled.
pub fn read_params(p: &Parameters) -> Result<PlantParams, String> {
    let integrator = Integrator::from_code(p.integrator).ok_or_else(|| {
        format!(
            "parameter 'integrator': {} is not 0 (exponential) or 1 (RK4)",
            p.integrator
        )
    })?;
    let layout = JointLayout::from_code(p.joint_layout).ok_or_else(|| {
        format!(
            "parameter 'joint_layout': {} is not 0 (symmetric) or 1 (as printed)",
            p.joint_layout
        )
    })?;
    #[rustfmt::skip]
    let inertia = Matrix3::new(
        p.i_xx, p.i_xy, p.i_xz,
        p.i_xy, p.i_yy, p.i_yz,
        p.i_xz, p.i_yz, p.i_zz,
    );
    Ok(PlantParams {
        r_t: p.r_t,
        r_b: p.r_b,
        phi_t: p.phi_t,
        phi_b: p.phi_b,
        layout,
        mass: p.m,
        inertia,
        payload_mass: p.payload_m,
        payload_offset: p.payload_r,
        payload_inertia: Matrix3::from_diagonal(&p.payload_i),
        p0: p.p0,
        rpy0: p.rpy0,
        gravity: p.g,
        actuator: ActuatorParams {
            lag: p.actuator_lag,
            friction: p.leg_friction,
            stroke_min: p.stroke_min,
            stroke_max: p.stroke_max,
            stop_stiffness: p.stop_stiffness,
            stop_damping: p.stop_damping,
            force_limit: p.force_limit,
        },
        max_substep: p.max_substep,
        integrator,
    })
}

/// The plant's parameters as the modelDescription ships them.
pub fn default_params() -> PlantParams {
    read_params(&Parameters::default()).expect("the start values are valid")
}

/// The inputs as the plant sees them.
pub fn read_inputs(v: &Values) -> PlantInputs {
    let rpy = v.vec3(vr::BASE_RPY);
    PlantInputs {
        leg_force: v.array(vr::LEG_FORCE),
        base: BaseState {
            pose: Pose {
                p: v.vec3(vr::BASE_P),
                q: quat_from_euler(&rpy),
            },
            twist: Twist {
                v: v.vec3(vr::BASE_V),
                w: v.vec3(vr::BASE_W),
            },
        },
        force_ext: v.vec3(vr::FORCE_EXT),
        torque_ext: v.vec3(vr::TORQUE_EXT),
    }
}

fn noisy<const N: usize>(
    x: &nalgebra::SVector<f64, N>,
    noise: &[f64],
) -> nalgebra::SVector<f64, N> {
    x + nalgebra::SVector::<f64, N>::from_column_slice(noise)
}

/// Writes the outputs at the inputs `u`; the Jacobian's singular values
/// wait for a read (`Model::before_read`).
fn write_outputs(sim: &mut Simulation, u: &PlantInputs, v: &mut Values) -> PlantOutputs {
    let (config, x) = (&sim.config, &sim.state);
    let o = config.outputs(x, u);
    // Sensor outputs: the true values plus the noise held now (order p, q, v, w).
    let n = &sim.noise;
    v.set_array(vr::P_MEAS, &noisy(&x.p, &n[0..3]));
    v.set_array(vr::Q_MEAS, &noisy(&x.q, &n[3..7]));
    v.set_array(vr::V_MEAS, &noisy(&x.v, &n[7..10]));
    v.set_array(vr::W_MEAS, &noisy(&x.w, &n[10..13]));
    v.set_array(vr::P, &x.p);
    v.set_array(vr::Q, &x.q);
    v.set_array(vr::V, &x.v);
    v.set_array(vr::W, &x.w);
    v.set_array(vr::RPY, &o.rpy);
    v.set_array(vr::LEG_LENGTH, &o.leg_length);
    v.set_array(vr::LEG_RATE, &o.leg_rate);
    v.set_array(vr::LEG_FORCE_APPLIED, &o.leg_force);
    v.set_array(vr::LEG_FORCE_TOTAL, &o.leg_force_total);
    v.set_array(vr::DECK_FORCE, &o.deck_force);
    v.set_array(vr::DECK_TORQUE, &o.deck_torque);
    v.set_real(vr::SUBSTEP, config.substep);
    sim.singular_pending = Some(o.jacobian);
    o
}

/// Writes `jacobian_sigma_min` and `jacobian_condition` if they are pending.
fn write_singular_values(sim: &mut Simulation, v: &mut Values) -> Result<(), String> {
    let Some(jacobian) = sim.singular_pending.take() else {
        return Ok(());
    };
    let s = singular_values(&jacobian);
    if !s.iter().all(|x| x.is_finite()) {
        return Err(format!(
            "outputs 'jacobian_sigma_min'/'jacobian_condition': the top Jacobian's singular values are not finite ({:?})",
            s.as_slice()
        ));
    }
    v.set_real(vr::JACOBIAN_SIGMA_MIN, s[0]);
    v.set_real(
        vr::JACOBIAN_CONDITION,
        if s[0] > 0.0 { s[5] / s[0] } else { f64::MAX },
    );
    Ok(())
}

fn configure(p: &Parameters) -> Result<PlantConfig, String> {
    read_params(p)?.build().map_err(|e| e.to_string())
}

/// The model's state by name ([`saved::SavedPlant`]).
impl PlantModel {
    fn saved(&self) -> Option<SavedPlant> {
        let s = self.sim.as_ref()?;
        Some(SavedPlant {
            top: SavedBody::of(&s.state),
            actuator_force: s.state.f_act.into(),
            sensor: s.sensor.as_ref().map(|n| SavedSensor {
                generator: n.state(),
                noise: s.noise,
            }),
            twist_watch: SavedTwistWatch::of(&s.twist_watch),
            integrator_stance: s
                .integration
                .stance()
                .map(|(top, deck)| [SavedPose::of(&top), SavedPose::of(&deck)]),
        })
    }

    /// Restores the state of [`Self::saved`].
    fn restore_saved(&mut self, saved: &SavedPlant, v: &mut Values) -> Result<(), String> {
        let p = Parameters::from_values(v);
        let config = configure(&p)?;
        let state = saved.plant_state()?;
        let (sensor, noise) = match (read_sensor(&p)?, &saved.sensor) {
            (None, None) => (None, [0.0; CHANNELS]),
            (Some(n), Some(held)) => {
                if held.noise.iter().any(|x| !x.is_finite()) {
                    return Err("the saved sensor noise has a non-finite number".into());
                }
                (Some(n.with_state(held.generator)), held.noise)
            }
            (Some(_), None) | (None, Some(_)) => {
                return Err(
                    "parameter 'sensor_noise': the saved state was taken with the sensor model switched the other way".into(),
                )
            }
        };
        let twist_watch = saved.twist_watch()?;
        let stance = saved
            .integrator_stance
            .as_ref()
            .map(|[top, deck]| (top.pose(), deck.pose()));
        let integration = ExponentialCache::from_stance(&config, stance)?;
        // Episodes in progress when the state was saved are not warned again.
        let at_restore = config.outputs(&state, &read_inputs(v));
        let watch = StanceWatch::armed_at(&at_restore, &config.actuator);
        let config_jacobian = at_restore.jacobian;
        self.sim = Some(Simulation {
            config,
            state,
            sensor,
            noise,
            watch,
            // The deck-twist watch goes on from its last step and episode.
            twist_watch,
            warnings: Vec::new(),
            integration,
            singular_pending: Some(config_jacobian),
        });
        Ok(())
    }
}

impl Model for PlantModel {
    fn initialize(&mut self, _t: f64, v: &mut Values) -> Result<(), String> {
        let p = Parameters::from_values(v);
        let params = read_params(&p)?;
        let config = params.build().map_err(|e| e.to_string())?;
        let u = read_inputs(v);
        let state = config.initial_state(&params.home_pose(), &u);
        let o = config.outputs(&state, &u);
        let a = &config.actuator;
        if let Some(i) = o
            .leg_length
            .iter()
            .position(|l| *l < a.stroke_min || *l > a.stroke_max)
        {
            return Err(format!(
                "parameters 'p0'/'rpy0' with inputs 'base_p'/'base_rpy': leg {} is {:.4} m long at t = start, outside the stroke [{}, {}] m",
                i + 1,
                o.leg_length[i],
                a.stroke_min,
                a.stroke_max
            ));
        }
        let mut sensor = read_sensor(&p)?;
        let noise = sensor
            .as_mut()
            .map(|s| s.sample())
            .unwrap_or([0.0; CHANNELS]);
        let mut sim = Simulation {
            config,
            state,
            sensor,
            noise,
            watch: StanceWatch::default(),
            twist_watch: DeckTwistWatch::default(),
            warnings: Vec::new(),
            integration: ExponentialCache::default(),
            singular_pending: None,
        };
        let o = write_outputs(&mut sim, &u, v);
        sim.warnings = sim.watch.check(&o, &sim.config.actuator);
        self.sim = Some(sim);
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64, v: &mut Values) {
        if let Some(s) = self.sim.as_mut() {
            write_outputs(s, &read_inputs(v), v);
        }
    }

    fn before_read(&mut self, vrs: &[u32], v: &mut Values) -> Result<(), String> {
        let deferred = [vr::JACOBIAN_SIGMA_MIN.0, vr::JACOBIAN_CONDITION.0];
        match self.sim.as_mut() {
            Some(s) if vrs.iter().any(|r| deferred.contains(r)) => write_singular_values(s, v),
            _ => Ok(()),
        }
    }

    fn do_step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        let sim = self.sim.as_mut().ok_or("the plant is not initialized")?;
        let u = read_inputs(v);
        let next = sim
            .config
            .checked_step(&sim.state, &u, h, &mut sim.integration)
            .map_err(StepError::Refused)?;
        if !next.is_finite() {
            return Err(format!(
                "the state became non-finite stepping from t = {t} by {h} s; the last finite state is kept (inputs: leg_force = {:?})",
                u.leg_force.as_slice()
            )
            .into());
        }
        sim.state = next;
        sim.warnings.extend(sim.twist_watch.check(&u.base, h));
        if let Some(s) = sim.sensor.as_mut() {
            sim.noise = s.sample();
        }
        // Outputs at t + h: the deck moved on with its twist until new inputs arrive.
        let mut u_end = u;
        u_end.base.pose = u.base.extrapolate(h);
        let o = write_outputs(sim, &u_end, v);
        let started = sim.watch.check(&o, &sim.config.actuator);
        sim.warnings.extend(started);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.sim
            .as_mut()
            .map(|s| std::mem::take(&mut s.warnings))
            .unwrap_or_default()
    }

    fn save_state(&self) -> Vec<u8> {
        self.saved().map(|s| to_bytes(&s)).unwrap_or_default()
    }

    fn restore_state(&mut self, _t: f64, saved: &[u8], v: &mut Values) -> Result<(), String> {
        if saved.is_empty() {
            return Err(
                "the saved plant state is empty (it was taken before initialization)".into(),
            );
        }
        self.restore_saved(&from_bytes(saved, "the saved plant state")?, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The leg-force start values hold the default platform at its home
    /// stance on a deck at rest: J^T f = (0, 0, m g), no torque (3.15).
    #[test]
    fn leg_force_start_values_are_the_home_gravity_compensation() {
        use stewart_core::physics::geometry::Geometry;
        use stewart_core::physics::kinematics::Legs;
        let v = Values::from_start(&INFO);
        let p = read_params(&Parameters::from_values(&v)).unwrap();
        let geom = Geometry::new(p.r_t, p.r_b, p.phi_t, p.phi_b, p.layout);
        let top = Pose {
            p: p.p0,
            q: quat_from_euler(&p.rpy0),
        };
        let base = Pose {
            p: nalgebra::Vector3::zeros(),
            q: stewart_core::math::quat_identity(),
        };
        let legs = Legs::new(&geom, &top, &base);
        let f = v.array(vr::LEG_FORCE);
        let (force, torque) = legs.wrench_on_top(&f);
        let weight = p.mass * p.gravity;
        assert!(
            (force - nalgebra::Vector3::new(0.0, 0.0, weight)).norm() < 1e-12 * weight,
            "{force:?}"
        );
        assert!(torque.norm() < 1e-12, "{torque:?}");
        // The deck carries the weight: the plant's deck_force output.
        let mut v = v;
        PlantModel::default().initialize(0.0, &mut v).unwrap();
        let on_deck = v.vec3(vr::DECK_FORCE);
        assert!(
            (on_deck + nalgebra::Vector3::new(0.0, 0.0, weight)).norm() < 1e-12 * weight,
            "{on_deck:?}"
        );
        assert!(v.vec3(vr::DECK_TORQUE).norm() < 1e-12);
    }

    #[test]
    fn a_refused_parameter_is_named() {
        let mut v = Values::from_start(&INFO);
        v.set_real(vr::LEG_FRICTION, -1.0);
        let e = PlantModel::default().initialize(0.0, &mut v).unwrap_err();
        assert!(e.starts_with("parameter 'leg_friction': "), "{e}");
    }

    /// A plant kicked off its home stance on a rolling deck, with sensor
    /// noise on and the actuator lag holding forces: every part of the
    /// saved state is in use.
    fn kicked() -> (PlantModel, Values) {
        let mut v = Values::from_start(&INFO);
        v.integer[vr::SENSOR_NOISE.0 as usize] = 1;
        v.set_real(vr::ACTUATOR_LAG, 0.02);
        let mut m = PlantModel::default();
        m.initialize(0.0, &mut v).unwrap();
        for k in 0..40 {
            let t = k as f64 * 1e-3;
            let roll = 0.05 * (2.0 * t).sin();
            v.set_real(vr::BASE_RPY.element(1), roll);
            v.set_real(vr::BASE_W.element(1), 0.1 * (2.0 * t).cos());
            v.set_real(vr::LEG_FORCE.element(1), 300.0);
            m.do_step(t, 1e-3, &mut v).unwrap();
        }
        (m, v)
    }

    #[test]
    fn a_saved_plant_restores_into_a_fresh_model_and_steps_on_identically() {
        let (mut m, v) = kicked();
        let saved = m.save_state();
        let mut r = PlantModel::default();
        let mut w = v.clone();
        r.restore_state(0.04, &saved, &mut w).unwrap();
        assert_eq!(r.save_state(), saved);
        let (mut a, mut b) = (v.clone(), w);
        for k in 40..60 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut a).unwrap();
            r.do_step(k as f64 * 1e-3, 1e-3, &mut b).unwrap();
        }
        assert_eq!(m.save_state(), r.save_state());
        let bits = |x: &[f64]| x.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a.real), bits(&b.real));
    }

    #[test]
    fn a_saved_plant_that_does_not_hold_together_is_refused_by_what_is_wrong() {
        let (m, v) = kicked();
        let good: SavedPlant = from_bytes(&m.save_state(), "state").unwrap();
        assert!(good.sensor.is_some() && good.integrator_stance.is_some());
        assert!(good.twist_watch.last_step.is_some());
        let refused = |edit: &dyn Fn(&mut SavedPlant), values: &Values| {
            let mut bad = good.clone();
            edit(&mut bad);
            PlantModel::default()
                .restore_state(0.04, &to_bytes(&bad), &mut values.clone())
                .unwrap_err()
        };
        let e = refused(&|s| s.top.q = [0.9, 0.0, 0.0, 0.0], &v);
        assert!(e.contains("quaternion has norm 0.9"), "{e}");
        let e = refused(&|s| s.sensor = None, &v);
        assert!(e.starts_with("parameter 'sensor_noise'"), "{e}");
        let e = refused(
            &|s| s.twist_watch.last_step.as_mut().unwrap().step = 0.0,
            &v,
        );
        assert!(e.contains("positive step"), "{e}");
        let e = refused(
            &|s| s.integrator_stance.as_mut().unwrap()[1].q = [0.0; 4],
            &v,
        );
        assert!(e.contains("unit quaternions"), "{e}");
        let e = refused(&|s| s.twist_watch.since_report = -1.0, &v);
        assert!(e.contains("not negative"), "{e}");
        let text = String::from_utf8(to_bytes(&good)).unwrap();
        let unknown = text.replacen("{", "{\"extra\":1,", 1);
        let e = PlantModel::default()
            .restore_state(0.04, unknown.as_bytes(), &mut v.clone())
            .unwrap_err();
        assert!(e.contains("unknown field"), "{e}");
    }
}
