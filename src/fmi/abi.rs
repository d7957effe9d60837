//! The C ABI: every co-simulation function of `fmi2Functions.h`, with the signature of its
//! official typedef (checked at compile time against `fmi-sys` in `tests/abi_signatures.rs`, and
//! by a C compiler against the official header in `tests/c_header.rs`).
//!
//! This is the only module with `unsafe`. Each function only turns pointers into safe values,
//! checks the call against the state machine ([`super::state_machine`]) in one place
//! ([`call`]), and catches panics so that none crosses the boundary.
#![allow(unsafe_code, non_camel_case_types, non_snake_case)]

use std::any::Any;
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::Status;
use super::instance::{Component, Outcome, Refusal};
use super::logging::{Logger, Sink};
use super::state_machine::{self, Function, State};
use super::uri;

// The types of fmi2TypesPlatform.h and fmi2FunctionTypes.h, as the C compiler sees them.
pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_uint;
pub type fmi2Type = c_uint;
pub type fmi2StatusKind = c_uint;

const FMI2_CO_SIMULATION: fmi2Type = 1;
const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
const FMI2_TERMINATED: fmi2StatusKind = 3;

pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// What an `fmi2Component` points to.
struct Handle {
    component: Box<dyn Component>,
}

/// A saved FMU state (what an `fmi2FMUstate` points to).
type StateBox = Box<dyn Any + Send>;

/// The importer's logger and environment, moved into the instance's log sink.
struct ImporterLogger {
    logger: unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: the environment pointer is opaque to us and owned by the importer, which by the FMI
// standard keeps it valid for the instance's life and accepts log calls from whichever thread
// it calls the instance on (libcosim steps instances on worker threads).
unsafe impl Send for ImporterLogger {}

impl ImporterLogger {
    fn log(&self, status: Status, category: &str, message: &str) {
        // Interior NULs would cut the message short: replace them. fmpy cuts at 2048 bytes.
        let category = CString::new(category.replace('\0', " ")).unwrap_or_default();
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: a valid function pointer from the importer; every string is NUL-terminated
        // and outlives the call. The message goes through "%s" so that a '%' in it is never
        // read as a format directive by the importer's printf-style logger.
        unsafe {
            (self.logger)(
                self.environment,
                self.instance_name.as_ptr(),
                status as fmi2Status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

fn status_code(s: Status) -> fmi2Status {
    s as fmi2Status
}

/// A slice from a C array; a null pointer is accepted only for length 0.
///
/// # Safety
/// `p` must point to `n` valid elements that stay valid and unaliased for `'a`, or be null.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], Refusal> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(Refusal::error(
            "a NULL array was passed with a nonzero length",
        ))
    } else {
        // SAFETY: non-null, and the caller guarantees n valid elements.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; see [`slice`].
///
/// # Safety
/// As for [`slice`], and nothing else may access the array during `'a`.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], Refusal> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(Refusal::error(
            "a NULL array was passed with a nonzero length",
        ))
    } else {
        // SAFETY: non-null, and the caller guarantees n valid, exclusive elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

fn panic_text(payload: &(dyn Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// The one place where every instance call is checked and run: null check, state check,
/// panic barrier, logging of refusals, and the error state after fmi2Error.
///
/// # Safety
/// `c` must be null or a pointer returned by [`fmi2Instantiate`] and not yet freed, with no other
/// call on the same instance running concurrently (the FMI standard requires importers to
/// serialize calls per instance).
unsafe fn call(
    c: fmi2Component,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut dyn Component) -> Outcome,
) -> fmi2Status {
    // SAFETY: per this function's contract, c is null or a live, exclusively used Handle.
    let Some(handle) = (unsafe { (c as *mut Handle).as_mut() }) else {
        return status_code(Status::Error);
    };
    let component = handle.component.as_mut();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let state = component.state();
        if !state_machine::allowed(function, state) {
            return Err(Refusal::error(format!(
                "{name} is not allowed in state {}; it is allowed in: {}",
                state.name(),
                state_machine::allowed_states(function).join(", ")
            )));
        }
        if component.logger().enabled("logCalls") {
            component.logger().debug("logCalls", name);
        }
        body(&mut *component)
    }));
    let refusal = match result {
        Ok(Ok(())) => return status_code(Status::Ok),
        Ok(Err(r)) => r,
        Err(payload) => Refusal::error(format!(
            "internal error in {name}: {}; the instance must be reset",
            panic_text(payload.as_ref())
        )),
    };
    // Logging and the state change cannot panic in a way that matters; guard them anyway.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        component
            .logger()
            .status(refusal.status, &format!("{name}: {}", refusal.message));
        if refusal.status == Status::Error {
            component.set_state(State::Error);
        }
    }));
    status_code(refusal.status)
}

fn c_str<'a>(p: fmi2String, what: &str) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: the importer passes NUL-terminated strings that live for the call.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(Some)
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

// ---------------------------------------------------------------------------------------------
// Inquire platform and version, instantiate and free

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Arguments as the FMI 2.0 standard defines them for `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible; // no user interface to show
    // SAFETY: functions is null or points to the importer's callback table for this call.
    let callbacks = unsafe { functions.as_ref() }.copied();
    let name = c_str(instanceName, "instanceName")
        .ok()
        .flatten()
        .unwrap_or("")
        .to_string();
    let importer_logger = callbacks.and_then(|f| {
        f.logger.map(|logger| ImporterLogger {
            logger,
            environment: f.componentEnvironment,
            instance_name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
        })
    });
    let result = catch_unwind(AssertUnwindSafe(|| {
        instantiate(
            &name,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            loggingOn != 0,
            importer_logger,
        )
    }));
    match result {
        Ok(Ok(handle)) => Box::into_raw(Box::new(handle)) as fmi2Component,
        Ok(Err((logger, message))) => {
            if let Some(l) = logger {
                l.log(
                    Status::Error,
                    "logStatusError",
                    &format!("fmi2Instantiate: {message}"),
                );
            }
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

type InstantiateError = (Option<ImporterLogger>, String);

fn instantiate(
    name: &str,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    logging_on: bool,
    logger: Option<ImporterLogger>,
) -> Result<Handle, InstantiateError> {
    macro_rules! fail {
        ($($t:tt)*) => { return Err((logger, format!($($t)*))) };
    }
    if name.is_empty() {
        fail!("instanceName must be a non-empty string");
    }
    if fmu_type != FMI2_CO_SIMULATION {
        fail!("fmuType = {fmu_type}: this FMU supports co-simulation (fmi2CoSimulation = 1) only");
    }
    let guid = match c_str(guid, "fmuGUID") {
        Ok(Some(g)) => g,
        Ok(None) => fail!("fmuGUID is NULL"),
        Err(e) => fail!("{e}"),
    };
    let models = match crate::models::all() {
        Ok(m) => m,
        Err(e) => fail!("this binary's model table is broken: {e}"),
    };
    let Some(entry) = models.iter().find(|m| m.guid == guid) else {
        let known: Vec<String> = models
            .iter()
            .map(|m| format!("{} {}", m.description.info.model_identifier, m.guid))
            .collect();
        fail!(
            "fmuGUID {guid} matches no model of this binary ({}): the modelDescription.xml and the binary are out of step",
            known.join(", ")
        );
    };
    let resources = match c_str(resource_location, "fmuResourceLocation") {
        Ok(Some(s)) if !s.is_empty() => Some(uri::file_uri_to_path(s)),
        Ok(_) => None,
        Err(e) => Some(Err(e)),
    };
    let categories = entry
        .description
        .log_categories()
        .into_iter()
        .map(|(c, _)| c)
        .collect();
    let sink: Option<Sink> =
        logger.map(|l| Box::new(move |s: Status, c: &str, m: &str| l.log(s, c, m)) as Sink);
    let logger = Logger::new(sink, categories, logging_on);
    match resources {
        Some(Ok(dir)) => logger.debug("logCalls", &format!("resources at {}", dir.display())),
        Some(Err(e)) => logger.status(
            Status::Warning,
            &format!("fmi2Instantiate: {e}; resources are not used"),
        ),
        None => {}
    }
    Ok(Handle {
        component: entry.instantiate(logger),
    })
}

/// # Safety
/// `c` is null or an instance from [`fmi2Instantiate`] not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: c came from Box::into_raw in fmi2Instantiate and is freed once (the importer
    // must not use it afterwards). A drop that panicked would abort, so catch it.
    let handle = unsafe { Box::from_raw(c as *mut Handle) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(handle)));
}

/// # Safety
/// FMI 2.0 arguments of `fmi2SetDebugLogging`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: call's contract is the importer's; the categories array has nCategories entries.
    unsafe {
        call(
            c,
            Function::SetDebugLogging,
            "fmi2SetDebugLogging",
            |comp| {
                let ptrs = slice(categories, nCategories)?;
                let names = ptrs
                    .iter()
                    .map(|p| match c_str(*p, "a log category") {
                        Ok(Some(s)) => Ok(s),
                        Ok(None) => Err(Refusal::error("a log category is NULL")),
                        Err(e) => Err(Refusal::error(e)),
                    })
                    .collect::<Result<Vec<&str>, Refusal>>()?;
                comp.logger()
                    .set_debug_logging(loggingOn != 0, &names)
                    .map_err(Refusal::error)
            },
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Lifecycle

/// # Safety
/// FMI 2.0 arguments of `fmi2SetupExperiment`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let _ = (toleranceDefined, tolerance); // fixed-step solvers: the tolerance is not used
    // SAFETY: see call.
    unsafe {
        call(
            c,
            Function::SetupExperiment,
            "fmi2SetupExperiment",
            |comp| comp.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime)),
        )
    }
}

/// # Safety
/// `c` as for every instance function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call.
    unsafe {
        call(
            c,
            Function::EnterInitializationMode,
            "fmi2EnterInitializationMode",
            |comp| comp.enter_initialization_mode(),
        )
    }
}

/// # Safety
/// `c` as for every instance function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call.
    unsafe {
        call(
            c,
            Function::ExitInitializationMode,
            "fmi2ExitInitializationMode",
            |comp| comp.exit_initialization_mode(),
        )
    }
}

/// # Safety
/// `c` as for every instance function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call.
    unsafe {
        call(c, Function::Terminate, "fmi2Terminate", |comp| {
            comp.terminate()
        })
    }
}

/// # Safety
/// `c` as for every instance function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call.
    unsafe { call(c, Function::Reset, "fmi2Reset", |comp| comp.reset()) }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see call, slice and slice_mut; the arrays have nvr elements.
    unsafe {
        call(c, Function::GetValues, "fmi2GetReal", |comp| {
            comp.get_real(slice(vr, nvr)?, slice_mut(value, nvr)?)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: see call, slice and slice_mut; the arrays have nvr elements.
    unsafe {
        call(c, Function::GetValues, "fmi2GetInteger", |comp| {
            comp.get_integer(slice(vr, nvr)?, slice_mut(value, nvr)?)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see call, slice and slice_mut; the arrays have nvr elements.
    unsafe {
        call(c, Function::GetValues, "fmi2GetBoolean", |comp| {
            let out = slice_mut(value, nvr)?;
            let mut b = vec![false; nvr];
            comp.get_boolean(slice(vr, nvr)?, &mut b)?;
            for (o, x) in out.iter_mut().zip(b) {
                *o = fmi2Boolean::from(x);
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: see call and slice.
    unsafe {
        call(c, Function::GetValues, "fmi2GetString", |_| {
            let _ = value;
            no_strings(slice(vr, nvr)?)
        })
    }
}

fn no_strings(vrs: &[fmi2ValueReference]) -> Outcome {
    match vrs.first() {
        None => Ok(()),
        Some(vr) => Err(Refusal::error(format!(
            "value reference {vr} is not a String: this FMU has no String variables"
        ))),
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: see call and slice; the arrays have nvr elements.
    unsafe {
        call(c, Function::SetValues, "fmi2SetReal", |comp| {
            comp.set_real(slice(vr, nvr)?, slice(value, nvr)?)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: see call and slice; the arrays have nvr elements.
    unsafe {
        call(c, Function::SetValues, "fmi2SetInteger", |comp| {
            comp.set_integer(slice(vr, nvr)?, slice(value, nvr)?)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see call and slice; the arrays have nvr elements.
    unsafe {
        call(c, Function::SetValues, "fmi2SetBoolean", |comp| {
            let b: Vec<bool> = slice(value, nvr)?.iter().map(|x| *x != 0).collect();
            comp.set_boolean(slice(vr, nvr)?, &b)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: see call and slice.
    unsafe {
        call(c, Function::SetValues, "fmi2SetString", |_| {
            let _ = value;
            no_strings(slice(vr, nvr)?)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// FMU state

/// Stores a snapshot into `*slot`, reusing a previous one the importer hands back.
///
/// # Safety
/// `slot` is non-null and `*slot` is null or a state from this module not yet freed.
unsafe fn store_state(slot: *mut fmi2FMUstate, snapshot: StateBox) {
    // SAFETY: per the contract, *slot is null or a live Box<StateBox> from Box::into_raw.
    unsafe {
        match ((*slot) as *mut StateBox).as_mut() {
            Some(existing) => *existing = snapshot,
            None => *slot = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate,
        }
    }
}

/// # Safety
/// `state` is null or a state from this module not yet freed.
unsafe fn load_state<'a>(state: fmi2FMUstate) -> Result<&'a StateBox, Refusal> {
    // SAFETY: per the contract.
    unsafe { (state as *const StateBox).as_ref() }.ok_or_else(|| Refusal::error("FMUstate is NULL"))
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see call and store_state.
    unsafe {
        call(c, Function::FmuState, "fmi2GetFMUstate", |comp| {
            if FMUstate.is_null() {
                return Err(Refusal::error("FMUstate is NULL"));
            }
            store_state(FMUstate, comp.get_fmu_state());
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2SetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: see call and load_state.
    unsafe {
        call(c, Function::FmuState, "fmi2SetFMUstate", |comp| {
            let s = load_state(FMUstate)?;
            comp.set_fmu_state(s.as_ref())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2FreeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see call; *FMUstate is null or a Box<StateBox> from this module, freed once here.
    unsafe {
        call(c, Function::FmuState, "fmi2FreeFMUstate", |_| {
            if FMUstate.is_null() || (*FMUstate).is_null() {
                return Ok(());
            }
            drop(Box::from_raw(*FMUstate as *mut StateBox));
            *FMUstate = std::ptr::null_mut();
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2SerializedFMUstateSize`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: see call and load_state; size is a valid out pointer when non-null.
    unsafe {
        call(
            c,
            Function::FmuState,
            "fmi2SerializedFMUstateSize",
            |comp| {
                let s = load_state(FMUstate)?;
                let bytes = comp.serialize_fmu_state(s.as_ref())?;
                if size.is_null() {
                    return Err(Refusal::error("size is NULL"));
                }
                *size = bytes.len();
                Ok(())
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2SerializeFMUstate`: `serializedState` has `size` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: see call, load_state and slice_mut.
    unsafe {
        call(c, Function::FmuState, "fmi2SerializeFMUstate", |comp| {
            let s = load_state(FMUstate)?;
            let bytes = comp.serialize_fmu_state(s.as_ref())?;
            if size < bytes.len() {
                return Err(Refusal::error(format!(
                    "the buffer has {size} bytes; the state needs {} (see fmi2SerializedFMUstateSize)",
                    bytes.len()
                )));
            }
            let out = slice_mut(serializedState as *mut u8, bytes.len())?;
            out.copy_from_slice(&bytes);
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2DeSerializeFMUstate`: `serializedState` has `size` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see call, slice and store_state.
    unsafe {
        call(c, Function::FmuState, "fmi2DeSerializeFMUstate", |comp| {
            if FMUstate.is_null() {
                return Err(Refusal::error("FMUstate is NULL"));
            }
            let bytes = slice(serializedState as *const u8, size)?;
            let snapshot = comp.deserialize_fmu_state(bytes)?;
            store_state(FMUstate, snapshot);
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetDirectionalDerivative`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    // SAFETY: see call.
    unsafe {
        call(
            c,
            Function::GetDirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            |_| {
                Err(Refusal::error(
                    "directional derivatives are not provided (providesDirectionalDerivative=false)",
                ))
            },
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

/// # Safety
/// FMI 2.0 arguments of `fmi2SetRealInputDerivatives`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, order, value);
    // SAFETY: see call.
    unsafe {
        call(
            c,
            Function::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives",
            |_| {
                if nvr == 0 {
                    return Ok(());
                }
                Err(Refusal::error(
                    "this FMU does not interpolate inputs (canInterpolateInputs=false)",
                ))
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetRealOutputDerivatives`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, order, value);
    // SAFETY: see call.
    unsafe {
        call(
            c,
            Function::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
            |_| {
                if nvr == 0 {
                    return Ok(());
                }
                Err(Refusal::error(
                    "output derivatives are not provided (maxOutputDerivativeOrder=0)",
                ))
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2DoStep`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint; // states are self-contained snapshots either way
    // SAFETY: see call.
    unsafe {
        call(c, Function::DoStep, "fmi2DoStep", |comp| {
            comp.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

/// # Safety
/// `c` as for every instance function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call. Steps are synchronous, so the state table refuses this always.
    unsafe { call(c, Function::CancelStep, "fmi2CancelStep", |_| Ok(())) }
}

fn status_unavailable(kind: fmi2StatusKind) -> Outcome {
    Err(Refusal::discard(format!(
        "status kind {kind} is not available: steps are synchronous and never pending"
    )))
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetStatus`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let _ = value;
    // SAFETY: see call.
    unsafe {
        call(c, Function::GetStatus, "fmi2GetStatus", |_| {
            let _ = FMI2_DO_STEP_STATUS;
            status_unavailable(s)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetRealStatus`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see call; value is a valid out pointer when non-null.
    unsafe {
        call(c, Function::GetStatus, "fmi2GetRealStatus", |comp| {
            if s != FMI2_LAST_SUCCESSFUL_TIME {
                return status_unavailable(s);
            }
            if value.is_null() {
                return Err(Refusal::error("value is NULL"));
            }
            *value = comp.time();
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetIntegerStatus`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = value;
    // SAFETY: see call.
    unsafe {
        call(c, Function::GetStatus, "fmi2GetIntegerStatus", |_| {
            status_unavailable(s)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetBooleanStatus`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see call; value is a valid out pointer when non-null.
    unsafe {
        call(c, Function::GetStatus, "fmi2GetBooleanStatus", |_| {
            if s != FMI2_TERMINATED {
                return status_unavailable(s);
            }
            if value.is_null() {
                return Err(Refusal::error("value is NULL"));
            }
            *value = 0; // the FMU never asks to end the simulation
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 arguments of `fmi2GetStringStatus`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    // SAFETY: see call.
    unsafe {
        call(c, Function::GetStatus, "fmi2GetStringStatus", |_| {
            status_unavailable(s)
        })
    }
}

#[cfg(test)]
#[path = "abi_tests.rs"]
mod tests;
