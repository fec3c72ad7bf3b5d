//! The error type of the crate.

use thiserror::Error;

/// Everything that can go wrong when building drives, reading catalogues, sizing motors or
/// computing electric energy.
///
/// Every variant names the offending value or field. Parameter errors
/// ([`MotorsError::InvalidParameter`]) are raised once, by constructors; after that the value
/// is known valid and the computations on it do not fail. Catalogue errors name the entry and
/// the field, so a user can fix the file at the right place.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum MotorsError {
    /// A parameter is out of its domain (zero or negative lead, ratio or inertia, an
    /// efficiency above 1, ...). Fix the data: the value cannot describe a physical drive.
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Name of the parameter (e.g. `"lead"`, `"ratio"`, `"rotor_inertia"`).
        name: &'static str,
        /// The rejected value (SI unit of the parameter).
        value: f64,
        /// Which condition it violates.
        reason: &'static str,
    },
    /// A sample of a time series is NaN or infinite.
    #[error("non-finite input: {what}[{index}] = {value}")]
    NonFinite {
        /// Which series (e.g. `"force"`).
        what: &'static str,
        /// Sample index.
        index: usize,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// A result is NaN or infinite although every input was finite: the inputs are so large
    /// that the computation overflows `f64`. `what` names the quantity (e.g. `"RMS torque"`);
    /// scale the inputs down.
    #[error("{what}[{index}] = {value}: the computation overflows (finite inputs too large)")]
    Overflow {
        /// Which result.
        what: &'static str,
        /// Index of the first non-finite component.
        index: usize,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// Two series that must have one sample per time instant differ in length.
    #[error("series `{what}` has {found} samples, expected {expected} (one per time instant)")]
    LengthMismatch {
        /// Which series.
        what: &'static str,
        /// Number of time instants.
        expected: usize,
        /// Number of samples found.
        found: usize,
    },
    /// A duty cycle needs at least two samples to span a time interval.
    #[error("a duty cycle needs at least {required} samples, got {found}")]
    TooFewSamples {
        /// Samples given.
        found: usize,
        /// Samples required.
        required: usize,
    },
    /// Time instants must increase strictly.
    #[error("time does not increase at sample {index}: t = {value} after {previous}")]
    TimeNotIncreasing {
        /// Index of the offending sample.
        index: usize,
        /// Previous time (s).
        previous: f64,
        /// Offending time (s).
        value: f64,
    },
    /// The electric model (eqs. 4.4-4.11) was asked of a motor whose data sheet has no
    /// electric constants. Add `[motor.electric]` to its catalogue entry.
    #[error(
        "motor `{motor}` has no electric constants (K_t, K_e, R, L): cannot compute its energy"
    )]
    MissingElectricConstants {
        /// Name of the motor.
        motor: String,
    },
    /// A catalogue entry lacks a required field.
    #[error("catalogue entry `{entry}`: missing field `{field}`")]
    MissingField {
        /// Entry name (or `"#<index>"` when the name itself is missing).
        entry: String,
        /// Field name as written in the file.
        field: String,
    },
    /// A catalogue field has the wrong type (e.g. a string where a number is expected).
    #[error("catalogue entry `{entry}`: field `{field}` is {found}, expected {expected}")]
    WrongType {
        /// Entry name.
        entry: String,
        /// Field name.
        field: String,
        /// Expected type.
        expected: &'static str,
        /// What was found (type, or the text that did not parse).
        found: String,
    },
    /// A catalogue entry has a field this crate does not know (often a typo).
    #[error("catalogue entry `{entry}`: unknown field `{field}`")]
    UnknownField {
        /// Entry name.
        entry: String,
        /// Field name.
        field: String,
    },
    /// A catalogue entry parsed but describes an invalid motor (see `cause`).
    #[error("catalogue entry `{entry}`: {cause}")]
    InvalidEntry {
        /// Entry name.
        entry: String,
        /// Why the entry was rejected.
        #[source]
        cause: Box<MotorsError>,
    },
    /// Two catalogue entries have the same name.
    #[error("catalogue has two entries named `{name}`")]
    DuplicateEntry {
        /// The repeated name.
        name: String,
    },
    /// No catalogue entry of that name (and kind).
    #[error("no catalogue entry named `{name}`")]
    UnknownEntry {
        /// The requested name.
        name: String,
    },
    /// The catalogue file cannot be read (missing, unreadable, a folder) or has neither the
    /// `.toml` nor the `.csv` extension.
    #[error("catalogue file {path}: {reason}")]
    File {
        /// The file.
        path: String,
        /// Why it cannot be read (the operating system's message).
        reason: String,
    },
    /// The catalogue file is not valid TOML or CSV at all.
    #[error("{format} syntax error: {message}")]
    Syntax {
        /// `"TOML"` or `"CSV"`.
        format: &'static str,
        /// The parser's message (with line and column).
        message: String,
    },
    /// A computation that needs at least one item (duty cycle, candidate, data point) got none.
    #[error("`{what}` is empty")]
    Empty {
        /// What is empty.
        what: &'static str,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = MotorsError> = std::result::Result<T, E>;

/// Checks that a parameter is finite and strictly positive.
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(MotorsError::InvalidParameter {
            name,
            value,
            reason: "must be finite and > 0",
        })
    }
}

/// Checks that a parameter is finite and non-negative.
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_non_negative(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(MotorsError::InvalidParameter {
            name,
            value,
            reason: "must be finite and >= 0",
        })
    }
}

/// Checks that an efficiency lies in `(0, 1]`.
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_efficiency(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 && value <= 1.0 {
        Ok(value)
    } else {
        Err(MotorsError::InvalidParameter {
            name,
            value,
            reason: "an efficiency must lie in (0, 1]",
        })
    }
}

/// Checks that every sample of a series is finite.
///
/// # Errors
/// [`MotorsError::NonFinite`] naming the first offending sample.
pub fn ensure_finite(what: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().position(|c| !c.is_finite()) {
        Some(index) => Err(MotorsError::NonFinite {
            what,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

/// Checks that every component of the result `v` is finite.
///
/// # Errors
/// [`MotorsError::Overflow`] naming `what` and the first offending component.
pub fn ensure_finite_result(what: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().position(|c| !c.is_finite()) {
        Some(index) => Err(MotorsError::Overflow {
            what,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}
