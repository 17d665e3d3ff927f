//! The FMUs' shared library under abuse through its C API, loaded as an importer loads it
//! (dlopen with fmi-sys's bindings): calls out of the FMI state-machine order in every phase,
//! null pointers, double free and calls after free, NaN and infinite inputs and parameters,
//! zero, negative, non-finite and huge step sizes, thousands of instantiate/free cycles, and
//! instances stepping on several threads at once. Every abuse must answer Error, with a logger
//! message while the instance is alive, and leave the process running; the instance stays
//! usable where the standard lets it (docs/fmu.md, "Abuse and leak checks").
//!
//! FMI 2.0 state machines: sections 3.2.3 (Model Exchange) and 4.2.4 (Co-Simulation); FMI 3.0
//! Co-Simulation: section 4.2.3.

#[path = "../../tests/fmu_common/mod.rs"]
mod fmu_common;

use std::ffi::{CStr, CString, c_char};
use std::path::PathBuf;
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};

use flexrotor_fmu::model_description::INSTANTIATION_TOKEN;
use flexrotor_fmu::variables::{STATE_SLOTS, vr};
use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;

const THETA0: u32 = vr::FIRST_INPUT;
const FZ: u32 = vr::FIRST_OUTPUT + 2;
const TIP_FLAP: u32 = vr::FIRST_OUTPUT + 12;
const STEP: f64 = 0.007;
const OK2: fmi2Status = fmi2Status_fmi2OK;
const ERROR2: fmi2Status = fmi2Status_fmi2Error;
const OK3: fmi3Status = fmi3Status_fmi3OK;
const ERROR3: fmi3Status = fmi3Status_fmi3Error;

/// The shared library inside both FMUs, as built (scripts/build_fmu.sh copies it unchanged
/// but for its debug sections).
pub fn library() -> PathBuf {
    let fmu = &fmu_common::fmus().0;
    fmu.parent().and_then(|p| p.parent()).expect("<target>/fmu/FlexRotor.fmu").join("release/libflexrotor_fmu.so")
}

fn fmi2() -> &'static Fmi2Binding {
    static LIB: OnceLock<Fmi2Binding> = OnceLock::new();
    LIB.get_or_init(|| unsafe { Fmi2Binding::new(library()) }.expect("load the FMU library (FMI 2)"))
}

fn fmi3() -> &'static Fmi3Binding {
    static LIB: OnceLock<Fmi3Binding> = OnceLock::new();
    LIB.get_or_init(|| unsafe { Fmi3Binding::new(library()) }.expect("load the FMU library (FMI 3)"))
}

/// Logger messages received, as (instance name, message). FMI 2 messages arrive through
/// fmi-sys's C logger and the `log` crate; FMI 3 ones through [`log3`].
static MESSAGES: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Recorder;

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        MESSAGES.lock().unwrap().push((record.target().to_string(), record.args().to_string()));
    }
    fn flush(&self) {}
}

fn record_messages() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        log::set_logger(&Recorder).expect("one logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// The messages logged for instance `name` since the last call.
fn take_messages(name: &str) -> Vec<String> {
    let mut all = MESSAGES.lock().unwrap();
    let (mine, others): (Vec<_>, Vec<_>) = all.drain(..).partition(|(n, _)| n == name);
    *all = others;
    mine.into_iter().map(|(_, m)| m).collect()
}

/// The FMI 3 logger: the instance environment is the instance name (a static C string).
unsafe extern "C" fn log3(environment: fmi3InstanceEnvironment, _status: fmi3Status, _category: fmi3String, message: fmi3String) {
    let name = unsafe { CStr::from_ptr(environment as *const c_char) }.to_string_lossy().into_owned();
    let message = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    MESSAGES.lock().unwrap().push((name, message));
}

fn c(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// An FMI 2 instance of `kind` named `name`, without a resource location (built-in cases).
fn instantiate2(name: &str, kind: fmi2Type) -> fmi2Component {
    record_messages();
    let functions = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let (name, guid) = (c(name), c(INSTANTIATION_TOKEN));
    let component = unsafe { fmi2().fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), null(), &functions, 0, 1) };
    assert!(!component.is_null(), "fmi2Instantiate");
    component
}

/// An FMI 3 Co-Simulation instance named `name`; the name is also the logger's environment.
fn instantiate3(name: &'static CStr) -> fmi3Instance {
    record_messages();
    let environment = name.as_ptr() as fmi3InstanceEnvironment;
    let token = c(INSTANTIATION_TOKEN);
    let instance = unsafe { fmi3().fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), null(), false, true, false, false, null(), 0, environment, Some(log3), None) };
    assert!(!instance.is_null(), "fmi3InstantiateCoSimulation");
    instance
}

/// 2 modes (a quick initialization) and collective `theta0`, set before initialization.
fn configure2(c: fmi2Component, theta0: f64) {
    let lib = fmi2();
    unsafe {
        assert_eq!(lib.fmi2SetInteger(c, &vr::N_MODES, 1, &2), OK2);
        assert_eq!(lib.fmi2SetReal(c, [vr::AZIMUTH_STEP, THETA0].as_ptr(), 2, [5f64.to_radians(), theta0].as_ptr()), OK2);
    }
}

fn initialize2(c: fmi2Component) {
    let lib = fmi2();
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
        assert_eq!(lib.fmi2EnterInitializationMode(c), OK2);
        assert_eq!(lib.fmi2ExitInitializationMode(c), OK2);
    }
}

fn get2(c: fmi2Component, vr: u32) -> (fmi2Status, f64) {
    let mut v = f64::NAN;
    let status = unsafe { fmi2().fmi2GetReal(c, &vr, 1, &mut v) };
    (status, v)
}

fn get3(i: fmi3Instance, vr: u32) -> (fmi3Status, f64) {
    let mut v = f64::NAN;
    let status = unsafe { fmi3().fmi3GetFloat64(i, &vr, 1, &mut v, 1) };
    (status, v)
}

/// Steps an FMI 2 instance `steps` times from `t`; thrust and tip flap after each, as bits.
fn run2(c: fmi2Component, t: &mut f64, steps: usize) -> Vec<[u64; 2]> {
    (0..steps)
        .map(|_| {
            assert_eq!(unsafe { fmi2().fmi2DoStep(c, *t, STEP, 1) }, OK2);
            *t += STEP;
            [get2(c, FZ).1.to_bits(), get2(c, TIP_FLAP).1.to_bits()]
        })
        .collect()
}

/// A named FMI 2 call with valid arguments, so that only the phase can make it illegal.
type Call2 = (&'static str, fn(fmi2Component) -> fmi2Status);

fn calls2() -> Vec<Call2> {
    vec![
        ("setupExperiment", |c| unsafe { fmi2().fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }),
        ("enterInitializationMode", |c| unsafe { fmi2().fmi2EnterInitializationMode(c) }),
        ("exitInitializationMode", |c| unsafe { fmi2().fmi2ExitInitializationMode(c) }),
        ("terminate", |c| unsafe { fmi2().fmi2Terminate(c) }),
        ("doStep", |c| unsafe { fmi2().fmi2DoStep(c, 0.0, STEP, 1) }),
        ("getReal(output)", |c| get2(c, FZ).0),
        ("setReal(input)", |c| unsafe { fmi2().fmi2SetReal(c, &THETA0, 1, &0.1) }),
        ("setReal(parameter)", |c| unsafe { fmi2().fmi2SetReal(c, &vr::RHO, 1, &1.0) }),
        ("setInteger(parameter)", |c| unsafe { fmi2().fmi2SetInteger(c, &vr::N_MODES, 1, &2) }),
        ("setString(parameter)", |c| unsafe { fmi2().fmi2SetString(c, &vr::CASE, 1, &c"baseline".as_ptr()) }),
        ("enterEventMode", |c| unsafe { fmi2().fmi2EnterEventMode(c) }),
        ("newDiscreteStates", |c| unsafe { fmi2().fmi2NewDiscreteStates(c, &mut fmi2EventInfo::default()) }),
        ("enterContinuousTimeMode", |c| unsafe { fmi2().fmi2EnterContinuousTimeMode(c) }),
        ("completedIntegratorStep", |c| unsafe { fmi2().fmi2CompletedIntegratorStep(c, 1, &mut 0, &mut 0) }),
        ("setTime", |c| unsafe { fmi2().fmi2SetTime(c, 0.0) }),
        ("setContinuousStates", |c| unsafe { fmi2().fmi2SetContinuousStates(c, [0.0; STATE_SLOTS].as_ptr(), STATE_SLOTS) }),
        ("getContinuousStates", |c| unsafe { fmi2().fmi2GetContinuousStates(c, [0.0; STATE_SLOTS].as_mut_ptr(), STATE_SLOTS) }),
        ("getDerivatives", |c| unsafe { fmi2().fmi2GetDerivatives(c, [0.0; STATE_SLOTS].as_mut_ptr(), STATE_SLOTS) }),
        ("getEventIndicators", |c| unsafe { fmi2().fmi2GetEventIndicators(c, null_mut(), 0) }),
        ("getNominalsOfContinuousStates", |c| unsafe { fmi2().fmi2GetNominalsOfContinuousStates(c, [0.0; STATE_SLOTS].as_mut_ptr(), STATE_SLOTS) }),
        ("cancelStep", |c| unsafe { fmi2().fmi2CancelStep(c) }),
    ]
}

/// Every call in `illegal` answers Error with a logger message, in the phase `phase`.
fn refused2(c: fmi2Component, name: &str, phase: &str, illegal: &[&str]) {
    let calls = calls2();
    for call in illegal {
        let (_, f) = calls.iter().find(|(n, _)| n == call).unwrap_or_else(|| panic!("no call {call}"));
        assert_eq!(f(c), ERROR2, "{call} in {phase} must answer Error");
        let messages = take_messages(name);
        assert!(!messages.is_empty(), "{call} in {phase}: no logger message");
    }
}

/// The Model Exchange calls, illegal on a Co-Simulation instance in every phase.
const ME_CALLS: [&str; 10] = [
    "enterEventMode",
    "newDiscreteStates",
    "enterContinuousTimeMode",
    "completedIntegratorStep",
    "setTime",
    "setContinuousStates",
    "getContinuousStates",
    "getDerivatives",
    "getEventIndicators",
    "getNominalsOfContinuousStates",
];

#[test]
fn fmi2_cosimulation_refuses_every_call_out_of_order_and_keeps_going() {
    let name = "cs-order";
    let c = instantiate2(name, fmi2Type_fmi2CoSimulation);
    let with_me = |own: &[&'static str]| [own, &ME_CALLS[..]].concat();
    refused2(c, name, "instantiated", &with_me(&["exitInitializationMode", "terminate", "doStep", "getReal(output)", "cancelStep"]));
    configure2(c, 0.15);
    let lib = fmi2();
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
        assert_eq!(lib.fmi2EnterInitializationMode(c), OK2);
    }
    refused2(c, name, "initialization", &with_me(&["setupExperiment", "enterInitializationMode", "terminate", "doStep"]));
    assert_eq!(unsafe { lib.fmi2ExitInitializationMode(c) }, OK2);
    let step_complete = ["setupExperiment", "enterInitializationMode", "exitInitializationMode", "setReal(parameter)", "setInteger(parameter)", "setString(parameter)"];
    refused2(c, name, "stepComplete", &with_me(&step_complete));
    let before = run2(c, &mut 0.0, 2);
    assert_eq!(unsafe { lib.fmi2Terminate(c) }, OK2);
    let terminated = ["setupExperiment", "enterInitializationMode", "exitInitializationMode", "terminate", "doStep", "setReal(input)", "setReal(parameter)"];
    refused2(c, name, "terminated", &with_me(&terminated));
    // Getters stay legal after terminate (FMI 2.0 table 4.2.4): the last step's values.
    assert_eq!([get2(c, FZ), get2(c, TIP_FLAP)].map(|(s, v)| (s, v.to_bits())), [(OK2, before[1][0]), (OK2, before[1][1])]);
    assert_eq!(unsafe { lib.fmi2Reset(c) }, OK2);
    refused2(c, name, "instantiated after reset", &["doStep", "terminate"]);
    unsafe { lib.fmi2FreeInstance(c) };
}

#[test]
fn fmi2_model_exchange_refuses_every_call_out_of_order() {
    let name = "me-order";
    let c = instantiate2(name, fmi2Type_fmi2ModelExchange);
    let lib = fmi2();
    let instantiated = [
        "exitInitializationMode",
        "terminate",
        "doStep",
        "getReal(output)",
        "enterEventMode",
        "newDiscreteStates",
        "enterContinuousTimeMode",
        "completedIntegratorStep",
        "setTime",
        "setContinuousStates",
        "getContinuousStates",
        "getDerivatives",
        "getEventIndicators",
    ];
    refused2(c, name, "instantiated", &instantiated);
    configure2(c, 0.15);
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
        assert_eq!(lib.fmi2EnterInitializationMode(c), OK2);
    }
    refused2(
        c,
        name,
        "initialization",
        &["setupExperiment", "enterInitializationMode", "enterEventMode", "enterContinuousTimeMode", "newDiscreteStates", "completedIntegratorStep", "doStep", "terminate"],
    );
    assert_eq!(unsafe { lib.fmi2ExitInitializationMode(c) }, OK2);
    refused2(c, name, "event", &["setupExperiment", "enterInitializationMode", "exitInitializationMode", "completedIntegratorStep", "doStep", "setReal(parameter)"]);
    assert_eq!(unsafe { lib.fmi2EnterContinuousTimeMode(c) }, OK2);
    refused2(
        c,
        name,
        "continuousTime",
        &["setupExperiment", "enterInitializationMode", "exitInitializationMode", "newDiscreteStates", "enterContinuousTimeMode", "doStep", "setInteger(parameter)"],
    );
    assert_eq!(calls2().iter().find(|(n, _)| *n == "completedIntegratorStep").unwrap().1(c), OK2);
    assert_eq!(unsafe { lib.fmi2Terminate(c) }, OK2);
    refused2(
        c,
        name,
        "terminated",
        &[
            "exitInitializationMode",
            "enterEventMode",
            "enterContinuousTimeMode",
            "newDiscreteStates",
            "completedIntegratorStep",
            "setTime",
            "setContinuousStates",
            "doStep",
            "terminate",
            "setReal(input)",
        ],
    );
    unsafe { lib.fmi2FreeInstance(c) };
}

#[test]
fn fmi3_cosimulation_refuses_every_call_out_of_order() {
    let name = "fmi3-order";
    let i = instantiate3(c"fmi3-order");
    let lib = fmi3();
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let mut step = |i: fmi3Instance, t: f64| unsafe { lib.fmi3DoStep(i, t, STEP, true, &mut event, &mut terminate, &mut early, &mut last) };
    let check = |what: &str, status: fmi3Status| {
        assert_eq!(status, ERROR3, "{what} must answer Error");
        assert!(!take_messages(name).is_empty(), "{what}: no logger message");
    };
    check("doStep before initialization", step(i, 0.0));
    check("exitInitializationMode before initialization", unsafe { lib.fmi3ExitInitializationMode(i) });
    check("terminate before initialization", unsafe { lib.fmi3Terminate(i) });
    check("getFloat64(output) before initialization", get3(i, FZ).0);
    check("enterStepMode", unsafe { lib.fmi3EnterStepMode(i) });
    check("enterEventMode", unsafe { lib.fmi3EnterEventMode(i) });
    check("setTime (Model Exchange)", unsafe { lib.fmi3SetTime(i, 0.0) });
    unsafe {
        assert_eq!(lib.fmi3SetInt32(i, &vr::N_MODES, 1, &2, 1), OK3);
        assert_eq!(lib.fmi3SetFloat64(i, &vr::AZIMUTH_STEP, 1, &5f64.to_radians(), 1), OK3);
        assert_eq!(lib.fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0), OK3);
    }
    check("enterInitializationMode twice", unsafe { lib.fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0) });
    check("doStep in initialization", step(i, 0.0));
    assert_eq!(unsafe { lib.fmi3ExitInitializationMode(i) }, OK3);
    check("exitInitializationMode twice", unsafe { lib.fmi3ExitInitializationMode(i) });
    check("setFloat64(parameter) after initialization", unsafe { lib.fmi3SetFloat64(i, &vr::RHO, 1, &1.0, 1) });
    check("setInt32(parameter) after initialization", unsafe { lib.fmi3SetInt32(i, &vr::N_MODES, 1, &3, 1) });
    assert_eq!(step(i, 0.0), OK3);
    let thrust = get3(i, FZ);
    assert_eq!(unsafe { lib.fmi3Terminate(i) }, OK3);
    check("terminate twice", unsafe { lib.fmi3Terminate(i) });
    check("doStep after terminate", step(i, STEP));
    check("setFloat64(input) after terminate", unsafe { lib.fmi3SetFloat64(i, &THETA0, 1, &0.1, 1) });
    assert_eq!(get3(i, FZ).0, OK3, "getters stay legal after terminate (FMI 3.0 section 4.2.3)");
    assert_eq!(get3(i, FZ).1.to_bits(), thrust.1.to_bits());
    unsafe { lib.fmi3FreeInstance(i) };
}

#[test]
fn null_pointers_answer_error() {
    let lib = fmi2();
    let name = "nulls";
    record_messages();
    let guid = c(INSTANTIATION_TOKEN);
    let functions = fmi2CallbackFunctions { logger: None, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: null_mut() };
    unsafe {
        // A null instance name, GUID or callbacks table: no instance, or one without a logger.
        assert!(lib.fmi2Instantiate(null(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), null(), &functions, 0, 0).is_null());
        assert!(lib.fmi2Instantiate(c"n".as_ptr(), fmi2Type_fmi2CoSimulation, null(), null(), &functions, 0, 0).is_null());
        assert!(lib.fmi2Instantiate(c"n".as_ptr(), 7, guid.as_ptr(), null(), &functions, 0, 0).is_null(), "an unknown fmuType");
        let quiet = lib.fmi2Instantiate(c"n".as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0);
        assert!(!quiet.is_null());
        assert_eq!(lib.fmi2DoStep(quiet, 0.0, STEP, 1), ERROR2, "an instance without a logger still answers");
        lib.fmi2FreeInstance(quiet);
        // A null instance to every kind of call.
        for (call, f) in calls2() {
            assert_eq!(f(null_mut()), ERROR2, "{call}(NULL)");
        }
        lib.fmi2FreeInstance(null_mut());
        let c = instantiate2(name, fmi2Type_fmi2CoSimulation);
        let mut v = 0.0;
        assert_eq!(lib.fmi2GetReal(c, null(), 1, &mut v), ERROR2, "null value references");
        assert_eq!(lib.fmi2GetReal(c, &THETA0, 1, null_mut()), ERROR2, "null values");
        assert_eq!(lib.fmi2SetReal(c, &THETA0, 1, null()), ERROR2);
        assert_eq!(lib.fmi2SetString(c, &vr::CASE, 1, &null()), ERROR2, "a null string");
        assert_eq!(lib.fmi2GetReal(c, null(), 0, null_mut()), OK2, "nothing asked: null arrays allowed");
        assert_eq!(lib.fmi2SetDebugLogging(c, 1, 0, null()), OK2);
        assert_eq!(lib.fmi2GetFMUstate(c, null_mut()), ERROR2);
        assert_eq!(lib.fmi2SetFMUstate(c, null_mut()), ERROR2);
        assert_eq!(lib.fmi2FreeFMUstate(c, null_mut()), OK2, "a null slot is ignored");
        let mut state: fmi2FMUstate = null_mut();
        assert_eq!(lib.fmi2FreeFMUstate(c, &mut state), OK2, "a null state is ignored (FMI 2.0 section 2.1.8)");
        assert_eq!(lib.fmi2SerializedFMUstateSize(c, null_mut(), &mut 0), ERROR2);
        assert_eq!(lib.fmi2DeSerializeFMUstate(c, null(), 10, &mut state), ERROR2);
        assert_eq!(lib.fmi2DeSerializeFMUstate(c, b"garbage".as_ptr() as *const fmi2Byte, 7, &mut state), ERROR2, "bytes that are no state");
        assert_eq!(lib.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()), ERROR2);
        assert!(take_messages(name).len() >= 10, "each refusal is logged");
        lib.fmi2FreeInstance(c);
    }
    let lib3 = fmi3();
    unsafe {
        assert!(lib3.fmi3InstantiateCoSimulation(null(), guid.as_ptr(), null(), false, false, false, false, null(), 0, null_mut(), None, None).is_null());
        let i = lib3.fmi3InstantiateCoSimulation(c"n3".as_ptr(), guid.as_ptr(), null(), false, false, false, false, null(), 0, null_mut(), None, None);
        assert!(!i.is_null(), "no logger and no resource path are allowed (FMI 3.0)");
        assert_eq!(lib3.fmi3GetFloat64(i, &THETA0, 1, null_mut(), 1), ERROR3);
        assert_eq!(lib3.fmi3GetFloat64(i, &THETA0, 1, &mut 0.0, 2), ERROR3, "nValues does not match");
        assert_eq!(lib3.fmi3DoStep(null_mut(), 0.0, STEP, true, null_mut(), null_mut(), null_mut(), null_mut()), ERROR3);
        lib3.fmi3FreeInstance(i);
        lib3.fmi3FreeInstance(null_mut());
    }
}

#[test]
fn double_free_and_calls_after_free_answer_error() {
    let (lib, lib3) = (fmi2(), fmi3());
    let c = instantiate2("freed", fmi2Type_fmi2CoSimulation);
    unsafe {
        let mut state: fmi2FMUstate = null_mut();
        assert_eq!(lib.fmi2GetFMUstate(c, &mut state), OK2);
        let copy = state;
        assert_eq!(lib.fmi2FreeFMUstate(c, &mut state), OK2);
        assert!(state.is_null());
        let mut stale = copy;
        assert_eq!(lib.fmi2FreeFMUstate(c, &mut stale), ERROR2, "a state freed twice");
        assert_eq!(lib.fmi2SetFMUstate(c, copy), ERROR2, "a freed state");
        assert!(take_messages("freed").iter().any(|m| m.contains("freed already")));
        // An FMI 2 instance given to FMI 3 functions.
        assert_eq!(lib3.fmi3Terminate(c), ERROR3);
        lib3.fmi3FreeInstance(c);
        assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2, "still alive after fmi3FreeInstance refused it");
        lib.fmi2FreeInstance(c);
        lib.fmi2FreeInstance(c);
        for (call, f) in calls2() {
            assert_eq!(f(c), ERROR2, "{call} after free");
        }
    }
    let i = instantiate3(c"freed3");
    unsafe {
        lib3.fmi3FreeInstance(i);
        lib3.fmi3FreeInstance(i);
        assert_eq!(lib3.fmi3Terminate(i), ERROR3);
        assert_eq!(get3(i, THETA0).0, ERROR3);
    }
}

#[test]
fn non_finite_inputs_parameters_and_times_answer_error_and_change_nothing() {
    let lib = fmi2();
    let name = "nan";
    let c = instantiate2(name, fmi2Type_fmi2CoSimulation);
    configure2(c, 0.15);
    let reals = [vr::AZIMUTH_STEP, vr::RHO, vr::OMEGA_REF, vr::LOG_INTERVAL];
    for vr in reals.iter().copied().chain(vr::FIRST_INPUT..vr::FIRST_INPUT + 8) {
        let kept = get2(c, vr);
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(unsafe { lib.fmi2SetReal(c, &vr, 1, &bad) }, ERROR2, "value reference {vr} = {bad}");
            assert!(take_messages(name).iter().any(|m| m.contains(&format!("{bad}"))), "the message names the value {bad}");
            assert_eq!(get2(c, vr).1.to_bits(), kept.1.to_bits(), "value reference {vr} kept");
        }
    }
    assert_eq!(unsafe { lib.fmi2SetupExperiment(c, 0, 0.0, f64::NAN, 0, 0.0) }, ERROR2, "a NaN start time");
    initialize2(c);
    let reference = {
        let r = instantiate2("nan-reference", fmi2Type_fmi2CoSimulation);
        configure2(r, 0.15);
        initialize2(r);
        let run = run2(r, &mut 0.0, 3);
        unsafe { lib.fmi2FreeInstance(r) };
        run
    };
    for vr in vr::FIRST_INPUT..vr::FIRST_INPUT + 8 {
        assert_eq!(unsafe { lib.fmi2SetReal(c, &vr, 1, &f64::NAN) }, ERROR2);
    }
    for (t, h) in [(f64::NAN, STEP), (0.0, f64::NAN), (0.0, f64::INFINITY), (f64::INFINITY, STEP), (0.0, -STEP)] {
        assert_eq!(unsafe { lib.fmi2DoStep(c, t, h, 1) }, ERROR2, "doStep({t}, {h})");
    }
    assert_eq!(run2(c, &mut 0.0, 3), reference, "the refused calls changed nothing: the run is bit for bit the reference");
    let fmi3 = fmi3();
    let i = instantiate3(c"nan3");
    unsafe {
        assert_eq!(fmi3.fmi3SetFloat64(i, &THETA0, 1, &f64::NAN, 1), ERROR3);
        assert_eq!(fmi3.fmi3EnterInitializationMode(i, false, 0.0, f64::INFINITY, false, 0.0), ERROR3, "an infinite start time");
        assert!(take_messages("nan3").len() >= 2);
        fmi3.fmi3FreeInstance(i);
        lib.fmi2FreeInstance(c);
    }
}

#[test]
fn zero_negative_and_huge_step_sizes() {
    let lib = fmi2();
    let name = "steps";
    let c = instantiate2(name, fmi2Type_fmi2CoSimulation);
    configure2(c, 0.15);
    initialize2(c);
    let at_start = get2(c, FZ).1;
    unsafe {
        assert_eq!(lib.fmi2DoStep(c, 0.0, 0.0, 1), OK2, "a zero step is legal");
        assert_eq!(get2(c, FZ).1.to_bits(), at_start.to_bits(), "and changes nothing");
        assert_eq!(lib.fmi2DoStep(c, 0.0, -1.0, 1), ERROR2, "a negative step");
        assert_eq!(lib.fmi2DoStep(c, 0.0, 1e6, 1), ERROR2, "a 1e6 s step (4.6e8 internal steps)");
        let message = take_messages(name).join("\n");
        assert!(message.contains("1000000") && message.contains("internal steps"), "the message names the step: {message}");
        let mut time = f64::NAN;
        assert_eq!(lib.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut time), OK2);
        assert_eq!(time, 0.0, "the refused steps left the time");
    }
    let mut t = 0.0;
    assert!(run2(c, &mut t, 2).iter().all(|v| f64::from_bits(v[0]).is_finite()), "the instance still steps");
    let fmi3 = fmi3();
    let i = instantiate3(c"steps3");
    unsafe {
        assert_eq!(fmi3.fmi3SetInt32(i, &vr::N_MODES, 1, &2, 1), OK3);
        assert_eq!(fmi3.fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0), OK3);
        assert_eq!(fmi3.fmi3ExitInitializationMode(i), OK3);
        let (mut e, mut term, mut early, mut last) = (false, false, false, f64::NAN);
        assert_eq!(fmi3.fmi3DoStep(i, 0.0, 1e6, true, &mut e, &mut term, &mut early, &mut last), ERROR3);
        assert_eq!(last, 0.0, "lastSuccessfulTime is the start");
        assert_eq!(fmi3.fmi3DoStep(i, 0.0, -1e-3, true, &mut e, &mut term, &mut early, &mut last), ERROR3);
        assert_eq!(fmi3.fmi3DoStep(i, 0.0, 0.0, true, &mut e, &mut term, &mut early, &mut last), OK3);
        fmi3.fmi3FreeInstance(i);
        lib.fmi2FreeInstance(c);
    }
}

/// Instantiate and free `cycles` times, every version and interface, with a state saved,
/// serialized and freed in each; every fifth instance set up and entered into initialization.
pub fn instantiate_free_cycles(cycles: usize) {
    let (lib, lib3) = (fmi2(), fmi3());
    for k in 0..cycles {
        let kind = if k % 2 == 0 { fmi2Type_fmi2CoSimulation } else { fmi2Type_fmi2ModelExchange };
        let c = instantiate2("cycle", kind);
        unsafe {
            let mut state: fmi2FMUstate = null_mut();
            assert_eq!(lib.fmi2GetFMUstate(c, &mut state), OK2);
            let mut size = 0;
            assert_eq!(lib.fmi2SerializedFMUstateSize(c, state, &mut size), OK2);
            let mut bytes = vec![0 as fmi2Byte; size];
            assert_eq!(lib.fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size), OK2);
            assert_eq!(lib.fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut state), OK2);
            assert_eq!(lib.fmi2FreeFMUstate(c, &mut state), OK2);
            if k % 5 == 0 {
                assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
                assert_eq!(lib.fmi2EnterInitializationMode(c), OK2);
                assert_eq!(lib.fmi2DoStep(c, 0.0, STEP, 1), ERROR2, "a refusal, logged, in every fifth cycle");
            }
            lib.fmi2FreeInstance(c);
        }
        let i = instantiate3(c"cycle3");
        unsafe { lib3.fmi3FreeInstance(i) };
    }
    take_messages("cycle");
}

#[test]
fn thousands_of_instantiate_free_cycles() {
    instantiate_free_cycles(5000);
}

/// The cycles scripts/leak_check.sh runs under valgrind (`FLEXROTOR_LEAK_CYCLES`, default 1000).
#[test]
#[ignore = "run under valgrind by scripts/leak_check.sh"]
fn instantiate_free_cycles_for_the_leak_check() {
    let cycles = std::env::var("FLEXROTOR_LEAK_CYCLES").map_or(1000, |v| v.parse().expect("FLEXROTOR_LEAK_CYCLES: a count"));
    instantiate_free_cycles(cycles);
}

/// Bytes valgrind reports lost of `kind` (`definitely`, `indirectly`); 0 when it found every
/// heap block freed.
fn lost(report: &str, kind: &str) -> u64 {
    if report.contains("All heap blocks were freed") {
        return 0;
    }
    let line = report.lines().find(|l| l.contains(&format!("{kind} lost:"))).unwrap_or_else(|| panic!("no `{kind} lost` line in:\n{report}"));
    let figure = line.split(&format!("{kind} lost:")).nth(1).and_then(|r| r.split_whitespace().next()).expect("a byte count");
    figure.replace(',', "").parse().expect("a byte count")
}

#[test]
fn a_thousand_instantiate_free_cycles_leak_nothing_under_valgrind() {
    let out = std::process::Command::new("bash")
        .arg(fmu_common::root().join("scripts/leak_check.sh"))
        .arg("1000")
        .env("FLEXROTOR_ABUSE_TEST", std::env::current_exe().unwrap())
        .output()
        .expect("run scripts/leak_check.sh");
    let report = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "scripts/leak_check.sh failed:\n{report}");
    assert!(report.contains("1000 cycles"), "{report}");
    assert_eq!(lost(&report, "definitely"), 0, "{report}");
    assert_eq!(lost(&report, "indirectly"), 0, "{report}");
}

#[test]
fn instances_on_several_threads_step_as_one_alone() {
    let collectives = [0.05, 0.10, 0.15, 0.20];
    let run = |k: usize, theta0: f64| {
        let name = format!("thread-{k}");
        let c = instantiate2(&name, fmi2Type_fmi2CoSimulation);
        configure2(c, theta0);
        initialize2(c);
        let run = run2(c, &mut 0.0, 10);
        unsafe { fmi2().fmi2FreeInstance(c) };
        run
    };
    let alone: Vec<_> = collectives.iter().enumerate().map(|(k, &theta0)| run(k, theta0)).collect();
    let threaded: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = collectives.iter().enumerate().map(|(k, &theta0)| s.spawn(move || run(k, theta0))).collect();
        handles.into_iter().map(|h| h.join().expect("a stepping thread")).collect()
    });
    assert_eq!(threaded, alone, "each thread's run is bit for bit the single-threaded one");
    assert_ne!(alone[0], alone[3], "the collectives differ, so the runs do");
}
