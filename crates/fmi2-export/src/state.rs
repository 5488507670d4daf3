//! The FMI 2.0 co-simulation state machine (FMI 2.0.4, section 4.2.4): one
//! table of the states in which each call is allowed.

/// Instance states. `StepInProgress`/`StepCanceled` never occur: doStep is
/// synchronous (`canRunAsynchronuously = false`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    Error = 1 << 5,
    Fatal = 1 << 6,
}

impl State {
    pub fn from_code(c: u8) -> Option<Self> {
        [
            Self::Instantiated,
            Self::InitializationMode,
            Self::StepComplete,
            Self::StepFailed,
            Self::Terminated,
            Self::Error,
            Self::Fatal,
        ]
        .into_iter()
        .find(|s| *s as u8 == c)
    }
}

/// The calls that the table constrains.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValue,
    SetValue,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    Serialize,
    DoStep,
    CancelStep,
    GetStatus,
    InputDerivatives,
    OutputDerivatives,
    DirectionalDerivative,
}

const INST: u8 = State::Instantiated as u8;
const INIT: u8 = State::InitializationMode as u8;
const DONE: u8 = State::StepComplete as u8;
const FAIL: u8 = State::StepFailed as u8;
const TERM: u8 = State::Terminated as u8;
const ERR: u8 = State::Error as u8;

/// States in which `call` is allowed.
pub const fn allowed(call: Call) -> u8 {
    match call {
        Call::SetDebugLogging
        | Call::Reset
        | Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::Serialize => INST | INIT | DONE | FAIL | TERM | ERR,
        Call::SetupExperiment | Call::EnterInitializationMode => INST,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => DONE | FAIL,
        Call::GetValue | Call::DirectionalDerivative => INIT | DONE | FAIL | TERM | ERR,
        Call::SetValue | Call::InputDerivatives => INST | INIT | DONE,
        Call::DoStep | Call::CancelStep => DONE,
        Call::OutputDerivatives => DONE | FAIL | TERM | ERR,
        Call::GetStatus => DONE | FAIL | TERM,
    }
}

pub fn is_allowed(call: Call, state: State) -> bool {
    allowed(call) & state as u8 != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_follows_the_standard_on_key_calls() {
        assert!(is_allowed(Call::DoStep, State::StepComplete));
        assert!(!is_allowed(Call::DoStep, State::Instantiated));
        assert!(!is_allowed(Call::DoStep, State::InitializationMode));
        assert!(!is_allowed(Call::GetValue, State::Instantiated));
        assert!(is_allowed(Call::SetValue, State::Instantiated));
        assert!(!is_allowed(Call::SetValue, State::Terminated));
        assert!(is_allowed(Call::SetFmuState, State::Error));
        assert!(!is_allowed(Call::Reset, State::Fatal));
        for s in 1..=64u8 {
            if let Some(st) = State::from_code(s) {
                assert_eq!(st as u8, s);
            }
        }
    }
}
