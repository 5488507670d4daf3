//! Plant physics checked against closed forms, conservation laws, an
//! independent Euler-angle model and the deck ride.

use nalgebra::{Matrix3, Vector3, Vector6};
use stewart_core::math::{euler_from_quat, quat_identity, rotation};
use stewart_core::motion::DeckMotion;
use stewart_core::physics::actuator::ActuatorParams;
use stewart_core::physics::exponential::ExponentialCache;
use stewart_core::physics::kinematics::{Legs, Pose};
use stewart_core::physics::lagrange::{LagrangeModel, LagrangeState};
use stewart_core::physics::plant::{
    BaseState, Integrator, PlantConfig, PlantInputs, PlantParams, PlantState,
};

const H: f64 = 1e-3;

fn ideal(mut p: PlantParams) -> PlantConfig {
    p.actuator = ActuatorParams::ideal();
    p.build().expect("valid parameters")
}

fn ideal_with(p: PlantParams, integrator: Integrator) -> PlantConfig {
    ideal(PlantParams { integrator, ..p })
}

/// The largest drift each integrator may show in the conservation tests at
/// a 1 ms step: RK4's rounding-level drift, and the second-order
/// exponential method's truncation (it reduces to Heun's method without
/// dampers), measured at about a tenth of these.
fn drift_bound(integrator: Integrator) -> f64 {
    match integrator {
        Integrator::Rk4 => 1e-9,
        Integrator::Exponential => 1e-4,
    }
}

const INTEGRATORS: [Integrator; 2] = [Integrator::Rk4, Integrator::Exponential];

fn at_home(cfg: &PlantConfig, params: &PlantParams) -> PlantState {
    cfg.initial_state(&params.home_pose(), &PlantInputs::zero())
}

#[test]
fn free_fall_matches_closed_form() {
    let params = PlantParams::reference();
    let cfg = ideal(params.clone());
    let mut x = at_home(&cfg, &params);
    let u = PlantInputs::zero();
    for _ in 0..300 {
        x = cfg.step(&x, &u, H);
    }
    let t: f64 = 0.3;
    let expect = params.p0.z - 0.5 * params.gravity * t * t;
    assert!((x.p.z - expect).abs() < 1e-12, "z {} vs {}", x.p.z, expect);
    assert!((x.v.z + params.gravity * t).abs() < 1e-12);
    assert!(x.p.xy().norm() < 1e-15 && x.w.norm() < 1e-15);
}

fn spin_params() -> PlantParams {
    PlantParams {
        gravity: 0.0,
        inertia: Matrix3::from_diagonal(&Vector3::new(1.7e-4, 2.5e-4, 3.4e-4)),
        ..PlantParams::reference()
    }
}

/// Energy and angular momentum drift of a torque-free tumble over `seconds`
/// at step `h`.
fn spin_drift(integrator: Integrator, h: f64, seconds: f64) -> (f64, f64, f64, PlantState) {
    let params = spin_params();
    let cfg = ideal_with(params.clone(), integrator);
    let mut x = at_home(&cfg, &params);
    x.w = Vector3::new(0.3, 2.0, -0.2); // near the unstable middle axis: a tumbling motion
    let u = PlantInputs::zero();
    let energy = |x: &PlantState| cfg.mass.kinetic_energy(&rotation(&x.q), &x.v, &x.w);
    let momentum = |x: &PlantState| cfg.mass.angular_momentum_com(&rotation(&x.q), &x.w);
    let (e0, h0) = (energy(&x), momentum(&x));
    let mut wy_min = f64::INFINITY;
    for _ in 0..(seconds / h).round() as usize {
        x = cfg.step(&x, &u, h);
        wy_min = wy_min.min(x.w.y);
    }
    let (de, dh) = (
        (energy(&x) - e0).abs() / e0,
        (momentum(&x) - h0).norm() / h0.norm(),
    );
    (de, dh, wy_min, x)
}

#[test]
fn torque_free_spin_conserves_energy_and_angular_momentum() {
    for integrator in INTEGRATORS {
        let (de, dh, wy_min, x) = spin_drift(integrator, H, 5.0);
        println!("{integrator:?}, torque-free spin, 5 s: relative energy drift {de:.2e}, momentum drift {dh:.2e}, min w_y {wy_min:.2}");
        let bound = drift_bound(integrator);
        assert!(de < bound && dh < bound);
        assert!((x.q.norm() - 1.0).abs() < 1e-14);
        assert!(
            wy_min < 0.0,
            "the body should tumble about its middle axis, not spin steadily"
        );
    }
    // The exponential method's drift is truncation of order 2: a quarter
    // at half the step.
    let (_, coarse, _, _) = spin_drift(Integrator::Exponential, H, 5.0);
    let (_, fine, _, _) = spin_drift(Integrator::Exponential, H / 2.0, 5.0);
    println!("exponential momentum drift at 1 ms {coarse:.3e}, at 0.5 ms {fine:.3e}");
    assert!(fine < 0.3 * coarse, "{fine:e} vs {coarse:e}");
}

#[test]
fn offset_payload_conserves_momenta_and_energy() {
    for integrator in INTEGRATORS {
        let mut params = spin_params();
        params.payload_mass = 1.56;
        params.payload_offset = Vector3::new(0.03, -0.02, 0.01);
        params.payload_inertia = Matrix3::from_diagonal(&Vector3::new(2e-4, 3e-4, 4e-4));
        let cfg = ideal_with(params.clone(), integrator);
        assert!(cfg.mass.com.norm() > 0.0);
        let mut x = at_home(&cfg, &params);
        x.w = Vector3::new(1.0, -2.0, 0.5);
        x.v = Vector3::new(0.01, 0.0, -0.02);
        let u = PlantInputs::zero();
        let r = |x: &PlantState| rotation(&x.q);
        let e0 = cfg.mass.kinetic_energy(&r(&x), &x.v, &x.w);
        let l0 = cfg.mass.linear_momentum(&r(&x), &x.v, &x.w);
        let h0 = cfg.mass.angular_momentum_com(&r(&x), &x.w);
        for _ in 0..3000 {
            x = cfg.step(&x, &u, H);
        }
        let de = (cfg.mass.kinetic_energy(&r(&x), &x.v, &x.w) - e0).abs() / e0;
        let dl = (cfg.mass.linear_momentum(&r(&x), &x.v, &x.w) - l0).norm() / l0.norm();
        let dh = (cfg.mass.angular_momentum_com(&r(&x), &x.w) - h0).norm() / h0.norm();
        println!("{integrator:?}, offset payload, 3 s: drifts energy {de:.2e}, linear {dl:.2e}, angular {dh:.2e}");
        let bound = drift_bound(integrator);
        assert!(de < bound && dl < bound && dh < bound);
    }
}

#[test]
fn offset_payload_in_free_fall_does_not_rotate() {
    for integrator in INTEGRATORS {
        offset_payload_falls_without_rotating(integrator);
    }
}

fn offset_payload_falls_without_rotating(integrator: Integrator) {
    let params = PlantParams {
        payload_mass: 1.56,
        payload_offset: Vector3::new(0.04, 0.0, 0.02),
        ..PlantParams::reference()
    };
    let cfg = ideal_with(params.clone(), integrator);
    let mut x = at_home(&cfg, &params);
    for _ in 0..200 {
        x = cfg.step(&x, &PlantInputs::zero(), H);
    }
    assert!(
        x.w.norm() < 1e-10,
        "uniform gravity exerts no torque about the centre of mass: {:?}",
        x.w
    );
    assert!((x.p.z - (params.p0.z - 0.5 * params.gravity * 0.04)).abs() < 1e-10);
}

#[test]
fn lagrange_model_agrees_with_quaternion_model() {
    // Section 3.3.2: sinusoidal torque on every axis and a sinusoidal z force,
    // sigma_c = 0.2 Hz. A1 is scaled to the platform's inertia so that the
    // attitude reaches about 30 degrees (the printed A1 = 1/3 N m would spin
    // a 1.7e-4 kg m^2 body thousands of radians).
    let params = PlantParams::reference();
    let cfg = ideal(params.clone());
    let lag = LagrangeModel {
        mass: params.mass,
        inertia: params.inertia,
        gravity: cfg.gravity,
    };
    let (a1, a2, sigma) = (2.0e-5, 5.0, 2.0 * std::f64::consts::PI * 0.2);
    let mut xq = at_home(&cfg, &params);
    let mut xl = LagrangeState::zeros();
    xl.fixed_rows_mut::<3>(0).copy_from(&params.p0);
    let (mut se_p, mut se_a, mut max_angle, mut n) = (0.0, 0.0, 0.0f64, 0);
    for k in 0..5000 {
        let t = k as f64 * H;
        let s = (sigma * t).sin();
        let tau = Vector3::repeat(a1 * s);
        let f = Vector3::new(0.0, 0.0, a2 * s);
        let u = PlantInputs {
            force_ext: f,
            torque_ext: tau,
            ..PlantInputs::zero()
        };
        xq = cfg.step(&xq, &u, H);
        xl = lag.step(&xl, &f, &tau, H, 1);
        let th_q = euler_from_quat(&xq.q);
        let th_l: Vector3<f64> = xl.fixed_rows::<3>(3).into();
        let p_l: Vector3<f64> = xl.fixed_rows::<3>(0).into();
        se_p += ((xq.p - params.p0).norm() - (p_l - params.p0).norm()).powi(2);
        se_a += (th_q.norm() - th_l.norm()).powi(2);
        max_angle = max_angle.max(th_q.abs().max());
        n += 1;
    }
    let (mse_p, mse_a) = (se_p / n as f64, se_a / n as f64);
    println!(
        "Lagrange vs quaternion, 5 s, attitude up to {:.1} deg: MSE position {mse_p:.3e} m^2, attitude {mse_a:.3e} rad^2",
        max_angle.to_degrees()
    );
    assert!(
        max_angle.to_degrees() > 20.0,
        "scenario too gentle: {max_angle}"
    );
    assert!(mse_p < 1e-18 && mse_a < 1e-14);
}

/// Plant on a moving deck, in-process, with leg forces from `forces`.
fn ride(
    params: &PlantParams,
    motion: &DeckMotion,
    seconds: f64,
    mut forces: impl FnMut(&PlantConfig, &PlantState, &Pose) -> Vector6<f64>,
) -> (PlantConfig, Vec<(PlantState, BaseState)>) {
    let cfg = params.build().unwrap();
    let mut x = at_home(&cfg, params);
    let mut out = Vec::new();
    let n = (seconds / H).round() as usize;
    for k in 0..n {
        let base = deck(motion, k as f64 * H);
        out.push((x, base));
        let u = PlantInputs {
            leg_force: forces(&cfg, &x, &base.pose),
            base,
            ..PlantInputs::zero()
        };
        x = cfg.step(&x, &u, H);
    }
    (cfg, out)
}

fn deck(motion: &DeckMotion, t: f64) -> BaseState {
    BaseState::from_deck(&motion.sample(t))
}

fn gravity_comp(cfg: &PlantConfig, x: &PlantState, base: &Pose) -> Vector6<f64> {
    cfg.gravity_compensation(x, base).unwrap()
}

/// Largest distance of the top platform from the pose it would have on legs
/// locked at their t = 0 lengths (docs/dissertation.md, note 18), and from its home pose.
fn deviations(traj: &[(PlantState, BaseState)]) -> (f64, f64, f64) {
    let (x0, b0) = traj[0];
    let rb0 = rotation(&b0.pose.q);
    let p_rel = rb0.transpose() * (x0.p - b0.pose.p);
    let r_rel = rb0.transpose() * rotation(&x0.q);
    let (mut dp, mut da, mut moved) = (0.0f64, 0.0f64, 0.0f64);
    for (x, b) in traj {
        let rb = rotation(&b.pose.q);
        dp = dp.max((x.p - (b.pose.p + rb * p_rel)).norm());
        let r_err = (rb * r_rel).transpose() * rotation(&x.q);
        da = da.max(((r_err.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos());
        moved = moved.max((x.p - x0.p).norm());
    }
    (dp, da, moved)
}

#[test]
fn platform_rides_with_the_deck_under_gravity_compensation() {
    let params = PlantParams::reference();
    let (cfg, traj) = ride(&params, &DeckMotion::eq_5_4(), 20.0, gravity_comp);
    let (dp, da, moved) = deviations(&traj);
    let legs = traj.iter().map(|(x, b)| {
        let l = Legs::new(&cfg.geometry, &x.pose(), &b.pose);
        l.length
            .iter()
            .fold((f64::INFINITY, 0.0f64), |a, v| (a.0.min(*v), a.1.max(*v)))
    });
    let (lmin, lmax) = legs.fold((f64::INFINITY, 0.0f64), |a, v| (a.0.min(v.0), a.1.max(v.1)));
    println!(
        "ride on (5.4), 20 s: top moved up to {:.1} mm; off the locked-leg ride by at most {:.2} mm and {:.3} deg; legs in [{:.1}, {:.1}] mm",
        moved * 1e3,
        dp * 1e3,
        da.to_degrees(),
        lmin * 1e3,
        lmax * 1e3
    );
    assert!(
        dp < 0.15 * moved,
        "the platform does not follow the deck: {dp} m off, moved {moved} m"
    );
    assert!(da.to_degrees() < 1.5);
    assert!(lmin > params.actuator.stroke_min && lmax < params.actuator.stroke_max);
}

#[test]
fn constant_leg_forces_leave_the_workspace() {
    // docs/dissertation.md, note 19: struts pushing with constant forces are unstable once the deck tilts.
    let params = PlantParams::reference();
    let cfg0 = params.build().unwrap();
    let x0 = at_home(&cfg0, &params);
    let f0 = gravity_comp(&cfg0, &x0, &BaseState::at_rest().pose);
    let (cfg, traj) = ride(&params, &DeckMotion::eq_5_4(), 20.0, |_, _, _| f0);
    let hit = traj.iter().position(|(x, b)| {
        let l = Legs::new(&cfg.geometry, &x.pose(), &b.pose);
        l.length
            .iter()
            .any(|v| *v <= params.actuator.stroke_min || *v >= params.actuator.stroke_max)
    });
    println!(
        "constant leg forces: an end stop is reached at t = {:?} s",
        hit.map(|k| k as f64 * H)
    );
    assert!(hit.is_some());
    let (dp, _, _) = deviations(&traj);
    let (_, traj_gc) = ride(&params, &DeckMotion::eq_5_4(), 20.0, gravity_comp);
    assert!(dp > 3.0 * deviations(&traj_gc).0);
}

#[test]
fn gravity_compensation_holds_the_platform_still_on_a_still_deck() {
    let params = PlantParams::reference();
    let (_, traj) = ride(&params, &DeckMotion::default(), 2.0, gravity_comp);
    let (x, _) = traj.last().unwrap();
    assert!((x.p - params.p0).norm() < 1e-12 && (x.q - quat_identity()).norm() < 1e-12);
}

/// Largest distance in position and in quaternion between the plant riding
/// the (5.4) deck under gravity compensation through its own Jacobian at the
/// default substep and the same ride by RK4 at 64 substeps per ms, over 3 s.
fn ride_error_against_fine_rk4(integrator: Integrator) -> (f64, f64) {
    let params = PlantParams {
        integrator,
        ..PlantParams::reference()
    };
    let cfg = params.build().unwrap();
    let motion = DeckMotion::eq_5_4();
    let mut coarse = at_home(&cfg, &params);
    let mut fine = coarse;
    let mut worst = (0.0f64, 0.0f64);
    let mut cache = ExponentialCache::default();
    for k in 0..3000 {
        let base = deck(&motion, k as f64 * H);
        let input = |x: &PlantState| PlantInputs {
            leg_force: gravity_comp(&cfg, x, &base.pose),
            base,
            ..PlantInputs::zero()
        };
        coarse = cfg.step_cached(&coarse, &input(&coarse), H, &mut cache);
        fine = cfg.step_rk4(&fine, &input(&fine), H, 64);
        worst.0 = worst.0.max((coarse.p - fine.p).norm());
        worst.1 = worst.1.max((coarse.q - fine.q).norm());
    }
    println!(
        "{integrator:?}, substep {:.3e} s ({} per ms) vs RK4 at 64 per ms over 3 s: max |dp| {:.2e} m, |dq| {:.2e}; damping operator frozen {} times in 3000 steps",
        cfg.substep,
        cfg.substeps_for(H),
        worst.0,
        worst.1,
        cache.rebuilds
    );
    worst
}

#[test]
fn default_substep_is_accurate_against_a_fine_reference() {
    // 0.1 um is a thousand times below the 60 dB sensor noise of section
    // 5.3.3 on a 10 mm signal (10 um).
    for integrator in INTEGRATORS {
        let (dp, dq) = ride_error_against_fine_rk4(integrator);
        assert!(dp < 1e-7 && dq < 1e-7, "{integrator:?}");
    }
    let cfg = PlantParams::reference().build().unwrap();
    assert_eq!(
        cfg.substeps_for(H),
        1,
        "one exponential substep per 1 ms step"
    );
}

/// The closed loop of a PD law on the pose through `J^-T` (gains for 45 and
/// 20 rad/s) at a 4 ms step, friction `c`, (5.4) deck, 2 s: the final state
/// from `n` exponential substeps per step against RK4 at 512, with the
/// damping operator frozen afresh at every substep or kept while it fits.
fn pd_loop_error(c: f64, n: usize, reuse: bool) -> (f64, f64) {
    let mut params = PlantParams::reference();
    params.actuator.friction = c;
    let cfg = params.build().unwrap();
    let motion = DeckMotion::eq_5_4();
    let home = at_home(&cfg, &params);
    let h = 4e-3;
    let law = |x: &PlantState, base: &BaseState| {
        let legs = Legs::new(&cfg.geometry, &x.pose(), &base.pose);
        let att = stewart_core::math::quat_vec(&x.q) * x.q[0].signum();
        let f = (-(x.p - home.p) * 2000.0 - x.v * 60.0) * cfg.mass.mass;
        let t = (-att * 800.0 - rotation(&x.q) * x.w * 30.0) * cfg.mass.inertia[(2, 2)];
        let wrench = Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z);
        gravity_comp(&cfg, x, &base.pose)
            + legs.jacobian_top().transpose().lu().solve(&wrench).unwrap()
    };
    let run = |step: &mut dyn FnMut(&PlantState, &PlantInputs) -> PlantState| {
        let mut x = home;
        for k in 0..500 {
            let base = deck(&motion, k as f64 * h);
            let u = PlantInputs {
                leg_force: law(&x, &base),
                base,
                ..PlantInputs::zero()
            };
            x = step(&x, &u);
        }
        x
    };
    let reference = run(&mut |x, u| cfg.step_rk4(x, u, h, 512));
    let mut cache = if reuse {
        ExponentialCache::default()
    } else {
        ExponentialCache::refreezing()
    };
    let x = run(&mut |x, u| cfg.step_exponential_cached(x, u, h, n, &mut cache));
    ((x.p - reference.p).norm(), (x.q - reference.q).norm())
}

/// ETD2RK keeps its second order under stiff friction (h c lambda up to
/// 145 here), where RK4 at 1 or 2 substeps per 4 ms diverges; keeping the
/// frozen operator adds an error bounded by its tolerance.
#[test]
fn exponential_integrator_is_second_order_under_stiff_friction() {
    for c in [50.0, 150.0] {
        let errors: Vec<(f64, f64)> = [1, 2, 4].map(|n| pd_loop_error(c, n, false)).to_vec();
        let kept: Vec<(f64, f64)> = [1, 2, 4].map(|n| pd_loop_error(c, n, true)).to_vec();
        let show = |e: &[(f64, f64)]| -> Vec<String> {
            e.iter()
                .map(|e| format!("{:.2e} m, {:.2e}", e.0, e.1))
                .collect()
        };
        println!(
            "friction {c}: errors at 4, 2, 1 ms substeps, refrozen each substep {:?}, kept while it fits {:?}",
            show(&errors),
            show(&kept)
        );
        for pair in errors.windows(2) {
            let ratio = pair[0].1 / pair[1].1;
            assert!(
                ratio > 3.0,
                "friction {c}: error ratio {ratio:.2} at half the substep"
            );
        }
        assert!(errors[2].0 < 1e-9 && errors[2].1 < 1e-7, "{errors:?}");
        // The reused operator: within 1e-8 m and 1e-6 at every substep.
        assert!(kept.iter().all(|e| e.0 < 1e-8 && e.1 < 1e-6), "{kept:?}");
    }
}

/// A known answer far beyond RK4's reach: with leg friction 1e8 N s/m
/// (decay rate about 2.4e10 /s, h lambda 2.4e7 at 1 ms) an extra force dF on
/// leg 1 moves the platform so that leg 1 extends at dF / c and the others
/// hold their length (J square: the quasi-static solution), and nothing
/// blows up.
#[test]
fn very_stiff_friction_reaches_its_quasi_static_rate() {
    let mut params = PlantParams::reference();
    params.actuator.friction = 1e8;
    let cfg = params.build().unwrap();
    let rk4 = PlantParams {
        integrator: Integrator::Rk4,
        ..params.clone()
    };
    assert_eq!(rk4.build().unwrap_err().name, "leg_friction");
    let mut x = at_home(&cfg, &params);
    let base = BaseState::at_rest();
    let extra = 2.0;
    for _ in 0..20 {
        let mut f = gravity_comp(&cfg, &x, &base.pose);
        f[0] += extra;
        let u = PlantInputs {
            leg_force: f,
            base,
            ..PlantInputs::zero()
        };
        x = cfg.step(&x, &u, H);
        assert!(x.is_finite());
    }
    let u = PlantInputs {
        base,
        ..PlantInputs::zero()
    };
    let rate = cfg.outputs(&x, &u).leg_rate;
    let expected = extra / 1e8;
    println!("leg rates {rate:?}, expected leg 1 {expected:e}");
    assert!((rate[0] - expected).abs() < 1e-6 * expected, "{rate:?}");
    assert!(rate.rows(1, 5).amax() < 1e-6 * expected, "{rate:?}");
}

#[test]
fn invalid_parameters_are_named() {
    type Change = Box<dyn Fn(&mut PlantParams)>;
    let cases: Vec<(Change, &str)> = vec![
        (Box::new(|p| p.mass = -1.0), "m"),
        (Box::new(|p| p.mass = f64::NAN), "m"),
        (Box::new(|p| p.inertia[(0, 0)] = -1e-4), "I_xx..I_yz"),
        (
            Box::new(|p| p.inertia = Matrix3::from_diagonal(&Vector3::new(1e-4, 1e-4, 5e-4))),
            "I_xx..I_yz",
        ),
        (Box::new(|p| p.inertia[(0, 1)] = 1e-5), "I_xx..I_yz"),
        (
            Box::new(|p| {
                p.r_t = p.r_b;
                p.phi_t = p.phi_b;
            }),
            "r_T",
        ),
        (Box::new(|p| p.p0.z = 0.5), "p0"),
        (Box::new(|p| p.actuator.stroke_max = 0.1), "stroke_max"),
        (Box::new(|p| p.actuator.friction = -1.0), "leg_friction"),
        (Box::new(|p| p.payload_mass = -0.1), "payload_m"),
        (Box::new(|p| p.phi_t = 3.0), "phi_T"),
    ];
    for (change, name) in cases {
        let mut p = PlantParams::reference();
        change(&mut p);
        let err = p.build().expect_err(name);
        assert_eq!(err.name, name, "{err}");
        assert!(!err.reason.is_empty());
    }
    assert!(PlantParams::reference().build().is_ok());
}

/// Every doStep is bounded in work: a step the substep cannot cover within
/// MAX_SUBSTEPS is refused before any substep, with the largest step that fits.
#[test]
fn steps_beyond_the_work_bound_are_refused_before_any_substep() {
    use stewart_core::physics::plant::MAX_SUBSTEPS;
    let cfg = PlantParams::reference().build().unwrap();
    let x = cfg.initial_state(&PlantParams::reference().home_pose(), &PlantInputs::zero());
    for h in [1e300, 100.0, f64::INFINITY] {
        let e = cfg
            .checked_step(&x, &PlantInputs::zero(), h, &mut Default::default())
            .unwrap_err();
        assert!(
            e.contains("communicationStepSize") && e.contains(&MAX_SUBSTEPS.to_string()),
            "{e}"
        );
    }
    let largest = cfg.substep * MAX_SUBSTEPS as f64;
    assert!(cfg
        .checked_step(&x, &PlantInputs::zero(), 1e-3, &mut Default::default())
        .is_ok());
    assert!(cfg
        .checked_step(
            &x,
            &PlantInputs::zero(),
            0.5 * largest,
            &mut Default::default()
        )
        .is_ok());
}

/// Parameters that initialization used to accept and that then hung the
/// first doStep are refused, naming the parameter that sets the substep.
#[test]
fn passive_dynamics_too_stiff_to_integrate_are_refused_by_name() {
    type Change = fn(&mut PlantParams);
    let cases: [(Change, &str); 4] = [
        (|p| p.max_substep = 1e-12, "max_substep"),
        (|p| p.actuator.friction = 1e300, "leg_friction"),
        (|p| p.actuator.lag = 1e-300, "actuator_lag"),
        (|p| p.actuator.stop_stiffness = 1e30, "stop_stiffness"),
    ];
    for (change, name) in cases {
        let mut p = PlantParams {
            integrator: Integrator::Rk4,
            ..PlantParams::reference()
        };
        change(&mut p);
        let e = p.build().unwrap_err();
        assert_eq!(e.name, name, "{e}");
        // The exponential method solves friction and the lag exactly: only
        // the step bound, the end-stop spring and a lag below the smallest
        // substep remain limits.
        let exponential = PlantParams {
            integrator: Integrator::Exponential,
            ..p
        };
        let refused = exponential.build().err().map(|e| e.name);
        let expect_refused = name != "leg_friction";
        assert_eq!(refused.is_some(), expect_refused, "{name}: {refused:?}");
    }
    // A featherweight platform: the damping's decay rate c lambda explodes.
    let defaults = PlantParams::reference();
    let p = PlantParams {
        mass: 1e-30,
        inertia: defaults.inertia * 1e-30,
        ..defaults
    };
    assert!(p.build().is_err());
}
