//! The modal blade model (MODEL.md 3, "Modal blade model"; Smith & Chopra 1993): the 19-DOF
//! finite element blade reduced to its first N rotating normal modes about the static
//! equilibrium, with the nonlinear structural terms kept exactly (the finite element residual
//! is evaluated at the reconstructed state) and quasi-steady strip-theory aerodynamics at the
//! element quadrature stations.
//!
//! With `q = q0 + Phi eta`, `psi = Omega t` and `' = d/dpsi`, the blade equations
//! `M q_tt + G q_t + R(q; theta(psi)) = Q_aero` become, projected on the modes and divided by
//! `Omega^2`, the periodic second-order system
//! `(Phi^T M Phi) eta'' + [Phi^T (Omega G Phi eta' + R) - Phi^T Q_aero] / Omega^2 = 0`,
//! solved by [`super::fet`]. `R` is the static residual of the beam energy, `d(U - T)/dq`,
//! evaluated with the pitch of the moment, `theta(psi) = theta_75 + theta_tw (r - 0.75) +
//! theta_1c cos psi + theta_1s sin psi`, so that cyclic pitch enters the structure as the paper's
//! rigid pitch theta_0 does. `M` is the mass matrix of the reference equilibrium; the
//! gyroscopic matrix is kept to first order in the state about it,
//! `Phi^T G Phi = G_0 + sum_k eta_k G_k + (theta - theta_ref) G_theta`, which keeps the
//! Coriolis forces bilinear in displacement and rate (the flap-lag coupling of a coned blade);
//! the derivatives are taken once, by central differences of the assembled matrix. The
//! velocity-squared inertia terms are dropped (second order in the modal rates).
//!
//! Section velocities (Johnson, *Helicopter Theory*, 1980, Sec. 5.2 and 5.12, small elastic
//! slopes): `U_T = Omega (x + u) + mu Omega R sin psi + v' U_r + v_t`, `U_P = lambda Omega R + w_t +
//! mu Omega R beta_p cos psi + w' U_r` with the air's radial velocity past the section
//! `U_r = mu Omega R cos psi + Omega v - u_t`, `U_R = mu Omega R cos psi`, pitch `theta_0 + phi`. The section
//! force acts in the deflected section: `F_x = -v' F_y - w' F_z` (the lift leans inboard with the
//! flap slope, the tilt of the thrust with the tip-path plane). The
//! apparent-mass terms take the rigid pitch acceleration and the rigid-body parts of U_T' and
//! U_P'; the elastic accelerations they would add (an added mass of about 2% of the blade's in
//! flap) are left out.

use faer::Mat;
use nalgebra::SMatrix;

use super::fet::SecondOrderSystem;
use super::modal_residual::ModalResidual;
use crate::aero::section::quasi_steady_loads;
use crate::aero::{SectionInput, SectionParameters};
use crate::beam::assembly;
use crate::beam::element::{self, ELEMENT_DOFS, GAUSS_4, KINETIC_FIELDS};
use crate::beam::{BeamError, BeamModel, ModeSet, modes, statics};
use crate::inflow::DreesInflow;

/// The rigid pitch controls (rad).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PitchControls {
    /// Collective at 0.75 R.
    pub theta_75: f64,
    /// Lateral cyclic (cos psi).
    pub theta_1c: f64,
    /// Longitudinal cyclic (sin psi).
    pub theta_1s: f64,
}

impl PitchControls {
    /// The collective-like pitch `theta_75 + theta_1c cos psi + theta_1s sin psi` and its first
    /// two psi-derivatives.
    pub fn at(&self, psi: f64) -> (f64, f64, f64) {
        let (s, c) = psi.sin_cos();
        let cyclic = self.theta_1c * c + self.theta_1s * s;
        (self.theta_75 + cyclic, -self.theta_1c * s + self.theta_1s * c, -cyclic)
    }
}

/// The inflow ratio over the disk (positive down through the rotor, in units of Omega R).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InflowField {
    /// The same everywhere.
    Uniform(f64),
    /// Drees' linear distribution.
    Drees(DreesInflow),
}

impl InflowField {
    /// Inflow ratio at radial station `r = x/R` and azimuth `psi`.
    pub fn at(&self, r: f64, psi: f64) -> f64 {
        match self {
            Self::Uniform(lambda) => *lambda,
            Self::Drees(drees) => drees.at(r, psi),
        }
    }
}

/// The flight condition of one blade in the rotating frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Operating {
    /// Advance ratio: in-plane free stream toward +x_H (aft) over Omega R.
    pub mu: f64,
    /// The inflow.
    pub inflow: InflowField,
    /// The pitch controls.
    pub controls: PitchControls,
}

/// Deflections of the blade tip, blade frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct TipDeflections {
    /// Flap `w` (m, + up).
    pub flap: f64,
    /// Lag `v` (m, + lead; lag back is negative).
    pub lag: f64,
    /// Elastic twist `phi` (rad, + nose up).
    pub twist: f64,
}

/// An aerodynamic station: one element quadrature point.
#[derive(Clone, Debug)]
pub(crate) struct Station {
    /// Position in [`ModalBlade`]'s station list.
    pub(crate) index: usize,
    pub(crate) element: usize,
    /// Distance from the rotation axis (m).
    pub(crate) radius: f64,
    /// Quadrature weight (m).
    pub(crate) weight: f64,
    /// `[u_e, v, v_b', w, w_b', phi]` as functions of the element's 19 DOFs.
    pub(crate) fields: SMatrix<f64, KINETIC_FIELDS, ELEMENT_DOFS>,
    /// The same fields as functions of the modal coordinates (fields by modes), `fields`
    /// times the mode shapes' rows of the element.
    modal: Mat<f64>,
    /// The fields at the reference equilibrium.
    reference: [f64; KINETIC_FIELDS],
}

impl Station {
    /// The fields at the reference equilibrium.
    pub(crate) fn reference(&self) -> &[f64; KINETIC_FIELDS] {
        &self.reference
    }

    /// The fields of a state on all global DOFs.
    pub(crate) fn values(&self, q: &[f64]) -> [f64; KINETIC_FIELDS] {
        std::array::from_fn(|r| (0..ELEMENT_DOFS).map(|i| self.fields[(r, i)] * q[assembly::global_index(self.element, i)]).sum())
    }

    /// The fields of a state whose fields are `offset` plus those of `Phi eta`.
    pub(crate) fn modal_values(&self, offset: &[f64; KINETIC_FIELDS], eta: &[f64]) -> [f64; KINETIC_FIELDS] {
        let mut out = *offset;
        for (k, e) in eta.iter().enumerate() {
            for (o, m) in out.iter_mut().zip(self.modal.col_as_slice(k)) {
                *o += m * e;
            }
        }
        out
    }

    /// Adds `scale` times the modal projection `modal^T p` of the distributed load `p` (per
    /// field `[u_e, v, v_b', w, w_b', phi]`) to the modal forces `out`.
    pub(crate) fn add_modal_load(&self, p: &[f64; KINETIC_FIELDS], scale: f64, out: &mut [f64]) {
        for (k, fk) in out.iter_mut().enumerate() {
            *fk += scale * self.modal.col_as_slice(k).iter().zip(p).map(|(m, p)| m * p).sum::<f64>();
        }
    }
}

/// A blade reduced to its rotating modes, with its aerodynamics.
#[derive(Clone, Debug)]
pub struct ModalBlade {
    /// The finite element blade at the reference pitch.
    pub beam: BeamModel,
    /// The reference static equilibrium (all global DOFs).
    pub equilibrium: Vec<f64>,
    /// The modes (shapes on all global DOFs, unit generalized mass).
    pub modes: ModeSet,
    /// Mode shapes as columns (global DOFs by modes).
    basis: Mat<f64>,
    /// `Phi^T M Phi` at the reference state.
    modal_mass: Mat<f64>,
    /// `Phi^T G Phi` at the reference state, then its derivatives along each mode and along
    /// the rigid pitch (the last).
    modal_gyroscopic: Vec<Mat<f64>>,
    /// The modal structural residual as a polynomial (see [`super::modal_residual`]).
    residual: ModalResidual,
    /// Section aerodynamics (uniform chord and airfoil).
    pub aero: SectionParameters,
    pub(crate) stations: Vec<Station>,
    /// A periodic correction added to the quasi-steady section loads of every station (the
    /// "delta airloads" of an unsteady model, [`super::unsteady`]); none by default.
    pub airload_correction: Option<std::sync::Arc<super::unsteady::AirloadCorrection>>,
}

impl ModalBlade {
    /// The blade `beam` (its `collective` is the reference pitch and its `omega` the rotor
    /// speed) reduced to `count` normal modes about its static equilibrium.
    pub fn new(beam: BeamModel, count: usize, aero: SectionParameters) -> Result<Self, BeamError> {
        let equilibrium = statics::solve_equilibrium(&beam, None)?.q;
        let modes = modes::normal_modes_about(&beam, &equilibrium, count)?;
        let n = equilibrium.len();
        let basis = Mat::from_fn(n, modes.modes.len(), |i, j| modes.modes[j].shape[i]);
        let modal_mass = basis.transpose() * &modes.mass * &basis;
        let modal_gyroscopic = gyroscopic_expansion(&beam, &equilibrium, &basis);
        let residual = ModalResidual::new(&beam, &equilibrium, &basis);
        let stations = stations(&beam, &equilibrium, &basis);
        Ok(Self { beam, equilibrium, modes, basis, modal_mass, modal_gyroscopic, residual, aero, stations, airload_correction: None })
    }

    /// Number of modes.
    pub fn mode_count(&self) -> usize {
        self.basis.ncols()
    }

    /// The finite element state `q0 + Phi eta` (all global DOFs).
    pub fn state(&self, eta: &[f64]) -> Vec<f64> {
        let mut q = self.equilibrium.clone();
        self.add_modal(&mut q, eta, 1.0);
        q
    }

    /// Adds `scale Phi eta` to `q`.
    pub(crate) fn add_modal(&self, q: &mut [f64], eta: &[f64], scale: f64) {
        for (j, e) in eta.iter().enumerate() {
            for (i, qi) in q.iter_mut().enumerate() {
                *qi += scale * self.basis[(i, j)] * e;
            }
        }
    }

    /// `Phi^T v`.
    pub(crate) fn project(&self, v: &[f64]) -> Vec<f64> {
        (0..self.mode_count()).map(|j| (0..v.len()).map(|i| self.basis[(i, j)] * v[i]).sum()).collect()
    }

    /// The modal gyroscopic matrix at modal state `eta` and rigid pitch `pitch`.
    fn gyroscopic_at(&self, eta: &[f64], pitch: f64) -> Mat<f64> {
        let mut g = self.modal_gyroscopic[0].clone();
        for (k, e) in eta.iter().enumerate() {
            g += &self.modal_gyroscopic[k + 1] * *e;
        }
        g + &self.modal_gyroscopic[eta.len() + 1] * (pitch - self.beam.collective)
    }

    /// The modal structural forces `Phi^T R(q) + Omega Phi^T G Phi eta'` at azimuth `psi`
    /// and, if given, the Jacobian of `Phi^T R` (the modal tangent stiffness).
    fn structural_forces(&self, controls: &PitchControls, psi: f64, eta: &[f64], eta_psi: &[f64], stiffness: Option<&mut Mat<f64>>) -> Vec<f64> {
        let mut residual = vec![0.0; eta.len()];
        self.structural_forces_into(controls.at(psi).0, eta, eta_psi, &mut residual, stiffness);
        residual
    }

    /// [`Self::structural_forces`] at rigid pitch `pitch` (rad), written into `out`.
    pub(crate) fn structural_forces_into(&self, pitch: f64, eta: &[f64], eta_psi: &[f64], out: &mut [f64], stiffness: Option<&mut Mat<f64>>) {
        self.residual.evaluate(eta, pitch, out, stiffness);
        let omega = self.beam.omega;
        let weights = std::iter::once(1.0).chain(eta.iter().copied()).chain(std::iter::once(pitch - self.beam.collective));
        for (g, w) in self.modal_gyroscopic.iter().zip(weights) {
            for (i, r) in out.iter_mut().enumerate() {
                *r += omega * w * (0..eta_psi.len()).map(|j| g[(i, j)] * eta_psi[j]).sum::<f64>();
            }
        }
    }

    /// The modal aerodynamic forces `Phi^T Q_aero` at modal state `eta` with time rates
    /// `eta_t`, from the stations' modal fields.
    pub(crate) fn modal_aero_forces(&self, op: &Operating, psi: f64, eta: &[f64], eta_t: &[f64]) -> Vec<f64> {
        let mut f = vec![0.0; eta.len()];
        for st in &self.stations {
            let x = st.modal_values(st.reference(), eta);
            let x_t = st.modal_values(&[0.0; KINETIC_FIELDS], eta_t);
            let (loads, _) = self.loads_from_fields(st, op, psi, &x, &x_t);
            st.add_modal_load(&[loads.force.x, loads.force.y, 0.0, loads.force.z, 0.0, loads.moment], st.weight, &mut f);
        }
        f
    }

    /// Section loads (blade frame, per unit span) at a station and the kinematic input used,
    /// the airload correction included.
    pub(crate) fn station_loads(&self, st: &Station, op: &Operating, psi: f64, q: &[f64], q_t: &[f64]) -> (crate::aero::SectionLoads, SectionInput) {
        self.loads_from_fields(st, op, psi, &st.values(q), &st.values(q_t))
    }

    /// Section loads and kinematic input at a station from its fields `x` and their rates `x_t`.
    pub(crate) fn loads_from_fields(&self, st: &Station, op: &Operating, psi: f64, x: &[f64; KINETIC_FIELDS], x_t: &[f64; KINETIC_FIELDS]) -> (crate::aero::SectionLoads, SectionInput) {
        let field = |v: &[f64; KINETIC_FIELDS], row: usize| v[row];
        let (omega, radius) = (self.beam.omega, self.beam.radius);
        let tip_speed = omega * radius;
        let r = st.radius / radius;
        let (sin_p, cos_p) = psi.sin_cos();
        let slope = field(x, 4) + self.beam.precone;
        let (pitch, pitch_psi, pitch_psipsi) = op.controls.at(psi);
        let twist = self.beam.pretwist * (r - 0.75);
        // The air's radial velocity past the section: the free stream's, and the section's own
        // (the lagged section sweeps radially through the air at -Omega v, plus u_t).
        let radial = op.mu * tip_speed * cos_p + omega * field(x, 1) - field(x_t, 0);
        let input = SectionInput {
            ut: omega * (st.radius + field(x, 0)) + op.mu * tip_speed * sin_p + field(x, 2) * radial + field(x_t, 1),
            up: op.inflow.at(r, psi) * tip_speed + field(x_t, 3) + op.mu * tip_speed * cos_p * self.beam.precone + field(x, 4) * radial,
            ur: op.mu * tip_speed * cos_p,
            theta: pitch + twist + field(x, 5),
            theta_dot: omega * pitch_psi + field(x_t, 5),
            theta_ddot: omega * omega * pitch_psipsi,
            ut_dot: op.mu * tip_speed * omega * cos_p,
            up_dot: -op.mu * tip_speed * omega * sin_p * slope,
            r,
        };
        let mut loads = quasi_steady_loads(&self.aero, &input);
        if let Some(correction) = &self.airload_correction {
            correction.add_to(st.index, psi, &mut loads);
        }
        // The section force acts in the deflected section: its chordwise and normal parts lean
        // inboard with the lag and flap slopes (the same slopes that turn U_R into U_T and U_P).
        loads.force.x -= field(x, 2) * loads.force.y + field(x, 4) * loads.force.z;
        (loads, input)
    }

    /// Tip flap `w` (m, + up), lag `v` (m, + lead) and elastic twist `phi` (rad, + nose up)
    /// of a state.
    pub fn tip(&self, q: &[f64]) -> TipDeflections {
        let node = |dof| q[assembly::node_index(self.beam.elements(), dof)];
        TipDeflections { flap: node(element::node_dof::W), lag: node(element::node_dof::V), twist: node(element::node_dof::PHI) }
    }

    /// The section loads and the section kinematics at every aerodynamic station for a state
    /// with rates `q_t` at azimuth `psi`: (deformed radius `x + u` from the axis, quadrature
    /// weight, loads, input).
    pub fn section_loads(&self, op: &Operating, psi: f64, q: &[f64], q_t: &[f64]) -> Vec<(f64, f64, crate::aero::SectionLoads, SectionInput)> {
        self.stations
            .iter()
            .map(|st| {
                let (loads, input) = self.station_loads(st, op, psi, q, q_t);
                let u: f64 = (0..ELEMENT_DOFS).map(|i| st.fields[(0, i)] * q[assembly::global_index(st.element, i)]).sum();
                (st.radius + u, st.weight, loads, input)
            })
            .collect()
    }

    /// The periodic system of one blade in a flight condition, for [`super::fet`].
    pub fn problem<'a>(&'a self, op: &'a Operating) -> BladeProblem<'a> {
        BladeProblem { blade: self, op }
    }
}

/// `Phi^T G Phi` at the reference and its central-difference derivatives along each mode
/// (step 1e-4 of a unit-mass mode) and along the rigid pitch (1e-4 rad).
fn gyroscopic_expansion(beam: &BeamModel, q0: &[f64], basis: &Mat<f64>) -> Vec<Mat<f64>> {
    let modal = |beam: &BeamModel, q: &[f64]| basis.transpose() * assembly::assemble(beam, q).gyroscopic * basis;
    let mut out = vec![modal(beam, q0)];
    let h = 1e-4;
    for k in 0..basis.ncols() {
        let shifted = |sign: f64| (0..q0.len()).map(|i| q0[i] + sign * h * basis[(i, k)]).collect::<Vec<f64>>();
        out.push((modal(beam, &shifted(1.0)) - modal(beam, &shifted(-1.0))) * (0.5 / h));
    }
    let pitched = |sign: f64| {
        let mut b = beam.clone();
        b.collective += sign * h;
        modal(&b, q0)
    };
    out.push((pitched(1.0) - pitched(-1.0)) * (0.5 / h));
    out
}

/// Element quadrature stations outboard of the hub, with their fields on the modes `basis`
/// about the reference state `q0`.
fn stations(beam: &BeamModel, q0: &[f64], basis: &Mat<f64>) -> Vec<Station> {
    let l = beam.element_length();
    (0..beam.elements())
        .flat_map(|e| {
            GAUSS_4.iter().enumerate().map(move |(k, &(xi, w))| {
                let fields = element::kinetic_fields(xi * l, l);
                let modal = Mat::from_fn(KINETIC_FIELDS, basis.ncols(), |r, m| (0..ELEMENT_DOFS).map(|i| fields[(r, i)] * basis[(assembly::global_index(e, i), m)]).sum());
                let radius = beam.hub_length + (e as f64 + xi) * l;
                let mut st = Station { index: e * GAUSS_4.len() + k, element: e, radius, weight: w * l, fields, modal, reference: [0.0; KINETIC_FIELDS] };
                st.reference = st.values(q0);
                st
            })
        })
        .collect()
}

/// One blade's periodic equations in a flight condition.
pub struct BladeProblem<'a> {
    blade: &'a ModalBlade,
    op: &'a Operating,
}

impl BladeProblem<'_> {
    /// The modal aerodynamic forces over Omega^2.
    fn aero_modal(&self, psi: f64, eta: &[f64], eta_psi: &[f64]) -> Vec<f64> {
        let omega = self.blade.beam.omega;
        let eta_t: Vec<f64> = eta_psi.iter().map(|v| omega * v).collect();
        self.blade.modal_aero_forces(self.op, psi, eta, &eta_t).iter().map(|f| f / (omega * omega)).collect()
    }
}

impl SecondOrderSystem for BladeProblem<'_> {
    fn dofs(&self) -> usize {
        self.blade.mode_count()
    }

    fn mass(&self) -> &Mat<f64> {
        &self.blade.modal_mass
    }

    fn force(&self, psi: f64, eta: &[f64], eta_psi: &[f64], out: &mut [f64]) {
        let structural = self.blade.structural_forces(&self.op.controls, psi, eta, eta_psi, None);
        let aero = self.aero_modal(psi, eta, eta_psi);
        let omega_sq = self.blade.beam.omega.powi(2);
        for k in 0..out.len() {
            out[k] = structural[k] / omega_sq - aero[k];
        }
    }

    /// Structural part from the modal residual's own Jacobian and the gyroscopic matrix; the
    /// aerodynamic part by central differences of the aerodynamic forces alone.
    fn force_jacobian(&self, psi: f64, eta: &[f64], eta_psi: &[f64], d_eta: &mut Mat<f64>, d_rate: &mut Mat<f64>) {
        let n = self.dofs();
        let mut k = Mat::<f64>::zeros(n, n);
        self.blade.structural_forces(&self.op.controls, psi, eta, eta_psi, Some(&mut k));
        let omega = self.blade.beam.omega;
        let g = self.blade.gyroscopic_at(eta, self.op.controls.at(psi).0);
        for i in 0..n {
            for j in 0..n {
                // d(G(eta) eta')/d eta_j = G eta' + (dG/d eta_j) eta'.
                let dg: f64 = (0..n).map(|l| self.blade.modal_gyroscopic[j + 1][(i, l)] * eta_psi[l]).sum();
                d_eta[(i, j)] = k[(i, j)] / (omega * omega) + dg / omega;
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
