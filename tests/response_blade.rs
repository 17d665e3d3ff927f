//! The modal blade model's periodic response, loads and hub loads: physics that must hold
//! (hover axisymmetry, N/rev filtering of identical blades, the energy balance) and the
//! agreement of finite elements in time with marching the same equations in time.

use flexrotor::aero::{Airfoil, SectionParameters};
use flexrotor::beam::BeamModel;
use flexrotor::case::Case;
use flexrotor::loads::harmonics::{amplitude, harmonic};
use flexrotor::response::fet::{FetOptions, PeriodicResponse, SecondOrderSystem, solve_periodic};
use flexrotor::rotor::blade::{InflowField, ModalBlade, Operating, PitchControls};
use std::f64::consts::TAU;

fn baseline_blade() -> (ModalBlade, usize) {
    let case = Case::resolve("baseline").unwrap();
    let rotor = case.rotor.clone().unwrap();
    let mut beam = BeamModel::from_case(&case).unwrap();
    beam.collective = 8f64.to_radians();
    let mut aero = SectionParameters::new(rotor.chord, Airfoil::Polynomial(rotor.airfoil.unwrap())).unwrap();
    aero.options.root_cutout = rotor.root_cutout;
    (ModalBlade::new(beam, 8, |_| aero.clone()).unwrap(), rotor.blades)
}

fn hover() -> Operating {
    Operating { wind_azimuth: 0.0, mu: 0.0, inflow: InflowField::Uniform(0.06), controls: PitchControls { theta_75: 8f64.to_radians(), ..Default::default() } }
}

fn forward() -> Operating {
    Operating {
        wind_azimuth: 0.0,
        mu: 0.35,
        inflow: InflowField::Uniform(0.03),
        controls: PitchControls { theta_75: 9f64.to_radians(), theta_1c: 2f64.to_radians(), theta_1s: -7f64.to_radians() },
    }
}

fn solve(blade: &ModalBlade, op: &Operating) -> PeriodicResponse {
    solve_periodic(&blade.problem(op), &FetOptions::default(), None).unwrap()
}

/// Samples at (k + 1/2) / n of a revolution, off the time-element boundaries.
fn azimuths(n: usize) -> Vec<f64> {
    (0..n).map(|k| TAU * (k as f64 + 0.5) / n as f64).collect()
}

#[test]
fn hover_response_is_axisymmetric_and_cones_up_and_lags_back() {
    let (blade, blades) = baseline_blade();
    let op = hover();
    let response = solve(&blade, &op);
    let tips: Vec<_> = azimuths(12).iter().map(|&psi| blade.tip(&blade.state(&response.at(psi).0))).collect();
    let first = tips[0];
    assert!(first.flap > 0.0 && first.lag < 0.0, "{first:?}");
    for t in &tips {
        assert!((t.flap - first.flap).abs() < 1e-10 * first.flap.abs() && (t.lag - first.lag).abs() < 1e-10 * first.lag.abs());
    }
    let hub: Vec<_> = azimuths(12).iter().map(|&psi| blade.hub_loads(&op, &response, blades, psi)).collect();
    let thrust = hub[0].force.z;
    assert!(thrust > 0.0 && hub[0].moment.z < 0.0, "thrust up, torque against the rotation");
    for h in &hub {
        assert!(h.force.x.abs() < 1e-9 * thrust && h.force.y.abs() < 1e-9 * thrust);
        assert!(h.moment.x.abs() < 1e-9 * thrust && h.moment.y.abs() < 1e-9 * thrust);
        assert!((h.force.z - thrust).abs() < 1e-9 * thrust);
    }
}

/// Shaft power from the hub torque equals the power the sections give the air, the induced part
/// `F_z lambda Omega R` plus the profile part `-(F_y U_T + F_z U_P)` (force and
/// velocities in the deflected section's axes), summed over the blades: an identity of steady hover once the force summation carries the
/// centrifugal and Coriolis forces right and the section force leans with the blade's slopes
/// as the velocities do (docs/trim.md, "Power").
#[test]
fn hover_shaft_power_equals_induced_plus_profile_power() {
    let (blade, blades) = baseline_blade();
    let op = hover();
    let response = solve(&blade, &op);
    let psi = 0.3;
    let omega = blade.beam.omega;
    let tip_speed = omega * blade.beam.radius;
    let shaft = -blade.hub_loads(&op, &response, blades, psi).moment.z * omega;
    let state = blade.state_at(&op, &response, psi);
    let (mut induced, mut profile) = (0.0, 0.0);
    for (_, weight, loads, input) in blade.section_loads(&op, psi, &state.q, &state.q_t) {
        let lambda = op.inflow.at(input.r, psi);
        induced += weight * loads.force.z * lambda * tip_speed;
        profile -= weight * (loads.force.y * input.ut + loads.force.z * input.up);
    }
    let aero = blades as f64 * (induced + profile);
    assert!(induced > 0.0 && profile > 0.0);
    eprintln!("hover: shaft {shaft:.1} W, induced {:.1} W + profile {:.1} W, difference {:.2e}", blades as f64 * induced, blades as f64 * profile, (shaft - aero) / shaft);
    assert!((shaft - aero).abs() < 1e-9 * shaft, "shaft {shaft:.1} W, induced + profile {aero:.1} W");
}

/// With identical blades the fixed-frame hub loads hold only multiples of N/rev (Johnson,
/// *Helicopter Theory*, 1980, Sec. 8.4): every other harmonic below 1e-9 of the steady thrust.
#[test]
fn forward_flight_hub_loads_hold_only_multiples_of_four_per_rev() {
    let (blade, blades) = baseline_blade();
    let op = forward();
    let response = solve(&blade, &op);
    let n = 48;
    let hub: Vec<_> = (0..n).map(|k| blade.hub_loads(&op, &response, blades, TAU * (k as f64 + 0.5) / n as f64)).collect();
    let thrust = hub.iter().map(|h| h.force.z).sum::<f64>() / n as f64;
    assert!(thrust > 0.0);
    let mut four_per_rev = 0.0_f64;
    for c in 0..6 {
        let series: Vec<f64> = hub.iter().map(|h| if c < 3 { h.force[c] } else { h.moment[c - 3] }).collect();
        for harmonic_number in 1..20 {
            let a = amplitude(&series, harmonic_number);
            if harmonic_number % blades == 0 {
                four_per_rev = four_per_rev.max(a);
            } else {
                assert!(a < 1e-9 * thrust, "component {c}, harmonic {harmonic_number}: {a:.3e} of thrust {thrust:.1}");
            }
        }
    }
    assert!(four_per_rev > 1e-3 * thrust, "forward flight has 4/rev hub loads");
}

/// Marching the same modal equations in time (classical RK4, 360 steps a revolution) from the
/// periodic state at psi = 0 for two revolutions reproduces the finite element in time
/// solution: the first five harmonics of the tip deflections agree within 0.5% of the largest
/// harmonic of each signal (MODEL.md: "must agree with marching the same equations in time").
#[test]
fn finite_elements_in_time_agree_with_time_marching() {
    let (blade, _) = baseline_blade();
    let op = forward();
    let fet = solve(&blade, &op);
    let problem = blade.problem(&op);
    let n = problem.dofs();
    let steps = 360;
    let h = TAU / steps as f64;
    let (mut eta, mut rate) = fet.at(0.0);
    let accel = |psi: f64, eta: &[f64], rate: &[f64]| {
        let mut f = vec![0.0; n];
        problem.force(psi, eta, rate, &mut f);
        f.iter().map(|v| -v).collect::<Vec<f64>>() // unit modal mass
    };
    let mut marched = Vec::new();
    for step in 0..2 * steps {
        let psi = step as f64 * h;
        let add = |x: &[f64], k: &[f64], s: f64| x.iter().zip(k).map(|(a, b)| a + s * b).collect::<Vec<f64>>();
        let (k1x, k1v) = (rate.clone(), accel(psi, &eta, &rate));
        let (x2, v2) = (add(&eta, &k1x, h / 2.0), add(&rate, &k1v, h / 2.0));
        let (k2x, k2v) = (v2.clone(), accel(psi + h / 2.0, &x2, &v2));
        let (x3, v3) = (add(&eta, &k2x, h / 2.0), add(&rate, &k2v, h / 2.0));
        let (k3x, k3v) = (v3.clone(), accel(psi + h / 2.0, &x3, &v3));
        let (x4, v4) = (add(&eta, &k3x, h), add(&rate, &k3v, h));
        let (k4x, k4v) = (v4.clone(), accel(psi + h, &x4, &v4));
        for i in 0..n {
            eta[i] += h / 6.0 * (k1x[i] + 2.0 * k2x[i] + 2.0 * k3x[i] + k4x[i]);
            rate[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
        }
        if step >= steps {
            marched.push(blade.tip(&blade.state(&eta)));
        }
    }
    let from_fet: Vec<_> = (1..=steps).map(|k| blade.tip(&blade.state(&fet.at(k as f64 * h).0))).collect();
    for (name, pick) in [("flap", 0), ("lag", 1), ("twist", 2)] {
        let series = |tips: &[flexrotor::rotor::blade::TipDeflections]| tips.iter().map(|t| [t.flap, t.lag, t.twist][pick]).collect::<Vec<f64>>();
        // Samples at psi = 2 pi k / steps for k = 1..steps: the same grid, shifted by one step.
        let (a, b) = (series(&marched), series(&from_fet));
        let scale = (0..=5).map(|n| amplitude(&a, n)).fold(0.0, f64::max);
        let worst = (0..=5)
            .map(|n| {
                let (ca, sa) = harmonic(&a, n);
                let (cb, sb) = harmonic(&b, n);
                (ca - cb).hypot(sa - sb)
            })
            .fold(0.0, f64::max);
        eprintln!("{name}: largest harmonic difference {:.2e} of the largest harmonic", worst / scale);
        for harmonic_number in 0..=5 {
            let (ca, sa) = harmonic(&a, harmonic_number);
            let (cb, sb) = harmonic(&b, harmonic_number);
            let diff = (ca - cb).hypot(sa - sb);
            assert!(diff < 0.005 * scale, "{name} harmonic {harmonic_number}: marched ({ca:.4e}, {sa:.4e}) vs FET ({cb:.4e}, {sb:.4e})");
        }
    }
}
