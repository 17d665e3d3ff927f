//! Leishman-Beddoes delta airloads along a periodic response (src/response/unsteady.rs).

use flexrotor::aero::AeroModel;
use flexrotor::aero::leishman_beddoes::LbParameters;
use flexrotor::case::Case;
use flexrotor::response::fet::{FetOptions, solve_periodic};
use flexrotor::response::unsteady::airload_correction;
use flexrotor::rotor::blade::{InflowField, Operating, PitchControls};
use flexrotor::rotor::unsteady::UnsteadyModel;
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::solver::NewtonOptions;

/// In hover without cyclic the flow is steady: the marched Leishman-Beddoes states settle on
/// their steady values and the correction is the same at every azimuth.
#[test]
fn hover_without_cyclic_gives_an_axisymmetric_correction() {
    let p = TrimProblem::from_case(&Case::resolve("baseline").unwrap(), 0.0, 1.225, 8).unwrap();
    let op = Operating { wind_azimuth: 0.0, mu: 0.0, inflow: InflowField::Uniform(0.05), controls: PitchControls { theta_75: 0.15, ..Default::default() } };
    let response = solve_periodic(&p.blade().problem(&op), &FetOptions::default(), None).unwrap();
    let params = p.blade().stations().iter().map(|st| LbParameters::new(st.aero().chord, st.aero().speed_of_sound, 5.73).unwrap()).collect();
    let c = airload_correction(p.blade(), &op, &response, &UnsteadyModel::Attached(params));
    let size = c.size();
    // In steady flow the two models differ only by the suction-and-normal-force resolution of
    // the Leishman-Beddoes loads: a small fraction of the largest section load.
    assert!(size < 0.02, "steady Leishman-Beddoes minus quasi-steady: {size:.3e} of the largest section load");
    for station in 0..20 {
        let first = c.at(station, 0.0);
        for k in 1..36 {
            let v = c.at(station, std::f64::consts::TAU * k as f64 / 36.0);
            for i in 0..3 {
                assert!((v[i] - first[i]).abs() < 1e-9 * (1.0 + first[i].abs()), "station {station} psi {k}: {v:?} vs {first:?}");
            }
        }
    }
}

/// The delta-airloads trim converges (the correction settles) and changes the 4/rev hub loads
/// of the baseline rotor at mu = 0.35.
#[test]
fn leishman_beddoes_trim_converges_at_high_speed() {
    let mut p = TrimProblem::from_case(&Case::resolve("baseline").unwrap(), 0.35, 1.225, 8).unwrap();
    p.set_thrust_over_solidity(0.07).unwrap();
    p.set_aero(AeroModel::LeishmanBeddoes).unwrap();
    let s = p.solve(&NewtonOptions { tolerance: 1e-7, ..NewtonOptions::default() }).unwrap();
    let changes = &s.airload_changes;
    assert!(changes.len() >= 2 && *changes.last().unwrap() < flexrotor::trim::coupled::AIRLOAD_TOLERANCE, "{changes:?}");
    assert!(s.residuals.iter().all(|r| r.abs() < 1e-7));
    assert!(s.blade.airload_correction.is_some());
}

/// Below stall the rotor's dynamic-stall model is its attached-flow model: with a separation
/// curve that stays at 1 for any lagged angle (alpha_1 = 1e4 deg, S1 = 0.01 deg: the
/// noncirculatory normal force of the inboard sections after reverse flow drives the lagged
/// angle far past any real alpha_1) and no leading-edge separation (C_N1 = 1e6), the delta airloads of dynamic stall along a forward-flight response are those
/// of Leishman-Beddoes to round-off (DynamicStallParameters::over_attached keeps the attached
/// flow's own slope, aerodynamic centre and chord force).
#[test]
fn without_separation_the_rotors_dynamic_stall_is_its_attached_flow() {
    use flexrotor::aero::{DynamicStallParameters, StallConstants, StallTable};
    let p = TrimProblem::from_case(&Case::resolve("baseline").unwrap(), 0.3, 1.225, 5).unwrap();
    let op = Operating { wind_azimuth: 0.0, mu: 0.3, inflow: InflowField::Uniform(0.03), controls: PitchControls { theta_75: 0.12, theta_1c: 0.02, theta_1s: -0.06 } };
    let response = solve_periodic(&p.blade().problem(&op), &FetOptions::default(), None).unwrap();
    let attached = p.rotor().unsteady().to_vec();
    let never_separating: Vec<StallConstants> = StallTable::naca0012().sets().iter().map(|k| StallConstants { alpha1_deg: 1e4, s1_deg: 0.01, cn1: 1e6, ..*k }).collect();
    let table = StallTable::new(never_separating).unwrap();
    let stall = attached.iter().map(|lb| DynamicStallParameters::over_attached(lb.clone(), &table).unwrap()).collect();
    let lb = airload_correction(p.blade(), &op, &response, &UnsteadyModel::Attached(attached));
    let ds = airload_correction(p.blade(), &op, &response, &UnsteadyModel::DynamicStall(stall));
    assert!(lb.size() > 1e-3, "the attached-flow correction is not trivial: {:.2e}", lb.size());
    assert!(ds.change_from(&lb) < 1e-12, "dynamic stall minus attached flow: {:.2e}", ds.change_from(&lb));
}

/// The dynamic-stall trim (delta airloads) converges at high thrust and speed, where the
/// flow separates, and its correction differs from the attached flow's.
#[test]
fn dynamic_stall_trim_converges_at_high_thrust_and_speed() {
    let trim = |aero| {
        let mut p = TrimProblem::from_case(&Case::resolve("baseline").unwrap(), 0.35, 1.225, 8).unwrap();
        p.set_thrust_over_solidity(0.10).unwrap();
        p.set_aero(aero).unwrap();
        p.solve(&NewtonOptions { tolerance: 1e-7, ..NewtonOptions::default() }).unwrap()
    };
    let (ds, lb) = (trim(AeroModel::DynamicStall), trim(AeroModel::LeishmanBeddoes));
    assert!(*ds.airload_changes.last().unwrap() < flexrotor::trim::coupled::AIRLOAD_TOLERANCE, "{:?}", ds.airload_changes);
    assert!(ds.residuals.iter().all(|r| r.abs() < 1e-7));
    let (a, b) = (ds.blade.airload_correction.unwrap(), lb.blade.airload_correction.unwrap());
    assert!(a.change_from(&b) > 0.05, "dynamic stall changes the correction by {:.3} of the largest section load", a.change_from(&b));
}

/// A case without dynamic-stall constants cannot trim with dynamic stall: the error names the
/// case and the `[rotor] stall` key to add.
#[test]
fn dynamic_stall_without_constants_is_a_clear_error() {
    let text = Case::resolve("baseline").unwrap().source_text().unwrap().replace("stall = \"naca0012\"", "");
    let case = Case::from_toml(&text, "no_stall.toml").unwrap();
    let mut p = TrimProblem::from_case(&case, 0.2, 1.225, 5).unwrap();
    let message = p.set_aero(AeroModel::DynamicStall).unwrap_err().to_string();
    assert!(message.contains("baseline") && message.contains("stall = \"naca0012\"") && message.contains("[rotor]"), "{message}");
}

/// A stall constants file that does not exist is refused when the rotor is built, naming the
/// case file, the key and the file.
#[test]
fn a_missing_stall_constants_file_is_named() {
    let text = Case::resolve("baseline").unwrap().source_text().unwrap().replace("stall = \"naca0012\"", "stall = \"no_such_constants.toml\"");
    let case = Case::from_toml(&text, "/tmp/flexrotor_case.toml").unwrap();
    let message = TrimProblem::from_case(&case, 0.2, 1.225, 5).err().expect("a missing file is an error").to_string();
    assert!(message.contains("/tmp/flexrotor_case.toml") && message.contains("rotor.stall") && message.contains("no_such_constants.toml"), "{message}");
}
