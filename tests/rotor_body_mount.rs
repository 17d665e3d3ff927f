//! The hub loads in the flight model's body axes about the centre of gravity
//! (`rotor::mount`, docs/conventions.md "Body axes"): the upright shaft is H turned half a
//! revolution about y, a tilt is a rotation, and a tilted thrust above the centre of gravity
//! gives the classical pitching moment.

use flexrotor::rotor::hub::HubLoads;
use flexrotor::rotor::mount::BodyMount;
use nalgebra::Vector3;

fn loads(f: [f64; 3], m: [f64; 3]) -> HubLoads {
    HubLoads { force: Vector3::from(f), moment: Vector3::from(m) }
}

/// Upright, hub at the centre of gravity: aft is -forward, up is -down, starboard stays.
#[test]
fn the_upright_shaft_turns_h_half_a_revolution_about_y() {
    let body = BodyMount::default().loads_at_cg(&loads([1.0, 2.0, 3.0], [4.0, 5.0, 6.0]));
    assert_eq!(body.force, Vector3::new(-1.0, 2.0, -3.0));
    assert_eq!(body.moment, Vector3::new(-4.0, 5.0, -6.0));
}

/// Tilts rotate: the rotation is orthonormal with determinant one, and the shaft's top
/// (+z_H) leans forward and to starboard by the tilts.
#[test]
fn the_tilts_are_a_rotation_of_the_shaft() {
    let (forward, lateral) = (0.07, -0.03);
    let mount = BodyMount { shaft_tilt_forward: forward, shaft_tilt_lateral: lateral, ..BodyMount::default() };
    let c = mount.rotation();
    assert!((c.transpose() * c - nalgebra::Matrix3::identity()).norm() < 1e-15);
    assert!((c.determinant() - 1.0).abs() < 1e-15);
    let up = c * Vector3::z();
    let expected = Vector3::new(forward.sin(), forward.cos() * lateral.sin(), -forward.cos() * lateral.cos());
    assert!((up - expected).norm() < 1e-15, "{up} against {expected}");
}

/// A thrust T on a shaft tilted forward by theta, the hub a height h above the centre of
/// gravity: the body force `(T sin theta, 0, -T cos theta)` and the pitching moment
/// `M = -h T sin theta` (nose down: the tilted thrust's moment arm about the c.g.), the hub
/// moment added as it is.
#[test]
fn a_tilted_thrust_above_the_cg_pitches_the_nose_down() {
    let (thrust, theta, h, hub_pitch) = (50_000.0, 0.05, 1.8, 1_200.0);
    let mount = BodyMount { shaft_tilt_forward: theta, hub_position: [0.0, 0.0, -h], ..BodyMount::default() };
    let body = mount.loads_at_cg(&loads([0.0, 0.0, thrust], [0.0, hub_pitch, 0.0]));
    let force = Vector3::new(thrust * theta.sin(), 0.0, -thrust * theta.cos());
    assert!((body.force - force).norm() < 1e-9, "{}", body.force);
    let pitch = -h * thrust * theta.sin() + hub_pitch;
    assert!((body.moment.y - pitch).abs() < 1e-9, "{} against {pitch}", body.moment.y);
    assert!(body.moment.x.abs() < 1e-9 && body.moment.z.abs() < 1e-9, "{}", body.moment);
}
