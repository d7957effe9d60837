//! Every exported function has the exact signature of its official FMI 2.0 typedef.
//!
//! The check is done by the compiler: each export must coerce to the `fmi-sys` bindings of
//! `fmi2Functions.h` (bindgen output of the official header). A mismatch in any argument or the
//! return type fails to compile. `fmi2Instantiate` takes a pointer to the callback struct, a
//! distinct Rust type on each side; its other arguments are checked the same way and the struct
//! field by field (types, offsets, size).

use std::mem::{align_of, offset_of, size_of};

use fmi_sys::fmi2 as official;
use rotorblade::fmi::abi as ours;

macro_rules! same_signature {
    ($($f:ident: $t:ident),* $(,)?) => {
        $( const _: official::$t = Some(ours::$f); )*
    };
}

same_signature! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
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
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

/// fmi2InstantiateTYPE with the callback struct of our side: identical otherwise.
type InstantiateWithOurCallbacks = unsafe extern "C" fn(
    official::fmi2String,
    official::fmi2Type,
    official::fmi2String,
    official::fmi2String,
    *const ours::fmi2CallbackFunctions,
    official::fmi2Boolean,
    official::fmi2Boolean,
) -> official::fmi2Component;
const _: InstantiateWithOurCallbacks = ours::fmi2Instantiate;

/// The same type with the official struct must be the official typedef.
type InstantiateWithOfficialCallbacks = unsafe extern "C" fn(
    official::fmi2String,
    official::fmi2Type,
    official::fmi2String,
    official::fmi2String,
    *const official::fmi2CallbackFunctions,
    official::fmi2Boolean,
    official::fmi2Boolean,
) -> official::fmi2Component;
const _: official::fmi2InstantiateTYPE = None::<InstantiateWithOfficialCallbacks>;

#[test]
fn callback_struct_matches_field_by_field() {
    // Field types: assigning each official field to ours compiles only if the types are equal.
    let theirs = official::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let mine = ours::fmi2CallbackFunctions {
        logger: theirs.logger,
        allocateMemory: theirs.allocateMemory,
        freeMemory: theirs.freeMemory,
        stepFinished: theirs.stepFinished,
        componentEnvironment: theirs.componentEnvironment,
    };
    assert!(mine.logger.is_none());
    assert_eq!(
        size_of::<ours::fmi2CallbackFunctions>(),
        size_of::<official::fmi2CallbackFunctions>()
    );
    assert_eq!(
        align_of::<ours::fmi2CallbackFunctions>(),
        align_of::<official::fmi2CallbackFunctions>()
    );
    macro_rules! same_offset {
        ($($field:ident),*) => {
            $( assert_eq!(
                offset_of!(ours::fmi2CallbackFunctions, $field),
                offset_of!(official::fmi2CallbackFunctions, $field),
                stringify!($field)
            ); )*
        };
    }
    same_offset!(
        logger,
        allocateMemory,
        freeMemory,
        stepFinished,
        componentEnvironment
    );
}
