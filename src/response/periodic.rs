//! The periodic system of one blade in a flight condition, for the finite elements in time
//! ([`super::fet`]): the blade equations ([`crate::rotor::equations`]) with the azimuth `psi`
//! as independent variable, `(Phi^T M Phi) eta'' + f(psi, eta, eta') = 0`, the hub fixed in
//! space and the section loads corrected by the blade's periodic airload table, if it has one.

use faer::Mat;

use super::fet::SecondOrderSystem;
use crate::rotor::blade::{ModalBlade, Operating};
use crate::rotor::equations::{BladeInputs, BladeOutputs, HubMotion, ModalState, Parts};

impl ModalBlade {
    /// The periodic system of one blade in a flight condition, for [`super::fet`].
    pub fn problem<'a>(&'a self, op: &'a Operating) -> BladeProblem<'a> {
        BladeProblem { blade: self, op }
    }
}

/// One blade's periodic equations in a flight condition.
pub struct BladeProblem<'a> {
    blade: &'a ModalBlade,
    op: &'a Operating,
}

impl BladeProblem<'_> {
    /// The blade equations at azimuth `psi`, modal state `eta` and rates per rev `eta_psi`.
    pub fn evaluate(&self, psi: f64, eta: &[f64], eta_psi: &[f64], parts: Parts) -> BladeOutputs {
        let omega = self.blade.beam.omega;
        let eta_t: Vec<f64> = eta_psi.iter().map(|v| omega * v).collect();
        let mut out = BladeOutputs::default();
        let inputs = BladeInputs { op: self.op, psi, motion: HubMotion::steady(omega) };
        self.blade.evaluate(&inputs, &ModalState { eta, eta_t: &eta_t }, &mut self.blade.periodic_correction(psi), parts, &mut out);
        out
    }

    /// The modal aerodynamic forces over Omega^2.
    fn aero_modal(&self, psi: f64, eta: &[f64], eta_psi: &[f64]) -> Vec<f64> {
        let omega = self.blade.beam.omega;
        self.evaluate(psi, eta, eta_psi, Parts::Aerodynamic).aerodynamic.iter().map(|f| f / (omega * omega)).collect()
    }
}

impl SecondOrderSystem for BladeProblem<'_> {
    fn dofs(&self) -> usize {
        self.blade.mode_count()
    }

    fn mass(&self) -> &Mat<f64> {
        self.blade.modal_mass()
    }

    fn force(&self, psi: f64, eta: &[f64], eta_psi: &[f64], out: &mut [f64]) {
        self.evaluate(psi, eta, eta_psi, Parts::Forces).generalized_forces(self.blade, out);
    }

    /// Structural part from the modal residual's own Jacobian and the gyroscopic matrix; the
    /// aerodynamic part by central differences of the aerodynamic forces alone.
    fn force_jacobian(&self, psi: f64, eta: &[f64], eta_psi: &[f64], d_eta: &mut Mat<f64>, d_rate: &mut Mat<f64>) {
        let n = self.dofs();
        let omega = self.blade.beam.omega;
        let (k, dg, g) = self.blade.structural_jacobians(self.op.controls.at(psi).0, eta, eta_psi);
        for i in 0..n {
            for j in 0..n {
                // d(G(eta) eta')/d eta_j = G eta' + (dG/d eta_j) eta'.
                d_eta[(i, j)] = k[(i, j)] / (omega * omega) + dg[(i, j)] / omega;
                d_rate[(i, j)] = g[(i, j)] / omega;
            }
        }
        let (mut x, mut v) = (eta.to_vec(), eta_psi.to_vec());
        for j in 0..n {
            let h = 1e-6 * (1.0 + eta[j].abs());
            x[j] = eta[j] + h;
            let plus = self.aero_modal(psi, &x, eta_psi);
            x[j] = eta[j] - h;
            let minus = self.aero_modal(psi, &x, eta_psi);
            x[j] = eta[j];
            let hv = 1e-6 * (1.0 + eta_psi[j].abs());
            v[j] = eta_psi[j] + hv;
            let plus_v = self.aero_modal(psi, eta, &v);
            v[j] = eta_psi[j] - hv;
            let minus_v = self.aero_modal(psi, eta, &v);
            v[j] = eta_psi[j];
            for i in 0..n {
                d_eta[(i, j)] -= (plus[i] - minus[i]) / (2.0 * h);
                d_rate[(i, j)] -= (plus_v[i] - minus_v[i]) / (2.0 * hv);
            }
        }
    }
}
