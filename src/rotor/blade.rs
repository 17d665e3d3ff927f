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
//! solved by [`crate::response::fet`]. `R` is the static residual of the beam energy, `d(U - T)/dq`,
//! evaluated with the pitch of the moment, `theta(psi) = theta_75 + theta_tw (r - 0.75) +
//! theta_1c cos psi + theta_1s sin psi`, so that cyclic pitch enters the structure as the paper's
//! rigid pitch theta_0 does. `M` is the mass matrix of the reference equilibrium; the velocity
//! matrix `G` (the gyroscopic matrix plus the root lag damper's, [`assembly::System::velocity`])
//! is kept to first order in the state about it,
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
use faer::linalg::solvers::Solve;
use nalgebra::SMatrix;

use super::modal_residual::ModalResidual;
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
    /// Advance ratio: the in-plane free stream's speed over Omega R.
    pub mu: f64,
    /// The azimuth the in-plane free stream blows toward (rad): 0 toward +x_H (aft), as in
    /// forward flight; pi/2 toward +y_H (starboard), as in flight to port.
    pub wind_azimuth: f64,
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

/// The six kinetic-energy fields of a section (the rows of
/// [`crate::beam::element::kinetic_fields`]), or their time rates or accelerations; as a
/// distributed load, the load conjugate to each (force per unit span along x, y, z and the
/// torsion moment per unit span; the slopes carry no load).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KineticFields {
    /// Axial elastic deflection `u_e` (m).
    pub axial: f64,
    /// Lag deflection `v = v_b + v_s` (m, + lead).
    pub lag: f64,
    /// Lag bending slope `v_b'`.
    pub lag_slope: f64,
    /// Flap deflection `w = w_b + w_s` (m, + up).
    pub flap: f64,
    /// Flap bending slope `w_b'`.
    pub flap_slope: f64,
    /// Elastic twist `phi` (rad, + nose up).
    pub twist: f64,
}

impl KineticFields {
    /// From the values in the row order of [`crate::beam::element::kinetic_fields`].
    pub fn from_array([axial, lag, lag_slope, flap, flap_slope, twist]: [f64; KINETIC_FIELDS]) -> Self {
        Self { axial, lag, lag_slope, flap, flap_slope, twist }
    }

    /// The values in the row order of [`crate::beam::element::kinetic_fields`].
    pub fn to_array(&self) -> [f64; KINETIC_FIELDS] {
        [self.axial, self.lag, self.lag_slope, self.flap, self.flap_slope, self.twist]
    }

    /// The distributed load of a section force `force` (N/m, blade frame) and torsion moment
    /// `moment` (N m/m).
    pub fn load(force: &nalgebra::Vector3<f64>, moment: f64) -> Self {
        Self { axial: force.x, lag: force.y, lag_slope: 0.0, flap: force.z, flap_slope: 0.0, twist: moment }
    }
}

/// An aerodynamic station: one element quadrature point.
#[derive(Clone, Debug)]
pub struct Station {
    /// Position in [`ModalBlade`]'s station list.
    index: usize,
    element: usize,
    /// Distance from the rotation axis (m).
    radius: f64,
    /// Quadrature weight (m).
    weight: f64,
    /// The kinetic fields as functions of the element's 19 DOFs.
    fields: SMatrix<f64, KINETIC_FIELDS, ELEMENT_DOFS>,
    /// The same fields as functions of the modal coordinates (fields by modes), `fields`
    /// times the mode shapes' rows of the element.
    modal: Mat<f64>,
    /// The fields at the reference equilibrium.
    reference: KineticFields,
    /// The aerodynamic section here.
    aero: SectionParameters,
}

impl Station {
    /// Position in the blade's station list, root to tip.
    pub fn index(&self) -> usize {
        self.index
    }

    /// The beam element the station lies in.
    pub fn element(&self) -> usize {
        self.element
    }

    /// The station's cross-section: its element's at its Gauss point.
    pub fn section<'a>(&self, beam: &'a BeamModel) -> &'a crate::section::Section {
        beam.section(self.element, self.index % GAUSS_4.len())
    }

    /// Distance from the rotation axis (m).
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The aerodynamic section here: chord, airfoil, reference-axis offset, air and options.
    pub fn aero(&self) -> &SectionParameters {
        &self.aero
    }

    /// Quadrature weight (m).
    pub fn weight(&self) -> f64 {
        self.weight
    }

    /// The fields at the reference equilibrium.
    pub fn reference(&self) -> &KineticFields {
        &self.reference
    }

    /// The fields of a state on all global DOFs.
    pub fn values(&self, q: &[f64]) -> KineticFields {
        KineticFields::from_array(std::array::from_fn(|r| (0..ELEMENT_DOFS).map(|i| self.fields[(r, i)] * q[assembly::global_index(self.element, i)]).sum()))
    }

    /// The fields of a state whose fields are `offset` plus those of `Phi eta`.
    pub fn modal_values(&self, offset: &KineticFields, eta: &[f64]) -> KineticFields {
        let mut out = offset.to_array();
        for (k, e) in eta.iter().enumerate() {
            for (o, m) in out.iter_mut().zip(self.modal.col_as_slice(k)) {
                *o += m * e;
            }
        }
        KineticFields::from_array(out)
    }

    /// The fields of the columns of `basis` (global DOFs by modes): fields by modes.
    pub fn fields_of(&self, basis: &Mat<f64>) -> Mat<f64> {
        Mat::from_fn(KINETIC_FIELDS, basis.ncols(), |r, j| (0..ELEMENT_DOFS).map(|i| self.fields[(r, i)] * basis[(assembly::global_index(self.element, i), j)]).sum())
    }

    /// Adds `scale` times the modal projection `modal^T p` of the distributed load `p` to the
    /// modal forces `out`.
    pub fn add_modal_load(&self, p: &KineticFields, scale: f64, out: &mut [f64]) {
        let p = p.to_array();
        for (k, fk) in out.iter_mut().enumerate() {
            *fk += scale * self.modal.col_as_slice(k).iter().zip(&p).map(|(m, p)| m * p).sum::<f64>();
        }
    }
}

/// The parts of a blade's modal structure that scale with the rotor speed.
#[derive(Clone, Debug)]
pub struct SpeedParts {
    /// The part of the modal residual proportional to `Omega^2` (the residual at the rotor
    /// speed less that at rest, on the same modes).
    centrifugal: ModalResidual,
    /// The part of the modal velocity matrix proportional to `Omega` (the Coriolis matrix and
    /// its derivatives: the velocity matrix less the root lag damper's).
    coriolis: Vec<Mat<f64>>,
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
    /// Its inverse.
    mass_inverse: Mat<f64>,
    /// The parts of the structure that scale with the speed, made at first use
    /// ([`Self::speed_parts`]).
    speed_parts: std::sync::OnceLock<SpeedParts>,
    /// `Phi^T G Phi` (the velocity matrix) at the reference state, then its derivatives along
    /// each mode and along the rigid pitch (the last).
    modal_velocity: Vec<Mat<f64>>,
    /// The modal structural residual as a polynomial (see [`super::modal_residual`]).
    residual: ModalResidual,
    /// The aerodynamic section at 0.75 R: the air, the strip-theory options and the chord that
    /// scale the blade's loads (each station has its own section, [`Station::aero`]).
    aero: SectionParameters,
    stations: Vec<Station>,
    /// A periodic correction added to the quasi-steady section loads of every station (the
    /// "delta airloads" of an unsteady model, [`super::unsteady`]); none by default.
    pub airload_correction: Option<std::sync::Arc<super::unsteady::AirloadCorrection>>,
}

impl ModalBlade {
    /// The blade `beam` (its `collective` is the reference pitch and its `omega` the rotor
    /// speed) reduced to `count` normal modes about its static equilibrium, with the
    /// aerodynamic section `aero(x)` at each station's radius `x` (m).
    pub fn new(beam: BeamModel, count: usize, aero: impl Fn(f64) -> SectionParameters) -> Result<Self, BeamError> {
        let equilibrium = statics::solve_equilibrium(&beam, None)?.q;
        let modes = modes::normal_modes_about(&beam, &equilibrium, count)?;
        let n = equilibrium.len();
        let basis = Mat::from_fn(n, modes.modes.len(), |i, j| modes.modes[j].shape[i]);
        let modal_mass = basis.transpose() * &modes.mass * &basis;
        let modal_velocity = velocity_expansion(&beam, &equilibrium, &basis);
        let residual = ModalResidual::new(&beam, &equilibrium, &basis);
        let stations = stations(&beam, &equilibrium, &basis, &aero);
        let aero = aero(0.75 * beam.radius);
        let count = basis.ncols();
        let mass_inverse = modal_mass.partial_piv_lu().solve(Mat::<f64>::identity(count, count));
        let speed_parts = std::sync::OnceLock::new();
        Ok(Self { beam, equilibrium, modes, basis, modal_mass, mass_inverse, speed_parts, modal_velocity, residual, aero, stations, airload_correction: None })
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
    pub fn add_modal(&self, q: &mut [f64], eta: &[f64], scale: f64) {
        for (j, e) in eta.iter().enumerate() {
            for (i, qi) in q.iter_mut().enumerate() {
                *qi += scale * self.basis[(i, j)] * e;
            }
        }
    }

    /// `Phi^T v`.
    pub fn project(&self, v: &[f64]) -> Vec<f64> {
        (0..self.mode_count()).map(|j| (0..v.len()).map(|i| self.basis[(i, j)] * v[i]).sum()).collect()
    }

    /// `Phi^T M Phi` at the reference state.
    pub fn modal_mass(&self) -> &Mat<f64> {
        &self.modal_mass
    }

    /// `(Phi^T M Phi)^-1`.
    pub fn modal_mass_inverse(&self) -> &Mat<f64> {
        &self.mass_inverse
    }

    /// The blade's moment of inertia about the shaft, `int m r^2 dx` over the stations (kg
    /// m^2), with the sections' mass on the blade axis.
    pub fn polar_inertia(&self) -> f64 {
        self.stations.iter().map(|st| st.weight * st.section(&self.beam).inertia.mass_per_length * st.radius * st.radius).sum()
    }

    /// The aerodynamic section at 0.75 R: the air, the strip-theory options and the reference
    /// chord (each station's own section is [`Station::aero`]).
    pub fn aero(&self) -> &SectionParameters {
        &self.aero
    }

    /// The aerodynamic stations, root to tip.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// The modal velocity matrix at modal state `eta` and rigid pitch `pitch`.
    fn velocity_at(&self, eta: &[f64], pitch: f64) -> Mat<f64> {
        let mut g = self.modal_velocity[0].clone();
        for (k, e) in eta.iter().enumerate() {
            g += &self.modal_velocity[k + 1] * *e;
        }
        g + &self.modal_velocity[eta.len() + 1] * (pitch - self.beam.collective)
    }

    /// The modal structural forces `Phi^T R(q; pitch) + Omega Phi^T G Phi eta'` at rigid pitch
    /// `pitch` (rad) and rates per rev `eta_psi`, written into `out`, and, if given, the Jacobian
    /// of `Phi^T R` (the modal tangent stiffness).
    pub fn structural_forces_into(&self, pitch: f64, eta: &[f64], eta_psi: &[f64], out: &mut [f64], stiffness: Option<&mut Mat<f64>>) {
        self.residual.evaluate(eta, pitch, out, stiffness);
        let omega = self.beam.omega;
        let weights = std::iter::once(1.0).chain(eta.iter().copied()).chain(std::iter::once(pitch - self.beam.collective));
        for (g, w) in self.modal_velocity.iter().zip(weights) {
            for (i, r) in out.iter_mut().enumerate() {
                *r += omega * w * (0..eta_psi.len()).map(|j| g[(i, j)] * eta_psi[j]).sum::<f64>();
            }
        }
    }

    /// Adds to the modal structural forces of the reference speed ([`Self::structural_forces_into`])
    /// what a blade turning at `spin` (rad/s) in space adds: the centrifugal part scaled by
    /// `(spin / Omega)^2 - 1` and the Coriolis part by `spin / Omega - 1`, at modal state `eta`
    /// with time rates `eta_t` (1/s). The beam's energy is exactly quadratic in the speed, so
    /// the sum is the residual of the blade at `spin` on the reference modes.
    pub fn add_spin_change(&self, spin: f64, pitch: f64, eta: &[f64], eta_t: &[f64], out: &mut [f64]) {
        let ratio = spin / self.beam.omega;
        if ratio == 1.0 {
            return;
        }
        let parts = self.speed_parts();
        parts.centrifugal.add_scaled(eta, pitch, ratio * ratio - 1.0, out);
        let weights = std::iter::once(1.0).chain(eta.iter().copied()).chain(std::iter::once(pitch - self.beam.collective));
        for (g, w) in parts.coriolis.iter().zip(weights) {
            for (i, r) in out.iter_mut().enumerate() {
                *r += (ratio - 1.0) * w * (0..eta_t.len()).map(|j| g[(i, j)] * eta_t[j]).sum::<f64>();
            }
        }
    }

    /// The parts of the modal structure proportional to the speed's square and to the speed,
    /// made on first use (as many assemblies as the blade's own expansion; a march makes them
    /// at its start, a trim at the reference speed never).
    pub fn speed_parts(&self) -> &SpeedParts {
        self.speed_parts.get_or_init(|| {
            let mut at_rest = self.beam.clone();
            at_rest.omega = 0.0;
            let centrifugal = self.residual.minus(&ModalResidual::new(&at_rest, &self.equilibrium, &self.basis));
            let coriolis = self.modal_velocity.iter().zip(velocity_expansion(&at_rest, &self.equilibrium, &self.basis)).map(|(g, damper)| g - damper).collect();
            SpeedParts { centrifugal, coriolis }
        })
    }

    /// The Jacobians of the modal structural forces at rigid pitch `pitch`: the modal tangent
    /// stiffness `d(Phi^T R)/d eta`, the derivative of the velocity forces along the modes with
    /// columns `(dG/d eta_j) eta'`, and the velocity matrix `G` (each without the factor Omega
    /// of the forces).
    pub fn structural_jacobians(&self, pitch: f64, eta: &[f64], eta_psi: &[f64]) -> (Mat<f64>, Mat<f64>, Mat<f64>) {
        let n = eta.len();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut scratch = vec![0.0; n];
        self.structural_forces_into(pitch, eta, eta_psi, &mut scratch, Some(&mut k));
        let dg = Mat::from_fn(n, n, |i, j| (0..n).map(|l| self.modal_velocity[j + 1][(i, l)] * eta_psi[l]).sum());
        (k, dg, self.velocity_at(eta, pitch))
    }

    /// The section loads and the section kinematics at every aerodynamic station for a state
    /// `q` with rates `q_t` (all global DOFs) at azimuth `psi`, the blade's periodic airload
    /// correction included: (deformed radius `x + u` from the axis, quadrature weight, loads,
    /// input).
    pub fn section_loads(&self, op: &Operating, psi: f64, q: &[f64], q_t: &[f64]) -> Vec<(f64, f64, crate::aero::SectionLoads, SectionInput)> {
        let states = self.station_states_of(q, q_t);
        let airloads = self.airloads(op, psi, &states, &mut self.periodic_correction(psi));
        self.stations.iter().zip(&states).zip(airloads).map(|((st, s), air)| (st.radius + s.x.axial, st.weight, air.loads, air.input)).collect()
    }

    /// Tip flap `w` (m, + up), lag `v` (m, + lead) and elastic twist `phi` (rad, + nose up)
    /// of a state.
    pub fn tip(&self, q: &[f64]) -> TipDeflections {
        let node = |dof| q[assembly::node_index(self.beam.elements(), dof)];
        TipDeflections { flap: node(element::node_dof::W), lag: node(element::node_dof::V), twist: node(element::node_dof::PHI) }
    }
}

/// `Phi^T G Phi` (the velocity matrix) at the reference and its central-difference derivatives
/// along each mode (step 1e-4 of a unit-mass mode) and along the rigid pitch (1e-4 rad).
fn velocity_expansion(beam: &BeamModel, q0: &[f64], basis: &Mat<f64>) -> Vec<Mat<f64>> {
    let modal = |beam: &BeamModel, q: &[f64]| basis.transpose() * assembly::assemble(beam, q).velocity() * basis;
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
/// about the reference state `q0` and their aerodynamic sections `aero(x)`.
fn stations(beam: &BeamModel, q0: &[f64], basis: &Mat<f64>, aero: &impl Fn(f64) -> SectionParameters) -> Vec<Station> {
    let l = beam.element_length();
    (0..beam.elements())
        .flat_map(|e| {
            GAUSS_4.iter().enumerate().map(move |(k, &(xi, w))| {
                let fields = element::kinetic_fields(xi * l, l);
                let radius = beam.hub_length + (e as f64 + xi) * l;
                let mut st = Station {
                    index: e * GAUSS_4.len() + k,
                    element: e,
                    radius,
                    weight: w * l,
                    fields,
                    modal: Mat::zeros(0, 0),
                    reference: KineticFields::default(),
                    aero: aero(radius),
                };
                st.modal = st.fields_of(basis);
                st.reference = st.values(q0);
                st
            })
        })
        .collect()
}
