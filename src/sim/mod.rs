//! The time-marching rotor (MODEL.md 3, "Time-marching model"): the modal blade physics of the
//! periodic response ([`crate::rotor::blade`]) as a first-order state-space model, each blade
//! integrated on its own (no periodicity or identical-response assumption), three Pitt-Peters
//! inflow states and the azimuth as states, advanced by explicit fourth-order Runge-Kutta with a
//! fixed azimuth step. Inputs are the pitch controls, shaft tilts, airspeed, the hub's
//! velocity, angular rates and accelerations ([`RotorInputs`]) and the rotor speed or the
//! engine torque ([`RotorSpeed`]); outputs the fixed-frame hub loads by force summation at the
//! blade roots, their aerodynamic part, C_T, torque, power and the rotor speed. Frames and signs: docs/conventions.md; equations, state vector and step: docs/sim.md.

pub mod inputs;
mod rk4;
mod rotor;

pub use rotor::Rotor;

use crate::aero::AeroModel;
use crate::rotor::blade::TipDeflections;
use crate::rotor::hub::HubLoads;

/// Inflow model of the marching model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum InflowModel {
    /// Drees' linear distribution about the mean induced inflow, which is the first Pitt-Peters
    /// state driven by C_T alone (momentum balance with apparent mass); the harmonic states
    /// stay zero. A steady periodic state reproduces the trim's momentum inflow.
    Drees,
    /// The three-state Pitt-Peters dynamic inflow driven by C_T and the hub roll and pitch
    /// moments.
    #[default]
    PittPeters,
    /// The three Pitt-Peters states held where they start (from a trim: its Drees
    /// distribution): a prescribed inflow, as a stability analysis without inflow dynamics.
    Frozen,
}

crate::named_option!(InflowModel, "inflow", {
    Drees => ("drees", 1, "Drees' distribution about the momentum mean inflow, with apparent mass"),
    PittPeters => ("pitt-peters", 2, "three-state Pitt-Peters dynamic inflow"),
    Frozen => ("frozen", 3, "the Pitt-Peters states held where they start (a prescribed inflow)"),
});

/// Whether the rotor speed is prescribed or the drivetrain's state (the FMU's
/// `speed_control`; [`SimOptions::drivetrain_inertia`], [`RotorSpeed`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SpeedControl {
    /// The rotor speed is an input.
    #[default]
    Prescribed,
    /// The rotor speed is a state driven by the engine torque.
    Drivetrain,
}

crate::named_option!(SpeedControl, "speed_control", {
    Prescribed => ("prescribed", 1, "the rotor speed is an input (omega, omega_dot)"),
    Drivetrain => ("drivetrain", 2, "the rotor speed is a state of the drivetrain driven by engine_torque"),
});

/// How a march starts: the CLI's `simulate --start`, the FMU's `mode`, the logs' `start`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Start {
    /// Blades at rest at the reference equilibrium ([`Rotor::start_from_rest`]).
    #[default]
    Rest,
    /// The coupled propulsive trim first, then on its periodic response
    /// ([`Rotor::start_from_trim`]).
    Trim,
}

crate::named_option!(Start, "start", {
    Rest => ("rest", 1, "march from the blades at rest"),
    Trim => ("trim", 2, "coupled propulsive trim, then march from its periodic response"),
});

/// The induced inflow states in the state's order ([`Rotor::state_names`],
/// [`RotorOutputs::inflow`]): the mean, the sin psi and the cos psi harmonic, by Omega R.
pub const INFLOW_STATES: [&str; 3] = ["lambda0", "lambda1s", "lambda1c"];

/// Settings of the marching model.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimOptions {
    /// Blade modes kept (the paper: 8).
    pub modes: usize,
    /// Section aerodynamics.
    pub aero: AeroModel,
    /// Inflow model.
    pub inflow: InflowModel,
    /// Fixed internal integration step as an azimuth increment (rad).
    pub azimuth_step: f64,
    /// Air density (kg/m^3).
    pub density: f64,
    /// Reference rotor speed (rad/s): the blade's modes, the nondimensional free stream and
    /// inflow; `None` takes the case's.
    pub omega: Option<f64>,
    /// The drivetrain's inertia about the shaft without the blades (kg m^2): with it the rotor
    /// speed is a state driven by the engine torque ([`RotorSpeed::Engine`]); `None`: the rotor
    /// speed is prescribed.
    pub drivetrain_inertia: Option<f64>,
}

/// The default internal step, 5 deg of azimuth (docs/sim.md, "Integrator and step").
pub const DEFAULT_AZIMUTH_STEP: f64 = 5.0 * std::f64::consts::PI / 180.0;

impl Default for SimOptions {
    /// 8 modes, quasi-steady aero, Pitt-Peters inflow, a 5 deg step (docs/sim.md, "Integrator
    /// and step": within 0.44% of the converged outputs), sea-level density 1.225 kg/m^3, the
    /// case's rotor speed.
    fn default() -> Self {
        Self { modes: 8, aero: AeroModel::QuasiSteady, inflow: InflowModel::PittPeters, azimuth_step: DEFAULT_AZIMUTH_STEP, density: 1.225, omega: None, drivetrain_inertia: None }
    }
}

/// The inputs of the marching model (rad, m/s, rad/s); a log written without an input reads it
/// as zero.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct RotorInputs {
    /// Collective pitch at 0.75 R (rad).
    pub theta0: f64,
    /// Lateral cyclic pitch, the cos psi coefficient (rad).
    pub theta1c: f64,
    /// Longitudinal cyclic pitch, the sin psi coefficient (rad).
    pub theta1s: f64,
    /// Longitudinal shaft tilt, + forward (rad).
    pub alpha_s: f64,
    /// Lateral shaft tilt, + toward starboard (rad).
    pub phi_s: f64,
    /// Flight speed (m/s).
    pub airspeed: f64,
    /// Hub roll rate about +x_H (aft), rad/s: + rolls the starboard side up.
    pub p_hub: f64,
    /// Hub pitch rate about +y_H (starboard), rad/s: + pitches the nose up.
    pub q_hub: f64,
    /// Hub velocity along +x_H (aft), m/s, added to the airspeed's (docs/sim.md, "Hub motion").
    pub u_hub: f64,
    /// Hub velocity along +y_H (starboard), m/s.
    pub v_hub: f64,
    /// Hub velocity along +z_H (up the shaft), m/s.
    pub w_hub: f64,
    /// Hub yaw rate about +z_H (up the shaft, the rotor's own sense of rotation), rad/s: the
    /// blades turn at `Omega + r_hub` in space.
    pub r_hub: f64,
    /// The hub centre's acceleration in space along +x_H, m/s^2 (zero unless connected).
    pub ax_hub: f64,
    /// The hub centre's acceleration along +y_H, m/s^2.
    pub ay_hub: f64,
    /// The hub centre's acceleration along +z_H, m/s^2.
    pub az_hub: f64,
    /// The hub's roll acceleration about +x_H, rad/s^2.
    pub pdot_hub: f64,
    /// The hub's pitch acceleration about +y_H, rad/s^2.
    pub qdot_hub: f64,
    /// The hub's yaw acceleration about +z_H, rad/s^2.
    pub rdot_hub: f64,
}

impl RotorInputs {
    /// The fields by name, in declaration order (the CSV columns and FMU variable names).
    pub const FIELDS: [&'static str; 18] = [
        "theta0", "theta1c", "theta1s", "alpha_s", "phi_s", "airspeed", "p_hub", "q_hub", "u_hub", "v_hub", "w_hub", "r_hub", "ax_hub", "ay_hub", "az_hub", "pdot_hub", "qdot_hub",
        "rdot_hub",
    ];

    /// The values in the order of [`Self::FIELDS`].
    pub fn to_array(&self) -> [f64; 18] {
        [
            self.theta0,
            self.theta1c,
            self.theta1s,
            self.alpha_s,
            self.phi_s,
            self.airspeed,
            self.p_hub,
            self.q_hub,
            self.u_hub,
            self.v_hub,
            self.w_hub,
            self.r_hub,
            self.ax_hub,
            self.ay_hub,
            self.az_hub,
            self.pdot_hub,
            self.qdot_hub,
            self.rdot_hub,
        ]
    }

    /// From values in the order of [`Self::FIELDS`].
    pub fn from_array(v: [f64; 18]) -> Self {
        let [theta0, theta1c, theta1s, alpha_s, phi_s, airspeed, p_hub, q_hub, u_hub, v_hub, w_hub, r_hub, ax_hub, ay_hub, az_hub, pdot_hub, qdot_hub, rdot_hub] = v;
        Self { theta0, theta1c, theta1s, alpha_s, phi_s, airspeed, p_hub, q_hub, u_hub, v_hub, w_hub, r_hub, ax_hub, ay_hub, az_hub, pdot_hub, qdot_hub, rdot_hub }
    }

    /// The hub's velocity in frame H (m/s): `(u_hub, v_hub, w_hub)` plus the airspeed's,
    /// `(-V cos alpha_s, 0, V sin alpha_s cos phi_s)` (flight toward -x_H with the shaft tilted
    /// forward by alpha_s; the lateral in-plane part `V sin alpha_s sin phi_s`, second order in
    /// the tilts, left out as the trim leaves it out).
    pub fn hub_velocity(&self) -> [f64; 3] {
        let v = self.airspeed;
        [self.u_hub - v * self.alpha_s.cos(), self.v_hub, self.w_hub + v * self.alpha_s.sin() * self.phi_s.cos()]
    }
}

/// How the rotor speed is set (docs/sim.md, "Rotor speed").
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotorSpeed {
    /// Prescribed: `omega` (rad/s) when set, changing at `omega_dot` (rad/s^2) from then.
    Prescribed {
        /// The rotor speed relative to the hub (rad/s).
        omega: f64,
        /// Its rate (rad/s^2).
        omega_dot: f64,
    },
    /// A state of the drivetrain ([`SimOptions::drivetrain_inertia`]) driven by the engine's
    /// torque on the shaft (N m, + driving the rotor).
    Engine {
        /// The engine torque (N m).
        torque: f64,
    },
}

/// The outputs of the marching model at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorOutputs {
    /// Hub loads at the hub centre, fixed hub frame H (N, N m), by force summation of every
    /// blade's root loads.
    pub hub: HubLoads,
    /// The aerodynamic part of [`Self::hub`]: the section airloads' share of the force
    /// summation (the loads that drive the inflow), without the inertia.
    pub hub_aerodynamic: HubLoads,
    /// Thrust coefficient `Fz / (rho pi R^2 (Omega R)^2)` at the reference rotor speed.
    pub ct: f64,
    /// Shaft power `torque * omega` (W).
    pub power: f64,
    /// Rotor torque, the shaft torque that drives the rotor, `-Mz` (N m, + for a rotor that
    /// absorbs power).
    pub torque: f64,
    /// The rotor speed relative to the hub (rad/s).
    pub omega: f64,
    /// The blades' polar moment of inertia about the shaft (kg m^2, [`Rotor::polar_inertia`]).
    pub polar_inertia: f64,
    /// Induced inflow states in the state's order `[lambda0, lambda1s, lambda1c]` (by Omega R;
    /// lambda1s the sin psi and lambda1c the cos psi harmonic).
    pub inflow: [f64; 3],
    /// Tip deflections of each blade, blade frame.
    pub tip: Vec<TipDeflections>,
    /// Azimuth of blade 1 in `[0, 2 pi)` (rad); blade `m` (from 0) is at `psi + 2 pi m / N`.
    pub azimuth: f64,
    /// Simulated time (s).
    pub time: f64,
}

/// Errors of the marching model; each names what is wrong.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The case or the options cannot make a rotor.
    #[error("{0}")]
    Setup(String),
    /// A model option that is not implemented yet.
    #[error("not supported: {0}")]
    Unsupported(String),
    /// A non-finite or out-of-range input.
    #[error("input `{field}` = {value}: {reason}")]
    Input {
        /// The input's name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// A state vector of the wrong length or with non-finite entries.
    #[error("state: {0}")]
    State(String),
    /// The model left its domain while marching (for example no mass flow through the disk).
    #[error("at t = {time} s: {reason}")]
    Evaluation {
        /// Simulated time (s).
        time: f64,
        /// What failed.
        reason: String,
    },
}
