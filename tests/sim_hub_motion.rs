//! The hub's velocity as the marching rotor's free stream (docs/sim.md, "Hub motion"): the
//! airspeed and shaft tilts are a convenience that maps onto it, a free stream from any
//! in-plane direction is the forward-flight rotor turned, and an advance ratio beyond the
//! model's is refused.

use flexrotor::case::Case;
use flexrotor::response::fet::{FetOptions, solve_periodic};
use flexrotor::rotor::RotorModel;
use flexrotor::rotor::blade::{InflowField, Operating, PitchControls};
use flexrotor::sim::{Rotor, RotorInputs, SimError, SimOptions};

/// Marches the baseline from rest with `inputs` for `steps` advances of 2 ms and returns the
/// hub loads `[Fx, Fy, Fz, Mx, My, Mz]` at each.
fn march(inputs: &RotorInputs, steps: usize) -> Vec<[f64; 6]> {
    let mut rotor = Rotor::new(&Case::resolve("baseline").unwrap(), &SimOptions { modes: 5, ..SimOptions::default() }).unwrap();
    rotor.start_from_rest();
    rotor.set_inputs(inputs).unwrap();
    (0..steps)
        .map(|_| {
            rotor.advance(2e-3).unwrap();
            let h = rotor.outputs().hub;
            [h.force.x, h.force.y, h.force.z, h.moment.x, h.moment.y, h.moment.z]
        })
        .collect()
}

/// The largest difference of two load histories over the largest load of the first.
fn difference(a: &[[f64; 6]], b: &[[f64; 6]]) -> f64 {
    let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter().flatten().zip(b.iter().flatten()).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

/// Airspeed and shaft tilts give the same run as the hub velocity they map onto,
/// `(-V cos alpha_s, 0, V sin alpha_s cos phi_s)`, to round-off.
#[test]
fn airspeed_and_tilts_are_the_hub_velocity_they_map_onto() {
    let (v, alpha_s, phi_s) = (50.0, 0.06, 0.02);
    let controls = RotorInputs { theta0: 0.14, theta1c: 0.01, theta1s: -0.04, ..RotorInputs::default() };
    let by_airspeed = march(&RotorInputs { airspeed: v, alpha_s, phi_s, ..controls }, 100);
    let by_velocity = march(&RotorInputs { u_hub: -v * f64::cos(alpha_s), w_hub: v * alpha_s.sin() * phi_s.cos(), ..controls }, 100);
    let d = difference(&by_airspeed, &by_velocity);
    eprintln!("airspeed against hub velocity: {d:.2e} of the largest hub load");
    assert!(d < 1e-12, "{d:.2e}");
}

/// Flight to starboard (the in-plane free stream toward -y_H, wind azimuth -pi/2) is forward
/// flight turned a quarter revolution: with four blades started alike from rest, each blade
/// sees what its neighbour sees in forward flight, so the hub forces and moments in H are the
/// forward flight's turned by -90 deg about z_H (and the thrust and torque the same), to the
/// round-off of the Pitt-Peters states' turning.
#[test]
fn a_free_stream_from_the_side_is_forward_flight_turned() {
    let controls = RotorInputs { theta0: 0.14, ..RotorInputs::default() };
    let forward = march(&RotorInputs { u_hub: -40.0, w_hub: 2.0, ..controls }, 150);
    let sideways = march(&RotorInputs { v_hub: 40.0, w_hub: 2.0, ..controls }, 150);
    let turned: Vec<[f64; 6]> = forward.iter().map(|&[fx, fy, fz, mx, my, mz]| [fy, -fx, fz, my, -mx, mz]).collect();
    let d = difference(&turned, &sideways);
    eprintln!("sideways flight against forward flight turned: {d:.2e} of the largest hub load");
    assert!(d < 1e-9, "{d:.2e}");
    assert!(forward.last().unwrap()[0].abs() > 1.0, "forward flight has an in-plane hub force to turn");
}

/// The blade equations see the free stream from its own azimuth: the section loads at azimuth
/// psi with the wind azimuth psi_w are those at psi - psi_w in forward flight (collective pitch,
/// uniform inflow), for a deformed blade.
#[test]
fn the_section_loads_depend_on_the_azimuth_from_the_wind() {
    let rotor = RotorModel::from_case(&Case::resolve("baseline").unwrap(), 1.225, 5).unwrap();
    let blade = rotor.blade();
    let forward = Operating { wind_azimuth: 0.0, mu: 0.3, inflow: InflowField::Uniform(0.04), controls: PitchControls { theta_75: 0.12, ..Default::default() } };
    let response = solve_periodic(&blade.problem(&forward), &FetOptions::default(), None).unwrap();
    let (eta, eta_psi) = response.at(1.0);
    let q = blade.state(&eta);
    let mut q_t = vec![0.0; q.len()];
    blade.add_modal(&mut q_t, &eta_psi, blade.beam.omega);
    for psi_w in [0.7, -2.0, std::f64::consts::PI] {
        let turned = Operating { wind_azimuth: psi_w, ..forward };
        for psi in [0.3, 2.0, 5.0] {
            let (a, b) = (blade.section_loads(&turned, psi, &q, &q_t), blade.section_loads(&forward, psi - psi_w, &q, &q_t));
            for ((_, _, la, _), (_, _, lb, _)) in a.iter().zip(&b) {
                let scale = lb.force.norm().max(1.0);
                assert!((la.force - lb.force).norm() < 1e-9 * scale && (la.moment - lb.moment).abs() < 1e-9 * scale, "psi_w {psi_w}, psi {psi}: {la:?} against {lb:?}");
            }
        }
    }
}

/// An in-plane hub speed beyond the model's advance ratio (0.5) is refused, naming the input.
#[test]
fn an_advance_ratio_beyond_the_model_is_refused() {
    let mut rotor = Rotor::new(&Case::resolve("baseline").unwrap(), &SimOptions { modes: 3, ..SimOptions::default() }).unwrap();
    let tip = 40.1235 * 4.93776;
    for (inputs, field) in
        [(RotorInputs { airspeed: 0.6 * tip, ..RotorInputs::default() }, "airspeed"), (RotorInputs { v_hub: 0.6 * tip, ..RotorInputs::default() }, "u_hub, v_hub")]
    {
        match rotor.set_inputs(&inputs) {
            Err(e @ SimError::Input { .. }) => assert!(e.to_string().contains(field) && e.to_string().contains("0.5"), "{e}"),
            other => panic!("accepted or another error: {other:?}"),
        }
    }
    assert!(rotor.set_inputs(&RotorInputs { v_hub: 0.4 * tip, ..RotorInputs::default() }).is_ok());
}
