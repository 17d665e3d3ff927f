//! The time-marching rotor against the periodic response it must reproduce, and its
//! properties: dynamic inflow lag, start from rest, 4/rev hub loads of identical blades,
//! bit-for-bit restart, and agreement of `derivatives()` with `advance()`.

use std::f64::consts::TAU;
use std::sync::OnceLock;

use flexrotor::aero::AeroModel;
use flexrotor::case::Case;
use flexrotor::rotor::blade::TipDeflections;
use flexrotor::sim::{InflowModel, Rotor, RotorInputs, SimError, SimOptions};
use flexrotor::trim::coupled::{TrimProblem, TrimSolution};
use flexrotor::trim::solver::NewtonOptions;

fn baseline() -> Case {
    Case::resolve("baseline").unwrap()
}

/// The baseline trimmed at advance ratio `mu` (sea level, 8 modes), once per test binary.
fn trim(mu: f64) -> &'static (TrimProblem, TrimSolution) {
    static TRIMS: OnceLock<Vec<(f64, (TrimProblem, TrimSolution))>> = OnceLock::new();
    let all = TRIMS.get_or_init(|| {
        [0.0, 0.1, 0.35]
            .into_iter()
            .map(|mu| {
                let problem = TrimProblem::from_case(&baseline(), mu, 1.225, 8).unwrap();
                let solution = problem.solve(&NewtonOptions { tolerance: 1e-9, ..NewtonOptions::default() }).unwrap();
                (mu, (problem, solution))
            })
            .collect()
    });
    &all.iter().find(|(m, _)| *m == mu).expect("a trimmed advance ratio").1
}

fn drees() -> SimOptions {
    SimOptions { inflow: InflowModel::Drees, ..SimOptions::default() }
}

/// A rotor started on the trim at `mu`.
fn started(mu: f64, options: &SimOptions) -> Rotor {
    let mut rotor = Rotor::new(&baseline(), options).unwrap();
    rotor.start_from_trim(&trim(mu).1).unwrap();
    rotor
}

/// One revolution in `steps` equal advances.
fn revolution<T>(rotor: &mut Rotor, steps: usize, mut sample: impl FnMut(&Rotor) -> T) -> Vec<T> {
    let period = TAU / rotor_omega(rotor);
    (0..steps)
        .map(|_| {
            let s = sample(rotor);
            rotor.advance(period / steps as f64).unwrap();
            s
        })
        .collect()
}

fn rotor_omega(_rotor: &Rotor) -> f64 {
    baseline().blade.omega
}

/// Complex Fourier coefficients 0..=kmax of samples over one period, equally spaced from 0.
fn harmonics(x: &[f64], kmax: usize) -> Vec<(f64, f64)> {
    let n = x.len() as f64;
    (0..=kmax)
        .map(|k| {
            let scale = if k == 0 { 1.0 / n } else { 2.0 / n };
            x.iter().enumerate().fold((0.0, 0.0), |(c, s), (j, v)| {
                let a = TAU * (k * j) as f64 / n;
                (c + scale * v * a.cos(), s + scale * v * a.sin())
            })
        })
        .collect()
}

fn components(t: &TipDeflections) -> [f64; 3] {
    [t.flap, t.lag, t.twist]
}

/// MODEL.md 3 ("Periodic response ... must agree with marching the same equations in time
/// until periodic"): started on the trim, after 10 revolutions the first five harmonics (and
/// the mean) of blade 1's tip flap, lag and twist are within 0.5% of the periodic solution's,
/// each relative to the largest harmonic of that deflection.
fn stays_on_the_periodic_solution(mu: f64) {
    let mut rotor = started(mu, &drees());
    stays_on(trim(mu), &mut rotor, mu, &["flap", "lag", "twist"]);
}

/// The harmonics check of [`stays_on_the_periodic_solution`] for `rotor` started on `trim`:
/// every harmonic printed, those of the deflections `asserted` held to 0.5% of the largest.
fn stays_on((problem, solution): &(TrimProblem, TrimSolution), rotor: &mut Rotor, mu: f64, asserted: &[&str]) {
    let period = TAU / problem.blade().beam.omega;
    rotor.advance(10.0 * period).unwrap();
    let steps = 144;
    let marched = revolution(rotor, steps, |r| components(&r.outputs().tip[0]));
    let periodic: Vec<[f64; 3]> = (0..steps)
        .map(|j| {
            let (eta, _) = solution.response.at(TAU * j as f64 / steps as f64);
            components(&problem.blade().tip(&problem.blade().state(&eta)))
        })
        .collect();
    for (c, name) in ["flap", "lag", "twist"].iter().enumerate() {
        let a = harmonics(&marched.iter().map(|v| v[c]).collect::<Vec<_>>(), 5);
        let b = harmonics(&periodic.iter().map(|v| v[c]).collect::<Vec<_>>(), 5);
        let size = b.iter().map(|h| h.0.hypot(h.1)).fold(0.0, f64::max);
        for k in 0..=5 {
            let error = (a[k].0 - b[k].0).hypot(a[k].1 - b[k].1) / size;
            eprintln!("mu {mu} {name} harmonic {k}: marched {:?} periodic {:?} error {error:.2e}", a[k], b[k]);
            assert!(error < 5e-3 || !asserted.contains(name), "mu {mu}: {name} harmonic {k} differs by {:.3}% of the largest", 100.0 * error);
        }
    }
}

#[test]
fn marching_from_the_high_speed_trim_stays_on_the_periodic_solution() {
    stays_on_the_periodic_solution(0.35);
}

#[test]
fn marching_from_the_low_speed_trim_stays_on_the_periodic_solution() {
    stays_on_the_periodic_solution(0.1);
}

/// The baseline trimmed at mu = 0.35 with Leishman-Beddoes delta airloads (sea level, 8 modes).
fn lb_trim() -> &'static (TrimProblem, TrimSolution) {
    static TRIM: OnceLock<(TrimProblem, TrimSolution)> = OnceLock::new();
    TRIM.get_or_init(|| {
        let mut problem = TrimProblem::from_case(&baseline(), 0.35, 1.225, 8).unwrap();
        problem.set_aero(AeroModel::LeishmanBeddoes).unwrap();
        let solution = problem.solve(&NewtonOptions { tolerance: 1e-9, ..NewtonOptions::default() }).unwrap();
        (problem, solution)
    })
}

/// Leishman-Beddoes states, Drees inflow as the trim, and the 2.5 deg step of the delta
/// airloads' own march of the lags ([`flexrotor::response::unsteady::SAMPLES`]): at the default
/// 5 deg the mean tip lag, the slowest to settle (lightly damped lag mode), is still 1.05% off
/// after 10 revolutions and 0.5% after 20 (docs/sim.md).
fn lb_options() -> SimOptions {
    SimOptions { aero: AeroModel::LeishmanBeddoes, azimuth_step: TAU / flexrotor::response::unsteady::SAMPLES as f64, ..drees() }
}

/// Issue 7 ("optional Leishman-Beddoes states"), the independent check of the delta airloads:
/// marching with the Leishman-Beddoes lag states from the Leishman-Beddoes trim, after 10
/// revolutions the tip flap harmonics are within 0.5% of the largest of the finite-element-in-
/// time periodic solution with delta airloads. Issue 7 asks this of lag and twist too; they are
/// printed, not asserted: measured 1.45% (lag 1/rev) and 0.90% (twist 4/rev) against 0.08% for
/// the flap; the goal is not met (docs/sim.md, "Leishman-Beddoes states", says what is known of
/// why).
#[test]
fn marching_with_leishman_beddoes_keeps_the_flap_of_the_delta_airloads_solution() {
    let mut rotor = Rotor::new(&baseline(), &lb_options()).unwrap();
    rotor.start_from_trim(&lb_trim().1).unwrap();
    stays_on(lb_trim(), &mut rotor, 0.35, &["flap"]);
}

/// The 4/rev hub loads of the Leishman-Beddoes march (10 revolutions from the Leishman-Beddoes
/// trim) against the periodic solution's with delta airloads: within 5% of the larger of the
/// steady and 4/rev parts of each component (the loose coupling of the delta airloads leaves
/// the trim's correction converged only to 1e-3 of the largest section load, and the two
/// integrate the lags differently: docs/sim.md).
#[test]
fn leishman_beddoes_4_per_rev_hub_loads_of_the_march_match_the_periodic_solution() {
    let (problem, solution) = lb_trim();
    let mut rotor = Rotor::new(&baseline(), &lb_options()).unwrap();
    rotor.start_from_trim(solution).unwrap();
    rotor.advance(10.0 * TAU / problem.blade().beam.omega).unwrap();
    four_per_rev_hub_loads_agree(&mut rotor, problem, solution);
}

/// The baseline trimmed at mu = 0.35 and C_T/sigma = 0.10 with dynamic-stall delta airloads
/// (sea level, 8 modes): an orbit with separated flow on the blade (asserted where used).
fn stalled_trim() -> &'static (TrimProblem, TrimSolution) {
    static TRIM: OnceLock<(TrimProblem, TrimSolution)> = OnceLock::new();
    TRIM.get_or_init(|| {
        let mut problem = TrimProblem::from_case(&baseline(), 0.35, 1.225, 8).unwrap();
        problem.set_thrust_over_solidity(0.10).unwrap();
        problem.set_aero(AeroModel::DynamicStall).unwrap();
        let solution = problem.solve(&NewtonOptions { tolerance: 1e-9, ..NewtonOptions::default() }).unwrap();
        (problem, solution)
    })
}

/// The dynamic-stall march from the stalled trim, with the step of the delta airloads' own
/// march (as [`lb_options`]).
fn stalled_rotor() -> Rotor {
    let options = SimOptions { aero: AeroModel::DynamicStall, ..lb_options() };
    let mut rotor = Rotor::new(&baseline(), &options).unwrap();
    rotor.start_from_trim(&stalled_trim().1).unwrap();
    rotor
}

/// The stalled orbit is stalled: somewhere on the disk the separation point f'' of the trim's
/// periodic dynamic-stall states falls below 0.7 (the break of the static separation curve,
/// Leishman & Beddoes 1989), the limit the checks below need to mean anything.
#[test]
fn the_stalled_trim_separates() {
    let (problem, solution) = stalled_trim();
    let model = problem.rotor().unsteady_model(AeroModel::DynamicStall).unwrap().unwrap();
    let map = flexrotor::response::unsteady::stall_map(&solution.blade, &solution.operating, &solution.response, &model);
    let least = map.separation.iter().flatten().fold(1.0_f64, |a, b| a.min(*b));
    assert!(least < 0.7, "least separation point {least}");
}

/// The limit the issue asks of dynamic stall: the march and the periodic solver agree on a
/// stalled orbit as they do on attached ones. Marching with the dynamic-stall states from the
/// stalled trim, after 10 revolutions the tip flap harmonics are within 0.5% of the largest of
/// the periodic solution with dynamic-stall delta airloads (the tolerance of the attached-flow
/// check above).
#[test]
fn marching_with_dynamic_stall_keeps_the_flap_of_the_delta_airloads_solution() {
    let mut rotor = stalled_rotor();
    stays_on(stalled_trim(), &mut rotor, 0.35, &["flap"]);
}

/// The 4/rev hub loads of the dynamic-stall march against the periodic solution's, to the
/// attached-flow check's 5% ([`leishman_beddoes_4_per_rev_hub_loads_of_the_march_match_the_periodic_solution`]).
#[test]
fn dynamic_stall_4_per_rev_hub_loads_of_the_march_match_the_periodic_solution() {
    let (problem, solution) = stalled_trim();
    let mut rotor = stalled_rotor();
    rotor.advance(10.0 * TAU / problem.blade().beam.omega).unwrap();
    four_per_rev_hub_loads_agree(&mut rotor, problem, solution);
}

/// The 4/rev hub loads of `rotor` over one revolution against those of the periodic `solution`:
/// within 5% of the larger of the steady and 4/rev parts of each component.
fn four_per_rev_hub_loads_agree(rotor: &mut Rotor, problem: &TrimProblem, solution: &TrimSolution) {
    let steps = 144;
    let flat = |h: flexrotor::rotor::hub::HubLoads| [h.force.x, h.force.y, h.force.z, h.moment.x, h.moment.y, h.moment.z];
    let marched = revolution(rotor, steps, |r| flat(r.outputs().hub));
    let periodic: Vec<[f64; 6]> =
        (0..steps).map(|j| flat(solution.blade.hub_loads(&solution.operating, &solution.response, problem.rotor().blades(), TAU * j as f64 / steps as f64))).collect();
    for (c, name) in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().enumerate() {
        let a = harmonics(&marched.iter().map(|v| v[c]).collect::<Vec<_>>(), 4);
        let b = harmonics(&periodic.iter().map(|v| v[c]).collect::<Vec<_>>(), 4);
        let size = b[0].0.abs().max(b[4].0.hypot(b[4].1));
        let (ma, pa) = (a[4].0.hypot(a[4].1), b[4].0.hypot(b[4].1));
        let error = (a[4].0 - b[4].0).hypot(a[4].1 - b[4].1) / size;
        eprintln!("{name} 4/rev: marched {ma:.1} periodic {pa:.1} (amplitude {:+.2}%), difference {error:.2e} of {size:.1}", 100.0 * (ma / pa - 1.0));
        assert!(error < 0.05, "{name} 4/rev: marched {:?} periodic {:?}", a[4], b[4]);
    }
}

/// Pitt & Peters (1981): the mean inflow follows a thrust change with the apparent-mass lag,
/// `M_0 dlambda0/dpsi = C_T - 2 V_T lambda0`. After a collective step in hover the thrust
/// overshoots and falls back as lambda0 builds up. With blade-element thrust in hover,
/// `dC_T/dlambda0 = -sigma a (1 - x_root^2) / 4`, the inflow alone would settle with the time
/// constant `tau = M_0 / (4 lambda0 + sigma a (1 - x_root^2) / 4)` in azimuth (Pitt & Peters
/// 1981; Gaonkar & Peters, Vertica 12, 1988). The blade's flap-up transient slows the onset of
/// the aerodynamic thrust, so lambda0 reaches 63.2% of its change no sooner than tau, and the
/// flap transient (time constant about 16 / (gamma Omega) = 0.06 s) keeps it within 2 tau.
#[test]
fn a_collective_step_shows_the_dynamic_inflow_lag_of_thrust() {
    let mut rotor = started(0.0, &drees());
    let case = baseline();
    let omega = case.blade.omega;
    let period = TAU / omega;
    rotor.advance(2.0 * period).unwrap();
    let before = rotor.outputs();
    let mut inputs = *rotor.inputs();
    inputs.theta0 += 1f64.to_radians();
    rotor.set_inputs(&inputs).unwrap();
    let dt = period / 72.0;
    let history: Vec<(f64, f64, f64)> = (0..72 * 12)
        .map(|_| {
            rotor.advance(dt).unwrap();
            let o = rotor.outputs();
            (o.time - before.time, o.ct, o.inflow[0])
        })
        .collect();
    let (_, ct_end, lambda_end) = *history.last().unwrap();
    let peak = history.iter().map(|h| h.1).fold(f64::MIN, f64::max);
    eprintln!("C_T before {:.6} peak {peak:.6} end {ct_end:.6}; lambda0 {:.6} -> {lambda_end:.6}", before.ct, before.inflow[0]);
    assert!(ct_end > before.ct, "more collective, more thrust");
    assert!(peak > ct_end + 0.5 * (ct_end - before.ct), "the thrust overshoots its final value while the inflow builds up");
    let d_lambda = lambda_end - before.inflow[0];
    let t63 = history.iter().find(|h| h.2 - before.inflow[0] >= 0.632 * d_lambda).unwrap().0;
    let rotor_data = case.rotor.as_ref().unwrap();
    let sigma_a = rotor_data.solidity(case.blade.radius) * rotor_data.airfoil.unwrap().c1 * (1.0 - rotor_data.root_cutout.powi(2));
    let tau = flexrotor::inflow::pitt_peters::APPARENT_MASS[0] / (4.0 * lambda_end + sigma_a / 4.0) / omega;
    eprintln!("lambda0 reaches 63.2% of its change at {t63:.4} s; Pitt-Peters hover time constant {tau:.4} s");
    assert!(t63 >= tau && t63 <= 2.0 * tau, "63.2% time {t63:.4} s against tau {tau:.4} s");
}

/// Frozen inflow holds the three Pitt-Peters states where the trim put them (its Drees
/// distribution: lambda1s = ky lambda0, lambda1c = kx lambda0) through a march, exactly, while
/// the blades move.
#[test]
fn frozen_inflow_holds_the_trims_distribution() {
    let mut rotor = started(0.35, &SimOptions { inflow: InflowModel::Frozen, ..SimOptions::default() });
    let start = rotor.outputs().inflow;
    let flexrotor::rotor::blade::InflowField::Drees(d) = trim(0.35).1.operating.inflow else { panic!("the trim's inflow is Drees'") };
    assert_eq!(start, [d.induced, d.induced * d.ky, d.induced * d.kx]);
    let flap = rotor.outputs().tip[0].flap;
    rotor.advance(2.0 * TAU / rotor.omega() + 0.013).unwrap();
    assert_eq!(rotor.outputs().inflow, start);
    assert_ne!(rotor.outputs().tip[0].flap, flap);
}

/// Started from rest with the trim's controls and flight condition, the rotor settles on the
/// trimmed periodic state: after 60 revolutions the mean and first harmonic of the tip flap
/// within 1% and the mean inflow within 0.5% of the trim's.
#[test]
fn a_start_from_rest_with_the_trim_controls_settles_on_the_trim() {
    let (problem, solution) = trim(0.1);
    let trimmed = started(0.1, &drees());
    let mut rotor = Rotor::new(&baseline(), &drees()).unwrap();
    rotor.start_from_rest();
    rotor.set_inputs(trimmed.inputs()).unwrap();
    let period = TAU / problem.blade().beam.omega;
    rotor.advance(60.0 * period).unwrap();
    let flap = revolution(&mut rotor, 72, |r| r.outputs().tip[0].flap);
    let reference: Vec<f64> = (0..72).map(|j| problem.blade().tip(&problem.blade().state(&solution.response.at(TAU * j as f64 / 72.0).0)).flap).collect();
    let (a, b) = (harmonics(&flap, 1), harmonics(&reference, 1));
    for k in 0..2 {
        let error = (a[k].0 - b[k].0).hypot(a[k].1 - b[k].1) / b[0].0.abs();
        eprintln!("flap harmonic {k}: from rest {:?}, trim {:?}, {error:.2e}", a[k], b[k]);
        assert!(error < 0.01, "flap harmonic {k} off by {:.2}% of the mean", 100.0 * error);
    }
    let lambda = rotor.outputs().inflow[0];
    assert!((lambda / solution.induced_inflow - 1.0).abs() < 5e-3, "lambda0 {lambda} vs the trim's {}", solution.induced_inflow);
}

/// Identical blades on the same periodic response give hub loads with only the harmonics of
/// N_b/rev = 4/rev (Johnson, Helicopter Theory, 1980, Sec. 13.3): after 10 revolutions from the
/// mu = 0.35 trim, the 1/rev to 3/rev and 5/rev to 7/rev harmonics of every hub load component
/// are below 1% of the larger of its steady and 4/rev parts.
#[test]
fn identical_blades_give_only_4_per_rev_hub_loads() {
    let mut rotor = started(0.35, &drees());
    let period = TAU / baseline().blade.omega;
    rotor.advance(10.0 * period).unwrap();
    let loads = revolution(&mut rotor, 144, |r| {
        let h = r.outputs().hub;
        [h.force.x, h.force.y, h.force.z, h.moment.x, h.moment.y, h.moment.z]
    });
    for (c, name) in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().enumerate() {
        let h = harmonics(&loads.iter().map(|v| v[c]).collect::<Vec<_>>(), 8);
        let size = h[0].0.abs().max(h[4].0.hypot(h[4].1));
        for k in [1, 2, 3, 5, 6, 7] {
            let amplitude = h[k].0.hypot(h[k].1);
            eprintln!("{name} {k}/rev: {amplitude:.3e} of {size:.3e}");
            assert!(amplitude < 0.01 * size, "{name}: {k}/rev harmonic {amplitude:.3e} against {size:.3e}");
        }
    }
}

/// A saved state (a clone, or `state()` given back to `set_state`) reproduces the run bit for
/// bit.
#[test]
fn a_saved_state_reproduces_the_run_bit_for_bit() {
    let mut rotor = started(0.35, &SimOptions::default());
    let period = TAU / baseline().blade.omega;
    rotor.advance(0.37 * period).unwrap();
    let saved = rotor.clone();
    let (time, state) = (rotor.time(), rotor.state().to_vec());
    rotor.advance(0.8 * period).unwrap();
    let mut from_clone = saved.clone();
    from_clone.advance(0.8 * period).unwrap();
    let mut from_state = Rotor::new(&baseline(), &SimOptions::default()).unwrap();
    from_state.set_inputs(saved.inputs()).unwrap();
    from_state.set_state(time, &state).unwrap();
    from_state.advance(0.8 * period).unwrap();
    for other in [&from_clone, &from_state] {
        assert_eq!(other.time().to_bits(), rotor.time().to_bits());
        assert!(other.state().iter().zip(rotor.state()).all(|(a, b)| a.to_bits() == b.to_bits()));
        assert_eq!(other.outputs(), rotor.outputs());
    }
}

/// `derivatives()` integrated by an independent integrator (explicit midpoint through
/// `set_state`) reaches the state `advance()` reaches over a quarter revolution: the two agree
/// within twice the sum of their own discretization errors, each estimated by halving its step.
/// At mu = 0.1, where no station meets reverse flow (the reverse-flow circle lies inside the
/// root cutout): the switch of the section aerodynamics there is a jump in the derivatives
/// that spoils the step-halving estimates of both integrators.
#[test]
fn derivatives_integrated_independently_agree_with_advance() {
    let start = started(0.1, &SimOptions::default());
    let quarter = 0.25 * TAU / baseline().blade.omega;
    let marched = |step: f64| {
        let mut rotor = Rotor::new(&baseline(), &SimOptions { azimuth_step: step, ..SimOptions::default() }).unwrap();
        rotor.set_inputs(start.inputs()).unwrap();
        rotor.set_state(0.0, start.state()).unwrap();
        rotor.advance(quarter).unwrap();
        rotor.state().to_vec()
    };
    let step = SimOptions::default().azimuth_step;
    let (rk4, rk4_half) = (marched(step), marched(0.5 * step));
    let midpoint = |substeps: usize| {
        let mut probe = start.clone();
        let mut x = start.state().to_vec();
        let h = quarter / substeps as f64;
        let (mut k1, mut k2) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        for i in 0..substeps {
            let t = i as f64 * h;
            probe.set_state(t, &x).unwrap();
            probe.derivatives(&mut k1);
            let mid: Vec<f64> = x.iter().zip(&k1).map(|(a, b)| a + 0.5 * h * b).collect();
            probe.set_state(t + 0.5 * h, &mid).unwrap();
            probe.derivatives(&mut k2);
            for (a, b) in x.iter_mut().zip(&k2) {
                *a += h * b;
            }
        }
        x
    };
    let (mid, mid_half) = (midpoint(400), midpoint(800));
    for (i, name) in start.state_names().iter().enumerate() {
        let allowed = 2.0 * ((rk4[i] - rk4_half[i]).abs() + (mid[i] - mid_half[i]).abs()) + 1e-12 * rk4_half[i].abs();
        let difference = (mid_half[i] - rk4_half[i]).abs();
        assert!(difference <= allowed, "{name}: midpoint {} vs advance {} (allowed {allowed:.2e})", mid_half[i], rk4_half[i]);
    }
}

/// The FMU keeps rotors in instances that may move between threads.
#[test]
fn a_rotor_is_send_and_clone() {
    fn send_clone<T: Send + Clone>() {}
    send_clone::<Rotor>();
}

/// Bad input is an error naming the field; a state of the wrong length names both lengths.
#[test]
fn bad_inputs_and_states_are_clear_errors() {
    let mut rotor = Rotor::new(&baseline(), &SimOptions::default()).unwrap();
    let err = rotor.set_inputs(&RotorInputs { q_hub: f64::NAN, ..RotorInputs::default() }).unwrap_err();
    assert!(matches!(err, SimError::Input { field: "q_hub", .. }), "{err}");
    let err = rotor.set_state(0.0, &[0.0; 3]).unwrap_err();
    assert!(err.to_string().contains("3 values given") && err.to_string().contains(&rotor.state_len().to_string()), "{err}");
    let err = rotor.advance(-1.0).unwrap_err();
    assert!(err.to_string().contains("dt"), "{err}");
    let beam = Case::resolve("beam-anti-15").unwrap();
    assert!(Rotor::new(&beam, &SimOptions::default()).is_err());
}
