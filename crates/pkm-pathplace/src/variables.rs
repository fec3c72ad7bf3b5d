//! The placement variables `(x_Op, y_Op, z_Op, phi, theta, psi)` of eq. (4.3) and the choice
//! of which are free.

use nalgebra::Vector3;
use pkm_kinematics::ParameterError;
use pkm_kinematics::trajectory::{EulerAngles, PathPlacement};
use pkm_moo::Variable;

use crate::error::{PathPlaceError, Result};

/// Names of the six placement variables, in order.
pub const VARIABLE_NAMES: [&str; 6] = ["x_Op", "y_Op", "z_Op", "phi", "theta", "psi"];

/// One placement variable: free within bounds, or fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum Bound {
    /// Free in `[lower, upper]` (m or rad).
    Free {
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// Fixed at this value (m or rad).
    Fixed(f64),
}

/// Which of the six placement variables `(x_Op, y_Op, z_Op, phi, theta, psi)` (m, m, m, rad,
/// rad, rad; sec. 4.2.1, eq. 4.3 with the Euler angles of fig. 4.1b) are free, and their
/// bounds. The free ones, in this order, are the decision vector of the optimizers.
///
/// With `serde`, the variables are stored as their six `bounds` and deserialize through
/// [`PlacementVariables::new`] (which free variables there are follows from the bounds).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        into = "PlacementVariablesFields",
        try_from = "PlacementVariablesFields"
    )
)]
pub struct PlacementVariables {
    bounds: [Bound; 6],
    free: [usize; 6],
    n_free: usize,
}

/// The serialized form of [`PlacementVariables`], checked by [`PlacementVariables::new`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PlacementVariablesFields {
    bounds: [Bound; 6],
}

#[cfg(feature = "serde")]
impl TryFrom<PlacementVariablesFields> for PlacementVariables {
    type Error = PathPlaceError;
    fn try_from(f: PlacementVariablesFields) -> Result<Self> {
        Self::new(f.bounds)
    }
}

#[cfg(feature = "serde")]
impl From<PlacementVariables> for PlacementVariablesFields {
    fn from(v: PlacementVariables) -> Self {
        Self { bounds: v.bounds }
    }
}

impl PlacementVariables {
    /// Checks the bounds (finite, `lower <= upper`) and fixed values (finite).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] naming the offending bound.
    pub fn new(bounds: [Bound; 6]) -> Result<Self> {
        let mut free = [0; 6];
        let mut n_free = 0;
        for (k, b) in bounds.iter().enumerate() {
            let name = VARIABLE_NAMES[k];
            match *b {
                Bound::Free { lower, upper } => {
                    if !(lower.is_finite() && upper.is_finite() && lower <= upper) {
                        return Err(PathPlaceError::Parameter(ParameterError {
                            name,
                            value: upper - lower,
                            reason: "bounds must be finite with lower <= upper",
                        }));
                    }
                    free[n_free] = k;
                    n_free += 1;
                }
                Bound::Fixed(v) if !v.is_finite() => {
                    return Err(PathPlaceError::Parameter(ParameterError {
                        name,
                        value: v,
                        reason: "a fixed value must be finite",
                    }));
                }
                Bound::Fixed(_) => {}
            }
        }
        Ok(Self {
            bounds,
            free,
            n_free,
        })
    }

    /// The thesis' choice (sec. 4.3.2): `x_Op, y_Op, z_Op` free in `[min, max]` (m), `phi`
    /// free in `[phi_min, phi_max]` (rad), `theta = psi = 0`.
    ///
    /// # Errors
    /// As [`PlacementVariables::new`].
    pub fn planar(min: f64, max: f64, phi_min: f64, phi_max: f64) -> Result<Self> {
        let p = Bound::Free {
            lower: min,
            upper: max,
        };
        Self::new([
            p,
            p,
            p,
            Bound::Free {
                lower: phi_min,
                upper: phi_max,
            },
            Bound::Fixed(0.0),
            Bound::Fixed(0.0),
        ])
    }

    /// The six bounds.
    #[must_use]
    pub fn bounds(&self) -> &[Bound; 6] {
        &self.bounds
    }

    /// Indices (into [`VARIABLE_NAMES`]) of the free variables, in decision-vector order.
    #[must_use]
    pub fn free(&self) -> &[usize] {
        &self.free[..self.n_free]
    }

    /// The decision variables for `pkm-moo`.
    #[must_use]
    pub fn decision_variables(&self) -> Vec<Variable> {
        self.free()
            .iter()
            .filter_map(|&k| match self.bounds[k] {
                Bound::Free { lower, upper } => Some(Variable::real(lower, upper)),
                Bound::Fixed(_) => None,
            })
            .collect()
    }

    /// The six values `(x, y, z, phi, theta, psi)` for the decision vector `free_values`.
    ///
    /// # Errors
    /// [`PathPlaceError::DimensionMismatch`] for a vector of the wrong length.
    pub fn full(&self, free_values: &[f64]) -> Result<[f64; 6]> {
        if free_values.len() != self.n_free {
            return Err(PathPlaceError::DimensionMismatch {
                what: "free placement variables",
                expected: self.n_free,
                found: free_values.len(),
            });
        }
        let mut full = self.bounds.map(|b| match b {
            Bound::Fixed(v) => v,
            Bound::Free { lower, upper } => 0.5 * (lower + upper),
        });
        for (&k, &v) in self.free().iter().zip(free_values) {
            full[k] = v;
        }
        Ok(full)
    }

    /// The path frame of the decision vector `free_values`, eq. (4.3).
    ///
    /// # Errors
    /// As [`full`](Self::full), and [`PathPlaceError::Kinematics`] for a non-finite value.
    pub fn placement(&self, free_values: &[f64]) -> Result<PathPlacement> {
        Ok(placement_of(&self.full(free_values)?)?)
    }
}

/// The path frame of the six values `(x, y, z, phi, theta, psi)` (m, rad), eq. (4.3).
///
/// # Errors
/// [`pkm_kinematics::KinematicsError::NonFinite`] for a non-finite value.
pub fn placement_of(v: &[f64; 6]) -> pkm_kinematics::Result<PathPlacement> {
    PathPlacement::new(
        Vector3::new(v[0], v[1], v[2]),
        EulerAngles {
            phi: v[3],
            theta: v[4],
            psi: v[5],
        },
    )
}
