//! Where the rotor sits on the helicopter: the hub loads in the flight model's body axes about
//! its centre of gravity (docs/conventions.md, "Body axes"). Body axes: x forward, y starboard,
//! z down. With the shaft upright the hub frame H (x aft, y starboard, z up the shaft) is the
//! body axes turned half a revolution about y; the shaft is then tilted forward by
//! `shaft_tilt_forward` (its top toward +x) and toward starboard by `shaft_tilt_lateral`.

use nalgebra::{Matrix3, Rotation3, Vector3};

use super::hub::HubLoads;

/// The shaft's tilts relative to the body and the hub centre's position from the centre of
/// gravity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyMount {
    /// The shaft tilted forward from the body's -z axis (rad, + the shaft's top forward).
    pub shaft_tilt_forward: f64,
    /// The shaft tilted toward starboard (rad, + the shaft's top toward +y).
    pub shaft_tilt_lateral: f64,
    /// The hub centre from the centre of gravity in body axes (m: forward, starboard, down).
    pub hub_position: [f64; 3],
}

impl BodyMount {
    /// The rotation from H to the body axes: `v_body = C v_H`,
    /// `C = R_x(shaft_tilt_lateral) R_y(-shaft_tilt_forward) diag(-1, 1, -1)`.
    pub fn rotation(&self) -> Matrix3<f64> {
        let upright = Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, -1.0));
        let tilt = Rotation3::from_axis_angle(&Vector3::x_axis(), self.shaft_tilt_lateral) * Rotation3::from_axis_angle(&Vector3::y_axis(), -self.shaft_tilt_forward);
        tilt.matrix() * upright
    }

    /// The hub loads `hub` (frame H, at the hub centre) in body axes about the centre of
    /// gravity: `F_b = C F_H`, `M_b = C M_H + r x F_b`.
    pub fn loads_at_cg(&self, hub: &HubLoads) -> HubLoads {
        let c = self.rotation();
        let force = c * hub.force;
        HubLoads { force, moment: c * hub.moment + Vector3::from(self.hub_position).cross(&force) }
    }
}
