//! `mode = trim`: at initialization the FMU solves the coupled propulsive trim for the initial
//! airspeed; its trim results are the library's `TrimProblem` solution, its inputs become the
//! trimmed controls, and the march starts on the trimmed periodic state.

use flexrotor::case::Case;
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::solver::NewtonOptions;
use flexrotor_fmu::instance::{Instance, Interface};
use flexrotor_fmu::variables::{TRIM_RESULTS, vr};

/// 30 m/s with 2 modes: a short trim (the FMU's plumbing does not depend on the mode count).
const AIRSPEED: f64 = 30.0;
const MODES: i32 = 2;

#[test]
fn trim_mode_reproduces_the_library_trim() {
    let mut m = Instance::new(Interface::CoSimulation, None);
    m.set_integer(vr::MODE, 2).unwrap();
    m.set_integer(vr::N_MODES, MODES).unwrap();
    m.set_integer(vr::INFLOW, 1).unwrap();
    m.set_real(vr::FIRST_INPUT + 5, AIRSPEED).unwrap();
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();

    let case = Case::resolve("baseline").unwrap();
    let mu = AIRSPEED / (case.blade.omega * case.blade.radius);
    let trim = TrimProblem::new(&case, mu, 1.225, MODES as usize).unwrap().solve(&NewtonOptions::default()).unwrap();
    let c = &trim.controls;
    let expected = [c.theta_75, c.theta_1c, c.theta_1s, c.theta_tail, c.alpha_s, c.phi_s];
    for (k, ((name, _), want)) in TRIM_RESULTS.iter().zip(expected).enumerate() {
        let got = m.real(vr::FIRST_TRIM + k as u32).unwrap();
        assert!((got - want).abs() <= 1e-9 * want.abs().max(1e-3), "{name}: FMU {got} vs library {want}");
    }
    // The inputs are the trimmed controls and shaft tilts, the airspeed the one asked for.
    for (input, want) in [(0, c.theta_75), (1, c.theta_1c), (2, c.theta_1s), (3, c.alpha_s), (4, c.phi_s), (5, AIRSPEED)] {
        let got = m.real(vr::FIRST_INPUT + input).unwrap();
        assert!((got - want).abs() <= 1e-9 * want.abs(), "input {input}: {got} vs {want}");
    }
    // Marching from the trim (Drees inflow, as the trim): the mean thrust over the first
    // revolution is the trim's to within the march's RK4 and 10 deg sampling against the
    // trim's finite elements in time (measured 2.4e-5).
    let revolution = std::f64::consts::TAU / case.blade.omega;
    let samples = 36;
    let mut mean = 0.0;
    for _ in 0..samples {
        let t = m.time();
        m.do_step(t, revolution / samples as f64).unwrap();
        mean += m.real(vr::FIRST_OUTPUT + 2).unwrap() / samples as f64;
    }
    let trim_fz = trim.mean_hub_loads.force.z;
    assert!(((mean - trim_fz) / trim_fz).abs() < 1e-3, "mean Fz over the first revolution {mean} vs the trim's {trim_fz}");
}
