//! BaseMotion FMU: maps modelDescription/BaseMotion.xml to [`stewart_core::motion`].

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{Parameters, GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, BaseMotionModel::default);

use fmi2_export::Values;
use fmi2_export::{Model, StepError};
use model_description::vr;
use stewart_core::motion::{Burst, DeckMotion, Preset, Sinusoid};

#[derive(Default)]
pub struct BaseMotionModel {
    motion: Option<DeckMotion>,
}

/// The deck motion the parameters select.
pub fn read_motion(p: &Parameters) -> Result<DeckMotion, String> {
    let code = p.preset;
    let preset = Preset::from_code(code).ok_or_else(|| {
        format!("parameter 'preset': {code} is not 0 (custom), 1 (eq. 5.4) or 2 (eq. 5.5)")
    })?;
    let mut m = match preset {
        Preset::Eq54 => DeckMotion::eq_5_4(),
        Preset::Eq55 => DeckMotion::eq_5_5(),
        Preset::Custom => {
            let (ap, ar) = (p.amplitude_p, p.amplitude_rpy);
            let (fp, fr) = (p.frequency_p, p.frequency_rpy);
            let (pp, pr) = (p.phase_p, p.phase_rpy);
            DeckMotion::single(std::array::from_fn(|k| {
                if k < 3 {
                    Sinusoid::new(ap[k], fp[k], pp[k])
                } else {
                    Sinusoid::new(ar[k - 3], fr[k - 3], pr[k - 3])
                }
            }))
        }
    };
    let (op, or) = (p.offset_p, p.offset_rpy);
    m.offset = [op.x, op.y, op.z, or.x, or.y, or.z];
    m.burst = Burst {
        factor: p.burst_factor,
        start: p.burst_start,
        end: p.burst_end,
        ramp: p.burst_ramp,
    };
    m.validate().map_err(|e| e.to_string())?;
    Ok(m)
}

fn write_outputs(m: &DeckMotion, t: f64, v: &mut Values) {
    let s = m.sample(t);
    v.set_array(vr::BASE_P, &s.p);
    v.set_array(vr::BASE_RPY, &s.rpy);
    v.set_array(vr::BASE_V, &s.v);
    v.set_array(vr::BASE_W, &s.w);
    v.set_array(vr::BASE_Q, &s.q);
    v.set_array(vr::BASE_RPY_RATE, &s.rpy_rate);
    v.set_array(vr::BASE_A, &s.a);
}

impl Model for BaseMotionModel {
    fn initialize(&mut self, t: f64, v: &mut Values) -> Result<(), String> {
        let m = read_motion(&Parameters::from_values(v))?;
        write_outputs(&m, t, v);
        self.motion = Some(m);
        Ok(())
    }

    fn update_outputs(&mut self, t: f64, v: &mut Values) {
        if let Some(m) = &self.motion {
            write_outputs(m, t, v);
        }
    }

    fn do_step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        let m = self
            .motion
            .as_ref()
            .ok_or("the deck motion is not initialized")?;
        write_outputs(m, t + h, v);
        Ok(())
    }

    fn save_state(&self) -> Vec<u8> {
        Vec::new()
    }

    fn restore_state(&mut self, _t: f64, _saved: &[u8], v: &mut Values) -> Result<(), String> {
        self.motion = Some(read_motion(&Parameters::from_values(v))?);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One source of truth: the default preset is (5.4), and the custom
    /// parameters' start values are (5.4) too.
    #[test]
    fn start_values_are_eq_5_4_as_preset_and_as_custom_parameters() {
        let mut v = Values::from_start(&INFO);
        assert_eq!(
            read_motion(&Parameters::from_values(&v)).unwrap(),
            DeckMotion::eq_5_4()
        );
        v.integer[vr::PRESET.0 as usize] = 0;
        let custom = read_motion(&Parameters::from_values(&v)).unwrap();
        let t = 3.7;
        let (a, b) = (custom.sample(t), DeckMotion::eq_5_4().sample(t));
        assert!((a.p - b.p).norm() < 1e-15 && (a.rpy - b.rpy).norm() < 1e-15);
    }

    #[test]
    fn a_pitch_that_reaches_gimbal_lock_is_refused_by_name() {
        let mut v = Values::from_start(&INFO);
        v.set_real(vr::OFFSET_RPY.element(2), 1.5);
        let e = read_motion(&Parameters::from_values(&v)).unwrap_err();
        assert!(e.starts_with("parameter 'offset_rpy[2]': "), "{e}");
    }
}
