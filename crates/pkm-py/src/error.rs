//! The exceptions of the package: `PkmError` (a `ValueError`) and one subclass per Rust
//! crate, each raised with the Rust error's message (`Display`), plus `InputError` for
//! arrays of the wrong shape or with non-finite entries.

use std::fmt::Display;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    pkm,
    PkmError,
    PyValueError,
    "Base class of every error of pkm (a ValueError): the message is the Rust error's."
);
create_exception!(
    pkm,
    InputError,
    PkmError,
    "An input array of the wrong shape, or with a NaN or infinite entry."
);
create_exception!(
    pkm,
    KinematicsError,
    PkmError,
    "An error of pkm-kinematics: unreachable pose, singularity, invalid mode or description."
);
create_exception!(pkm, StiffnessError, PkmError, "An error of pkm-stiffness.");
create_exception!(pkm, DynamicsError, PkmError, "An error of pkm-dynamics.");
create_exception!(pkm, DesignError, PkmError, "An error of pkm-design.");
create_exception!(pkm, PlacementError, PkmError, "An error of pkm-pathplace.");

/// Adds the exception classes to the module.
///
/// # Errors
/// A Python error if the module refuses an attribute.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("PkmError", py.get_type::<PkmError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("KinematicsError", py.get_type::<KinematicsError>())?;
    m.add("StiffnessError", py.get_type::<StiffnessError>())?;
    m.add("DynamicsError", py.get_type::<DynamicsError>())?;
    m.add("DesignError", py.get_type::<DesignError>())?;
    m.add("PlacementError", py.get_type::<PlacementError>())?;
    Ok(())
}

/// `InputError` with `message`.
pub fn input(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}

/// `KinematicsError` with the message of `e`.
pub fn kinematics(e: impl Display) -> PyErr {
    KinematicsError::new_err(e.to_string())
}

/// `StiffnessError` with the message of `e`.
pub fn stiffness(e: impl Display) -> PyErr {
    StiffnessError::new_err(e.to_string())
}

/// `DynamicsError` with the message of `e`.
pub fn dynamics(e: impl Display) -> PyErr {
    DynamicsError::new_err(e.to_string())
}

/// `DesignError` with the message of `e`.
pub fn design(e: impl Display) -> PyErr {
    DesignError::new_err(e.to_string())
}

/// `PlacementError` with the message of `e`.
pub fn placement(e: impl Display) -> PyErr {
    PlacementError::new_err(e.to_string())
}

/// The error of row `row` of a vectorized call made with `strict=True`: the exception
/// `make` gives for the Rust message, prefixed by the row.
pub fn at_row(row: usize, message: impl Display, make: impl Fn(String) -> PyErr) -> PyErr {
    make(format!("row {row}: {message}"))
}
