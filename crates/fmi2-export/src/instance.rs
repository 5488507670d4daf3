//! One FMU instance: lifecycle, state machine, value access and logging,
//! shared by every model.

use crate::description::{Causality, ModelInfo, VarType, Variability, Variable};
use crate::model::{Model, ModelEntry, StepError};
use crate::snapshot::Snapshot;
use crate::state::{is_allowed, Call, State};
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use crate::values::Values;
use std::ffi::CString;

/// An error to report: the status to return and the message to log.
#[derive(Debug)]
pub struct FmiError {
    pub status: Status,
    pub message: String,
    /// The call was refused before it changed anything: the instance keeps
    /// its state instead of entering the Error state.
    pub rejected: bool,
}

impl FmiError {
    /// The model failed: the instance enters the Error state.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: Status::Error,
            message: message.into(),
            rejected: false,
        }
    }
    /// A bad argument refused before anything changed: nothing is lost.
    pub fn rejected(message: impl Into<String>) -> Self {
        Self {
            rejected: true,
            ..Self::error(message)
        }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: Status::Discard,
            message: message.into(),
            rejected: true,
        }
    }
}

pub type FmiResult = Result<Status, FmiError>;

/// Log categories declared in every modelDescription.
pub const LOG_CATEGORIES: [&str; 6] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

/// The logger callback with its environment and switches.
pub struct Logger {
    pub callback: Option<fmi2CallbackLogger>,
    pub env: fmi2ComponentEnvironment,
    pub instance_name: CString,
    pub logging_on: bool,
    pub enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger with no callback (in-process use): nothing is reported.
    pub fn silent(instance_name: &str) -> Self {
        Self {
            callback: None,
            env: std::ptr::null_mut(),
            instance_name: CString::new(instance_name.replace('\0', " ")).unwrap_or_default(),
            logging_on: false,
            enabled: [false; LOG_CATEGORIES.len()],
        }
    }

    fn category_for(status: Status) -> usize {
        match status {
            Status::Ok => 0,
            Status::Warning => 1,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
        }
    }

    /// Warnings, errors and fatal errors are always logged (a model warns
    /// once per episode, not every step); everything else only when logging
    /// is on and its category is enabled.
    pub fn log(&self, status: Status, message: &str) {
        let cat = Self::category_for(status);
        let always = status >= Status::Warning;
        if !(always || (self.logging_on && (self.enabled[cat] || self.enabled[5]))) {
            return;
        }
        let Some(cb) = self.callback else { return };
        // '#' starts a value-reference escape in FMI messages (#r12#): double
        // it. The message is the format string itself with '%' escaped, so a
        // master that prints the format without formatting still shows it.
        let text = compact_numbers(message)
            .replace('#', "##")
            .replace('%', "%%")
            .replace('\0', " ");
        let Ok(msg) = CString::new(text) else { return };
        let Ok(category) = CString::new(LOG_CATEGORIES[cat]) else {
            return;
        };
        // SAFETY: the callback was supplied by the importer in fmi2Instantiate
        // for this instance; every pointer passed is a valid C string that
        // outlives the call, and the format consumes no variadic argument.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                status.code(),
                category.as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}

/// Digits past which a number in a log message is written in scientific
/// notation: Rust prints an f64 in full decimal, so 1e300 would be a
/// 301-digit number in the log.
const LONGEST_NUMBER: usize = 21;

/// `message` with every decimal number longer than [`LONGEST_NUMBER`]
/// digits written as the same f64 in scientific notation (`1e300`,
/// `-2.5e-200`): the value is unchanged, since Rust's full decimal form
/// round-trips.
pub fn compact_numbers(message: &str) -> String {
    let bytes = message.as_bytes();
    let mut out = String::with_capacity(message.len());
    let mut i = 0;
    while i < bytes.len() {
        let starts_number = bytes[i].is_ascii_digit()
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_'));
        if !starts_number {
            let ch = message[i..].chars().next().expect("a char boundary");
            out.push(ch);
            i += ch.len_utf8();
            continue;
        }
        let mut j = i;
        while j < bytes.len() && bytes[j].is_ascii_digit() {
            j += 1;
        }
        if j + 1 < bytes.len() && bytes[j] == b'.' && bytes[j + 1].is_ascii_digit() {
            j += 1;
            while j < bytes.len() && bytes[j].is_ascii_digit() {
                j += 1;
            }
        }
        let token = &message[i..j];
        let digits = token.bytes().filter(u8::is_ascii_digit).count();
        match token.parse::<f64>() {
            Ok(x) if digits > LONGEST_NUMBER => out.push_str(&format!("{x:e}")),
            _ => out.push_str(token),
        }
        i = j;
    }
    out
}

pub struct Instance {
    pub entry: &'static ModelEntry,
    pub model: Box<dyn Model>,
    pub values: Values,
    pub state: State,
    pub time: f64,
    pub logger: Logger,
    /// Outputs need recomputing (a parameter or input changed).
    dirty: bool,
    /// The String values last returned by fmi2GetString: C strings that
    /// stay valid until the next call on this instance, as FMI 2.0 requires.
    text_out: Vec<CString>,
}

/// Longest String value accepted, in bytes.
pub const MAX_TEXT: usize = 4096;

const TIME_TOLERANCE: f64 = 1e-9;

/// The largest time, in seconds (about 3.2 years), an FMU of this layer
/// runs to. Below it an f64 time resolves 15 ns, so a wave phase `w t` keeps
/// its first eight digits at sea frequencies; past it a start time or a
/// step is refused, nothing changed, so no FMU hands out outputs of a time it
/// can no longer tell apart from its neighbours (a step to 1e300 s).
pub const TIME_HORIZON: f64 = 1e8;

impl Instance {
    pub fn new(entry: &'static ModelEntry, logger: Logger) -> Self {
        Self {
            entry,
            model: (entry.create)(),
            values: Values::from_start(entry.info),
            state: State::Instantiated,
            time: 0.0,
            logger,
            dirty: true,
            text_out: Vec::new(),
        }
    }

    pub fn info(&self) -> &'static ModelInfo {
        self.entry.info
    }

    /// The one entry guard: is `call` allowed in the current state?
    pub fn check_call(&self, call: Call) -> Result<(), FmiError> {
        if is_allowed(call, self.state) {
            return Ok(());
        }
        Err(FmiError::rejected(format!(
            "illegal call sequence: not allowed in state {:?}",
            self.state
        )))
    }

    pub fn log_event(&self, message: &str) {
        self.logger.log(Status::Ok, message);
    }

    pub fn setup_experiment(&mut self, start_time: f64) -> FmiResult {
        if !start_time.is_finite() {
            return Err(FmiError::rejected(format!(
                "startTime must be finite, got {start_time}"
            )));
        }
        if start_time.abs() > TIME_HORIZON {
            return Err(FmiError::rejected(format!(
                "startTime {start_time:e} s lies beyond the time horizon of {TIME_HORIZON:e} s, where the FMU's time would no longer resolve its steps"
            )));
        }
        self.time = start_time;
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.state = State::InitializationMode;
        self.dirty = true;
        Ok(Status::Ok)
    }

    /// A parameter the model refuses leaves the instance in Initialization
    /// Mode, so the parameter can be corrected and the call repeated. A model
    /// already initialized for reads in Initialization Mode, with nothing set
    /// since, is not initialized again (the controller would solve its
    /// design twice).
    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        if self.dirty {
            self.model
                .initialize(self.time, &mut self.values)
                .map_err(FmiError::rejected)?;
        }
        self.check_finite("fmi2ExitInitializationMode")?;
        self.dirty = false;
        self.state = State::StepComplete;
        self.log_event(&format!("initialized at t = {}", self.time));
        Ok(self.report_warnings("fmi2ExitInitializationMode"))
    }

    pub fn terminate(&mut self) -> FmiResult {
        self.state = State::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> FmiResult {
        self.model = (self.entry.create)();
        self.values = Values::from_start(self.entry.info);
        self.state = State::Instantiated;
        self.time = 0.0;
        self.dirty = true;
        Ok(Status::Ok)
    }

    fn variable(&self, ty: VarType, vr: u32) -> Result<&'static Variable, FmiError> {
        self.info().variable(ty, vr).ok_or_else(|| {
            FmiError::rejected(format!(
                "unknown value reference {vr} for a variable of type {ty:?}"
            ))
        })
    }

    /// May `var` be set now?
    fn check_settable(&self, var: &Variable) -> Result<(), FmiError> {
        let early = matches!(self.state, State::Instantiated | State::InitializationMode);
        let ok = match (var.causality, var.variability) {
            (_, Variability::Constant) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => early,
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = if var.causality == Causality::Parameter && var.variability == Variability::Fixed
        {
            "is a fixed parameter: it can be set only before fmi2ExitInitializationMode".to_string()
        } else {
            format!(
                "has causality {:?} and variability {:?} and cannot be set",
                var.causality, var.variability
            )
        };
        Err(FmiError::rejected(format!(
            "variable '{}' (vr {}) {why}",
            var.name, var.vr
        )))
    }

    fn check_value(var: &Variable, x: f64) -> Result<(), FmiError> {
        if !x.is_finite() {
            return Err(FmiError::rejected(format!(
                "variable '{}' (vr {}): value {x} is not a finite number; the value was not set",
                var.name, var.vr
            )));
        }
        let below = var.min.is_some_and(|m| x < m);
        let above = var.max.is_some_and(|m| x > m);
        if below || above {
            return Err(FmiError::rejected(format!(
                "variable '{}' (vr {}): value {x} is outside [{}, {}]; the value was not set",
                var.name,
                var.vr,
                var.min.map_or("-inf".into(), |m| m.to_string()),
                var.max.map_or("inf".into(), |m| m.to_string()),
            )));
        }
        Ok(())
    }

    /// Sets values of one type after checking all of them: either every
    /// value is set or none is.
    pub fn set(&mut self, ty: VarType, vrs: &[u32], values: &[f64]) -> FmiResult {
        for (vr, x) in vrs.iter().zip(values) {
            let var = self.variable(ty, *vr)?;
            self.check_settable(var)?;
            Self::check_value(var, *x)?;
            if ty == VarType::Integer && x.fract() != 0.0 {
                return Err(FmiError::rejected(format!(
                    "variable '{}': {x} is not an integer",
                    var.name
                )));
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            let i = *vr as usize;
            match ty {
                VarType::Real => self.values.real[i] = *x,
                VarType::Integer => self.values.integer[i] = *x as i32,
                VarType::Boolean => self.values.boolean[i] = *x != 0.0,
                VarType::String => unreachable!("no string variables are settable"),
            }
        }
        self.model.values_set(ty, vrs);
        self.dirty = true;
        Ok(Status::Ok)
    }

    /// Sets String values after checking all of them (settable, UTF-8, at
    /// most [`MAX_TEXT`] bytes): either every value is set or none is.
    pub fn set_text(&mut self, vrs: &[u32], values: &[&[u8]]) -> FmiResult {
        let mut texts = Vec::with_capacity(values.len());
        for (vr, bytes) in vrs.iter().zip(values) {
            let var = self.variable(VarType::String, *vr)?;
            self.check_settable(var)?;
            let text = std::str::from_utf8(bytes).map_err(|_| {
                FmiError::rejected(format!(
                    "variable '{}' (vr {}): the value is not UTF-8; the value was not set",
                    var.name, var.vr
                ))
            })?;
            if text.len() > MAX_TEXT {
                return Err(FmiError::rejected(format!(
                    "variable '{}' (vr {}): {} bytes exceed the limit of {MAX_TEXT}; the value was not set",
                    var.name,
                    var.vr,
                    text.len()
                )));
            }
            texts.push(text.to_string());
        }
        for (vr, text) in vrs.iter().zip(texts) {
            self.values.text[*vr as usize] = text;
        }
        self.dirty = true;
        Ok(Status::Ok)
    }

    /// The String values of `vrs`, valid until the next call.
    pub fn get_text(&mut self, vrs: &[u32]) -> Result<&[CString], FmiError> {
        self.refresh()?;
        let mut out = Vec::with_capacity(vrs.len());
        for vr in vrs {
            self.variable(VarType::String, *vr)?;
            let text = &self.values.text[*vr as usize];
            out.push(CString::new(text.as_str()).unwrap_or_default());
        }
        self.text_out = out;
        Ok(&self.text_out)
    }

    /// Brings outputs up to date before they are read.
    fn refresh(&mut self) -> Result<(), FmiError> {
        if !self.dirty {
            return Ok(());
        }
        match self.state {
            State::InitializationMode => {
                self.model
                    .initialize(self.time, &mut self.values)
                    .map_err(FmiError::rejected)?;
            }
            State::StepComplete => {
                self.model.update_outputs(self.time, &mut self.values);
                // Never a non-finite output behind OK, whatever the inputs:
                // refused, the instance kept (other inputs can mend it).
                self.check_finite("outputs after the inputs changed")
                    .map_err(|e| FmiError::rejected(e.message))?;
            }
            _ => {}
        }
        self.dirty = false;
        Ok(())
    }

    pub fn get(&mut self, ty: VarType, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        self.refresh()?;
        if ty == VarType::Real {
            self.model
                .before_read(vrs, &mut self.values)
                .map_err(FmiError::rejected)?;
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.variable(ty, *vr)?;
            let i = *vr as usize;
            *o = match ty {
                VarType::Real => self.values.real[i],
                VarType::Integer => self.values.integer[i] as f64,
                VarType::Boolean => self.values.boolean[i] as u8 as f64,
                VarType::String => unreachable!("no string variables"),
            };
            if !o.is_finite() {
                // Only after an error (fmi2GetReal is allowed in the Error
                // state): the values the failure left are not passed as OK.
                let name = self.info().variable(ty, *vr).map_or("?", |v| v.name);
                return Err(FmiError::rejected(format!(
                    "variable '{name}' is {o} after the error that stopped this instance"
                )));
            }
        }
        Ok(Status::Ok)
    }

    /// Never a silent NaN: name the first non-finite Real.
    fn check_finite(&self, when: &str) -> Result<(), FmiError> {
        if self.values.real.iter().all(|x| x.is_finite()) {
            return Ok(());
        }
        let bad = self
            .info()
            .variables
            .iter()
            .find(|v| v.ty == VarType::Real && !self.values.real[v.vr as usize].is_finite());
        match bad {
            Some(v) => Err(FmiError::error(format!(
                "{when}: variable '{}' became {} at t = {}",
                v.name, self.values.real[v.vr as usize], self.time
            ))),
            None => Ok(()),
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::rejected(format!(
                "communicationStepSize must be positive and finite, got {h}"
            )));
        }
        if !t.is_finite() || (t - self.time).abs() > TIME_TOLERANCE * self.time.abs().max(1.0) {
            return Err(FmiError::rejected(format!(
                "currentCommunicationPoint {t} does not match the FMU's time {}",
                self.time
            )));
        }
        if t + h > TIME_HORIZON {
            return Err(FmiError::rejected(format!(
                "communicationStepSize {h:e} s would take the FMU to t = {:e} s, beyond its time horizon of {TIME_HORIZON:e} s (which allows at most {:e} s from here); the step was not taken",
                t + h,
                TIME_HORIZON - t
            )));
        }
        self.model
            .do_step(self.time, h, &mut self.values)
            .map_err(|e| match e {
                StepError::Refused(m) => FmiError::rejected(m),
                StepError::Failed(m) => FmiError::error(m),
            })?;
        self.time = t + h;
        self.dirty = false;
        self.check_finite("fmi2DoStep")?;
        Ok(self.report_warnings("fmi2DoStep"))
    }

    /// Logs the model's pending warnings; fmi2Warning if there were any.
    fn report_warnings(&mut self, func: &str) -> Status {
        let warnings = self.model.take_warnings();
        for w in &warnings {
            self.logger
                .log(Status::Warning, &format!("{func}: t = {}: {w}", self.time));
        }
        if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            model_identifier: self.info().model_identifier.to_string(),
            guid: self.info().guid.to_string(),
            state: self.state,
            time: self.time,
            values: self.values.clone(),
            model: self.model.save_state(),
        }
    }

    pub fn restore(&mut self, s: &Snapshot) -> FmiResult {
        let info = self.info();
        if s.guid != info.guid {
            return Err(FmiError::rejected(format!(
                "FMU state belongs to GUID {} but this instance is {} ({})",
                s.guid, info.guid, info.model_identifier
            )));
        }
        let shape = (
            s.values.real.len(),
            s.values.integer.len(),
            s.values.boolean.len(),
            s.values.text.len(),
        );
        if shape != (info.n_real, info.n_integer, info.n_boolean, info.n_string) {
            return Err(FmiError::rejected(
                "FMU state has the wrong number of variables",
            ));
        }
        self.check_restored_values(&s.values)?;
        if !s.time.is_finite() {
            return Err(FmiError::rejected(format!(
                "FMU state has a non-finite time {}",
                s.time
            )));
        }
        let mut values = s.values.clone();
        let mut model = (self.entry.create)();
        let initialized = !matches!(s.state, State::Instantiated | State::InitializationMode);
        if initialized {
            model
                .restore_state(s.time, &s.model, &mut values)
                .map_err(FmiError::rejected)?;
        }
        self.model = model;
        self.values = values;
        self.state = s.state;
        self.time = s.time;
        self.dirty = matches!(s.state, State::Instantiated | State::InitializationMode);
        Ok(Status::Ok)
    }

    /// A restored value must be one the instance could have had: finite,
    /// within its variable's range, Integers whole.
    fn check_restored_values(&self, v: &Values) -> Result<(), FmiError> {
        for var in self.info().variables {
            let i = var.vr as usize;
            let x = match var.ty {
                VarType::Real => v.real[i],
                VarType::Integer => v.integer[i] as f64,
                VarType::Boolean => continue,
                VarType::String if v.text[i].len() <= MAX_TEXT => continue,
                VarType::String => {
                    return Err(FmiError::rejected(format!(
                        "FMU state refused: variable '{}' is longer than {MAX_TEXT} bytes",
                        var.name
                    )))
                }
            };
            Self::check_value(var, x)
                .map_err(|e| FmiError::rejected(format!("FMU state refused: {}", e.message)))?;
        }
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> FmiResult {
        let mut enabled = [categories.is_empty(); LOG_CATEGORIES.len()];
        for c in categories {
            let i = LOG_CATEGORIES.iter().position(|k| k == c).ok_or_else(|| {
                FmiError::rejected(format!(
                    "unknown log category '{c}'; known: {}",
                    LOG_CATEGORIES.join(", ")
                ))
            })?;
            enabled[i] = true;
        }
        self.logger.logging_on = on;
        self.logger.enabled = enabled;
        Ok(Status::Ok)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::{Causality, Variability, Variable};

    /// Counts its initializations; output y = 2 u.
    struct Doubler;
    thread_local! {
        /// Initializations of the test model on this thread: per thread, so
        /// the tests that run beside each other do not count each other's.
        static INITIALIZED: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }

    impl Model for Doubler {
        fn initialize(&mut self, _t: f64, v: &mut Values) -> Result<(), String> {
            INITIALIZED.with(|n| n.set(n.get() + 1));
            v.real[1] = 2.0 * v.real[0];
            Ok(())
        }
        fn update_outputs(&mut self, _t: f64, v: &mut Values) {
            v.real[1] = 2.0 * v.real[0];
        }
        fn do_step(&mut self, t: f64, _h: f64, v: &mut Values) -> Result<(), StepError> {
            self.update_outputs(t, v);
            Ok(())
        }
        fn save_state(&self) -> Vec<u8> {
            Vec::new()
        }
        fn restore_state(&mut self, _t: f64, _s: &[u8], _v: &mut Values) -> Result<(), String> {
            Ok(())
        }
    }

    const fn var(name: &'static str, vr: u32, causality: Causality) -> Variable {
        Variable {
            name,
            vr,
            ty: VarType::Real,
            causality,
            variability: Variability::Continuous,
            start: Some(1.0),
            start_text: None,
            min: None,
            max: None,
            description: "test",
            unit: Some("1"),
            display_unit: None,
        }
    }
    static VARIABLES: [Variable; 3] = [
        var("u", 0, Causality::Input),
        var("y", 1, Causality::Output),
        Variable {
            ty: VarType::String,
            variability: Variability::Fixed,
            start: None,
            start_text: Some("default.csv"),
            unit: None,
            ..var("table", 0, Causality::Parameter)
        },
    ];
    static INFO: ModelInfo = ModelInfo {
        model_identifier: "Doubler",
        guid: "{doubler}",
        variables: &VARIABLES,
        n_real: 2,
        n_integer: 0,
        n_boolean: 0,
        n_string: 1,
        by_vr: [&[0, 1], &[], &[], &[2]],
    };
    static ENTRY: ModelEntry = ModelEntry {
        info: &INFO,
        create: || Box::new(Doubler),
    };

    #[test]
    fn a_model_read_in_initialization_mode_is_not_initialized_again_at_exit() {
        let mut inst = Instance::new(&ENTRY, Logger::silent("t"));
        inst.enter_initialization_mode().unwrap();
        let before = INITIALIZED.with(|n| n.get());
        let mut y = [0.0];
        inst.get(VarType::Real, &[1], &mut y).unwrap();
        inst.get(VarType::Real, &[1], &mut y).unwrap();
        inst.exit_initialization_mode().unwrap();
        assert_eq!(INITIALIZED.with(|n| n.get()), before + 1);
        assert_eq!(y, [2.0]);
        // A value set after the read: initialized again at exit, with it.
        let mut inst = Instance::new(&ENTRY, Logger::silent("t"));
        inst.enter_initialization_mode().unwrap();
        inst.get(VarType::Real, &[1], &mut y).unwrap();
        inst.set(VarType::Real, &[0], &[3.0]).unwrap();
        inst.exit_initialization_mode().unwrap();
        inst.get(VarType::Real, &[1], &mut y).unwrap();
        assert_eq!(y, [6.0]);
        assert_eq!(INITIALIZED.with(|n| n.get()), before + 3);
    }

    #[test]
    fn a_string_parameter_starts_at_its_start_is_set_whole_and_travels_with_the_state() {
        let mut inst = Instance::new(&ENTRY, Logger::silent("t"));
        assert_eq!(inst.get_text(&[0]).unwrap()[0].to_str(), Ok("default.csv"));
        inst.set_text(&[0], &[b"/data/my vessel.csv"]).unwrap();
        let saved = inst.snapshot();
        let bytes = saved.to_bytes();
        assert_eq!(Snapshot::from_bytes(&bytes).unwrap(), saved);
        // Unknown, non-UTF-8 or over-long values are refused and change nothing.
        let e = inst.set_text(&[0, 1], &[b"x", b"y"]).unwrap_err();
        assert!(
            e.rejected && e.message.contains("unknown value reference 1"),
            "{}",
            e.message
        );
        let e = inst.set_text(&[0], &[&[0xff, 0xfe]]).unwrap_err();
        assert!(
            e.message.contains("'table'") && e.message.contains("UTF-8"),
            "{}",
            e.message
        );
        let long = vec![b'a'; MAX_TEXT + 1];
        assert!(inst.set_text(&[0], &[&long]).is_err());
        assert_eq!(inst.values.text[0], "/data/my vessel.csv");
        // A fixed String parameter cannot change after initialization.
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let e = inst.set_text(&[0], &[b"other.csv"]).unwrap_err();
        assert!(e.message.contains("fixed parameter"), "{}", e.message);
        inst.restore(&saved).unwrap();
        assert_eq!(inst.values.text[0], "/data/my vessel.csv");
    }

    /// A step or a start time past the time horizon is refused with the
    /// largest step that fits, and loses nothing: the next step is taken.
    #[test]
    fn a_step_past_the_time_horizon_is_refused_with_the_largest_that_fits() {
        let mut inst = Instance::new(&ENTRY, Logger::silent("t"));
        let e = inst.setup_experiment(2.0 * TIME_HORIZON).unwrap_err();
        assert!(
            e.rejected && e.message.contains("time horizon"),
            "{}",
            e.message
        );
        inst.setup_experiment(TIME_HORIZON - 10.0).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let t = TIME_HORIZON - 10.0;
        for h in [1e300, 10.5] {
            let e = inst.do_step(t, h).unwrap_err();
            assert!(
                e.rejected && e.message.contains("allows at most 1e1 s from here"),
                "{}",
                e.message
            );
            assert_eq!(inst.time, t, "nothing changed");
        }
        inst.do_step(t, 10.0).unwrap();
        assert_eq!(inst.time, TIME_HORIZON);
    }

    /// Huge and tiny numbers in log messages come out in scientific
    /// notation with the same value; ordinary numbers, names with digits
    /// and text are left alone.
    #[test]
    fn log_messages_write_huge_and_tiny_numbers_in_scientific_notation() {
        let huge = format!("got {} for 'leg_force[1]' at t = 0.25", 1e300);
        assert!(huge.len() > 300, "Rust's full decimal form");
        assert_eq!(
            compact_numbers(&huge),
            "got 1e300 for 'leg_force[1]' at t = 0.25"
        );
        let tiny = format!("step {} s, gain -{}", 2.5e-200, 123456.789);
        assert_eq!(compact_numbers(&tiny), "step 2.5e-200 s, gain -123456.789");
        let plain = "variable 'p[3]' became NaN; vr 12, x2 = 0.001, é";
        assert_eq!(compact_numbers(plain), plain);
    }
}
