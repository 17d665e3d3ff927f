//! The rotor speed and the hub's yaw rate and accelerations in the marching rotor (docs/sim.md,
//! "Rotor speed" and "Hub motion"): the blade turning at another speed on the reference modes
//! is the blade built at that speed, the hub's yaw rate is a change of the blade's speed in
//! space, the hub's accelerations load the hub with the rotor's inertia, and the drivetrain
//! answers an engine torque step with the time constant of the rotor's torque derivative.

use flexrotor::beam::assembly;
use flexrotor::case::Case;
use flexrotor::rotor::RotorModel;
use flexrotor::sim::{InflowModel, Rotor, RotorInputs, RotorOutputs, RotorSpeed, SimError, SimOptions};

const MODES: usize = 5;
/// Revolutions from rest before the mean loads are taken.
const WAIT: usize = 60;

fn baseline() -> Case {
    Case::resolve("baseline").unwrap()
}

fn options() -> SimOptions {
    SimOptions { modes: MODES, inflow: InflowModel::Drees, ..SimOptions::default() }
}

/// The mean hub loads `[Fx, Fy, Fz, Mx, My, Mz]` over `AVERAGED` revolutions after `revolutions`
/// revolutions (of the reference speed, sampled every 5 deg of it).
fn mean_loads(rotor: &mut Rotor, revolutions: usize) -> [f64; 6] {
    mean_of(rotor, revolutions, |o| o.hub.components())
}

/// The mean of `f` of the outputs over `AVERAGED` revolutions after `revolutions` revolutions.
fn mean_of(rotor: &mut Rotor, revolutions: usize, f: impl Fn(&RotorOutputs) -> [f64; 6]) -> [f64; 6] {
    let step = 5f64.to_radians() / rotor.omega();
    let samples = 72 * AVERAGED;
    rotor.advance(revolutions as f64 * 72.0 * step).unwrap();
    let mut sum = [0.0; 6];
    for _ in 0..samples {
        rotor.advance(step).unwrap();
        for (s, v) in sum.iter_mut().zip(f(&rotor.outputs())) {
            *s += v / samples as f64;
        }
    }
    sum
}

/// Revolutions the mean loads average over.
const AVERAGED: usize = 10;

/// The structural forces of the blade turning at 0.8 and 1.3 times its reference speed, on the
/// reference modes, are the projection of the finite element residual of the beam at that
/// speed: the beam's energy is quadratic in the speed, so scaling the centrifugal and Coriolis
/// parts is exact, and what is left is the modal residual's own Taylor error, the same as at
/// the reference speed but for the centrifugal part's (a millionth of the change).
#[test]
fn structural_forces_at_another_speed_are_the_beam_at_that_speed() {
    let rotor = RotorModel::from_case(&baseline(), 1.225, MODES).unwrap();
    let blade = rotor.blade();
    let eta: Vec<f64> = (0..MODES).map(|k| 0.02 * (k as f64 + 1.0).sin()).collect();
    let eta_t = vec![0.0; MODES];
    let pitch = blade.beam.collective;
    let exact = |omega: f64| {
        let mut beam = blade.beam.clone();
        beam.omega = omega;
        blade.project(&assembly::residual_and_stiffness(&beam, &blade.state(&eta)).residual)
    };
    let modal = |omega: f64| {
        let mut out = vec![0.0; MODES];
        blade.structural_forces_into(pitch, &eta, &eta_t, &mut out, None);
        blade.add_spin_change(omega, pitch, &eta, &eta_t, &mut out);
        out
    };
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let error = |omega: f64| modal(omega).iter().zip(exact(omega)).map(|(a, b)| a - b).collect::<Vec<_>>();
    let reference = error(blade.beam.omega);
    for ratio in [0.8, 1.3] {
        let omega = ratio * blade.beam.omega;
        let change = norm(&exact(omega).iter().zip(exact(blade.beam.omega)).map(|(a, b)| a - b).collect::<Vec<_>>());
        let e = norm(&error(omega).iter().zip(&reference).map(|(a, b)| a - b).collect::<Vec<_>>());
        eprintln!(
            "speed ratio {ratio}: Taylor error {:.3e} (at the reference speed {:.3e}), their difference {e:.3e}, change of the residual {change:.3e}",
            norm(&error(omega)),
            norm(&reference)
        );
        assert!(e < 1e-6 * change, "{e:.3e} against a change of {change:.3e}");
    }
}

/// In hover, the reference rotor turned at 0.9 times its speed gives the thrust and torque of
/// the rotor built at that speed (its own modes and equilibrium) to the modes' truncation:
/// within a hundredth of what the speed change does to them.
#[test]
fn a_prescribed_speed_is_the_rotor_built_at_that_speed() {
    let inputs = RotorInputs { theta0: 8f64.to_radians(), ..RotorInputs::default() };
    let mut reference = Rotor::new(&baseline(), &options()).unwrap();
    let omega = 0.9 * reference.omega();
    reference.set_inputs(&inputs).unwrap();
    let nominal = mean_loads(&mut reference.clone(), WAIT);
    reference.set_speed(RotorSpeed::Prescribed { omega, omega_dot: 0.0 }).unwrap();
    let turned = mean_loads(&mut reference, WAIT);
    let mut built = Rotor::new(&baseline(), &SimOptions { omega: Some(omega), ..options() }).unwrap();
    built.set_inputs(&inputs).unwrap();
    let own = mean_loads(&mut built, WAIT);
    for (name, k) in [("thrust", 2), ("torque", 5)] {
        let (d, change) = ((turned[k] - own[k]).abs(), (nominal[k] - own[k]).abs());
        eprintln!("{name}: reference speed {:.2}, at 0.9 on the reference modes {:.2}, built at 0.9 {:.2}", nominal[k], turned[k], own[k]);
        assert!(d < 0.01 * change, "{name}: {d:.3e} against a change of {change:.3e}");
    }
    assert!((reference.outputs().omega - omega).abs() < 1e-12);
}

/// The hub's yaw rate turns the blades at `Omega + r` in space: in hover, rotor speed `Omega -
/// r` with yaw rate `r` loads the hub as the steady rotor at `Omega`, to round-off of the march
/// (the swashplate's collective does not care how fast the azimuth turns).
#[test]
fn the_hub_yaw_rate_adds_to_the_blades_speed_in_space() {
    let inputs = RotorInputs { theta0: 8f64.to_radians(), ..RotorInputs::default() };
    let mut steady = Rotor::new(&baseline(), &options()).unwrap();
    steady.set_inputs(&inputs).unwrap();
    let r = 0.3;
    let mut yawing = steady.clone();
    yawing.set_inputs(&RotorInputs { r_hub: r, ..inputs }).unwrap();
    yawing.set_speed(RotorSpeed::Prescribed { omega: steady.omega() - r, omega_dot: 0.0 }).unwrap();
    let (a, b) = (mean_loads(&mut steady, 4), mean_loads(&mut yawing, 4));
    let d = (a[2] - b[2]).abs().max((a[5] - b[5]).abs()) / a[2].abs();
    eprintln!("thrust {:.3} against {:.3}, torque {:.3} against {:.3}: {d:.2e}", a[2], b[2], a[5], b[5]);
    assert!(d < 1e-6, "{d:.2e}");
}

/// A steady acceleration of the hub adds the rotor's inertia force `-M a` to the mean hub force
/// beyond its aerodynamic part: in a periodic response the elastic accelerations average to
/// zero over a revolution, so the mean inertia force is the hub's. The aerodynamic part
/// changes too, in the plane by some 3% of `M a` in hover: the axially stiff blades answer the
/// in-plane load with a 1/rev lag motion that is not a steady offset of the rotor, and its
/// section velocities flap the disk.
#[test]
fn a_hub_acceleration_adds_the_rotors_inertia_force() {
    let case = baseline();
    let model = RotorModel::from_case(&case, 1.225, MODES).unwrap();
    let blade = model.blade();
    let mass = model.blades() as f64 * blade.stations().iter().map(|st| st.weight() * st.section(&blade.beam).inertia.mass_per_length).sum::<f64>();
    let inputs = RotorInputs { theta0: 8f64.to_radians(), ..RotorInputs::default() };
    let mut still = Rotor::new(&case, &options()).unwrap();
    still.set_inputs(&inputs).unwrap();
    let mut accelerating = still.clone();
    let (ax, ay, az) = (1.5, -1.0, 3.0);
    accelerating.set_inputs(&RotorInputs { ax_hub: ax, ay_hub: ay, az_hub: az, ..inputs }).unwrap();
    let inertia = |o: &RotorOutputs| {
        let (h, a) = (o.hub.components(), o.hub_aerodynamic.components());
        std::array::from_fn(|k| h[k] - a[k])
    };
    let (a, b) = (mean_of(&mut still, WAIT, inertia), mean_of(&mut accelerating, WAIT, inertia));
    let (total_still, total) = (mean_loads(&mut still, 0), mean_loads(&mut accelerating, 0));
    for (axis, k, accel) in [("x", 0, ax), ("y", 1, ay), ("z", 2, az)] {
        let (change, expected) = (b[k] - a[k], -mass * accel);
        eprintln!("F{axis}: inertia part {change:.4} N, -M a {expected:.4} N; the whole hub force {:.4} N", total[k] - total_still[k]);
        assert!((change - expected).abs() < 1e-4 * expected.abs(), "F{axis}: {change:.4} against {expected:.4}");
    }
}

/// With a drivetrain, an engine torque step from the steady rotor's torque moves the rotor
/// speed as the first-order lag `tau dOmega/dt + Omega = ...` with `tau = (I_d + I_rotor) /
/// (dQ/dOmega)`, the torque derivative from two steady rotors at prescribed speeds: the time
/// to 63% of the final change within 5% of tau (the inflow's own lag and the torque's curvature
/// over the step are what is left out of the first-order model).
#[test]
fn an_engine_torque_step_gives_the_drivetrains_first_order_lag() {
    let inputs = RotorInputs { theta0: 8f64.to_radians(), ..RotorInputs::default() };
    let mut prescribed = Rotor::new(&baseline(), &options()).unwrap();
    prescribed.set_inputs(&inputs).unwrap();
    let omega = prescribed.omega();
    let torque_at = |ratio: f64| {
        let mut rotor = prescribed.clone();
        rotor.set_speed(RotorSpeed::Prescribed { omega: ratio * omega, omega_dot: 0.0 }).unwrap();
        -mean_loads(&mut rotor, WAIT)[5]
    };
    let (q0, q_plus, q_minus) = (torque_at(1.0), torque_at(1.01), torque_at(0.99));
    let slope = (q_plus - q_minus) / (0.02 * omega);
    let polar = prescribed.polar_inertia();
    let tau = 24.0 * std::f64::consts::TAU / omega;
    let drivetrain = tau * slope - polar;
    assert!(drivetrain > 0.0, "a drivetrain inertia for tau of 24 revolutions: {drivetrain}");
    let mut driven = Rotor::new(&baseline(), &SimOptions { drivetrain_inertia: Some(drivetrain), ..options() }).unwrap();
    driven.set_inputs(&inputs).unwrap();
    driven.set_speed(RotorSpeed::Engine { torque: q0 }).unwrap();
    driven.advance(WAIT as f64 * std::f64::consts::TAU / omega).unwrap();
    let start = driven.outputs().omega;
    let step = 0.01 * q0;
    driven.set_speed(RotorSpeed::Engine { torque: q0 + step }).unwrap();
    let target = start + 0.632 * step / slope;
    let dt = tau / 200.0;
    let mut t = 0.0;
    while driven.outputs().omega < target && t < 5.0 * tau {
        driven.advance(dt).unwrap();
        t += dt;
    }
    eprintln!("steady at {start:.5} rad/s (reference {omega:.5}); dQ/dOmega {slope:.3} N m s; polar inertia {polar:.4} kg m^2; tau {tau:.4} s; 63% after {t:.4} s");
    assert!((start - omega).abs() < 1e-3 * omega, "the engine at the steady torque holds the speed: {start} against {omega}");
    assert!((t - tau).abs() < 0.05 * tau, "63% after {t:.4} s, tau {tau:.4} s");
}

/// Rotor speeds outside `(0, 1.5 Omega_ref]` and settings that do not fit the drivetrain are
/// refused, naming the input.
#[test]
fn bad_rotor_speeds_are_refused_by_name() {
    let mut rotor = Rotor::new(&baseline(), &options()).unwrap();
    let omega = rotor.omega();
    for (speed, field) in [
        (RotorSpeed::Prescribed { omega: 0.0, omega_dot: 0.0 }, "omega"),
        (RotorSpeed::Prescribed { omega: 1.6 * omega, omega_dot: 0.0 }, "omega"),
        (RotorSpeed::Prescribed { omega: f64::NAN, omega_dot: 0.0 }, "omega"),
        (RotorSpeed::Prescribed { omega, omega_dot: f64::INFINITY }, "omega_dot"),
        (RotorSpeed::Engine { torque: 100.0 }, "engine_torque"),
    ] {
        match rotor.set_speed(speed) {
            Err(SimError::Input { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{speed:?}: {other:?}"),
        }
    }
    let mut driven = Rotor::new(&baseline(), &SimOptions { drivetrain_inertia: Some(1.0), ..options() }).unwrap();
    assert!(matches!(driven.set_speed(RotorSpeed::Prescribed { omega, omega_dot: 0.0 }), Err(SimError::Input { field: "omega", .. })));
    assert!(matches!(driven.set_speed(RotorSpeed::Engine { torque: f64::NAN }), Err(SimError::Input { field: "engine_torque", .. })));
    assert_eq!(driven.state_names().last().map(String::as_str), Some("omega"));
}
