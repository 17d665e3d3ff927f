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
    for (vr, value, name) in [(vr::RHO, -1.0, "rho"), (vr::AZIMUTH_STEP, 0.0, "azimuth_step"), (vr::OMEGA_REF, f64::NAN, "omega_ref")] {
        let e = p.set_real(vr, value).unwrap_err();
        assert!(e.message.contains(&format!("`{name}` = {value}")), "{}", e.message);
    }
    let e = p.set_string(vr::CASE, "no_such_rotor").unwrap_err();
    assert!(e.message.contains("`case` = \"no_such_rotor\""), "{}", e.message);
    assert_eq!(p.string(vr::CASE).unwrap(), "baseline");
}

/// An instance set up like [`ready`] with `log_file` = `log`, up to the end of initialization.
fn logging(interface: Interface, log: &std::path::Path) -> (Instance, Result<(), flexrotor_fmu::problem::Problem>) {
    let mut m = Instance::new(interface, None);
    m.set_integer(vr::N_MODES, 2).unwrap();
    m.set_real(AIRSPEED, 30.0).unwrap();
    m.set_string(vr::LOG_FILE, log.to_str().unwrap()).unwrap();
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    let exit = m.exit_initialization();
    (m, exit)
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("flexrotor-fmu-instance-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The thrust of each `/hub_loads` message of a finished log, with its time.
fn logged_thrust(log: &std::path::Path) -> Vec<(f64, f64)> {
    let read = flexrotor::log::RunLog::open(log).unwrap();
    read.messages::<flexrotor::log::HubLoads>(flexrotor::log::TOPIC_HUB_LOADS).unwrap().map(|m| m.unwrap()).map(|m| (m.time_s(), m.message.fz)).collect()
}

#[test]
fn a_log_that_cannot_be_opened_is_an_error_naming_the_file() {
    let (mut m, exit) = logging(Interface::CoSimulation, std::path::Path::new("/nonexistent-folder/run.mcap"));
    let e = exit.unwrap_err();
    assert_eq!(e.severity, Severity::Error);
    assert!(e.message.contains("`log_file` = \"/nonexistent-folder/run.mcap\""), "{}", e.message);
    // The instance goes on without a log.
    run(&mut m, 2);
    m.terminate().unwrap();
}

#[test]
fn model_exchange_writes_no_log_and_says_so() {
    let log = scratch("me").join("me.mcap");
    let (_, exit) = logging(Interface::ModelExchange, &log);
    let w = exit.unwrap_err();
    assert_eq!(w.severity, Severity::Warning);
    assert!(w.message.contains("Model Exchange writes no log"), "{}", w.message);
    assert!(!log.exists());
}

/// Restoring an earlier state keeps the log open and appending, with no time logged twice:
/// the steps re-marched up to the last logged time are not logged again. Terminate finishes
/// the log once; freeing the instance afterwards does not write it again.
#[test]
fn a_restored_state_keeps_appending_to_the_log_in_time_order() {
    let log = scratch("restore").join("restore.mcap");
    let (mut m, exit) = logging(Interface::CoSimulation, &log);
    exit.unwrap();
    let before = run(&mut m, 2);
    let saved = m.clone();
    run(&mut m, 3);
    m.restore(&saved).unwrap();
    let again = run(&mut m, 5);
    assert_eq!(before.len() + again.len(), 7);
    m.terminate().unwrap();
    let finished = std::fs::read(&log).unwrap();
    drop(m);
    assert_eq!(std::fs::read(&log).unwrap(), finished, "freeing after terminate leaves the file alone");
    let thrust = logged_thrust(&log);
    let times: Vec<f64> = thrust.iter().map(|(t, _)| *t).collect();
    assert_eq!(times.len(), 1 + 7, "the initial sample and one per step up to t = 7 steps: {times:?}");
    assert!(times.windows(2).all(|w| w[0] < w[1]), "{times:?}");
    // The samples after the rollback are the re-marched run's (the same inputs: the same values).
    assert_eq!(thrust.last().unwrap().1.to_bits(), again.last().unwrap().0);
}

/// Freeing an instance without terminate finishes its log.
#[test]
fn freeing_an_instance_finishes_its_log() {
    let log = scratch("free").join("free.mcap");
    let (mut m, exit) = logging(Interface::CoSimulation, &log);
    exit.unwrap();
    run(&mut m, 3);
    drop(m);
    assert_eq!(logged_thrust(&log).len(), 4);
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

/// With Leishman-Beddoes or dynamic-stall aerodynamics (extra section states after the
/// azimuth) the Co-Simulation state outputs still map each blade's modal coordinates, the
/// inflow states and the azimuth: they equal those of the library's rotor marched with the same
/// options and inputs, bit for bit.
#[test]
fn unsteady_state_outputs_are_the_rotor_modal_coordinates() {
    for aero in [flexrotor::aero::AeroModel::LeishmanBeddoes, flexrotor::aero::AeroModel::DynamicStall] {
        unsteady_state_outputs_match(aero);
    }
}

fn unsteady_state_outputs_match(aero: flexrotor::aero::AeroModel) {
    use flexrotor::names::FmuCoded;
    use flexrotor::sim::{Rotor, RotorInputs, SimOptions};
    let mut m = Instance::new(Interface::CoSimulation, None);
    m.set_integer(vr::N_MODES, 2).unwrap();
    m.set_integer(vr::AERO, aero.fmu_code()).unwrap();
    m.set_real(vr::AZIMUTH_STEP, 5f64.to_radians()).unwrap();
    m.set_real(THETA0, 0.15).unwrap();
    m.set_real(AIRSPEED, 30.0).unwrap();
    m.setup_experiment(0.0).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    let inputs: Vec<f64> = (0..RotorInputs::FIELDS.len() as u32).map(|i| m.real(vr::FIRST_INPUT + i).unwrap()).collect();
    let case = flexrotor::case::Case::resolve("baseline").unwrap();
    let options = SimOptions { modes: 2, aero, azimuth_step: 5f64.to_radians(), ..SimOptions::default() };
    let mut rotor = Rotor::new(&case, &options).unwrap();
    rotor.set_inputs(&RotorInputs::from_array(inputs.try_into().unwrap())).unwrap();
    run(&mut m, 3);
    for _ in 0..3 {
        rotor.advance(0.007).unwrap();
    }
    for blade in 0..4 {
        for mode in 0..2 {
            let slot = (2 * MAX_MODES * blade + mode) as u32;
            assert_eq!(m.real(STATE_VR + slot).unwrap(), rotor.modal_coordinates(blade)[mode], "{aero}: blade {} mode {}", blade + 1, mode + 1);
        }
    }
    // The inflow states and the azimuth follow the blades' modal states in the rotor's state.
    for k in 0..4 {
        let slot = (2 * MAX_MODES * 4 + k) as u32;
        assert_eq!(m.real(STATE_VR + slot).unwrap(), rotor.state()[2 * 2 * 4 + k], "inflow/azimuth slot {k}");
    }
}

/// Model Exchange has no slots for the Leishman-Beddoes or dynamic-stall states: refused at
/// initialization, by name.
#[test]
fn model_exchange_refuses_unsteady_section_states() {
    for (code, name) in [(2, "leishman-beddoes"), (3, "dynamic-stall")] {
        let mut m = Instance::new(Interface::ModelExchange, None);
        m.set_integer(vr::AERO, code).unwrap();
        m.setup_experiment(0.0).unwrap();
        m.enter_initialization().unwrap();
        let error = m.exit_initialization().unwrap_err();
        assert!(error.message.contains(name), "{}", error.message);
    }
}
