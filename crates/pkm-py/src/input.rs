//! Checks of the input arrays: 2-D, the expected number of columns, every entry finite.

use numpy::{AllowTypeChange, PyArrayLikeDyn, PyUntypedArrayMethods};
use pkm::kinematics::Vector;

use crate::error;

/// An array-like argument: any sequence numpy can convert to `float64`.
pub type ArrayArg<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;

/// The rows of a checked 2-D array, flattened row-major: `n` rows of `cols` values.
#[derive(Clone, Debug, PartialEq)]
pub struct Rows {
    /// Row-major values.
    pub values: Vec<f64>,
    /// Number of columns.
    pub cols: usize,
}

impl Rows {
    /// Number of rows.
    #[must_use]
    pub fn len(&self) -> usize {
        self.values.len().checked_div(self.cols).unwrap_or(0)
    }

    /// Whether there is no row.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Row `i`.
    #[must_use]
    pub fn row(&self, i: usize) -> &[f64] {
        &self.values[i * self.cols..(i + 1) * self.cols]
    }

    /// Row `i` as a vector of `N` (the caller checked `cols == N`).
    #[must_use]
    pub fn vector<const N: usize>(&self, i: usize) -> Vector<N> {
        Vector::<N>::from_column_slice(self.row(i))
    }
}

/// Reads `array` (named `what` in the messages) as a finite 2-D array of `cols` columns
/// (`None`: any positive number of columns).
///
/// # Errors
/// `InputError` naming `what` for another number of dimensions or columns, and naming the
/// row and column of the first NaN or infinite entry.
pub fn rows(array: &ArrayArg<'_>, cols: Option<usize>, what: &str) -> pyo3::PyResult<Rows> {
    let shape = array.shape().to_vec();
    let expected = cols.map_or_else(|| "(n, d)".to_owned(), |c| format!("(n, {c})"));
    if shape.len() != 2 {
        return Err(error::input(format!(
            "{what} must be a 2-D array of shape {expected}, got shape {shape:?}"
        )));
    }
    if cols.is_some_and(|c| c != shape[1]) || shape[1] == 0 {
        return Err(error::input(format!(
            "{what} must have shape {expected}, got shape {shape:?}"
        )));
    }
    let values: Vec<f64> = array.as_array().iter().copied().collect();
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        return Err(error::input(format!(
            "{what}[{}, {}] is {}: every entry must be finite",
            k / shape[1],
            k % shape[1],
            values[k]
        )));
    }
    Ok(Rows {
        values,
        cols: shape[1],
    })
}

/// Checks that the arrays of a trajectory have the same number of rows.
///
/// # Errors
/// `InputError` naming the first array whose length differs.
pub fn same_length(arrays: &[(&str, &Rows)]) -> pyo3::PyResult<()> {
    if let Some(((first, a), (name, b))) = arrays.first().and_then(|f| {
        arrays
            .iter()
            .find(|(_, r)| r.len() != f.1.len())
            .map(|o| (f, o))
    }) {
        return Err(error::input(format!(
            "{name} has {} rows but {first} has {}: one row per sample",
            b.len(),
            a.len()
        )));
    }
    Ok(())
}
