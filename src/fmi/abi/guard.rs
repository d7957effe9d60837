//! The guards every C function shares: the instance handle, C arrays and strings checked for
//! null, and [`call`], where every instance call is checked against the state machine and run
//! behind a panic barrier.
#![allow(unsafe_code)]

use std::any::Any;
use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::types::{fmi2Component, fmi2Status, fmi2String};
use crate::fmi::Status;
use crate::fmi::instance::{Component, Outcome, Refusal};
use crate::fmi::state_machine::{self, Function, State};

/// What an `fmi2Component` points to.
pub(super) struct Handle {
    pub(super) component: Box<dyn Component>,
}

/// A saved FMU state (what an `fmi2FMUstate` points to).
pub(super) type StateBox = Box<dyn Any + Send>;

pub(super) fn status_code(s: Status) -> fmi2Status {
    s as fmi2Status
}

/// A slice from a C array; a null pointer is accepted only for length 0.
///
/// # Safety
/// `p` must point to `n` valid elements that stay valid and unaliased for `'a`, or be null.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], Refusal> {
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
pub(super) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], Refusal> {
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
/// `c` must be null or a pointer returned by [`super::lifecycle::fmi2Instantiate`] and not yet freed, with no other
/// call on the same instance running concurrently (the FMI standard requires importers to
/// serialize calls per instance).
pub(super) unsafe fn call(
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

pub(super) fn c_str<'a>(p: fmi2String, what: &str) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: the importer passes NUL-terminated strings that live for the call.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(Some)
        .map_err(|_| format!("{what} is not valid UTF-8"))
}
