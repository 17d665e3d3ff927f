//! Blade root loads and hub loads of a rotor of identical blades along a periodic response, by
//! force summation (Smith & Chopra 1993, "Coupled Trim Solution"), and the harmonics of the hub
//! loads.
//!
//! The station-level force summation is [`crate::rotor::loads`].

use super::harmonics::{HubHarmonics, hub_harmonics_of};
use crate::response::fet::{PeriodicResponse, SecondOrderSystem};
use crate::rotor::blade::{KineticFields, ModalBlade, Operating};
use crate::rotor::hub::{self, BladeRootLoads, HubLoads};

/// The kinematic state of the blade at one azimuth: physical displacements, rates and
/// accelerations on all global DOFs (time derivatives, SI).
#[derive(Clone, Debug)]
pub struct BladeState {
    /// Displacements `q`.
    pub q: Vec<f64>,
    /// Rates `dq/dt`.
    pub q_t: Vec<f64>,
    /// Accelerations `d2q/dt2`.
    pub q_tt: Vec<f64>,
}

impl ModalBlade {
    /// The physical state at `psi` of a periodic modal response, accelerations from the modal
    /// equations of motion.
    pub fn state_at(&self, op: &Operating, response: &PeriodicResponse, psi: f64) -> BladeState {
        let (eta, eta_psi) = response.at(psi);
        let problem = self.problem(op);
        let mut f = vec![0.0; eta.len()];
        problem.force(psi, &eta, &eta_psi, &mut f);
        let m = problem.mass().clone();
        let rhs = faer::Mat::from_fn(f.len(), 1, |i, _| -f[i]);
        let eta_psipsi = faer::linalg::solvers::Solve::solve(&m.partial_piv_lu(), &rhs);
        let omega = self.beam.omega;
        let q = self.state(&eta);
        let mut q_t = vec![0.0; q.len()];
        self.add_modal(&mut q_t, &eta_psi, omega);
        let mut q_tt = vec![0.0; q.len()];
        let accel: Vec<f64> = (0..eta.len()).map(|i| eta_psipsi[(i, 0)]).collect();
        self.add_modal(&mut q_tt, &accel, omega * omega);
        BladeState { q, q_t, q_tt }
    }

    /// Root loads the blade exerts on the hub (blade frame, at the elastic root) by force
    /// summation ([`crate::rotor::equations`]), the blade's periodic airload correction included.
    pub fn root_loads(&self, op: &Operating, state: &BladeState, psi: f64) -> BladeRootLoads {
        let stations = self.station_states_of(&state.q, &state.q_t);
        let airloads = self.airloads(op, psi, &stations, &mut self.periodic_correction(psi));
        let (rest, _) = self.root_loads_without_accelerations(op, psi, &stations, &airloads);
        let accelerations: Vec<KineticFields> = self.stations().iter().map(|st| st.values(&state.q_tt)).collect();
        rest + self.acceleration_root_loads(&stations, &accelerations)
    }

    /// Hub loads in H at the hub centre of `blades` identical blades, the reference blade at
    /// `psi`, from the periodic response (each blade at its own azimuth on the same response).
    pub fn hub_loads(&self, op: &Operating, response: &PeriodicResponse, blades: usize, psi: f64) -> HubLoads {
        hub::hub_loads(blades, psi, self.beam.precone, self.beam.hub_length, |psi_m| {
            let state = self.state_at(op, response, psi_m);
            self.root_loads(op, &state, psi_m)
        })
    }
}

/// The number of azimuths over one revolution at which [`ModalBlade::hub_harmonics`] samples
/// the hub loads of `blades` blades along `response` for harmonic `n`: four per interval
/// between the response's nodes (`4 E p` for `E` time elements of order `p`), raised to a
/// multiple of the blade count, so that every blade's azimuth is a sample, and above `2 n`.
///
/// The discrete Fourier coefficients of `K` uniform samples are exact for trigonometric
/// polynomials of degree below `K / 2`, but the loads are not one: their rates break at the
/// time elements' boundaries (where the response's slope jumps) and where the sections enter
/// reverse flow, so the coefficients converge only as `1 / K^2`. Four samples per node interval
/// keep that error below the response's own discretization error, the change of the
/// harmonics when the time elements are doubled (`tests/loads_harmonics.rs`).
pub fn hub_samples(response: &PeriodicResponse, blades: usize, n: usize) -> usize {
    (4 * response.nodes()).max(2 * n + 1).div_ceil(blades) * blades
}

impl ModalBlade {
    /// The mean and harmonic `n` of the hub loads of `blades` identical blades along the
    /// periodic response ([`hub_harmonics_of`] the root loads at the [`hub_samples`]
    /// azimuths). For `n = 0` the cosine is the mean and the sine zero.
    pub fn hub_harmonics(&self, op: &Operating, response: &PeriodicResponse, blades: usize, n: usize) -> HubHarmonics {
        let (precone, root) = (self.beam.precone, self.beam.hub_length);
        hub_harmonics_of(blades, hub_samples(response, blades, n), (precone, root), n, |psi| self.root_loads(op, &self.state_at(op, response, psi), psi))
    }
}
