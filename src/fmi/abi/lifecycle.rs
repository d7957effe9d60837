//! Inquire platform and version, instantiate and free, debug logging, the lifecycle (setup,
//! initialization, terminate, reset) and getting and setting values: FMI 2.0 §2.1.4-2.1.7.
#![allow(unsafe_code, non_snake_case)]

use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::guard::{Handle, c_str, call, slice, slice_mut};
use super::types::*;
use crate::fmi::Status;
use crate::fmi::instance::{Outcome, Refusal};
use crate::fmi::logging::{Logger, Sink};
use crate::fmi::registry::Registry;
use crate::fmi::state_machine::Function;
use crate::fmi::uri;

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

// ---------------------------------------------------------------------------------------------
// Inquire platform and version, instantiate and free

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// A new instance of the model of `registry` whose GUID is `fmuGUID`.
///
/// # Safety
/// Arguments as the FMI 2.0 standard defines them for `fmi2Instantiate`.
#[allow(clippy::too_many_arguments)] // fmi2Instantiate's own six, and the registry
pub unsafe fn fmi2Instantiate(
    registry: &Registry,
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
            registry,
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
    registry: &Registry,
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
    let entry = match registry.find(guid) {
        Ok(e) => e,
        Err(e) => fail!("{e}"),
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
pub unsafe fn fmi2FreeInstance(c: fmi2Component) {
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
pub unsafe fn fmi2SetDebugLogging(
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
pub unsafe fn fmi2SetupExperiment(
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
pub unsafe fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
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
pub unsafe fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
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
pub unsafe fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call.
    unsafe {
        call(c, Function::Terminate, "fmi2Terminate", |comp| {
            comp.terminate()
        })
    }
}

/// # Safety
/// `c` as for every instance function.
pub unsafe fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: see call.
    unsafe { call(c, Function::Reset, "fmi2Reset", |comp| comp.reset()) }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

/// # Safety
/// FMI 2.0 arguments: `vr` and `value` have `nvr` elements.
pub unsafe fn fmi2GetReal(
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
pub unsafe fn fmi2GetInteger(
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
pub unsafe fn fmi2GetBoolean(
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
pub unsafe fn fmi2GetString(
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
pub unsafe fn fmi2SetReal(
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
pub unsafe fn fmi2SetInteger(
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
pub unsafe fn fmi2SetBoolean(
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
pub unsafe fn fmi2SetString(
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
