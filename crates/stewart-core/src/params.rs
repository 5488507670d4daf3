//! Parameter validation shared by every model: one error type that names the
//! parameter (as the modelDescription names it) and says why, and the checks
//! the plant, the deck motion and the controller use alike.

/// A parameter that failed validation: its name (as in the modelDescription)
/// and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub reason: String,
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter '{}': {}", self.name, self.reason)
    }
}

impl std::error::Error for ParamError {}

/// `Err` naming `name` with `reason`.
pub fn fail<T>(name: &'static str, reason: impl Into<String>) -> Result<T, ParamError> {
    Err(ParamError {
        name,
        reason: reason.into(),
    })
}

pub fn check_positive(name: &'static str, x: f64) -> Result<(), ParamError> {
    if !(x.is_finite() && x > 0.0) {
        return fail(name, format!("must be a positive finite number, got {x}"));
    }
    Ok(())
}

pub fn check_nonnegative(name: &'static str, x: f64) -> Result<(), ParamError> {
    if !(x.is_finite() && x >= 0.0) {
        return fail(
            name,
            format!("must be a non-negative finite number, got {x}"),
        );
    }
    Ok(())
}

pub fn check_finite(name: &'static str, x: f64) -> Result<(), ParamError> {
    if !x.is_finite() {
        return fail(name, format!("must be a finite number, got {x}"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_parameter_and_the_reason() {
        let e = check_positive("m", -1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter 'm': must be a positive finite number, got -1"
        );
        assert!(check_nonnegative("c", f64::NAN).is_err());
        assert!(check_nonnegative("c", 0.0).is_ok());
        assert!(check_finite("g", f64::INFINITY).is_err());
    }
}
