//! The main rotor's power balance at a trim (docs/trim.md, "Power").

use flexrotor::case::Case;
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::power::power_balance;
use flexrotor::trim::solver::NewtonOptions;

fn balance(mu: f64) -> flexrotor::trim::power::PowerBalance {
    let case = Case::resolve("baseline").unwrap();
    let mut problem = TrimProblem::new(&case, mu, 1.225, 8).unwrap();
    problem.set_thrust_over_solidity(0.07).unwrap();
    let s = problem.solve(&NewtonOptions { tolerance: 1e-7, ..NewtonOptions::default() }).unwrap();
    power_balance(&problem, &s, 72)
}

/// Energy conservation over a revolution: shaft power = induced + profile + parasite - pitch
/// control power (Johnson, Helicopter Theory, 1980, Ch. 5), to 1% in forward flight.
/// Known to fail: measured -1.5% at mu = 0, -5.6% at 0.30 and -8.2% at 0.35 (docs/trim.md,
/// "Power"); kept as the acceptance test of the open issue.
#[test]
#[ignore = "the balance misses by 8% at mu = 0.35: open, see docs/trim.md \"Power\""]
fn shaft_power_equals_induced_profile_and_parasite_power() {
    let b = balance(0.35);
    assert!(b.induced > 0.0 && b.profile > 0.0 && b.parasite > 0.0, "{b:?}");
    assert!(b.mismatch().abs() < 0.01, "{b:?}: mismatch {:.4}", b.mismatch());
}

/// In hover there is no parasite power and the parts are positive.
#[test]
fn hover_power_has_no_parasite_part() {
    let b = balance(0.0);
    assert!(b.induced > 0.0 && b.profile > 0.0, "{b:?}");
    assert!(b.parasite.abs() < 1e-9 * b.shaft, "{b:?}");
}
