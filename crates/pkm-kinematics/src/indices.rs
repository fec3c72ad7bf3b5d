//! Kinetostatic performance indices (thesis sec. 2.2.2-2.2.3).
//!
//! All functions take a square Jacobian. For a matrix whose entries do not share one unit,
//! normalize it first ([`Mechanism::normalized_jacobian`], eq. 2.31): the condition number
//! of a heterogeneous matrix depends on the units.

use crate::error::Result;
use crate::linalg::{Matrix, Vector, singular_values, symmetric_eigenvalues_3};
use crate::mechanism::{CoordinateKind, Mechanism};

/// Condition number in the 2-norm, `kappa = sigma_max / sigma_min` (eq. 2.3).
///
/// It is 1 at an isotropic posture and `+inf` at a singularity (or for a zero matrix).
#[must_use]
pub fn condition_number<const N: usize>(j: &Matrix<N>) -> f64 {
    let inv = inverse_condition_number(j);
    if inv > 0.0 { 1.0 / inv } else { f64::INFINITY }
}

/// Inverse condition number (conditioning index, CI) `1 / kappa = sigma_min / sigma_max`,
/// in `[0, 1]`: 1 at an isotropic posture, 0 at a singularity (sec. 2.2.3).
///
/// A zero or non-finite matrix gives 0.
#[must_use]
pub fn inverse_condition_number<const N: usize>(j: &Matrix<N>) -> f64 {
    if !j.iter().all(|v| v.is_finite()) {
        return 0.0;
    }
    let (max, min) = if N == 3 {
        // closed-form eigenvalues of J^T J: several times faster than the Jacobi SVD. The
        // two largest are accurate to a few ulps of sigma_max^2; the smallest one is not (its
        // absolute error is of that size too, i.e. an error growing like kappa on the
        // result), so sigma_min comes from |det J| = sigma_1 sigma_2 sigma_3 instead, which
        // keeps the error of order 1e-16 while sigma_2 is not small as well
        let j3 = Matrix::<3>::from_fn(|r, c| j[(r, c)]);
        let eig = symmetric_eigenvalues_3(&(j3.transpose() * j3));
        let top_two = (eig[0] * eig[1]).max(0.0).sqrt();
        let min = if top_two > 0.0 {
            j3.determinant().abs() / top_two
        } else {
            0.0
        };
        (eig[0].max(0.0).sqrt(), min)
    } else {
        let sv = singular_values(j);
        (sv[0], sv[N - 1])
    };
    if max > 0.0 {
        (min / max).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// Manipulability `mu = sqrt(det(J J^T)) = prod sigma_i` (eq. 2.1-2.2).
///
/// Not unit invariant: use a normalized Jacobian to compare mechanisms.
#[must_use]
pub fn manipulability<const N: usize>(j: &Matrix<N>) -> f64 {
    singular_values(j).iter().product()
}

/// Distances of a configuration to the two kinds of singularity, as inverse condition numbers
/// of the dimensionless `A` and `B` (each in `[0, 1]`, 0 on the singularity).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SingularityDistance {
    /// Inverse condition number of the normalized parallel Jacobian `A`.
    pub parallel: f64,
    /// Inverse condition number of the normalized serial Jacobian `B`.
    pub serial: f64,
}

/// Singularity distance of a configuration `(x, q)` of `mechanism`.
///
/// `A` and `B` are made dimensionless as eq. (2.31) does for `J`: column `j` of `A` is
/// multiplied by `s(x_j)` and column `i` of `B` by `s(q_i)`, with `s = l_ch` for a linear and
/// 1 for an angular coordinate. Then `B~^-1 A~` is exactly the normalized Jacobian of
/// [`Mechanism::normalized_jacobian`], and the two inverse condition numbers measure how
/// close the configuration is to a parallel and to a serial singularity.
///
/// # Errors
/// Those of [`Mechanism::jacobians`].
pub fn singularity_distance<M, const N: usize>(
    mechanism: &M,
    x: &Vector<N>,
    q: &Vector<N>,
) -> Result<SingularityDistance>
where
    M: Mechanism<N> + ?Sized,
{
    let jac = mechanism.jacobians(x, q)?;
    let l_ch = mechanism.characteristic_length();
    let s = |kind| match kind {
        CoordinateKind::Linear => l_ch,
        CoordinateKind::Angular => 1.0,
    };
    let ops = mechanism.operational_kinds();
    let joints = mechanism.joint_kinds();
    let a = Matrix::<N>::from_fn(|i, j| jac.a[(i, j)] * s(ops[j]));
    let b = Matrix::<N>::from_fn(|i, j| jac.b[(i, j)] * s(joints[j]));
    Ok(SingularityDistance {
        parallel: inverse_condition_number(&a),
        serial: inverse_condition_number(&b),
    })
}
