//! The default loop performs alike under ordered (Gauss-Seidel) and Jacobi
//! exchange: the three models in-process, the same scenario run with both
//! by the report's master (`cosim::run`, `exchange` of the scenario).

use stewart::analysis::metrics::rms;
use stewart::master::cosim::run_direct;
use stewart::master::scenario::{Exchange, Scenario};

/// Steady-state RMS of |position_error| (m) and |attitude_error| (the
/// error quaternion's vector part), second half of the run.
fn run(sc: &Scenario, exchange: Exchange) -> (f64, f64) {
    let sc = Scenario {
        exchange,
        ..sc.clone()
    };
    let rec = run_direct(&sc).unwrap();
    let second_half = |base: &str| {
        let rows: Vec<[f64; 3]> = rec.array(base).unwrap();
        rms(&rows[rows.len() / 2..])
    };
    (second_half("position_error"), second_half("attitude_error"))
}

#[test]
fn the_default_loop_performs_alike_under_ordered_and_jacobi_exchange() {
    for file in [
        "scenarios/5_3_1_proposed.toml",
        "scenarios/5_3_2_payload.toml",
    ] {
        let mut sc =
            Scenario::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file)).unwrap();
        for feedforward in [0, 1] {
            sc.controller.push((
                "feedforward".into(),
                stewart::master::scenario::Value::Integer(feedforward),
            ));
            let (ordered, jacobi) = (run(&sc, Exchange::Ordered), run(&sc, Exchange::Jacobi));
            println!(
                "{file}, feedforward {feedforward}: RMS position {:.4e} / {:.4e} m, attitude (eps) {:.4e} / {:.4e}, ordered / Jacobi",
                ordered.0, jacobi.0, ordered.1, jacobi.1
            );
            // With the feedforward the deck's friction is cancelled, under
            // Jacobi exchange on a reading one exchange old that the
            // controller extrapolates over its age (the feedforward one
            // exchange late left 5.7e-8 m and 2.9e-7 on 5.3.1): a residual
            // far below the feedback alone's 0.049 mm, alike within 1 %.
            assert!((jacobi.0 / ordered.0 - 1.0).abs() < 0.01, "{file}");
            assert!((jacobi.1 / ordered.1 - 1.0).abs() < 0.01, "{file}");
            if feedforward == 1 {
                assert!(ordered.0.max(jacobi.0) < 1e-6, "{file}");
                assert!(ordered.1.max(jacobi.1) < 1e-5, "{file}");
            }
        }
    }
}

#[test]
fn a_scenario_names_its_exchange_and_refuses_an_unknown_one() {
    let sc = Scenario::parse("exchange = \"jacobi\"\n").unwrap();
    assert_eq!(sc.exchange, Exchange::Jacobi);
    assert_eq!(Scenario::parse("").unwrap().exchange, Exchange::Ordered);
    let e = Scenario::parse("exchange = \"sideways\"\n").unwrap_err();
    assert!(e.contains("exchange must be"), "{e}");
}

/// The dissertation's exact design on the plant it was designed for (ideal
/// actuators): no passive damping, so the wrench that leg forces computed
/// with the Jacobian of a stance one exchange old add (the weight-holding
/// forces through a Jacobian that lags the platform's rate) was enough to
/// make it drift to 1.7 mm and 0.31 (eps) RMS under Jacobi exchange
/// (6.2e-8 m and 2.4e-4 ordered). The controller now maps its wrench
/// through the stance moved forward by the measurement's age, and the two
/// exchanges agree.
#[test]
fn the_dissertations_exact_design_performs_alike_under_ordered_and_jacobi_exchange() {
    let file = "scenarios/5_3_1_dissertation_ideal_plant.toml";
    let sc = Scenario::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file)).unwrap();
    let (ordered, jacobi) = (run(&sc, Exchange::Ordered), run(&sc, Exchange::Jacobi));
    println!(
        "{file}: RMS position {:.4e} / {:.4e} m, attitude (eps) {:.4e} / {:.4e}, ordered / Jacobi",
        ordered.0, jacobi.0, ordered.1, jacobi.1
    );
    assert!(ordered.0 < 1e-6 && ordered.1 < 1e-3, "{ordered:?}");
    assert!((jacobi.0 / ordered.0 - 1.0).abs() < 0.01, "{jacobi:?}");
    assert!((jacobi.1 / ordered.1 - 1.0).abs() < 0.01, "{jacobi:?}");
}
