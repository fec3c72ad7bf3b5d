//! Natural frequencies (sec. 2.2.7, eq. 2.9-2.11): the generalized eigenproblem
//! `(K - omega^2 M) phi = 0`.

use nalgebra::{DMatrix, DVector, Dim, Matrix, Storage, SymmetricEigen};
use pkm_kinematics::ParameterError;

use crate::error::{Result, StiffnessError, ensure_finite, ensure_finite_result};
use crate::vjm::smallest_relative_eigenvalue;

/// Relative tolerance on the symmetry of `K` and `M`, and under which a negative eigenvalue
/// of `K` is taken as a rigid-body mode (`omega = 0`).
const TOLERANCE: f64 = 1e-9;

/// The natural modes of a stiffness/mass pair.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NaturalModes {
    /// Natural angular frequencies `omega` (rad/s), in increasing order (2.9); zero for a
    /// rigid-body mode.
    pub angular_frequencies: DVector<f64>,
    /// Mode shapes, one column per frequency, normalized so that `phi^T M phi = 1`.
    pub shapes: DMatrix<f64>,
}

impl NaturalModes {
    /// The first natural frequency `f_n1 = omega_1 / (2 pi)` (Hz), eq. (2.10)-(2.11).
    #[must_use]
    pub fn first_frequency(&self) -> f64 {
        self.angular_frequencies
            .get(0)
            .map_or(0.0, |w| w / (2.0 * std::f64::consts::PI))
    }
}

/// Checks that `m` is a finite, symmetric `size x size` matrix and returns its symmetric part.
fn symmetric<R: Dim, C: Dim, S: Storage<f64, R, C>>(
    what: &'static str,
    m: &Matrix<f64, R, C, S>,
    size: usize,
) -> Result<DMatrix<f64>> {
    if m.nrows() != size || m.ncols() != size {
        return Err(StiffnessError::DimensionMismatch {
            what,
            expected: size,
            found: if m.nrows() == size {
                m.ncols()
            } else {
                m.nrows()
            },
        });
    }
    let values: Vec<f64> = m.iter().copied().collect();
    ensure_finite(what, &values)?;
    let scale = m.amax();
    for i in 0..size {
        for j in 0..i {
            if (m[(i, j)] - m[(j, i)]).abs() > TOLERANCE * scale {
                return Err(StiffnessError::Parameter(ParameterError {
                    name: what,
                    value: m[(i, j)] - m[(j, i)],
                    reason: "must be symmetric",
                }));
            }
        }
    }
    Ok(DMatrix::from_fn(size, size, |i, j| {
        0.5 * (m[(i, j)] + m[(j, i)])
    }))
}

/// Solves (2.9) `|K - omega^2 M| = 0` for a symmetric positive semi-definite stiffness `K`
/// and a symmetric positive definite mass matrix `M` of the same size (any consistent units,
/// e.g. N/m and kg, or the 6x6 Cartesian `K` and the platform's spatial inertia, both
/// ordered angular first as in [`crate::six_vector`]).
///
/// Method: `M = L L^T` (Cholesky), then the symmetric eigenproblem of `L^-1 K L^-T`
/// (nalgebra's symmetric QR algorithm), mode shapes `phi = L^-T y`.
///
/// # Errors
/// * [`StiffnessError::DimensionMismatch`] for non-square or mismatched matrices;
/// * [`StiffnessError::NonFinite`]; [`StiffnessError::Parameter`] for asymmetric input;
/// * [`StiffnessError::NotPositiveDefinite`] if `M` is not positive definite or `K` has a
///   clearly negative eigenvalue.
///
/// # Example
/// A mass `m` on a spring `k`: `omega = sqrt(k/m)`.
/// ```
/// use nalgebra::Matrix1;
/// let modes = pkm_stiffness::natural_frequencies(&Matrix1::new(400.0), &Matrix1::new(4.0))?;
/// assert!((modes.angular_frequencies[0] - 10.0).abs() < 1e-12);
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
pub fn natural_frequencies<R1, C1, S1, R2, C2, S2>(
    k: &Matrix<f64, R1, C1, S1>,
    m: &Matrix<f64, R2, C2, S2>,
) -> Result<NaturalModes>
where
    R1: Dim,
    C1: Dim,
    S1: Storage<f64, R1, C1>,
    R2: Dim,
    C2: Dim,
    S2: Storage<f64, R2, C2>,
{
    let n = k.nrows();
    let k_s = symmetric("stiffness matrix", k, n)?;
    let m_s = symmetric("mass matrix", m, n)?;
    let not_positive_definite = || StiffnessError::NotPositiveDefinite {
        what: "mass matrix",
        smallest: smallest_relative_eigenvalue(&m_s),
    };
    let l = m_s
        .clone()
        .cholesky()
        .ok_or_else(not_positive_definite)?
        .unpack();
    // A = L^-1 K L^-T, computed as L^-1 (L^-1 K)^T since K is symmetric
    let a = l
        .solve_lower_triangular(&k_s)
        .and_then(|x| l.solve_lower_triangular(&x.transpose()))
        .ok_or_else(not_positive_definite)?;
    let a = DMatrix::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let eigen =
        SymmetricEigen::try_new(a, f64::EPSILON, 0).ok_or(StiffnessError::NotPositiveDefinite {
            what: "reduced stiffness L^-1 K L^-T (eigensolver did not converge)",
            smallest: f64::NAN,
        })?;
    // eigenpairs in increasing order of the eigenvalue
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let largest = eigen.eigenvalues.amax();
    let mut omegas = DVector::zeros(n);
    for (slot, &i) in order.iter().enumerate() {
        let lambda = eigen.eigenvalues[i];
        if lambda < -TOLERANCE * largest {
            return Err(StiffnessError::NotPositiveDefinite {
                what: "stiffness matrix (negative eigenvalue of the eigenproblem)",
                smallest: lambda / largest,
            });
        }
        omegas[slot] = lambda.max(0.0).sqrt();
    }
    let y = DMatrix::from_fn(n, n, |r, c| eigen.eigenvectors[(r, order[c])]);
    // phi = L^-T y
    let shapes = l
        .transpose()
        .solve_upper_triangular(&y)
        .ok_or_else(not_positive_definite)?;
    // stiffness and mass of extreme scales can overflow the eigenproblem
    ensure_finite_result("natural frequencies", omegas.as_slice())?;
    ensure_finite_result("mode shapes", shapes.as_slice())?;
    Ok(NaturalModes {
        angular_frequencies: omegas,
        shapes,
    })
}
