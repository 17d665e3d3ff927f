//! The FMU's hub motion and rotor speed inputs (docs/fmu.md): the airspeed and shaft tilts give
//! the run of the hub velocity they map onto, a prescribed rotor speed is the rotor's, the
//! drivetrain answers the engine torque, and bad speeds are refused by name.

use flexrotor::names::FmuCoded;
use flexrotor::sim::SpeedControl;
use flexrotor_fmu::instance::{Instance, Interface};
use flexrotor_fmu::variables::{common, vr};

/// The value reference of FMU variable `name`.
fn vr_of(name: &str) -> u32 {
    common().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no FMU variable `{name}`")).vr
}

/// An instance (2 modes, 5 deg steps) with the drivetrain of inertia `drivetrain` (kg m^2)
/// if given and `inputs` set, initialized.
fn ready(interface: Interface, drivetrain: Option<f64>, inputs: &[(&str, f64)]) -> Instance {
    let mut m = Instance::new(interface, None);
    m.set_integer(vr::N_MODES, 2).unwrap();
    m.set_real(vr::AZIMUTH_STEP, 5f64.to_radians()).unwrap();
    if let Some(inertia) = drivetrain {
        m.set_integer(vr::SPEED_CONTROL, SpeedControl::Drivetrain.fmu_code()).unwrap();
        m.set_real(vr::DRIVETRAIN_INERTIA, inertia).unwrap();
    }
    for &(name, value) in inputs {
        m.set_real(vr_of(name), value).unwrap();
    }
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    m
}

/// The hub loads after each of `steps` Co-Simulation steps of 7 ms.
fn hub_loads(m: &mut Instance, steps: usize) -> Vec<Vec<f64>> {
    let names = ["hub.Fx", "hub.Fy", "hub.Fz", "hub.Mx", "hub.My", "hub.Mz"];
    (0..steps)
        .map(|_| {
            let t = m.time();
            m.do_step(t, 0.007).unwrap();
            names.iter().map(|n| m.real(vr_of(n)).unwrap()).collect()
        })
        .collect()
}

/// `airspeed`, `alpha_s` and `phi_s` are a convenience that maps onto the hub velocity
/// `(-V cos alpha_s, 0, V sin alpha_s cos phi_s)`: through the FMU the two give the same run to
/// round-off.
#[test]
fn airspeed_and_tilts_give_the_run_of_their_hub_velocity() {
    let (v, alpha_s, phi_s) = (45.0, 0.05, 0.02);
    let controls = [("theta0", 0.14), ("theta1s", -0.04)];
    let by_airspeed = ready(Interface::CoSimulation, None, &[controls[0], controls[1], ("airspeed", v), ("alpha_s", alpha_s), ("phi_s", phi_s)]);
    let by_velocity =
        ready(Interface::CoSimulation, None, &[controls[0], controls[1], ("airspeed", 0.0), ("u_hub", -v * alpha_s.cos()), ("w_hub", v * alpha_s.sin() * phi_s.cos())]);
    let (a, b) = (hub_loads(&mut by_airspeed.clone(), 40), hub_loads(&mut by_velocity.clone(), 40));
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let d = a.iter().flatten().zip(b.iter().flatten()).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale;
    eprintln!("airspeed against hub velocity through the FMU: {d:.2e} of the largest hub load");
    assert!(d < 1e-12, "{d:.2e}");
}

/// `omega` prescribes the rotor speed (0: the reference speed), `rotor_speed` reports it and
/// `power` is the torque times it; a speed beyond 1.5 times the reference is an error naming
/// `omega`, and the instance keeps its speed.
#[test]
fn a_prescribed_rotor_speed_is_the_rotors() {
    let mut m = ready(Interface::CoSimulation, None, &[("theta0", 0.14)]);
    let reference = m.real(vr_of("rotor_speed")).unwrap();
    assert!(reference > 0.0, "0 is the reference speed: {reference}");
    m.set_real(vr_of("omega"), 0.9 * reference).unwrap();
    hub_loads(&mut m, 3);
    let (speed, torque, power) = (m.real(vr_of("rotor_speed")).unwrap(), m.real(vr_of("torque")).unwrap(), m.real(vr_of("power")).unwrap());
    assert_eq!(speed, 0.9 * reference);
    assert!((power - torque * speed).abs() <= 1e-12 * power.abs(), "power {power} = torque {torque} x speed {speed}");
    let err = m.set_real(vr_of("omega"), 1.6 * reference).unwrap_err();
    assert!(err.message.contains("omega"), "{}", err.message);
    assert_eq!(m.real(vr_of("omega")).unwrap(), 0.9 * reference, "the refused value is not kept");
    assert!(m.real(vr_of("polar_inertia")).unwrap() > 0.0);
}

/// With `speed_control` = drivetrain the rotor speed is a state: twice the torque the rotor
/// takes at its reference speed speeds it up, no engine torque lets it slow down; Model
/// Exchange, with no slot for it, refuses the drivetrain at initialization.
#[test]
fn the_drivetrain_answers_the_engine_torque() {
    let mut prescribed = ready(Interface::CoSimulation, None, &[("theta0", 0.14)]);
    hub_loads(&mut prescribed, 20);
    let torque = prescribed.real(vr_of("torque")).unwrap();
    let mut m = ready(Interface::CoSimulation, Some(500.0), &[("theta0", 0.14)]);
    let start = m.real(vr_of("rotor_speed")).unwrap();
    let mut driven = m.clone();
    driven.set_real(vr_of("engine_torque"), 2.0 * torque).unwrap();
    hub_loads(&mut driven, 20);
    hub_loads(&mut m, 20);
    let (faster, slower) = (driven.real(vr_of("rotor_speed")).unwrap(), m.real(vr_of("rotor_speed")).unwrap());
    eprintln!("from {start:.4} rad/s: {faster:.4} with an engine torque of {:.1} N m, {slower:.4} without", 2.0 * torque);
    assert!(faster > start && slower < start, "{faster} and {slower} about {start}");
    let mut me = Instance::new(Interface::ModelExchange, None);
    me.set_integer(vr::SPEED_CONTROL, SpeedControl::Drivetrain.fmu_code()).unwrap();
    me.setup_experiment(0.0).unwrap();
    let err = me.enter_initialization().and_then(|_| me.exit_initialization()).unwrap_err();
    assert!(err.message.contains("speed_control"), "{}", err.message);
}

/// The `body.*` outputs are the `hub.*` loads in body axes about the centre of gravity for the
/// mounting parameters (`flexrotor::rotor::mount::BodyMount`).
#[test]
fn body_loads_are_the_hub_loads_moved_to_the_cg() {
    let mut m = Instance::new(Interface::CoSimulation, None);
    m.set_integer(vr::N_MODES, 2).unwrap();
    let mount = flexrotor::rotor::mount::BodyMount { shaft_tilt_forward: 0.06, shaft_tilt_lateral: -0.02, hub_position: [0.3, -0.1, -1.9] };
    m.set_real(vr::SHAFT_TILT_FORWARD, mount.shaft_tilt_forward).unwrap();
    m.set_real(vr::SHAFT_TILT_LATERAL, mount.shaft_tilt_lateral).unwrap();
    for (vr, x) in vr::HUB_POSITION.into_iter().zip(mount.hub_position) {
        m.set_real(vr, x).unwrap();
    }
    m.set_real(vr_of("theta0"), 0.14).unwrap();
    m.set_real(vr_of("airspeed"), 40.0).unwrap();
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    let hub = hub_loads(&mut m, 10).pop().unwrap();
    let hub = flexrotor::rotor::hub::HubLoads { force: [hub[0], hub[1], hub[2]].into(), moment: [hub[3], hub[4], hub[5]].into() };
    let expected = mount.loads_at_cg(&hub).components();
    let body: Vec<f64> = ["body.X", "body.Y", "body.Z", "body.L", "body.M", "body.N"].iter().map(|n| m.real(vr_of(n)).unwrap()).collect();
    assert_eq!(body, expected);
}
