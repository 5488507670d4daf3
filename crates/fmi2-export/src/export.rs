//! The exported FMI 2.0 C functions: pointer checks, the entry guard, panic
//! containment, status escalation. Everything else is in [`Instance`].
//!
//! This is the only module with `unsafe`: it is the FMI boundary.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::description::VarType;
use crate::instance::{FmiError, FmiResult, Instance, Logger, LOG_CATEGORIES};
use crate::snapshot::Snapshot;
use crate::state::{Call, State};
use crate::types::*;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, Once};

const MAGIC: u64 = 0x5354_4557_4152_5431; // "STEWART1"
const STATE_MAGIC: u64 = 0x5354_4557_5354_4154;

struct Handle {
    magic: u64,
    inst: Instance,
}

struct StateHandle {
    magic: u64,
    snapshot: Snapshot,
}

/// Every FMU state this library has allocated and not yet freed, with the
/// instance (its `fmi2Component`) that made it. A state pointer is looked up
/// here before it is ever dereferenced, so a pointer from another FMU's
/// library, a freed one or garbage is refused by name, never read or freed.
static LIVE_STATES: Mutex<Vec<(usize, usize)>> = Mutex::new(Vec::new());

fn live_states() -> std::sync::MutexGuard<'static, Vec<(usize, usize)>> {
    LIVE_STATES.lock().unwrap_or_else(|p| p.into_inner())
}

/// The instance that made state `s`, if this library made it and it lives.
fn state_owner(s: fmi2FMUstate) -> Option<usize> {
    live_states()
        .iter()
        .find(|(state, _)| *state == s as usize)
        .map(|(_, owner)| *owner)
}

/// A new state of instance `c`, registered.
fn new_state(c: fmi2Component, snapshot: Snapshot) -> fmi2FMUstate {
    let s = Box::into_raw(Box::new(StateHandle {
        magic: STATE_MAGIC,
        snapshot,
    })) as fmi2FMUstate;
    live_states().push((s as usize, c as usize));
    s
}

/// Frees a registered state and forgets it.
fn free_state(s: fmi2FMUstate) {
    let mut live = live_states();
    let Some(k) = live.iter().position(|(state, _)| *state == s as usize) else {
        return;
    };
    live.swap_remove(k);
    // SAFETY: `s` was registered by `new_state` (a Box::into_raw) and is
    // removed from the registry here, so it is freed exactly once.
    let mut h = unsafe { Box::from_raw(s as *mut StateHandle) };
    h.magic = 0;
}

/// Frees every state instance `c` still owns (fmi2FreeInstance frees all
/// the memory the instance's functions allocated).
fn free_states_of(c: fmi2Component) {
    let owned: Vec<usize> = live_states()
        .iter()
        .filter(|(_, owner)| *owner == c as usize)
        .map(|(state, _)| *state)
        .collect();
    for s in owned {
        free_state(s as fmi2FMUstate);
    }
}

/// Where the panic hook leaves the location of the last panic.
static PANIC_LOCATION: Mutex<String> = Mutex::new(String::new());
static HOOK: Once = Once::new();

/// Replaces the default panic hook, which would print to stderr and touch
/// thread-locals with destructors (a crash after dlclose), by one that only
/// records where the panic happened; the message reaches the FMI logger.
fn install_panic_hook() {
    HOOK.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            if let Ok(mut loc) = PANIC_LOCATION.lock() {
                *loc = info
                    .location()
                    .map(|l| format!("{}:{}", l.file(), l.line()))
                    .unwrap_or_default();
            }
        }));
    });
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let msg = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    let loc = PANIC_LOCATION.lock().map(|l| l.clone()).unwrap_or_default();
    format!("internal error (panic) '{msg}' at {loc}; the instance is unusable, free it")
}

fn handle<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() {
        return None;
    }
    // SAFETY: a non-null fmi2Component is one fmi2Instantiate returned (the
    // importer's contract); the magic rejects freed or foreign pointers in
    // the common cases.
    let h = unsafe { &mut *(c as *mut Handle) };
    (h.magic == MAGIC).then_some(&mut h.inst)
}

/// The entry guard of every instance function: state machine check, panic
/// containment, logging and status escalation (an error moves the instance
/// to the Error state, a panic to Fatal).
fn guarded(
    c: fmi2Component,
    func: &str,
    call: Option<Call>,
    f: impl FnOnce(&mut Instance) -> FmiResult,
) -> fmi2Status {
    let Some(inst) = handle(c) else {
        return Status::Error.code();
    };
    if inst.state == State::Fatal {
        inst.logger.log(
            Status::Error,
            &format!("{func}: the instance had a fatal error; only fmi2FreeInstance is allowed"),
        );
        return Status::Error.code();
    }
    if let Some(call) = call {
        if let Err(e) = inst.check_call(call) {
            // Wrong call order changes nothing in the instance.
            inst.logger.log(e.status, &format!("{func}: {}", e.message));
            return e.status.code();
        }
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(Ok(status)) => status.code(),
        Ok(Err(e)) => {
            inst.logger.log(e.status, &format!("{func}: {}", e.message));
            if e.status == Status::Fatal {
                inst.state = State::Fatal;
            } else if e.status == Status::Error && !e.rejected {
                inst.state = State::Error;
            }
            e.status.code()
        }
        Err(payload) => {
            inst.state = State::Fatal;
            inst.logger.log(
                Status::Fatal,
                &format!("{func}: {}", panic_message(payload.as_ref())),
            );
            Status::Fatal.code()
        }
    }
}

/// `slice::from_raw_parts` that accepts a null pointer for an empty array.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmiError::rejected(
            "null array pointer with a non-zero length",
        ));
    }
    // SAFETY: the importer passes arrays of n elements (FMI contract).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmiError::rejected(
            "null array pointer with a non-zero length",
        ));
    }
    // SAFETY: as in `slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

unsafe fn string(p: fmi2String) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: FMI strings are NUL-terminated.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    install_panic_hook();
    let result = catch_unwind(AssertUnwindSafe(|| unsafe {
        instantiate(instanceName, fmuType, fmuGUID, functions, loggingOn)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

unsafe fn instantiate(
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: `functions` is null or points to the importer's callbacks.
    let (callback, env) = match unsafe { functions.as_ref() } {
        Some(f) => (f.logger, f.componentEnvironment),
        None => (None, std::ptr::null_mut()),
    };
    let given = unsafe { string(name) };
    let name = given.clone().unwrap_or_default();
    let logger = Logger {
        callback,
        env,
        instance_name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
        logging_on: logging_on != fmi2False,
        enabled: [true; LOG_CATEGORIES.len()],
    };
    // FMI 2.0 (2.1.5): instanceName is neither NULL nor empty nor blank.
    if given.as_deref().is_none_or(|n| n.trim().is_empty()) {
        logger.log(
            Status::Error,
            &format!(
                "fmi2Instantiate: instanceName is {}; FMI 2.0 requires a non-empty name",
                if given.is_none() {
                    "NULL"
                } else {
                    "empty or blank"
                }
            ),
        );
        return std::ptr::null_mut();
    }
    let guid = unsafe { string(guid) }.unwrap_or_default();
    let Some(entry) = crate::model_for_guid(&guid) else {
        logger.log(
            Status::Error,
            &format!("fmi2Instantiate: unknown GUID '{guid}': this library has no such model"),
        );
        return std::ptr::null_mut();
    };
    if fmu_type != fmi2CoSimulation {
        logger.log(
            Status::Error,
            &format!(
                "fmi2Instantiate: {} supports Co-Simulation only (fmuType {fmu_type} requested)",
                entry.info.model_identifier
            ),
        );
        return std::ptr::null_mut();
    }
    let inst = Instance::new(entry, logger);
    Box::into_raw(Box::new(Handle { magic: MAGIC, inst })) as fmi2Component
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if handle(c).is_none() {
        return;
    }
    // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed once;
    // the magic is cleared so a second free is ignored.
    let mut h = unsafe { Box::from_raw(c as *mut Handle) };
    h.magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(move || {
        free_states_of(c);
        drop(h)
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded(
        c,
        "fmi2SetDebugLogging",
        Some(Call::SetDebugLogging),
        |inst| {
            let cats = unsafe { slice(categories, nCategories) }?;
            let cats: Vec<String> = cats
                .iter()
                .map(|p| unsafe { string(*p) }.unwrap_or_default())
                .collect();
            inst.set_debug_logging(loggingOn != fmi2False, &cats)
        },
    )
}

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetupExperiment", Some(Call::SetupExperiment), |i| {
        i.setup_experiment(startTime)
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        "fmi2EnterInitializationMode",
        Some(Call::EnterInitializationMode),
        |i| i.enter_initialization_mode(),
    )
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        "fmi2ExitInitializationMode",
        Some(Call::ExitInitializationMode),
        |i| i.exit_initialization_mode(),
    )
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Terminate", Some(Call::Terminate), |i| i.terminate())
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Reset", Some(Call::Reset), |i| i.reset())
}

fn get_values<T: Copy>(
    c: fmi2Component,
    func: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    conv: fn(f64) -> T,
) -> fmi2Status {
    guarded(c, func, Some(Call::GetValue), |inst| {
        let vrs = unsafe { slice(vr, nvr) }?;
        let out = unsafe { slice_mut(value, nvr) }?;
        let mut tmp = vec![0.0; nvr];
        let s = inst.get(ty, vrs, &mut tmp)?;
        for (o, x) in out.iter_mut().zip(tmp) {
            *o = conv(x);
        }
        Ok(s)
    })
}

fn set_values<T: Copy>(
    c: fmi2Component,
    func: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    conv: fn(T) -> f64,
) -> fmi2Status {
    guarded(c, func, Some(Call::SetValue), |inst| {
        let vrs = unsafe { slice(vr, nvr) }?;
        let vals: Vec<f64> = unsafe { slice(value, nvr) }?
            .iter()
            .map(|x| conv(*x))
            .collect();
        inst.set(ty, vrs, &vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, "fmi2GetReal", VarType::Real, vr, nvr, value, |x| x)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, "fmi2GetInteger", VarType::Integer, vr, nvr, value, |x| {
        x as fmi2Integer
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", VarType::Boolean, vr, nvr, value, |x| {
        x as fmi2Boolean
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetString", Some(Call::GetValue), |inst| {
        let vrs = unsafe { slice(vr, nvr) }?;
        let out = unsafe { slice_mut(value, nvr) }?;
        let texts = inst.get_text(vrs)?;
        for (o, t) in out.iter_mut().zip(texts) {
            *o = t.as_ptr();
        }
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", VarType::Real, vr, nvr, value, |x| x)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, "fmi2SetInteger", VarType::Integer, vr, nvr, value, |x| {
        x as f64
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |x| {
        (x != fmi2False) as u8 as f64
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetString", Some(Call::SetValue), |inst| {
        let vrs = unsafe { slice(vr, nvr) }?;
        let ptrs = unsafe { slice(value, nvr) }?;
        if ptrs.iter().any(|p| p.is_null()) {
            return Err(FmiError::rejected("a String value pointer is null"));
        }
        // SAFETY: each non-null pointer is a NUL-terminated C string of the
        // importer, valid for the duration of this call (FMI contract).
        let bytes: Vec<&[u8]> = ptrs
            .iter()
            .map(|p| unsafe { CStr::from_ptr(*p) }.to_bytes())
            .collect();
        inst.set_text(vrs, &bytes)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2GetFMUstate", Some(Call::GetFmuState), |inst| {
        if FMUstate.is_null() {
            return Err(FmiError::rejected("FMUstate pointer is null"));
        }
        let snapshot = inst.snapshot();
        // SAFETY: FMUstate points to the importer's fmi2FMUstate variable; a
        // non-null value there must be a state this instance made (reused).
        let previous = unsafe { *FMUstate };
        if previous.is_null() {
            unsafe { *FMUstate = new_state(c, snapshot) };
            return Ok(Status::Ok);
        }
        if state_owner(previous) != Some(c as usize) {
            return Err(FmiError::rejected(
                "*FMUstate is neither NULL nor a state of this instance to overwrite",
            ));
        }
        let h = unsafe { state_handle(previous) }
            .ok_or_else(|| FmiError::rejected("*FMUstate is not a live state"))?;
        h.snapshot = snapshot;
        Ok(Status::Ok)
    })
}

unsafe fn state_handle<'a>(s: fmi2FMUstate) -> Option<&'a mut StateHandle> {
    state_owner(s)?;
    // SAFETY: registered states are live boxes this library allocated.
    let h = unsafe { &mut *(s as *mut StateHandle) };
    (h.magic == STATE_MAGIC).then_some(h)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded(c, "fmi2SetFMUstate", Some(Call::SetFmuState), |inst| {
        let h = unsafe { state_handle(FMUstate) }
            .ok_or_else(|| FmiError::rejected("FMUstate is null or not a state of this library"))?;
        inst.restore(&h.snapshot)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2FreeFMUstate", Some(Call::FreeFmuState), |_| {
        if FMUstate.is_null() {
            return Ok(Status::Ok);
        }
        // SAFETY: FMUstate points to the importer's fmi2FMUstate variable.
        let state = unsafe { *FMUstate };
        if state.is_null() {
            return Ok(Status::Ok);
        }
        match state_owner(state) {
            Some(owner) if owner == c as usize => {}
            Some(_) => {
                return Err(FmiError::rejected(
                    "FMUstate belongs to another instance; it was not freed",
                ))
            }
            None => {
                return Err(FmiError::rejected(
                    "FMUstate is not a live state of this FMU (freed already, or another FMU's); it was not freed",
                ))
            }
        }
        free_state(state);
        // SAFETY: as above.
        unsafe { *FMUstate = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(
        c,
        "fmi2SerializedFMUstateSize",
        Some(Call::Serialize),
        |_| {
            let h = unsafe { state_handle(FMUstate) }.ok_or_else(|| {
                FmiError::rejected("FMUstate is null or not a state of this library")
            })?;
            if size.is_null() {
                return Err(FmiError::rejected("size pointer is null"));
            }
            // SAFETY: checked non-null above.
            unsafe { *size = h.snapshot.to_bytes().len() };
            Ok(Status::Ok)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(c, "fmi2SerializeFMUstate", Some(Call::Serialize), |_| {
        let h = unsafe { state_handle(FMUstate) }
            .ok_or_else(|| FmiError::rejected("FMUstate is null or not a state of this library"))?;
        let bytes = h.snapshot.to_bytes();
        if size < bytes.len() {
            return Err(FmiError::rejected(format!(
                "buffer of {size} bytes is smaller than the {} needed",
                bytes.len()
            )));
        }
        let out = unsafe { slice_mut(serializedState, bytes.len()) }?;
        for (o, b) in out.iter_mut().zip(bytes) {
            *o = b as fmi2Byte;
        }
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(
        c,
        "fmi2DeSerializeFMUstate",
        Some(Call::Serialize),
        |inst| {
            let bytes: Vec<u8> = unsafe { slice(serializedState, size) }?
                .iter()
                .map(|b| *b as u8)
                .collect();
            let snapshot = Snapshot::from_bytes(&bytes).map_err(FmiError::rejected)?;
            if snapshot.guid != inst.info().guid {
                return Err(FmiError::rejected(format!(
                    "serialized state is for GUID {}, not {}",
                    snapshot.guid,
                    inst.info().guid
                )));
            }
            if FMUstate.is_null() {
                return Err(FmiError::rejected("FMUstate pointer is null"));
            }
            // SAFETY: FMUstate points to the importer's variable.
            unsafe { *FMUstate = new_state(c, snapshot) };
            Ok(Status::Ok)
        },
    )
}

/// A call this FMU does not support: refused, nothing changes.
fn unsupported(c: fmi2Component, func: &str, call: Option<Call>, what: &str) -> fmi2Status {
    let what = what.to_string();
    guarded(c, func, call, move |_| Err(FmiError::rejected(what)))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2GetDirectionalDerivative",
        Some(Call::DirectionalDerivative),
        "directional derivatives are not provided (providesDirectionalDerivative=\"false\")",
    )
}

const NO_ME: &str = "this FMU is Co-Simulation only; Model Exchange functions are not available";

#[no_mangle]
pub extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    unsupported(c, "fmi2EnterEventMode", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    _eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    unsupported(c, "fmi2NewDiscreteStates", None, NO_ME)
}

#[no_mangle]
pub extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    unsupported(c, "fmi2EnterContinuousTimeMode", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    _enterEventMode: *mut fmi2Boolean,
    _terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsupported(c, "fmi2CompletedIntegratorStep", None, NO_ME)
}

#[no_mangle]
pub extern "C" fn fmi2SetTime(c: fmi2Component, _time: fmi2Real) -> fmi2Status {
    unsupported(c, "fmi2SetTime", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    _x: *const fmi2Real,
    _nx: usize,
) -> fmi2Status {
    unsupported(c, "fmi2SetContinuousStates", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    _derivatives: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    unsupported(c, "fmi2GetDerivatives", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    _ni: usize,
) -> fmi2Status {
    unsupported(c, "fmi2GetEventIndicators", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    _x: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    unsupported(c, "fmi2GetContinuousStates", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    _x_nominal: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    unsupported(c, "fmi2GetNominalsOfContinuousStates", None, NO_ME)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2SetRealInputDerivatives",
        Some(Call::InputDerivatives),
        "input derivatives are not used (canInterpolateInputs=\"false\")",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2GetRealOutputDerivatives",
        Some(Call::OutputDerivatives),
        "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
    )
}

#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2DoStep", Some(Call::DoStep), |i| {
        i.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(
        c,
        "fmi2CancelStep",
        Some(Call::CancelStep),
        "fmi2DoStep is synchronous; there is no pending step to cancel",
    )
}

const NOT_PENDING: &str =
    "no asynchronous step is pending (canRunAsynchronuously=\"false\"); this status is not defined";

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded(c, "fmi2GetStatus", Some(Call::GetStatus), |_| {
        Err(FmiError::discard(NOT_PENDING))
    })
}

/// `fmi2LastSuccessfulTime` of `fmi2StatusKind`.
const LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated` of `fmi2StatusKind`.
const TERMINATED: fmi2StatusKind = 3;

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetRealStatus", Some(Call::GetStatus), |inst| {
        if s != LAST_SUCCESSFUL_TIME || value.is_null() {
            return Err(FmiError::discard(NOT_PENDING));
        }
        // SAFETY: checked non-null.
        unsafe { *value = inst.time };
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetIntegerStatus", Some(Call::GetStatus), |_| {
        Err(FmiError::discard(NOT_PENDING))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBooleanStatus", Some(Call::GetStatus), |_| {
        if s != TERMINATED || value.is_null() {
            return Err(FmiError::discard(NOT_PENDING));
        }
        // SAFETY: checked non-null.
        unsafe { *value = fmi2False };
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetStringStatus", Some(Call::GetStatus), |_| {
        Err(FmiError::discard(NOT_PENDING))
    })
}
