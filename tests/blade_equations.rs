//! The blade equations are written once (`rotor::equations`): the periodic solver's system,
//! the marching rotor's derivatives and the linearization's entry points evaluate the same
//! function, so at the same state they give the same bits.

use flexrotor::case::Case;
use flexrotor::inflow::DreesInflow;
use flexrotor::response::fet::SecondOrderSystem;
use flexrotor::rotor::RotorModel;
use flexrotor::rotor::blade::{InflowField, ModalBlade, Operating, PitchControls};
use flexrotor::rotor::equations::{BladeInputs, BladeOutputs, HubMotion, ModalState, Parts};
use flexrotor::sim::{InflowModel, Rotor, RotorInputs, SimOptions};

const MODES: usize = 4;

/// A forward-flight state of blade 1: modal coordinates, rates per rev, inflow states
/// `[lambda0, lambda1s, lambda1c]`, inputs.
struct Point {
    eta: Vec<f64>,
    eta_psi: Vec<f64>,
    inflow: [f64; 3],
    inputs: RotorInputs,
}

fn point(rotor: &RotorModel) -> Point {
    let eta = (0..MODES).map(|k| 0.02 * (k as f64 + 1.0).recip()).collect();
    let eta_psi = (0..MODES).map(|k| -0.01 * (k as f64 + 0.5)).collect();
    let inputs = RotorInputs { theta0: 0.15, theta1c: 0.02, theta1s: -0.06, airspeed: 0.3 * rotor.tip_speed(), ..RotorInputs::default() };
    Point { eta, eta_psi, inflow: [0.03, 0.004, 0.012], inputs }
}

/// The flight condition the marching rotor forms from the point's inputs and inflow states
/// (no shaft tilt, no hub rates: `mu = V / Omega R`, no free-stream inflow, Drees' form of the
/// Pitt-Peters harmonics).
fn operating(rotor: &RotorModel, p: &Point) -> Operating {
    let [lambda0, lambda1s, lambda1c] = p.inflow;
    let inflow = DreesInflow { free: 0.0, induced: lambda0, kx: lambda1c / lambda0, ky: lambda1s / lambda0 };
    let controls = PitchControls { theta_75: p.inputs.theta0, theta_1c: p.inputs.theta1c, theta_1s: p.inputs.theta1s };
    Operating { wind_azimuth: 0.0, mu: p.inputs.airspeed / rotor.tip_speed(), inflow: InflowField::Drees(inflow), controls }
}

fn evaluate(blade: &ModalBlade, op: &Operating, psi: f64, eta: &[f64], eta_t: &[f64], parts: Parts) -> BladeOutputs {
    let mut out = BladeOutputs::default();
    blade.evaluate(&BladeInputs { op, psi, motion: HubMotion::steady(blade.beam.omega) }, &ModalState { eta, eta_t }, &mut blade.periodic_correction(psi), parts, &mut out);
    out
}

fn rotor() -> RotorModel {
    RotorModel::from_case(&Case::resolve("baseline").unwrap(), 1.225, MODES).unwrap()
}

#[test]
fn the_periodic_system_is_the_blade_equations() {
    let rotor = rotor();
    let blade = rotor.blade();
    let p = point(&rotor);
    let op = operating(&rotor, &p);
    let psi = 1.1;
    let eta_t: Vec<f64> = p.eta_psi.iter().map(|v| blade.beam.omega * v).collect();
    let mut want = vec![0.0; MODES];
    evaluate(blade, &op, psi, &p.eta, &eta_t, Parts::Forces).generalized_forces(blade, &mut want);
    let mut got = vec![0.0; MODES];
    blade.problem(&op).force(psi, &p.eta, &p.eta_psi, &mut got);
    assert_eq!(got.iter().map(|f| f.to_bits()).collect::<Vec<_>>(), want.iter().map(|f| f.to_bits()).collect::<Vec<_>>());
}

#[test]
fn the_marching_rotor_is_the_blade_equations() {
    let rotor = rotor();
    let blade = rotor.blade();
    let p = point(&rotor);
    let op = operating(&rotor, &p);
    let omega = blade.beam.omega;
    let options = SimOptions { modes: MODES, inflow: InflowModel::Frozen, ..SimOptions::default() };
    let mut march = Rotor::from_model(&rotor, &options).unwrap();
    march.set_inputs(&p.inputs).unwrap();
    let eta_t: Vec<f64> = p.eta_psi.iter().map(|v| omega * v).collect();
    let mut x = vec![0.0; march.state_len()];
    x[..MODES].copy_from_slice(&p.eta);
    x[MODES..2 * MODES].copy_from_slice(&eta_t);
    let inflow = 2 * MODES * rotor.blades();
    x[inflow..inflow + 3].copy_from_slice(&p.inflow);
    march.set_state(0.0, &x).unwrap();
    let mut dx = vec![0.0; x.len()];
    march.derivatives(&mut dx);

    let mut forces = vec![0.0; MODES];
    evaluate(blade, &op, 0.0, &p.eta, &eta_t, Parts::ForcesAndRootLoads).generalized_forces(blade, &mut forces);
    let m_inv = blade.modal_mass_inverse();
    let want: Vec<u64> = (0..MODES).map(|i| (-omega * omega * (0..MODES).map(|j| m_inv[(i, j)] * forces[j]).sum::<f64>()).to_bits()).collect();
    assert_eq!(dx[MODES..2 * MODES].iter().map(|a| a.to_bits()).collect::<Vec<_>>(), want);
}

#[test]
fn the_linearization_entry_points_are_the_blade_equations() {
    let rotor = rotor();
    let blade = rotor.blade();
    let p = point(&rotor);
    let op = operating(&rotor, &p);
    let psi = 2.3;
    let eta_t: Vec<f64> = p.eta_psi.iter().map(|v| blade.beam.omega * v).collect();
    let whole = evaluate(blade, &op, psi, &p.eta, &eta_t, Parts::ForcesAndRootLoads);
    let states = blade.station_states(&ModalState { eta: &p.eta, eta_t: &eta_t });
    assert_eq!(states, whole.stations);
    let airloads = blade.airloads(&op, psi, &states, &mut blade.periodic_correction(psi));
    let (root, aerodynamic_root) = blade.root_loads_without_accelerations(&op, psi, &states, &airloads);
    assert_eq!((root, aerodynamic_root), (whole.root, whole.aerodynamic_root));
    let mut projected = vec![0.0; MODES];
    for (st, air) in blade.stations().iter().zip(&airloads) {
        st.add_modal_load(&flexrotor::rotor::blade::KineticFields::load(&air.loads.force, air.loads.moment), st.weight(), &mut projected);
    }
    assert_eq!(projected, whole.aerodynamic);
}
