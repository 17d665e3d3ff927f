//! The pitch bearing's radius (`[blade] pitch_bearing`): the control pitch turns the blade
//! outboard of it only, which in hover is a step of the built-in twist; the sections inboard of
//! it keep their built-in pitch under cyclic; the power balance closes with the bearing's
//! torsion moment; and a bearing off the nodes is refused.

use flexrotor::case::Case;
use flexrotor::response::fet::{FetOptions, solve_periodic};
use flexrotor::rotor::RotorModel;
use flexrotor::rotor::blade::{InflowField, Operating, PitchControls};
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::power::power_balance;
use flexrotor::trim::solver::NewtonOptions;

/// The baseline's elastic root, radius (m) and elements; its first interior node.
const HUB_LENGTH: f64 = 0.246888;
const RADIUS: f64 = 4.93776;
const ELEMENTS: f64 = 5.0;
const NODE_1: f64 = HUB_LENGTH + (RADIUS - HUB_LENGTH) / ELEMENTS;

/// The baseline with the `[blade]` lines `extra`.
fn baseline_with(extra: &str) -> Result<Case, String> {
    let text = Case::resolve("baseline").unwrap().source_text().unwrap().replace("pretwist_deg = 0.0\n", &format!("{extra}\n"));
    Case::from_toml(&text, "bearing.toml").map_err(|e| e.to_string())
}

fn rotor(case: &Case) -> RotorModel {
    RotorModel::from_case(case, 1.225, 5).unwrap()
}

/// Hub thrust and torque (N, N m) in hover with the uniform inflow 0.05 at the collective `theta`.
fn hover(rotor: &RotorModel, theta: f64) -> (f64, f64) {
    let op = Operating { wind_azimuth: 0.0, mu: 0.0, inflow: InflowField::Uniform(0.05), controls: PitchControls { theta_75: theta, ..Default::default() } };
    let response = solve_periodic(&rotor.blade().problem(&op), &FetOptions::default(), None).unwrap();
    let hub = rotor.blade().hub_loads(&op, &response, rotor.blades(), 0.0);
    (hub.force.z, hub.moment.z)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A bearing at the first interior node under the collective theta is, in hover, the blade
/// pitched at its root with a twist table stepped down by theta inboard of that node: the same
/// pitch at every section, structural and aerodynamic, so the same hub thrust and torque (at
/// the reference pitch of the modes, which both blades share) within the periodic solver's
/// Newton tolerance, 1e-10 (`FetOptions::default`): the twist table's degrees round the step by
/// an ulp, and the two solves stop at different iterates of that size.
#[test]
fn in_hover_a_pitch_bearing_is_a_step_of_the_twist() {
    let bearing = rotor(&baseline_with(&format!("pitch_bearing = {NODE_1}")).unwrap());
    let theta = bearing.blade().beam.collective;
    let step = format!("[blade.twist]\nradius = [{HUB_LENGTH}, {NODE_1}, {NODE_1}, {RADIUS}]\ntwist_deg = [{0}, {0}, 0.0, 0.0]", -theta.to_degrees());
    let text = Case::resolve("baseline").unwrap().source_text().unwrap().replace("pretwist_deg = 0.0\n", "").replace("[rotor]", &format!("{step}\n\n[rotor]"));
    let stepped = rotor(&Case::from_toml(&text, "stepped.toml").unwrap());
    assert!((stepped.blade().beam.collective - theta).abs() < 1e-15, "the same reference pitch");
    let (a, b) = (hover(&bearing, theta), hover(&stepped, theta));
    let root = rotor(&Case::resolve("baseline").unwrap());
    let at_root = hover(&root, theta);
    eprintln!(
        "bearing at node 1 against the stepped twist: thrust {:.2e}, torque {:.2e}; against the bearing at the root: thrust {:+.3}",
        relative(a.0, b.0),
        relative(a.1, b.1),
        a.0 / at_root.0 - 1.0
    );
    assert!(relative(a.0, b.0) < 1e-10 && relative(a.1, b.1) < 1e-10, "bearing {a:?}, stepped twist {b:?}");
    assert!(relative(a.0, at_root.0) > 1e-3, "the inboard element without collective changes the thrust");
}

/// Under cyclic the sections inboard of the bearing keep their built-in pitch (the baseline is
/// untwisted: zero) and those outboard take the control pitch, in the undeformed blade's
/// aerodynamic inputs at every azimuth.
#[test]
fn sections_inboard_of_the_bearing_take_no_control_pitch() {
    let bearing = rotor(&baseline_with(&format!("pitch_bearing = {NODE_1}")).unwrap());
    let blade = bearing.blade();
    let controls = PitchControls { theta_75: 0.12, theta_1c: 0.02, theta_1s: -0.06 };
    let op = Operating { wind_azimuth: 0.0, mu: 0.3, inflow: InflowField::Uniform(0.03), controls };
    let n = blade.stations().len();
    let zero = vec![0.0; blade.state(&vec![0.0; blade.mode_count()]).len()];
    for psi in [0.0, 1.0, 2.5, 4.0] {
        let control = controls.at(psi).0;
        for (st, (_, _, _, input)) in blade.stations().iter().zip(blade.section_loads(&op, psi, &zero, &zero)) {
            let expected = if st.radius() < NODE_1 { 0.0 } else { control };
            assert!((input.theta - expected).abs() < 1e-14, "psi {psi}, r = {:.3} m: theta {} against {expected}", st.radius(), input.theta);
        }
    }
    assert_eq!(blade.stations().iter().filter(|st| st.radius() < NODE_1).count(), n / ELEMENTS as usize);
}

/// The power balance closes with the bearing outboard of the root as with it at the root
/// (tests/trim_power.rs, 1e-3 at mu = 0.3): the pitch links' power is the bearing's torsion
/// moment times the control rate, not the root's.
#[test]
fn the_power_balance_closes_with_the_bearing_moment() {
    let case = baseline_with(&format!("pitch_bearing = {NODE_1}")).unwrap();
    let mut problem = TrimProblem::from_case(&case, 0.3, 1.225, 8).unwrap();
    problem.set_thrust_over_solidity(0.07).unwrap();
    let s = problem.solve(&NewtonOptions { tolerance: 1e-7, ..NewtonOptions::default() }).unwrap();
    let b = power_balance(&problem, &s, 72);
    eprintln!("mu = 0.3, bearing at {NODE_1:.4} m: pitch control {:.1} W of {:.1} W shaft, mismatch {:.2e}", b.pitch_control, b.shaft, b.mismatch());
    assert!(b.mismatch().abs() < 1e-3, "{b:?}: mismatch {:.2e}", b.mismatch());
}

/// A bearing off the nodes, at or beyond the tip or inboard of the elastic root is refused,
/// naming the field, the value and the nodes.
#[test]
fn a_bearing_off_the_nodes_is_refused() {
    for value in ["1.0", "4.93776", "6.0", "0.1", "nan"] {
        let message = baseline_with(&format!("pitch_bearing = {value}")).unwrap_err();
        assert!(message.contains("bearing.toml") && message.contains("blade.pitch_bearing") && message.contains("0.246888, 1.185062"), "{message}");
    }
}
