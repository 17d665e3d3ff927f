//! The FMU instance without FFI: state save and restore, independence of instances, the
//! state machine and the checks on bad input.

use flexrotor_fmu::instance::{Instance, Interface, Phase};
use flexrotor_fmu::problem::Severity;
use flexrotor_fmu::variables::{DERIVATIVE_VR, MAX_MODES, STATE_SLOTS, STATE_VR, vr};

const THETA0: u32 = vr::FIRST_INPUT;
const AIRSPEED: u32 = vr::FIRST_INPUT + 5;
const FZ: u32 = vr::FIRST_OUTPUT + 2;
const TIP_FLAP: u32 = vr::FIRST_OUTPUT + 12;

/// An initialized instance: 2 modes, 5 deg steps (short runs; nothing here depends on them).
fn ready(interface: Interface, theta0: f64) -> Instance {
    let mut m = Instance::new(interface, None);
    m.set_integer(vr::N_MODES, 2).unwrap();
    m.set_real(vr::AZIMUTH_STEP, 5f64.to_radians()).unwrap();
    m.set_real(THETA0, theta0).unwrap();
    m.set_real(AIRSPEED, 30.0).unwrap();
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    m
}

/// Steps of 7 ms (not a multiple of the internal step, so each ends with a partial step);
/// returns the thrust and flap after each, as bits.
fn run(m: &mut Instance, steps: usize) -> Vec<(u64, u64)> {
    (0..steps)
        .map(|_| {
            let t = m.time();
            m.do_step(t, 0.007).unwrap();
            (m.real(FZ).unwrap().to_bits(), m.real(TIP_FLAP).unwrap().to_bits())
        })
        .collect()
}

#[test]
fn a_restored_state_reproduces_the_run_bit_for_bit() {
    let mut m = ready(Interface::CoSimulation, 0.15);
    run(&mut m, 5);
    let saved = m.clone();
    let bytes = m.serialize();
    let first = run(&mut m, 10);
    m.restore(&saved).unwrap();
    assert_eq!(run(&mut m, 10), first, "get/set FMU state");
    let mut fresh = Instance::new(Interface::CoSimulation, None);
    fresh.deserialize(&bytes).unwrap();
    assert_eq!(fresh.phase(), Phase::StepComplete);
    assert_eq!(run(&mut fresh, 10), first, "serialize/deserialize into a fresh instance");
    m.deserialize(&bytes).unwrap();
    assert_eq!(run(&mut m, 10), first, "deserialize into the same instance (rotor reused)");
}

#[test]
fn a_corrupt_serialized_state_is_an_error() {
    let m = ready(Interface::CoSimulation, 0.15);
    let bytes = m.serialize();
    let mut other = Instance::new(Interface::CoSimulation, None);
    for bad in [&bytes[..bytes.len() - 3], &bytes[1..], b"flexrotor"] {
        let e = other.deserialize(bad).unwrap_err();
        assert_eq!(e.severity, Severity::Error);
        assert!(e.message.starts_with("deSerializeFMUstate"), "{}", e.message);
    }
}

#[test]
fn interleaved_instances_do_not_interfere() {
    let alone = run(&mut ready(Interface::CoSimulation, 0.15), 8);
    let (mut a, mut b) = (ready(Interface::CoSimulation, 0.15), ready(Interface::CoSimulation, 0.05));
    let mut interleaved = Vec::new();
    for _ in 0..8 {
        interleaved.extend(run(&mut a, 1));
        run(&mut b, 1);
    }
    assert_eq!(interleaved, alone);
    assert_ne!(a.real(FZ).unwrap(), b.real(FZ).unwrap());
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_by_name() {
    let mut m = ready(Interface::CoSimulation, 0.15);
    for (vr, value, name) in [(THETA0, f64::NAN, "theta0"), (AIRSPEED, f64::INFINITY, "airspeed"), (AIRSPEED, -1.0, "airspeed")] {
        let e = m.set_real(vr, value).unwrap_err();
        assert_eq!(e.severity, Severity::Error);
        assert!(e.message.contains(&format!("`{name}` = {value}")), "{}", e.message);
    }
    assert_eq!(m.real(THETA0).unwrap(), 0.15, "a refused value leaves the input as it was");
    run(&mut m, 1);

    let mut p = Instance::new(Interface::CoSimulation, None);
    for (vr, value, name) in [(vr::N_MODES, 0, "n_modes"), (vr::N_MODES, 99, "n_modes"), (vr::MODE, 7, "mode"), (vr::INFLOW, 0, "inflow")] {
        let e = p.set_integer(vr, value).unwrap_err();
        assert!(e.message.contains(&format!("`{name}` = {value}")), "{}", e.message);
    }
    for (vr, value, name) in [(vr::RHO, -1.0, "rho"), (vr::AZIMUTH_STEP, 0.0, "azimuth_step"), (vr::OMEGA, f64::NAN, "omega")] {
        let e = p.set_real(vr, value).unwrap_err();
        assert!(e.message.contains(&format!("`{name}` = {value}")), "{}", e.message);
    }
    let e = p.set_string(vr::CASE, "no_such_rotor").unwrap_err();
    assert!(e.message.contains("`case` = \"no_such_rotor\""), "{}", e.message);
    assert_eq!(p.string(vr::CASE).unwrap(), "baseline");
}

#[test]
fn a_log_file_is_kept_with_a_warning() {
    let mut m = Instance::new(Interface::CoSimulation, None);
    let w = m.set_string(vr::LOG_FILE, "run.mcap").unwrap_err();
    assert_eq!(w.severity, Severity::Warning);
    assert!(w.message.contains("`log_file` = \"run.mcap\""));
    assert_eq!(m.string(vr::LOG_FILE).unwrap(), "run.mcap");
}

#[test]
fn calls_out_of_order_are_errors_that_leave_the_instance_usable() {
    let mut m = Instance::new(Interface::CoSimulation, None);
    assert!(m.do_step(0.0, 0.01).unwrap_err().message.contains("doStep called in phase Instantiated"));
    assert!(m.exit_initialization().is_err());
    assert!(m.real(FZ).is_err(), "no outputs before initialization");
    let mut m = ready(Interface::CoSimulation, 0.15);
    assert!(m.set_integer(vr::N_MODES, 3).unwrap_err().message.contains("n_modes"));
    assert!(m.enter_initialization().is_err());
    assert!(m.do_step(1.0, 0.01).unwrap_err().message.contains("currentCommunicationPoint = 1"));
    assert!(m.do_step(0.0, -0.01).is_err());
    assert!(m.set_time(0.0).is_err(), "a Model Exchange call on a Co-Simulation instance");
    run(&mut m, 1);
    m.terminate().unwrap();
    assert!(m.do_step(m.time(), 0.01).is_err());
    m.reset();
    assert_eq!(m.phase(), Phase::Instantiated);
}

/// Model Exchange slots: the live ones carry the rotor's states and derivatives, the rest
/// (modes past n_modes) stay zero with zero derivative; states set are states read.
#[test]
fn model_exchange_slots_map_the_rotor_state() {
    let mut me = ready(Interface::ModelExchange, 0.15);
    me.enter_continuous_time_mode().unwrap();
    let mut x = vec![0.0; STATE_SLOTS];
    me.continuous_states(&mut x).unwrap();
    for (k, value) in x.iter_mut().enumerate() {
        *value += 1e-3 * (k % 7) as f64 * if k % (2 * MAX_MODES) % MAX_MODES < 2 { 1.0 } else { 0.0 };
    }
    me.set_continuous_states(&x).unwrap();
    let mut back = vec![0.0; STATE_SLOTS];
    me.continuous_states(&mut back).unwrap();
    let mut dx = vec![0.0; STATE_SLOTS];
    me.derivatives(&mut dx).unwrap();
    for slot in 0..STATE_SLOTS {
        let live = slot >= 2 * MAX_MODES * 4 || slot % (2 * MAX_MODES) % MAX_MODES < 2;
        if live {
            assert_eq!(back[slot], x[slot], "slot {slot}");
        } else {
            assert_eq!((back[slot], dx[slot]), (0.0, 0.0), "unused slot {slot}");
        }
        assert_eq!(me.real(STATE_VR + slot as u32).unwrap(), back[slot]);
        assert_eq!(me.real(DERIVATIVE_VR + slot as u32).unwrap(), dx[slot]);
    }
    // eta_dot is the time rate of eta: d(eta_k)/dt is the eta_k_dot slot.
    for mode in 0..2 {
        assert_eq!(dx[mode], back[MAX_MODES + mode]);
    }
}
