//! The nonlinear time-domain check of the rotor's Floquet stability (issue 6): the marching
//! rotor (`flexrotor::sim`, quasi-steady aerodynamics, Pitt-Peters inflow) started from the
//! trim at mu = 0.35, perturbed by a small regressive lag pattern, minus the unperturbed run,
//! decays at the Floquet rate of the linearized rotor
//! (`flexrotor::validation::stability::marched_regressive_lag_decay` says how).

use flexrotor::sim::{AeroModel, SimOptions};
use flexrotor::validation::stability::{MARCH_AMPLITUDES, MARCHED_RUNS, marched_regressive_lag_decay};

/// Within 2% of the Floquet rate at mu = 0.35 (issue 6 acceptance), and the same rate for
/// amplitudes a decade apart (0.1%): the perturbation is in the linear range, so the difference
/// is the linearization's, not the amplitude's. For the baseline and for symmetric A, whose
/// trend with speed differs from the paper's. (The validation document also reports the
/// baseline at mu = 0.1 and 0.2.)
#[test]
fn marched_nonlinear_regressive_lag_perturbation_decays_at_the_floquet_rate() {
    for (blade, mu) in MARCHED_RUNS.iter().filter(|r| r.1 == 0.35) {
        let check = marched_regressive_lag_decay(blade, *mu, 8, &MARCH_AMPLITUDES, &SimOptions::default()).unwrap();
        assert!(check.floquet < 0.0, "{blade}: regressive lag stable at mu = {mu}: {check:?}");
        for (a, marched) in MARCH_AMPLITUDES.iter().zip(&check.marched) {
            eprintln!("{blade}, amplitude {a:.0e}: marched {marched:.5} 1/s, Floquet {:.5} 1/s ({:+.2}%)", check.floquet, 100.0 * (marched / check.floquet - 1.0));
            assert!((marched - check.floquet).abs() < 0.02 * check.floquet.abs(), "{blade}: marched {marched:.5} 1/s vs Floquet {:.5} 1/s", check.floquet);
        }
        let (small, large) = (check.marched[0], check.marched[1]);
        assert!((small - large).abs() < 1e-3 * small.abs(), "{blade}: amplitude dependence: {small:.6} vs {large:.6} 1/s");
    }
}

/// With Leishman-Beddoes states in the march (from the Leishman-Beddoes trim) at mu = 0.1, where
/// the reverse-flow circle lies inside the root cutout, the regressive lag perturbation decays
/// at one rate for amplitudes a decade apart (0.1%): a linear mode of the unsteady model. (At
/// mu = 0.35 it does not: the lags' restart on leaving reverse flow is an event that a small
/// perturbation moves, docs/sim.md.)
#[test]
fn with_leishman_beddoes_states_and_no_reverse_flow_the_regressive_lag_decays_at_one_rate() {
    let check = marched_regressive_lag_decay("baseline", 0.1, 8, &MARCH_AMPLITUDES, &SimOptions { aero: AeroModel::LeishmanBeddoes, ..SimOptions::default() }).unwrap();
    let (small, large) = (check.marched[0], check.marched[1]);
    eprintln!("Leishman-Beddoes march at mu = 0.1: {small:.5} / {large:.5} 1/s; quasi-steady Floquet {:.5} 1/s", check.floquet);
    assert!(small < 0.0, "the regressive lag decays: {small:.5} 1/s");
    assert!((small - large).abs() < 1e-3 * small.abs(), "amplitude dependence: {small:.6} vs {large:.6} 1/s");
}
