//! Building the returned numpy arrays from row-major vectors.

use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;

/// Values and the boolean mask of the rows that were evaluated.
pub type WithMask<'py, T> = (Bound<'py, T>, Bound<'py, PyArray1<bool>>);

/// A 1-D array.
pub fn vec1<'py, T: numpy::Element>(py: Python<'py>, values: Vec<T>) -> Bound<'py, PyArray1<T>> {
    PyArray1::from_vec(py, values)
}

/// An array of shape `shape` from row-major `values` (their number is the product of
/// `shape`).
///
/// # Errors
/// A Python error if the sizes disagree (a defect of the caller).
pub fn shaped<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, values).reshape(shape)?.into_any())
}

/// A column of `width` values per row from the rows' values (`None`: zeros, masked).
pub fn flatten<const W: usize>(rows: &[Option<[f64; W]>]) -> Vec<f64> {
    rows.iter().flat_map(|r| r.unwrap_or([0.0; W])).collect()
}

/// The lower and upper bounds of `variables` as two 1-D arrays.
pub fn bounds<'py>(
    py: Python<'py>,
    variables: &[pkm::moo::Variable],
) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
    (
        vec1(py, variables.iter().map(|v| v.lower).collect()),
        vec1(py, variables.iter().map(|v| v.upper).collect()),
    )
}
