//! The FMI 2.0 co-simulation state machine as data.
//!
//! One const table gives, for each function, the set of states in which it may be called
//! (FMI 2.0.4, section 4.2.4, the table of co-simulation calling sequences). The ABI layer checks
//! every call against it in one place; an illegal call returns `fmi2Error` and logs why.

/// The states of a co-simulation slave (asynchronous stepping is not supported, so
/// `StepInProgress` and `StepCanceled` are never entered, but they stay in the masks as in the
/// specification).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepInProgress = 1 << 3,
    StepFailed = 1 << 4,
    StepCanceled = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
}

/// `fmi2Fatal` is not a state an instance can be used in at all: every call but
/// `fmi2GetTypesPlatform`/`fmi2GetVersion` is refused. Kept apart from [`State`] so that the masks
/// fit in one byte.
pub const FATAL_NOTE: &str = "the instance had a fatal error; only fmi2FreeInstance remains";

impl State {
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
        }
    }

    pub(crate) fn to_byte(self) -> u8 {
        self as u8
    }

    pub(crate) fn from_byte(b: u8) -> Option<State> {
        ALL_STATES.iter().copied().find(|s| *s as u8 == b)
    }
}

const ALL_STATES: [State; 8] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
];

/// Every function whose legality depends on the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

use State::*;

const fn mask(states: &[State]) -> u8 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i] as u8;
        i += 1;
    }
    m
}

/// States from which an instance may be freed, reset, or have its FMU state saved or restored.
const ANY_BUT_IN_PROGRESS: u8 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const AFTER_INSTANTIATED: u8 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);

/// The allowed-state table (FMI 2.0.4 section 4.2.4).
pub const ALLOWED: &[(Function, u8)] = &[
    (
        Function::SetDebugLogging,
        ANY_BUT_IN_PROGRESS | StepInProgress as u8,
    ),
    (Function::FreeInstance, ANY_BUT_IN_PROGRESS),
    (Function::SetupExperiment, mask(&[Instantiated])),
    (Function::EnterInitializationMode, mask(&[Instantiated])),
    (
        Function::ExitInitializationMode,
        mask(&[InitializationMode]),
    ),
    (Function::Terminate, mask(&[StepComplete, StepFailed])),
    (Function::Reset, ANY_BUT_IN_PROGRESS),
    (Function::GetValues, AFTER_INSTANTIATED),
    (
        Function::SetValues,
        mask(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (Function::FmuState, ANY_BUT_IN_PROGRESS),
    (Function::GetDirectionalDerivative, AFTER_INSTANTIATED),
    (
        Function::SetRealInputDerivatives,
        mask(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Function::GetRealOutputDerivatives,
        mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Function::DoStep, mask(&[StepComplete])),
    (Function::CancelStep, mask(&[StepInProgress])),
    (
        Function::GetStatus,
        mask(&[StepComplete, StepInProgress, StepFailed, Terminated]),
    ),
];

/// Whether `f` may be called in `state`.
pub fn allowed(f: Function, state: State) -> bool {
    ALLOWED
        .iter()
        .find(|(g, _)| *g == f)
        .is_some_and(|(_, m)| m & state as u8 != 0)
}

/// The states in which `f` is allowed, for the error message.
pub fn allowed_states(f: Function) -> Vec<&'static str> {
    ALL_STATES
        .iter()
        .filter(|s| allowed(f, **s))
        .map(|s| s.name())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_has_a_row() {
        use Function::*;
        for f in [
            SetDebugLogging,
            FreeInstance,
            SetupExperiment,
            EnterInitializationMode,
            ExitInitializationMode,
            Terminate,
            Reset,
            GetValues,
            SetValues,
            FmuState,
            GetDirectionalDerivative,
            SetRealInputDerivatives,
            GetRealOutputDerivatives,
            DoStep,
            CancelStep,
            GetStatus,
        ] {
            assert_eq!(ALLOWED.iter().filter(|(g, _)| *g == f).count(), 1, "{f:?}");
        }
    }

    #[test]
    fn some_rows_of_the_specification() {
        assert!(allowed(Function::DoStep, StepComplete));
        assert!(!allowed(Function::DoStep, InitializationMode));
        assert!(!allowed(Function::GetValues, Instantiated));
        assert!(allowed(Function::Reset, Error));
        assert!(!allowed(Function::Terminate, Terminated));
        assert_eq!(
            allowed_states(Function::ExitInitializationMode),
            vec!["initializationMode"]
        );
        for s in ALL_STATES {
            assert_eq!(State::from_byte(s.to_byte()), Some(s));
        }
    }
}
