//! The default loop performs alike under ordered (Gauss-Seidel) and Jacobi
//! exchange: the three models in-process, the same scenario run with both.

use stewart::cosim::{apply, wires, Direct, Unit};
use stewart::scenario::Scenario;

/// Steady-state RMS of |position_error| (m) and |attitude_error| (the
/// error quaternion's vector part), second half of the run.
fn run(sc: &Scenario, jacobi: bool) -> (f64, f64) {
    let mut deck = Direct::of("BaseMotion", "deck").unwrap();
    let mut plant = Direct::of("StewartPlatform", "plant").unwrap();
    let mut ctrl = Direct::of("StewartController", "controller").unwrap();
    let mut u: [&mut dyn Unit; 3] = [&mut deck, &mut plant, &mut ctrl];
    for x in u.iter_mut() {
        x.start(0.0, sc.stop_time).unwrap();
    }
    apply(u[0], &sc.deck).unwrap();
    apply(u[1], &sc.plant_settings()).unwrap();
    apply(u[2], &sc.controller_settings()).unwrap();
    let links: Vec<(usize, usize, Vec<u32>, Vec<u32>)> = [(0, 1), (0, 2), (1, 2), (2, 1)]
        .iter()
        .map(|&(a, b)| {
            let (from, to) = wires(u[a].info(), u[b].info());
            (a, b, from, to)
        })
        .collect();
    let pe = u[2].vrs("position_error", 3).unwrap();
    let ae = u[2].vrs("attitude_error", 3).unwrap();
    let (h, n) = (sc.step, (sc.stop_time / sc.step).round() as usize);
    let (mut sp, mut sa, mut count) = (0.0, 0.0, 0);
    for k in 0..=n {
        // Initialization exchanges in order (as libcosim iterates its
        // initial values); then Jacobi reads every output before any set.
        if jacobi && k > 0 {
            let values: Vec<Vec<f64>> = links
                .iter()
                .map(|(a, _, f, _)| u[*a].get(f).unwrap())
                .collect();
            for ((_, b, _, t), x) in links.iter().zip(&values) {
                u[*b].set_real(t, x).unwrap();
            }
        } else {
            for (a, b, f, t) in &links {
                let x = u[*a].get(f).unwrap();
                u[*b].set_real(t, &x).unwrap();
            }
        }
        if k == 0 {
            for x in u.iter_mut() {
                x.exit_init().unwrap();
            }
        }
        if 2 * k >= n {
            sp += u[2].get(&pe).unwrap().iter().map(|x| x * x).sum::<f64>();
            sa += u[2].get(&ae).unwrap().iter().map(|x| x * x).sum::<f64>();
            count += 1;
        }
        if k < n {
            for x in u.iter_mut() {
                x.step(k as f64 * h, h).unwrap();
            }
        }
    }
    ((sp / count as f64).sqrt(), (sa / count as f64).sqrt())
}

#[test]
fn the_default_loop_performs_alike_under_ordered_and_jacobi_exchange() {
    for file in [
        "scenarios/5_3_1_proposed.toml",
        "scenarios/5_3_2_payload.toml",
    ] {
        let sc =
            Scenario::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file)).unwrap();
        let (ordered, jacobi) = (run(&sc, false), run(&sc, true));
        println!(
            "{file}: RMS position {:.5} / {:.5} mm, attitude (eps) {:.3e} / {:.3e}, ordered / Jacobi",
            ordered.0 * 1e3,
            jacobi.0 * 1e3,
            ordered.1,
            jacobi.1
        );
        assert!((jacobi.0 / ordered.0 - 1.0).abs() < 0.01, "{file}");
        assert!((jacobi.1 / ordered.1 - 1.0).abs() < 0.01, "{file}");
    }
}
