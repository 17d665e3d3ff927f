//! The main rotor's power balance at a trim: shaft power from the hub torque against the power
//! the blades give the air, split into induced, profile and parasite parts (docs/trim.md,
//! "Power").
//!
//! Over one revolution the blades' kinetic and strain energy is periodic, so the mean shaft
//! power plus the mean power of the hub force on the rotor moving with the helicopter equals the
//! mean power of the aerodynamic forces on the air. With `F` the section force on the blade
//! (blade frame), `v_rel` the air's velocity relative to the section (in the deflected section,
//! whose axes the force components `F_y`, `F_z` and the velocities `U_T`, `U_P` refer to,
//! `F . v_rel = -F_y U_T - F_z U_P`; the radial drag of yawed flow is not counted) and
//! `v_i = (0, 0, -lambda_i Omega R)` the induced velocity (the air's own, in the air's frame):
//! the blade moves through the air at `v_i - v_rel`, so the power it gives the air is
//! `-F . (v_i - v_rel) = F_z lambda_i Omega R + F . v_rel`:
//!
//! - induced `P_i = N_b mean_psi int F_z lambda_i(r, psi) Omega R dx`;
//! - profile `P_0 = N_b mean_psi int (F . v_rel - M theta') dx` (the drag times the speed; the
//!   lift does no work in the relative flow; the apparent-mass forces' and the section moment's
//!   work on the pitch rate `theta'` are included here);
//! - parasite (propulsive) `P_p = -V F_W,x`: the rotor's force along the flight direction times
//!   the speed (W: x aft; the helicopter flies toward -x_W);
//! - pitch control `P_c = -N_b mean_psi M_x,bearing theta'_control`, the pitch links' work
//!   (the torsion moment at the pitch bearing,
//!   [`crate::rotor::blade::ModalBlade::pitch_bearing_moment`]);
//! - lag damper `P_d = N_b mean_psi C (v_b')_t^2` at the root, the power the dampers dissipate.
//!
//! Then `-M_z Omega = P_i + P_0 + P_p - P_c + P_d`, the energy form of the rotor's power in
//! forward flight (Johnson, *Helicopter Theory*, 1980, Ch. 5).

use super::coupled::{TrimProblem, TrimSolution};
use super::vehicle::hub_to_wind;
use crate::beam::assembly::node_index;
use crate::beam::element::node_dof;

/// The terms of the power balance (W).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerBalance {
    /// `-M_z Omega` from the mean hub torque.
    pub shaft: f64,
    /// Induced power.
    pub induced: f64,
    /// Profile power.
    pub profile: f64,
    /// Parasite (propulsive) power.
    pub parasite: f64,
    /// Power the pitch controls put into the blades.
    pub pitch_control: f64,
    /// Power the lag dampers dissipate.
    pub lag_damper: f64,
}

impl PowerBalance {
    /// `(P_i + P_0 + P_p - P_c + P_d) / P_shaft - 1`.
    pub fn mismatch(&self) -> f64 {
        (self.induced + self.profile + self.parasite - self.pitch_control + self.lag_damper) / self.shaft - 1.0
    }
}

/// The power balance of a trim, the blade integrals from `samples` azimuths.
pub fn power_balance(problem: &TrimProblem, s: &TrimSolution, samples: usize) -> PowerBalance {
    let blade = &s.blade;
    let omega = problem.flight().omega;
    let tip = omega * blade.beam.radius;
    let c = &s.controls;
    let free = problem.flight().airspeed * c.alpha_s.sin() * c.phi_s.cos() / tip;
    let (mut induced, mut profile, mut pitch_control, mut lag_damper) = (0.0, 0.0, 0.0, 0.0);
    let lag_hinge = node_index(0, node_dof::V_SLOPE);
    for k in 0..samples {
        let psi = std::f64::consts::TAU * k as f64 / samples as f64;
        let state = blade.state_at(&s.operating, &s.response, psi);
        for (_, weight, loads, input) in blade.section_loads(&s.operating, psi, &state.q, &state.q_t) {
            let lambda_i = s.operating.inflow.at(input.r, psi) - free;
            induced += weight * loads.force.z * lambda_i * tip;
            profile -= weight * (loads.force.y * input.ut + loads.force.z * input.up + loads.moment * input.theta_dot);
        }
        pitch_control -= blade.pitch_bearing_moment(&s.operating, psi, (&state.q, &state.q_t, &state.q_tt)) * omega * s.operating.controls.at(psi).1;
        lag_damper += blade.beam.root.lag_damper() * state.q_t[lag_hinge].powi(2);
    }
    let per_rotor = problem.rotor().blades() as f64 / samples as f64;
    let force_wind = hub_to_wind(c.alpha_s, c.phi_s) * s.mean_hub_loads.force;
    PowerBalance {
        shaft: -s.mean_hub_loads.moment.z * omega,
        induced: induced * per_rotor,
        profile: profile * per_rotor,
        parasite: -problem.flight().airspeed * force_wind.x,
        pitch_control: pitch_control * per_rotor,
        lag_damper: lag_damper * per_rotor,
    }
}
