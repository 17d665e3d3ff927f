//! The nonlinear time-domain check of the rotor's Floquet stability (issue 6): the marching
//! rotor (`flexrotor::sim`, quasi-steady aerodynamics, Pitt-Peters inflow) started from the
//! trim at mu = 0.35, perturbed by a small regressive lag pattern, minus the unperturbed run,
//! decays at the Floquet rate of the linearized rotor
//! (`flexrotor::validation::stability::marched_regressive_lag_decay` says how).

use flexrotor::validation::stability::{MARCH_AMPLITUDES, MARCHED_BLADES, marched_regressive_lag_decay};

/// Within 2% of the Floquet rate (issue 6 acceptance), and the same rate for amplitudes a
/// decade apart (0.1%): the perturbation is in the linear range, so the difference is the
/// linearization's, not the amplitude's. For the baseline and for symmetric A, whose trend
/// with speed differs from the paper's.
#[test]
fn marched_nonlinear_regressive_lag_perturbation_decays_at_the_floquet_rate() {
    for blade in MARCHED_BLADES {
        let check = marched_regressive_lag_decay(blade, 0.35, &MARCH_AMPLITUDES).unwrap();
        assert!(check.floquet < 0.0, "{blade}: regressive lag stable at mu = 0.35: {check:?}");
        for (a, marched) in MARCH_AMPLITUDES.iter().zip(&check.marched) {
            eprintln!("{blade}, amplitude {a:.0e}: marched {marched:.5} 1/s, Floquet {:.5} 1/s ({:+.2}%)", check.floquet, 100.0 * (marched / check.floquet - 1.0));
            assert!((marched - check.floquet).abs() < 0.02 * check.floquet.abs(), "{blade}: marched {marched:.5} 1/s vs Floquet {:.5} 1/s", check.floquet);
        }
        let (small, large) = (check.marched[0], check.marched[1]);
        assert!((small - large).abs() < 1e-3 * small.abs(), "{blade}: amplitude dependence: {small:.6} vs {large:.6} 1/s");
    }
}
