//! StewartController FMU: maps modelDescription/StewartController.xml to
//! [`stewart_control::control::controller`]. The gains are synthesized when the FMU
//! leaves initialization mode, from its tuning parameters.

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, ControllerModel::default);

use fmi2_export::Values;
use fmi2_export::{Model, StepError};
use model_description::vr;
use nalgebra::DVector;
use stewart_control::control::controller::{
    Controller, ControllerParams, ControllerState, Measurement, Mode,
};
use stewart_control::control::region::Region;
use stewart_control::control::rotational::L2Params;
use stewart_core::math::quat_from_euler;
use stewart_core::physics::geometry::{Geometry, JointLayout};
use stewart_core::physics::kinematics::Pose;

#[derive(Default)]
pub struct ControllerModel {
    ctrl: Option<Controller>,
}

fn read_params(v: &Values) -> Result<ControllerParams, String> {
    let mode = Mode::from_code(v.integer(vr::MODE))
        .ok_or_else(|| format!("parameter 'mode': {} is not 0, 1 or 2", v.integer(vr::MODE)))?;
    let layout = JointLayout::from_code(v.integer(vr::JOINT_LAYOUT))
        .ok_or("parameter 'joint_layout' must be 0 or 1")?;
    let nh = v.integer(vr::N_HARMONICS);
    let sigma = v.real(vr::SIGMA_R);
    let inertia = nalgebra::Vector3::new(v.real(vr::I_XX), v.real(vr::I_YY), v.real(vr::I_ZZ));
    let ref_q = quat_from_euler(&v.vec3(vr::RPY_REF));
    Ok(ControllerParams {
        mode,
        mass: v.real(vr::M),
        inertia,
        gravity: v.real(vr::G),
        geometry: Geometry::checked(
            v.real(vr::R_T),
            v.real(vr::R_B),
            v.real(vr::PHI_T),
            v.real(vr::PHI_B),
            layout,
        )
        .map_err(|e| e.to_string())?,
        design_friction: v.real(vr::DESIGN_FRICTION),
        harmonics: (1..=nh).map(|k| k as f64 * sigma).collect(),
        region_translation: Region {
            radius: v.real(vr::TRANS_RADIUS),
            centre: v.real(vr::TRANS_CENTRE),
            xi: v.real(vr::TRANS_XI),
        },
        region_rotation: Region {
            radius: v.real(vr::ROT_RADIUS),
            centre: v.real(vr::ROT_CENTRE),
            xi: v.real(vr::ROT_XI),
        },
        l2: L2Params {
            rho: v.real(vr::RHO),
            a: v.real(vr::L2_A),
            b1: v.real(vr::B1),
            b2: v.real(vr::B2),
            nu: v.real(vr::NU),
            rho1: v.real(vr::RHO1),
            rho2: v.real(vr::RHO2),
        },
        kp: v.real(vr::KP),
        kd: v.real(vr::KD),
        ki: v.real(vr::KI),
        p_ref: v.vec3(vr::P_REF),
        q_ref: ref_q,
    })
}

fn measurement(v: &Values) -> Measurement {
    let q = v.array(vr::Q);
    Measurement {
        p: v.vec3(vr::P),
        v: v.vec3(vr::V),
        q: if q.norm() > 0.0 { q / q.norm() } else { q },
        w: v.vec3(vr::W),
        base: Pose {
            p: v.vec3(vr::BASE_P),
            q: quat_from_euler(&v.vec3(vr::BASE_RPY)),
        },
    }
}

/// Writes the command for the current inputs; the reference inputs are read
/// every time, so a driven reference takes effect at once.
fn write_outputs(c: &mut Controller, v: &mut Values) -> Result<(), String> {
    c.params.p_ref = v.vec3(vr::P_REF);
    c.params.q_ref = quat_from_euler(&v.vec3(vr::RPY_REF));
    let cmd = c.command(&measurement(v))?;
    v.set_array(vr::LEG_FORCE, &cmd.leg_force);
    v.set_array(vr::CONTROL_FORCE, &cmd.force);
    v.set_array(vr::CONTROL_TORQUE, &cmd.torque);
    v.set_array(vr::POSITION_ERROR, &cmd.position_error);
    v.set_array(vr::ATTITUDE_ERROR, &cmd.attitude_error);
    Ok(())
}

impl ControllerModel {
    fn configure(v: &mut Values) -> Result<Controller, String> {
        let c = Controller::new(read_params(v)?)?;
        let (mu, slowest, time) = c
            .gains
            .as_ref()
            .map(|g| (g.mu, g.slowest_pole, g.solve_time))
            .unwrap_or((0.0, 0.0, 0.0));
        v.set_real(vr::MU, mu);
        v.set_real(vr::SLOWEST_POLE, slowest);
        v.set_real(vr::SOLVE_TIME, time);
        Ok(c)
    }
}

impl Model for ControllerModel {
    fn initialize(&mut self, _t: f64, v: &mut Values) -> Result<(), String> {
        let mut c = Self::configure(v)?;
        write_outputs(&mut c, v)?;
        self.ctrl = Some(c);
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64, v: &mut Values) {
        if let Some(c) = self.ctrl.as_mut() {
            // A singular stance keeps the last command; doStep reports it.
            let _ = write_outputs(c, v);
        }
    }

    fn do_step(&mut self, _t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        let c = self
            .ctrl
            .as_mut()
            .ok_or("the controller is not initialized")?;
        c.advance(&measurement(v), h);
        // The command for the advanced state; the master's next inputs refresh it.
        Ok(write_outputs(c, v)?)
    }

    fn save_state(&self) -> Vec<f64> {
        let Some(c) = &self.ctrl else {
            return Vec::new();
        };
        let s = &c.state;
        s.trans
            .iter()
            .chain(s.rot.iter())
            .flat_map(|x| x.iter().copied())
            .chain(s.idc_integral.iter().copied())
            .collect()
    }

    fn restore_state(&mut self, _t: f64, saved: &[f64], v: &mut Values) -> Result<(), String> {
        let mut c = Self::configure(v)?;
        let n = c.state.trans[0].len();
        if saved.len() != 6 * n + 6 {
            return Err(format!(
                "controller state has {} numbers, expected {}",
                saved.len(),
                6 * n + 6
            ));
        }
        if saved.iter().any(|x| !x.is_finite()) {
            return Err("controller state has a non-finite number".into());
        }
        let axis = |k: usize| DVector::from_column_slice(&saved[k * n..(k + 1) * n]);
        c.state = ControllerState {
            trans: [axis(0), axis(1), axis(2)],
            rot: [axis(3), axis(4), axis(5)],
            idc_integral: nalgebra::Vector6::from_column_slice(&saved[6 * n..]),
        };
        self.ctrl = Some(c);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use stewart_control::control::controller::ControllerParams;

    /// One source of truth: the Rust defaults of the controller (Tables 2
    /// and 3, the friction-aware design, Table 4's IDC gains) are the
    /// modelDescription's start values.
    #[test]
    fn rust_defaults_are_the_model_description_start_values() {
        let v = Values::from_start(&INFO);
        assert_eq!(read_params(&v).unwrap(), ControllerParams::default());
    }

    #[test]
    fn refused_parameters_are_named_before_any_synthesis() {
        for (var, x, name) in [
            (vr::M, -1.0, "m"),
            (vr::KP, -5.0, "Kp"),
            (vr::R_T, 0.0, "r_T"),
        ] {
            let mut v = Values::from_start(&INFO);
            v.set_real(var, x);
            let e = ControllerModel::default()
                .initialize(0.0, &mut v)
                .unwrap_err();
            assert!(e.starts_with(&format!("parameter '{name}': ")), "{e}");
        }
    }
}
