//! The typed parameters each FMU's build generates from its
//! modelDescription: their `Default` (literals written by the generator)
//! and the reader over an instance's values (the variable table) give the
//! same start values, and the shipped start values make a valid model.

use fmi2_export::Values;

macro_rules! defaults_are_the_start_values {
    ($test:ident, $fmu:ident) => {
        #[test]
        fn $test() {
            let from_table = $fmu::Parameters::from_values(&Values::from_start(&$fmu::INFO));
            assert_eq!($fmu::Parameters::default(), from_table);
        }
    };
}

defaults_are_the_start_values!(plant_defaults_are_its_start_values, stewart_platform_fmu);
defaults_are_the_start_values!(
    controller_defaults_are_its_start_values,
    stewart_controller_fmu
);
defaults_are_the_start_values!(deck_defaults_are_its_start_values, base_motion_fmu);
defaults_are_the_start_values!(ship_defaults_are_its_start_values, ship_motion_fmu);
defaults_are_the_start_values!(ship_deck_defaults_are_its_start_values, ship_deck_fmu);

/// A parameter set in an instance reaches its typed field, an array's
/// element its vector's entry.
#[test]
fn a_set_parameter_reaches_its_field() {
    use stewart_controller_fmu::{Parameters, INFO};
    let mut v = Values::from_start(&INFO);
    let at = |name: &str| {
        INFO.variables
            .iter()
            .find(|x| x.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr as usize
    };
    v.real[at("trans_xi")] = 0.123;
    v.real[at("mru_bias_w[2]")] = -0.004;
    v.integer[at("n_harmonics")] = 3;
    v.text[at("design_cache_dir")] = "/tmp".into();
    let p = Parameters::from_values(&v);
    assert_eq!(p.trans_xi, 0.123);
    assert_eq!(p.mru_bias_w, nalgebra::Vector3::new(0.0, -0.004, 0.0));
    assert_eq!(p.n_harmonics, 3);
    assert_eq!(p.design_cache_dir, "/tmp");
}

/// The shipped start values build a plant and a controller that pass
/// their own validation.
#[test]
fn the_shipped_start_values_are_a_valid_platform_and_controller() {
    stewart_platform_fmu::default_params().build().unwrap();
    stewart_controller_fmu::default_params().validate().unwrap();
}
