//! Blade loads by force summation (Smith & Chopra 1993, "Coupled Trim Solution": blade
//! aerodynamic and inertia forces integrated over the blade) and the hub loads of a rotor of
//! identical blades from a periodic response.
//!
//! At each aerodynamic station the distributed load is the aerodynamic force plus the inertia
//! force `-m a` of the section, with the acceleration in the rotating frame
//! `a = (u_tt - 2 Omega v_t - Omega^2 (x + u), v_tt + 2 Omega u_t - Omega^2 v, w_tt)` (no
//! precone; section centre of mass on the reference axis), and the distributed torsion moment
//! is the aerodynamic moment plus `-m km^2 theta_tt - m Omega^2 (km2^2 - km1^2) sin theta cos theta`
//! (the propeller moment). The root force is their integral over the blade and the root moment
//! their moment about the elastic root in the deformed position, so that the centrifugal force
//! acting on the deflected blade relieves the bending moments. Rotary inertia of the sections in
//! flap and lag is neglected.

use nalgebra::Vector3;

use super::blade::{ModalBlade, Operating, Station};
use super::fet::{PeriodicResponse, SecondOrderSystem};
use crate::aero::SectionLoads;
use crate::beam::element::KINETIC_FIELDS;
use crate::loads::hub::{self, BladeRootLoads, HubLoads};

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
    /// summation.
    pub fn root_loads(&self, op: &Operating, state: &BladeState, psi: f64) -> BladeRootLoads {
        self.root_loads_from_fields(op, psi, |st| [st.values(&state.q), st.values(&state.q_t), st.values(&state.q_tt)]).0
    }

    /// Root loads by force summation from the fields `[u_e, v, v_b', w, w_b', phi]` of the
    /// displacements, rates and accelerations at each station: (all loads, the aerodynamic part).
    fn root_loads_from_fields(&self, op: &Operating, psi: f64, fields: impl Fn(&Station) -> [[f64; KINETIC_FIELDS]; 3]) -> (BladeRootLoads, BladeRootLoads) {
        let (pitch, _, pitch_psipsi) = op.controls.at(psi);
        let (mut total, mut aerodynamic) = (BladeRootLoads::default(), BladeRootLoads::default());
        for st in &self.stations {
            let [x_q, x_t, x_tt] = fields(st);
            let (aero, _) = self.loads_from_fields(st, op, psi, &x_q, &x_t);
            let (rest, aero_part) = self.station_root_loads(st, (pitch, pitch_psipsi), &aero, &x_q, &x_t);
            let accelerated = self.station_acceleration_root_loads(st, &x_q, &x_tt);
            total.force += rest.force + accelerated.force;
            total.moment += rest.moment + accelerated.moment;
            aerodynamic.force += aero_part.force;
            aerodynamic.moment += aero_part.moment;
        }
        (total, aerodynamic)
    }

    /// One station's share of the root loads (weighted, about the elastic root) with the
    /// section loads `aero` at fields `x_q` and rates `x_t`, but for the inertia of the elastic
    /// accelerations ([`Self::station_acceleration_root_loads`]): (loads, the aerodynamic part).
    /// `pitch` and `pitch_psipsi` are the rigid pitch and its second azimuth derivative
    /// ([`super::blade::PitchControls::at`]).
    pub(crate) fn station_root_loads(&self, st: &Station, (pitch, pitch_psipsi): (f64, f64), aero: &SectionLoads, x_q: &[f64; KINETIC_FIELDS], x_t: &[f64; KINETIC_FIELDS]) -> (BladeRootLoads, BladeRootLoads) {
        let omega = self.beam.omega;
        let (u, v, phi) = (x_q[0], x_q[1], x_q[5]);
        let (u_t, v_t) = (x_t[0], x_t[1]);
        let section = &self.beam.sections[st.element];
        let m = section.inertia.mass_per_length;
        let x = st.radius + u;
        let a = Vector3::new(-2.0 * omega * v_t - omega * omega * x, 2.0 * omega * u_t - omega * omega * v, 0.0);
        let p = aero.force - m * a;
        let theta = pitch + self.beam.pretwist * (st.radius / self.beam.radius - 0.75) + phi;
        let (km1, km2) = (section.inertia.km1, section.inertia.km2);
        let torsion = aero.moment - m * (km1 * km1 + km2 * km2) * omega * omega * pitch_psipsi - m * omega * omega * (km2 * km2 - km1 * km1) * theta.sin() * theta.cos();
        let arm = self.arm(st, x_q);
        let total = BladeRootLoads { force: st.weight * p, moment: st.weight * (arm.cross(&p) + Vector3::new(torsion, 0.0, 0.0)) };
        let aerodynamic = BladeRootLoads { force: st.weight * aero.force, moment: st.weight * (arm.cross(&aero.force) + Vector3::new(aero.moment, 0.0, 0.0)) };
        (total, aerodynamic)
    }

    /// One station's share of the root loads from the inertia of the elastic accelerations
    /// `x_tt` (weighted, about the elastic root, fields `x_q`).
    pub(crate) fn station_acceleration_root_loads(&self, st: &Station, x_q: &[f64; KINETIC_FIELDS], x_tt: &[f64; KINETIC_FIELDS]) -> BladeRootLoads {
        let section = &self.beam.sections[st.element];
        let m = section.inertia.mass_per_length;
        let (km1, km2) = (section.inertia.km1, section.inertia.km2);
        let p = -m * Vector3::new(x_tt[0], x_tt[1], x_tt[3]);
        let torsion = -m * (km1 * km1 + km2 * km2) * x_tt[5];
        BladeRootLoads { force: st.weight * p, moment: st.weight * (self.arm(st, x_q).cross(&p) + Vector3::new(torsion, 0.0, 0.0)) }
    }

    /// The deformed position of a station with fields `x_q` relative to the elastic root.
    fn arm(&self, st: &Station, x_q: &[f64; KINETIC_FIELDS]) -> Vector3<f64> {
        Vector3::new(st.radius + x_q[0] - self.beam.hub_length, x_q[1], x_q[3])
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
