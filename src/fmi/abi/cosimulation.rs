//! FMU state and its serialization, directional derivatives (FMI 2.0 §2.1.8-2.1.9), and
//! co-simulation: input and output derivatives, stepping and status (§4.2).
#![allow(unsafe_code, non_snake_case)]

use super::guard::{StateBox, call, slice, slice_mut};
use super::types::*;
use crate::fmi::instance::{Outcome, Refusal};
use crate::fmi::state_machine::Function;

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
pub unsafe fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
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
pub unsafe fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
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
pub unsafe fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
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
pub unsafe fn fmi2SerializedFMUstateSize(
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
pub unsafe fn fmi2SerializeFMUstate(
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
pub unsafe fn fmi2DeSerializeFMUstate(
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
pub unsafe fn fmi2GetDirectionalDerivative(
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
pub unsafe fn fmi2SetRealInputDerivatives(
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
pub unsafe fn fmi2GetRealOutputDerivatives(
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
pub unsafe fn fmi2DoStep(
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
pub unsafe fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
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
pub unsafe fn fmi2GetStatus(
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
pub unsafe fn fmi2GetRealStatus(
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
pub unsafe fn fmi2GetIntegerStatus(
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
pub unsafe fn fmi2GetBooleanStatus(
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
pub unsafe fn fmi2GetStringStatus(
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
