//! The FMI 2.0 entry points (Co-Simulation and Model Exchange): thin adapters that convert C
//! arguments, call [`Instance`] and turn its [`Problem`]s into a status and a logger message.
//! Every function is written against the header's types and checked against its
//! function-pointer type at compile time (the `signatures` block at the end).

#![allow(non_snake_case, non_upper_case_globals)]

use std::ffi::{CString, c_char};

use fmi_sys::fmi2::*;

use crate::ffi::{array, array_mut, guarded, resource_folder, text};
use crate::instance::{Instance, Interface};
use crate::model_description::INSTANTIATION_TOKEN;
use crate::problem::{Problem, Severity};
use crate::variables::STATE_SLOTS;

/// What `fmi2Component` points to.
struct Component {
    instance: Instance,
    name: CString,
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    /// The strings last returned by `fmi2GetString`, alive until the next call.
    strings: Vec<CString>,
}

impl Component {
    fn log(&self, status: fmi2Status, call: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let text = CString::new(format!("{call}: {message}").replace('\0', " ")).unwrap_or_default();
        let category = if status == fmi2Status_fmi2Warning { c"logStatusWarning" } else { c"logStatusError" };
        // SAFETY: the importer's logger, called with NUL-terminated strings and a "%s" format.
        unsafe { logger(self.environment, self.name.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), text.as_ptr()) };
    }
}

fn status(severity: Severity) -> fmi2Status {
    match severity {
        Severity::Warning => fmi2Status_fmi2Warning,
        Severity::Error => fmi2Status_fmi2Error,
    }
}

/// Runs `f` on the component behind `c`, logging a problem and returning its status.
unsafe fn call(c: fmi2Component, name: &str, f: impl FnOnce(&mut Component) -> Result<(), Problem>) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let component = c as *mut Component;
    // SAFETY: `c` came from fmi2Instantiate and is not freed (the importer's contract).
    let result = guarded(|| f(unsafe { &mut *component }));
    match result {
        Ok(()) => fmi2Status_fmi2OK,
        Err(problem) => {
            // SAFETY: as above; the closure's borrow has ended.
            let component = unsafe { &mut *component };
            if problem.message.starts_with("internal error") {
                component.instance.mark_failed();
            }
            let s = status(problem.severity);
            component.log(s, name, &problem.message);
            s
        }
    }
}

/// Applies `f` to each `(vr, value)` pair, stopping at the first error; the worst warning
/// is kept.
fn each<T>(vrs: &[u32], values: &mut [T], mut f: impl FnMut(u32, &mut T) -> Result<(), Problem>) -> Result<(), Problem> {
    let mut warning = None;
    for (vr, value) in vrs.iter().zip(values.iter_mut()) {
        match f(*vr, value) {
            Ok(()) => {}
            Err(p) if p.severity == Severity::Warning => warning = Some(p),
            Err(p) => return Err(p),
        }
    }
    warning.map_or(Ok(()), Err)
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, _logging_on: fmi2Boolean, _n: usize, _categories: *const fmi2String) -> fmi2Status {
    // Warnings and errors are always logged; there are no other categories.
    unsafe { call(c, "fmi2SetDebugLogging", |_| Ok(())) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    _loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: the importer passes valid callbacks or null.
    let callbacks = unsafe { functions.as_ref() };
    let logger = callbacks.and_then(|f| f.logger);
    let environment = callbacks.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
    let made = guarded(|| {
        // SAFETY: NUL-terminated strings or null, per the standard.
        let name = unsafe { text(instanceName, "instanceName") }?;
        let guid = unsafe { text(fmuGUID, "fmuGUID") }?;
        if guid != INSTANTIATION_TOKEN {
            return Err(Problem::error(format!("fmuGUID = {guid}: this binary is {INSTANTIATION_TOKEN}")));
        }
        let interface = match fmuType {
            fmi2Type_fmi2ModelExchange => Interface::ModelExchange,
            fmi2Type_fmi2CoSimulation => Interface::CoSimulation,
            other => return Err(Problem::error(format!("fmuType = {other}: neither Model Exchange (0) nor Co-Simulation (1)"))),
        };
        let resources = if fmuResourceLocation.is_null() { None } else { resource_folder(unsafe { text(fmuResourceLocation, "fmuResourceLocation") }?) };
        let name = CString::new(name).expect("from a C string");
        Ok(Component { instance: Instance::new(interface, resources), name, logger, environment, strings: Vec::new() })
    });
    match made {
        Ok(component) => Box::into_raw(Box::new(component)) as fmi2Component,
        Err(problem) => {
            let failed = Component {
                instance: Instance::new(Interface::CoSimulation, None),
                name: CString::new("flexrotor").expect("no NUL"),
                logger,
                environment,
                strings: Vec::new(),
            };
            failed.log(fmi2Status_fmi2Error, "fmi2Instantiate", &problem.message);
            std::ptr::null_mut()
        }
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        // SAFETY: made by Box::into_raw in fmi2Instantiate, freed once.
        let _ = guarded(|| {
            drop(unsafe { Box::from_raw(c as *mut Component) });
            Ok(())
        });
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    unsafe { call(c, "fmi2SetupExperiment", |m| m.instance.setup_experiment(startTime)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { call(c, "fmi2EnterInitializationMode", |m| m.instance.enter_initialization()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { call(c, "fmi2ExitInitializationMode", |m| m.instance.exit_initialization()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { call(c, "fmi2Terminate", |m| m.instance.terminate()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe {
        call(c, "fmi2Reset", |m| {
            m.instance.reset();
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetReal", |m| {
            let (vrs, values) = (array(vr, nvr, "vr")?, array_mut(value, nvr, "value")?);
            each(vrs, values, |vr, v| m.instance.real(vr).map(|x| *v = x))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetInteger", |m| {
            let (vrs, values) = (array(vr, nvr, "vr")?, array_mut(value, nvr, "value")?);
            each(vrs, values, |vr, v| m.instance.integer(vr).map(|x| *v = x))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *mut fmi2Boolean) -> fmi2Status {
    unsafe { call(c, "fmi2GetBoolean", |_| no_variables("Boolean", vr, nvr)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetString", |m| {
            let (vrs, values) = (array(vr, nvr, "vr")?, array_mut(value, nvr, "value")?);
            m.strings.clear();
            for vr in vrs {
                let s = m.instance.string(*vr)?;
                m.strings.push(CString::new(s).map_err(|_| Problem::error("a string with a NUL byte"))?);
            }
            for (v, s) in values.iter_mut().zip(&m.strings) {
                *v = s.as_ptr();
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    unsafe {
        call(c, "fmi2SetReal", |m| {
            let (vrs, values) = (array(vr, nvr, "vr")?, array(value, nvr, "value")?);
            each(vrs, &mut values.to_vec(), |vr, v| m.instance.set_real(vr, *v))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status {
    unsafe {
        call(c, "fmi2SetInteger", |m| {
            let (vrs, values) = (array(vr, nvr, "vr")?, array(value, nvr, "value")?);
            each(vrs, &mut values.to_vec(), |vr, v| m.instance.set_integer(vr, *v))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *const fmi2Boolean) -> fmi2Status {
    unsafe { call(c, "fmi2SetBoolean", |_| no_variables("Boolean", vr, nvr)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
    unsafe {
        call(c, "fmi2SetString", |m| {
            let (vrs, values) = (array(vr, nvr, "vr")?, array(value, nvr, "value")?);
            each(vrs, &mut values.to_vec(), |vr, v| m.instance.set_string(vr, text(*v, "value")?))
        })
    }
}

/// Value references given to a type the FMU has no variables of.
unsafe fn no_variables(kind: &str, vr: *const fmi2ValueReference, nvr: usize) -> Result<(), Problem> {
    match unsafe { array(vr, nvr, "vr") }?.first() {
        Some(vr) => Err(Problem::error(format!("value reference {vr}: the FMU has no {kind} variables"))),
        None => Ok(()),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetFMUstate", |m| {
            let slot = FMUstate.as_mut().ok_or_else(|| Problem::error("FMUstate: null pointer"))?;
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(m.instance.clone())) as fmi2FMUstate;
            } else {
                *(*slot as *mut Instance) = m.instance.clone();
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        call(c, "fmi2SetFMUstate", |m| {
            let saved = (FMUstate as *const Instance).as_ref().ok_or_else(|| Problem::error("FMUstate: null"))?;
            m.instance.restore(saved)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call(c, "fmi2FreeFMUstate", |_| {
            if let Some(slot) = FMUstate.as_mut().filter(|s| !s.is_null()) {
                drop(Box::from_raw(*slot as *mut Instance));
                *slot = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    unsafe {
        call(c, "fmi2SerializedFMUstateSize", |_| {
            let saved = (FMUstate as *const Instance).as_ref().ok_or_else(|| Problem::error("FMUstate: null"))?;
            *size.as_mut().ok_or_else(|| Problem::error("size: null"))? = saved.serialize().len();
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status {
    unsafe {
        call(c, "fmi2SerializeFMUstate", |_| {
            let saved = (FMUstate as *const Instance).as_ref().ok_or_else(|| Problem::error("FMUstate: null"))?;
            let bytes = saved.serialize();
            if bytes.len() != size {
                return Err(Problem::error(format!("size = {size}: the state takes {} bytes", bytes.len())));
            }
            array_mut(serializedState as *mut u8, size, "serializedState")?.copy_from_slice(&bytes);
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call(c, "fmi2DeSerializeFMUstate", |m| {
            let bytes = array(serializedState as *const u8, size, "serializedState")?;
            let slot = FMUstate.as_mut().ok_or_else(|| Problem::error("FMUstate: null pointer"))?;
            let mut state = m.instance.clone();
            state.deserialize(bytes)?;
            if !slot.is_null() {
                drop(Box::from_raw(*slot as *mut Instance));
            }
            *slot = Box::into_raw(Box::new(state)) as fmi2FMUstate;
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe { call(c, "fmi2GetDirectionalDerivative", |_| Err(Problem::error("not provided (providesDirectionalDerivative is false)"))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    unsafe { call(c, "fmi2EnterEventMode", |m| m.instance.enter_event_mode()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status {
    unsafe {
        call(c, "fmi2NewDiscreteStates", |m| {
            m.instance.new_discrete_states()?;
            *info.as_mut().ok_or_else(|| Problem::error("fmi2eventInfo: null"))? = fmi2EventInfo::default();
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    unsafe { call(c, "fmi2EnterContinuousTimeMode", |m| m.instance.enter_continuous_time_mode()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call(c, "fmi2CompletedIntegratorStep", |_| {
            for flag in [enterEventMode, terminateSimulation] {
                *flag.as_mut().ok_or_else(|| Problem::error("a null flag pointer"))? = fmi2False as fmi2Boolean;
            }
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe { call(c, "fmi2SetTime", |m| m.instance.set_time(time)) }
}

fn check_state_count(nx: usize) -> Result<(), Problem> {
    if nx == STATE_SLOTS { Ok(()) } else { Err(Problem::error(format!("nx = {nx}: the FMU has {STATE_SLOTS} continuous states"))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    unsafe {
        call(c, "fmi2SetContinuousStates", |m| {
            check_state_count(nx)?;
            m.instance.set_continuous_states(array(x, nx, "x")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetContinuousStates", |m| {
            check_state_count(nx)?;
            m.instance.continuous_states(array_mut(x, nx, "x")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetDerivatives", |m| {
            check_state_count(nx)?;
            m.instance.derivatives(array_mut(derivatives, nx, "derivatives")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, _eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
    unsafe { call(c, "fmi2GetEventIndicators", |_| if ni == 0 { Ok(()) } else { Err(Problem::error(format!("ni = {ni}: the FMU has no event indicators"))) }) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetNominalsOfContinuousStates", |_| {
            check_state_count(nx)?;
            array_mut(x_nominal, nx, "x_nominal")?.fill(1.0);
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe { call(c, "fmi2SetRealInputDerivatives", |_| Err(Problem::error("not provided (canInterpolateInputs is false)"))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { call(c, "fmi2GetRealOutputDerivatives", |_| Err(Problem::error("not provided (maxOutputDerivativeOrder is 0)"))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe { call(c, "fmi2DoStep", |m| m.instance.do_step(currentCommunicationPoint, communicationStepSize)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe { call(c, "fmi2CancelStep", |_| Err(Problem::error("steps are synchronous: nothing to cancel"))) }
}

fn no_status() -> Result<(), Problem> {
    Err(Problem::error("steps are synchronous: no pending status"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, _s: fmi2StatusKind, _value: *mut fmi2Status) -> fmi2Status {
    unsafe { call(c, "fmi2GetStatus", |_| no_status()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetRealStatus", |m| {
            if s != fmi2StatusKind_fmi2LastSuccessfulTime {
                return no_status();
            }
            *value.as_mut().ok_or_else(|| Problem::error("value: null"))? = m.instance.time();
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, _s: fmi2StatusKind, _value: *mut fmi2Integer) -> fmi2Status {
    unsafe { call(c, "fmi2GetIntegerStatus", |_| no_status()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    unsafe {
        call(c, "fmi2GetBooleanStatus", |_| {
            if s != fmi2StatusKind_fmi2Terminated {
                return no_status();
            }
            *value.as_mut().ok_or_else(|| Problem::error("value: null"))? = fmi2False as fmi2Boolean;
            Ok(())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, _s: fmi2StatusKind, _value: *mut fmi2String) -> fmi2Status {
    unsafe { call(c, "fmi2GetStringStatus", |_| no_status()) }
}

/// Each entry point against the header's function-pointer type: a signature that drifts from
/// `fmi2FunctionTypes.h` does not compile.
mod signatures {
    use super::*;

    macro_rules! check {
        ($($f:ident: $t:ident),* $(,)?) => { $(const _: $t = Some($f);)* };
    }

    check!(
        fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
        fmi2GetVersion: fmi2GetVersionTYPE,
        fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
        fmi2Instantiate: fmi2InstantiateTYPE,
        fmi2FreeInstance: fmi2FreeInstanceTYPE,
        fmi2SetupExperiment: fmi2SetupExperimentTYPE,
        fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
        fmi2Terminate: fmi2TerminateTYPE,
        fmi2Reset: fmi2ResetTYPE,
        fmi2GetReal: fmi2GetRealTYPE,
        fmi2GetInteger: fmi2GetIntegerTYPE,
        fmi2GetBoolean: fmi2GetBooleanTYPE,
        fmi2GetString: fmi2GetStringTYPE,
        fmi2SetReal: fmi2SetRealTYPE,
        fmi2SetInteger: fmi2SetIntegerTYPE,
        fmi2SetBoolean: fmi2SetBooleanTYPE,
        fmi2SetString: fmi2SetStringTYPE,
        fmi2GetFMUstate: fmi2GetFMUstateTYPE,
        fmi2SetFMUstate: fmi2SetFMUstateTYPE,
        fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
        fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
        fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
        fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
        fmi2EnterEventMode: fmi2EnterEventModeTYPE,
        fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
        fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
        fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
        fmi2SetTime: fmi2SetTimeTYPE,
        fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
        fmi2GetDerivatives: fmi2GetDerivativesTYPE,
        fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
        fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
        fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
        fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
        fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
        fmi2DoStep: fmi2DoStepTYPE,
        fmi2CancelStep: fmi2CancelStepTYPE,
        fmi2GetStatus: fmi2GetStatusTYPE,
        fmi2GetRealStatus: fmi2GetRealStatusTYPE,
        fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
        fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
        fmi2GetStringStatus: fmi2GetStringStatusTYPE,
    );
}
