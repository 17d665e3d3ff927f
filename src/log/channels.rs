//! The flexrotor channels: inputs, hub loads, rotor performance and inflow, blade response.
//!
//! Frames and signs as in `docs/conventions.md`: hub frame H (x aft, y starboard, z up along
//! the shaft), azimuth zero aft, rotor counter-clockwise seen from above; SI units, radians.

use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

use super::schema::{number, numbers, object, ChannelSchema};

/// Controls and flight condition at one instant (topic `/inputs`): the marching model's inputs
/// (names as the FMU inputs, flattened into the message) and the rotor speed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Controls, shaft tilts, airspeed and hub rates.
    #[serde(flatten)]
    pub rotor: crate::sim::RotorInputs,
    /// Rotor speed Omega, rad/s.
    pub omega: f64,
}

impl ChannelSchema for Inputs {
    const NAME: &'static str = "flexrotor.Inputs";
    fn schema() -> Value {
        numbers("Inputs", "Controls and flight condition (FMU inputs)", &[
            ("theta0", "collective pitch at 0.75 R, rad"),
            ("theta1c", "lateral cyclic pitch, cos psi coefficient, rad"),
            ("theta1s", "longitudinal cyclic pitch, sin psi coefficient, rad"),
            ("alpha_s", "longitudinal shaft tilt, + forward, rad"),
            ("phi_s", "lateral shaft tilt, rad"),
            ("airspeed", "flight speed, m/s"),
            ("p_hub", "hub roll rate about x_H, rad/s"),
            ("q_hub", "hub pitch rate about y_H, rad/s"),
            ("omega", "rotor speed, rad/s"),
        ])
    }
}

/// Forces and moments at the hub centre in the hub frame H (topic `/hub_loads`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HubLoads {
    /// Force along x_H (aft), N.
    #[serde(rename = "Fx")]
    pub fx: f64,
    /// Force along y_H (starboard), N.
    #[serde(rename = "Fy")]
    pub fy: f64,
    /// Force along z_H (thrust, up), N.
    #[serde(rename = "Fz")]
    pub fz: f64,
    /// Rolling moment about x_H, N m.
    #[serde(rename = "Mx")]
    pub mx: f64,
    /// Pitching moment about y_H, N m.
    #[serde(rename = "My")]
    pub my: f64,
    /// Moment about the shaft z_H, N m.
    #[serde(rename = "Mz")]
    pub mz: f64,
}

impl ChannelSchema for HubLoads {
    const NAME: &'static str = "flexrotor.HubLoads";
    fn schema() -> Value {
        numbers("HubLoads", "Hub loads at the hub centre, fixed hub frame H", &[
            ("Fx", "force along x_H (aft), N"),
            ("Fy", "force along y_H (starboard), N"),
            ("Fz", "force along z_H (thrust, up), N"),
            ("Mx", "rolling moment about x_H, N m"),
            ("My", "pitching moment about y_H, N m"),
            ("Mz", "moment about the shaft z_H, N m"),
        ])
    }
}

/// Inflow ratios of the rotor disk (Drees or Pitt-Peters), nondimensional by Omega R.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inflow {
    /// Uniform inflow ratio.
    pub lambda0: f64,
    /// Longitudinal (cos psi) inflow ratio.
    pub lambda1c: f64,
    /// Lateral (sin psi) inflow ratio.
    pub lambda1s: f64,
}

/// Rotor performance and inflow (topic `/rotor`); names as the FMU outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RotorState {
    /// Thrust coefficient T / (rho pi R^2 (Omega R)^2).
    #[serde(rename = "CT")]
    pub ct: f64,
    /// Shaft power, W (positive when the rotor absorbs power).
    pub power: f64,
    /// Shaft torque, N m (positive when the rotor absorbs power; power = torque Omega).
    pub torque: f64,
    /// Inflow ratios.
    pub inflow: Inflow,
}

impl ChannelSchema for RotorState {
    const NAME: &'static str = "flexrotor.Rotor";
    fn schema() -> Value {
        let inflow = numbers("Inflow", "inflow ratios, by Omega R", &[
            ("lambda0", "uniform inflow ratio"),
            ("lambda1c", "longitudinal (cos psi) inflow ratio"),
            ("lambda1s", "lateral (sin psi) inflow ratio"),
        ]);
        object("Rotor", "Rotor performance and inflow", &[
            ("CT", number("thrust coefficient T / (rho pi R^2 (Omega R)^2)")),
            ("power", number("shaft power, W, + when the rotor absorbs power")),
            ("torque", number("shaft torque, N m, + when the rotor absorbs power")),
            ("inflow", inflow),
        ])
    }
}

/// Response of one blade at one instant.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BladeState {
    /// Azimuth psi, rad (0 aft, increasing counter-clockwise seen from above).
    pub azimuth: f64,
    /// Tip out-of-plane deflection w, + up, m.
    pub tip_flap: f64,
    /// Tip lag deflection -v, + lagging back, m.
    pub tip_lag: f64,
    /// Tip elastic twist phi, + nose up, rad.
    pub tip_twist: f64,
    /// Modal coordinates of the blade modes, in mode order (units of the mode normalization).
    pub modal: Vec<f64>,
}

/// Response of every blade (topic `/blades`), blade k at index k - 1.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Blades {
    /// One entry per blade.
    pub blade: Vec<BladeState>,
}

impl ChannelSchema for Blades {
    const NAME: &'static str = "flexrotor.Blades";
    fn schema() -> Value {
        let modal = json!({
            "type": "array",
            "description": "modal coordinates of the blade modes, in mode order",
            "items": { "type": "number" },
        });
        let blade = object("BladeState", "response of one blade", &[
            ("azimuth", number("azimuth psi, rad, 0 aft, counter-clockwise seen from above")),
            ("tip_flap", number("tip out-of-plane deflection w, + up, m")),
            ("tip_lag", number("tip lag deflection -v, + lagging back, m")),
            ("tip_twist", number("tip elastic twist phi, + nose up, rad")),
            ("modal", modal),
        ]);
        let blades = json!({ "type": "array", "description": "blade k at index k - 1", "items": blade });
        object("Blades", "Blade response, one entry per blade", &[("blade", blades)])
    }
}
