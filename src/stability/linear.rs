//! The blade equations linearized about a trimmed periodic response, in the normal modes
//! recomputed about the time-averaged deflected position (Smith & Chopra 1993, "Aeroelastic
//! Stability"; Johnson, *Rotorcraft Aeromechanics*, 2013, Sec. 15.5).
//!
//! The finite element blade `M q_tt + G(q) q_t + R(q; theta(psi)) = Q(q, q_t, lambda; psi)`
//! (`rotor::blade`) is perturbed about the periodic solution `q(psi)` along the modes `Psi`
//! of the tangent stiffness at the mean deflection `q_bar = q0 + Phi eta_bar` (pitch
//! `theta_75`): `dq = Psi xi`. Projected on `Psi` and divided by `Omega^2` (`' = d/dpsi`):
//!
//! `M_xi xi'' + C(psi) xi' + K(psi) xi = B_u(psi) d lambda_u + B_r(psi) d lambda_r`, with
//! `K = Psi^T [K_T(q, theta) + (dG/d xi) q_t - dQ/dq Psi] / Omega^2`,
//! `C = Psi^T [G(q) - dQ/dq_t] Psi / Omega`,
//!
//! where `K_T` and `G` are the assembled tangent stiffness and velocity matrix (gyroscopic plus
//! root lag damper, [`assembly::System::velocity`]) at the state of each azimuth (exact),
//! `dG/d xi` (of the gyroscopic part: the damper's is constant) is taken once about `q_bar` by
//! central differences, and the aerodynamic derivatives (quasi-steady strip theory, as the
//! paper's stability analysis) by central differences of the section loads. `d lambda_u` is a
//! uniform and `d lambda_r = r eps` a radially linear perturbation of the inflow ratio (the
//! shapes of the Pitt-Peters states).
//! The blade's aerodynamic contribution to the hub thrust and to the hub roll and pitch moments
//! (frame H, [`crate::rotor::hub::blade_contribution`] of the aerodynamic root loads, moments
//! taken about the deformed blade as in the force summation) is linearized the same way, for the
//! inflow forcing.
//!
//! The coefficient matrices are sampled at `samples` equally spaced azimuths and represented
//! by their trigonometric interpolant, so that any azimuth the Floquet integration asks for
//! costs a short Fourier sum instead of an assembly.

use faer::Mat;

use super::floquet::StabilityError;
use crate::beam::assembly;
use crate::beam::element::KINETIC_FIELDS;
use crate::beam::{BeamModel, ModeSet, modes};
use crate::inflow::DreesInflow;
use crate::response::fet::PeriodicResponse;
use crate::rotor::blade::{InflowField, KineticFields, ModalBlade, Operating};
use crate::rotor::equations::{ModalState, StationState};
use crate::rotor::hub::blade_contribution;

/// Central-difference step of the modal coordinates and rates (unit modal mass) and of the
/// inflow ratio in the aerodynamic derivatives.
const STEP: f64 = 1e-6;
/// Central-difference step of the modal coordinates in the gyroscopic derivatives (as
/// `rotor::blade` takes it).
const GYROSCOPIC_STEP: f64 = 1e-4;

/// The linearized blade matrices at one azimuth (per rev units, divided by `Omega^2`).
#[derive(Clone, Debug)]
pub struct BladeMatrices {
    /// `K(psi)`, modes by modes.
    pub stiffness: Mat<f64>,
    /// `C(psi)`, modes by modes.
    pub damping: Mat<f64>,
    /// `[B_u, B_r]`: generalized force over `Omega^2` per unit uniform and per unit radially
    /// linear inflow ratio perturbation, modes by 2.
    pub inflow: Mat<f64>,
    /// Rows `[F_z, M_x / R, -M_y / R]` (N): derivatives of the blade's aerodynamic contribution
    /// to the hub thrust, roll moment and (negative) pitch moment over R (frame H, the blade at
    /// this azimuth), the generalized forces of the Pitt-Peters shapes, with respect to
    /// `[xi (modes), xi' (modes), lambda_u, lambda_r]`.
    pub loads: Mat<f64>,
}

/// A trigonometric interpolant of a vector-valued periodic function of psi (period 2 pi)
/// through equally spaced samples: exact for a trigonometric polynomial of degree below half
/// the number of samples.
#[derive(Clone, Debug)]
pub(crate) struct Trigonometric {
    /// `coefficients[h] = (a_h, b_h)`, `f = sum_h a_h cos h psi + b_h sin h psi`.
    coefficients: Vec<(Vec<f64>, Vec<f64>)>,
}

impl Trigonometric {
    /// From samples `values[k] = f(2 pi k / S)`.
    pub(crate) fn new(values: &[Vec<f64>]) -> Self {
        let s = values.len();
        let len = values[0].len();
        let coefficients = (0..=s / 2)
            .map(|h| {
                let nyquist = 2 * h == s;
                let weight = if h == 0 || nyquist { 1.0 } else { 2.0 } / s as f64;
                let (mut a, mut b) = (vec![0.0; len], vec![0.0; len]);
                for (k, v) in values.iter().enumerate() {
                    let (sin, cos) = (std::f64::consts::TAU * (h * k) as f64 / s as f64).sin_cos();
                    for i in 0..len {
                        a[i] += weight * cos * v[i];
                        if !nyquist {
                            b[i] += weight * sin * v[i];
                        }
                    }
                }
                (a, b)
            })
            .collect();
        Self { coefficients }
    }

    /// The interpolant at `psi` into `out`.
    pub(crate) fn at(&self, psi: f64, out: &mut [f64]) {
        out.fill(0.0);
        for (h, (a, b)) in self.coefficients.iter().enumerate() {
            let (sin, cos) = (h as f64 * psi).sin_cos();
            for ((o, a), b) in out.iter_mut().zip(a).zip(b) {
                *o += a * cos + b * sin;
            }
        }
    }
}

/// One blade linearized along its periodic response.
#[derive(Clone, Debug)]
pub struct LinearizedBlade {
    /// Rotor speed (rad/s).
    pub omega: f64,
    /// Blade radius (m).
    pub radius: f64,
    /// Air density (kg/m^3).
    pub density: f64,
    /// The modes about the time-averaged deflected position (unit generalized mass).
    pub modes: ModeSet,
    /// `M_xi = Psi^T M Psi`.
    pub mass: Mat<f64>,
    /// The coefficient matrices' interpolant, flattened as [`BladeMatrices`] column-major.
    series: Trigonometric,
    /// Its number of samples per revolution.
    samples: usize,
}

impl LinearizedBlade {
    /// Linearizes `blade` in the flight condition `op` along `response`, with the matrices
    /// sampled at `samples` azimuths per revolution (at least 8).
    pub fn new(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse, samples: usize) -> Result<Self, StabilityError> {
        if samples < 8 {
            return Err(StabilityError::Input(format!("the blade linearization needs at least 8 azimuth samples per revolution (got {samples})")));
        }
        let count = blade.mode_count();
        let eta_bar: Vec<f64> = (0..count).map(|k| response.harmonic(k, 0).0).collect();
        let mut mean_beam = blade.beam.clone();
        mean_beam.collective = op.controls.theta_75;
        let q_bar = blade.state(&eta_bar);
        let modes = modes::normal_modes_about(&mean_beam, &q_bar, count).map_err(|e| StabilityError::Input(format!("modes about the mean deflection: {e}")))?;
        let basis = Mat::from_fn(q_bar.len(), modes.modes.len(), |i, j| modes.modes[j].shape[i]);
        let mass = basis.transpose() * &modes.mass * &basis;
        let sampler = Sampler::new(blade, op, &mean_beam, &q_bar, basis);
        let values: Vec<Vec<f64>> = (0..samples).map(|k| sampler.flattened(response, std::f64::consts::TAU * k as f64 / samples as f64)).collect();
        Ok(Self { omega: blade.beam.omega, radius: blade.beam.radius, density: blade.aero().air_density, modes, mass, series: Trigonometric::new(&values), samples })
    }

    /// Number of modes.
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// Azimuth samples per revolution of the coefficient matrices.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The coefficient matrices at azimuth `psi` (rad).
    pub fn at(&self, psi: f64) -> BladeMatrices {
        let n = self.dofs();
        let mut flat = vec![0.0; flat_len(n)];
        self.series.at(psi, &mut flat);
        unflatten(n, &flat)
    }
}

/// Rows of [`BladeMatrices::loads`].
const LOAD_ROWS: usize = 3;

fn flat_len(n: usize) -> usize {
    2 * n * n + 2 * n + LOAD_ROWS * (2 * n + 2)
}

fn unflatten(n: usize, flat: &[f64]) -> BladeMatrices {
    let mut offset = 0;
    let mut take = |rows: usize, cols: usize| {
        let m = Mat::from_fn(rows, cols, |i, j| flat[offset + j * rows + i]);
        offset += rows * cols;
        m
    };
    BladeMatrices { stiffness: take(n, n), damping: take(n, n), inflow: take(n, 2), loads: take(LOAD_ROWS, 2 * n + 2) }
}

/// What the linearization at one azimuth needs.
struct Sampler<'a> {
    blade: &'a ModalBlade,
    op: &'a Operating,
    basis: Mat<f64>,
    /// `dG/d xi_j` about the mean deflection (all global DOFs), one per mode.
    gyroscopic_derivatives: Vec<Mat<f64>>,
    /// Per aerodynamic station, the six kinetic fields of each mode (fields by modes).
    station_modes: Vec<Mat<f64>>,
}

impl<'a> Sampler<'a> {
    fn new(blade: &'a ModalBlade, op: &'a Operating, mean_beam: &BeamModel, q_bar: &[f64], basis: Mat<f64>) -> Self {
        let n = basis.ncols();
        let gyroscopic_derivatives = (0..n)
            .map(|j| {
                let shifted = |sign: f64| (0..q_bar.len()).map(|i| q_bar[i] + sign * GYROSCOPIC_STEP * basis[(i, j)]).collect::<Vec<f64>>();
                (assembly::assemble(mean_beam, &shifted(1.0)).gyroscopic - assembly::assemble(mean_beam, &shifted(-1.0)).gyroscopic) * (0.5 / GYROSCOPIC_STEP)
            })
            .collect();
        let station_modes = blade.stations().iter().map(|st| st.fields_of(&basis)).collect();
        Self { blade, op, basis, gyroscopic_derivatives, station_modes }
    }

    /// `[Psi^T Q / Omega^2 (modes), F_z, M_x / R, -M_y / R]` for station kinematics `states`
    /// and an inflow: the generalized aerodynamic forces (quasi-steady, as the paper's stability
    /// analysis) and the blade's aerodynamic hub contribution.
    fn aero(&self, op: &Operating, psi: f64, states: &[StationState]) -> Vec<f64> {
        let n = self.basis.ncols();
        let omega_sq = self.blade.beam.omega.powi(2);
        let radius = self.blade.beam.radius;
        let airloads = self.blade.airloads(op, psi, states, &mut |_, _, _| None);
        let mut out = vec![0.0; n + LOAD_ROWS];
        for ((st, fields), air) in self.blade.stations().iter().zip(&self.station_modes).zip(&airloads) {
            let p = KineticFields::load(&air.loads.force, air.loads.moment).to_array();
            for j in 0..n {
                out[j] += st.weight() * (0..KINETIC_FIELDS).map(|r| fields[(r, j)] * p[r]).sum::<f64>() / omega_sq;
            }
        }
        let (_, root) = self.blade.root_loads_without_accelerations(op, psi, states, &airloads);
        let hub = blade_contribution(&root, psi, self.blade.beam.precone, self.blade.beam.hub_length);
        out[n..].copy_from_slice(&[hub.force.z, hub.moment.x / radius, -hub.moment.y / radius]);
        out
    }

    /// The station kinematics `states` moved by `scale` along mode `j` of the basis, in the
    /// displacements (`rates = false`) or the rates.
    fn along(&self, states: &[StationState], j: usize, scale: f64, rates: bool) -> Vec<StationState> {
        states
            .iter()
            .zip(&self.station_modes)
            .map(|(s, fields)| {
                let shift = |x: &KineticFields| KineticFields::from_array(std::array::from_fn(|r| x.to_array()[r] + scale * fields[(r, j)]));
                if rates { StationState { x_t: shift(&s.x_t), ..*s } } else { StationState { x: shift(&s.x), ..*s } }
            })
            .collect()
    }

    /// The matrices of [`BladeMatrices`] at `psi`, flattened column-major.
    fn flattened(&self, response: &PeriodicResponse, psi: f64) -> Vec<f64> {
        let n = self.basis.ncols();
        let omega = self.blade.beam.omega;
        let (eta, eta_psi) = response.at(psi);
        let q = self.blade.state(&eta);
        let mut q_t = vec![0.0; q.len()];
        self.blade.add_modal(&mut q_t, &eta_psi, omega);
        let eta_t: Vec<f64> = eta_psi.iter().map(|v| omega * v).collect();
        let mut beam = self.blade.beam.clone();
        beam.collective = self.op.controls.at(psi).0;
        let system = assembly::assemble(&beam, &q);
        let q_t_col = Mat::from_fn(q.len(), 1, |i, _| q_t[i]);
        let mut k = self.basis.transpose() * &system.stiffness * &self.basis * (1.0 / (omega * omega));
        for (j, dg) in self.gyroscopic_derivatives.iter().enumerate() {
            let column = self.basis.transpose() * (dg * &q_t_col);
            for i in 0..n {
                k[(i, j)] += column[(i, 0)] / (omega * omega);
            }
        }
        let mut c = self.basis.transpose() * system.velocity() * &self.basis * (1.0 / omega);
        let mut loads = Mat::<f64>::zeros(LOAD_ROWS, 2 * n + 2);
        let mut inflow = Mat::<f64>::zeros(n, 2);
        // Central differences: columns of -dQ/dxi into K, -dQ/dxi' into C, the loads' rows.
        let mut record = |column: usize, plus: &[f64], minus: &[f64], h: f64| {
            let d: Vec<f64> = plus.iter().zip(minus).map(|(p, m)| (p - m) / (2.0 * h)).collect();
            for i in 0..n {
                match column {
                    j if j < n => k[(i, j)] -= d[i],
                    j if j < 2 * n => c[(i, j - n)] -= d[i],
                    j => inflow[(i, j - 2 * n)] = d[i],
                }
            }
            for r in 0..LOAD_ROWS {
                loads[(r, column)] = d[n + r];
            }
        };
        let states = self.blade.station_states(&ModalState { eta: &eta, eta_t: &eta_t });
        for j in 0..n {
            let (plus, minus) = (self.aero(self.op, psi, &self.along(&states, j, STEP, false)), self.aero(self.op, psi, &self.along(&states, j, -STEP, false)));
            record(j, &plus, &minus, STEP);
            let (plus, minus) = (self.aero(self.op, psi, &self.along(&states, j, STEP * omega, true)), self.aero(self.op, psi, &self.along(&states, j, -STEP * omega, true)));
            record(n + j, &plus, &minus, STEP);
        }
        let base = normalized_drees(&self.op.inflow);
        let (sin, cos) = psi.sin_cos();
        let perturbed = |uniform: f64, linear: f64| Operating {
            inflow: InflowField::Drees(DreesInflow { free: base.free + uniform, kx: base.kx + linear * cos, ky: base.ky + linear * sin, ..base }),
            ..*self.op
        };
        for (column, (u, l)) in [(2 * n, (STEP, 0.0)), (2 * n + 1, (0.0, STEP))] {
            let (plus, minus) = (self.aero(&perturbed(u, l), psi, &states), self.aero(&perturbed(-u, -l), psi, &states));
            record(column, &plus, &minus, STEP);
        }
        let mut flat = Vec::with_capacity(flat_len(n));
        for m in [&k, &c, &inflow, &loads] {
            for j in 0..m.ncols() {
                flat.extend((0..m.nrows()).map(|i| m[(i, j)]));
            }
        }
        flat
    }
}

/// The same inflow field written as Drees' form with unit induced part, so that a uniform
/// perturbation is a change of `free` and a radially linear one `r eps` a change of
/// `(kx, ky)` by `eps (cos psi, sin psi)`.
fn normalized_drees(field: &InflowField) -> DreesInflow {
    match *field {
        InflowField::Uniform(lambda) => DreesInflow { free: lambda - 1.0, induced: 1.0, kx: 0.0, ky: 0.0 },
        InflowField::Drees(d) => DreesInflow { free: d.free + d.induced - 1.0, induced: 1.0, kx: d.induced * d.kx, ky: d.induced * d.ky },
    }
}
