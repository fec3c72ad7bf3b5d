//! The sparse path of the static condensation: assembly as triplets into faer's
//! `SparseColMat`, sparse Cholesky (`LL^T`, fill-reducing ordering) of `K_ff`, and
//! `K_C = K_cc - K_fc^T X` with `K_ff X = K_fc`. faer stays inside this module: no faer type
//! crosses the crate's public API.

use faer::Side;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::LltError;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, MatRef};
use nalgebra::Matrix6;

use super::CLAMPED;
use crate::error::{Result, StiffnessError};

/// Where an unknown of the structure goes in the condensation.
#[derive(Clone, Copy)]
enum Slot {
    /// The `k`-th coordinate of the condensation node (`c`).
    Kept(usize),
    /// The `k`-th condensed-out unknown (`f`).
    Condensed(usize),
}

/// `K_C = K_cc - K_fc^T K_ff^-1 K_fc` for the structure of `unknowns` unknowns whose global
/// stiffness entries `assemble` passes to its callback (`K[i][j] += v`, repeated pairs summed),
/// the condensation node's unknowns being `masters`.
///
/// Cost: assembly `O(nnz)`, the sparse Cholesky `O(sum over columns of |L_j|^2)` (for the
/// chains of beams of a mechanism, close to linear in the number of unknowns), the 6 solves
/// `O(|L|)`; memory `O(|L|)`, against `O(n^2)` memory and `O(n^3)` time for the dense path.
///
/// # Errors
/// [`StiffnessError::NotPositiveDefinite`] (with `smallest = NaN`) if `K_ff` is not positive
/// definite; [`StiffnessError::SparseSolver`] if faer cannot build or factor the matrix for a
/// non-numerical reason (allocation, index overflow).
pub(super) fn condense(
    unknowns: usize,
    masters: &[usize; 6],
    assemble: impl FnOnce(&mut dyn FnMut(usize, usize, f64)),
) -> Result<Matrix6<f64>> {
    let mut slots = vec![Slot::Condensed(0); unknowns];
    for (k, &m) in masters.iter().enumerate() {
        slots[m] = Slot::Kept(k);
    }
    let mut condensed = 0;
    for slot in &mut slots {
        if let Slot::Condensed(index) = slot {
            *index = condensed;
            condensed += 1;
        }
    }
    let mut k_cc = Matrix6::zeros();
    let mut k_fc = Mat::<f64>::zeros(condensed, 6);
    let mut triplets = Vec::new();
    assemble(&mut |i, j, v| match (slots[i], slots[j]) {
        (Slot::Kept(r), Slot::Kept(c)) => k_cc[(r, c)] += v,
        (Slot::Condensed(r), Slot::Kept(c)) => k_fc[(r, c)] += v,
        // the lower triangle of K_ff is all the factorization reads
        (Slot::Condensed(r), Slot::Condensed(c)) if r >= c => triplets.push(Triplet::new(r, c, v)),
        _ => {}
    });
    if condensed == 0 {
        return Ok(k_cc);
    }
    let k_ff = SparseColMat::<usize, f64>::try_new_from_triplets(condensed, condensed, &triplets)
        .map_err(|_| solver_failure("assembly of K_ff"))?;
    let llt = k_ff.sp_cholesky(Side::Lower).map_err(|e| match e {
        LltError::Numeric(_) => StiffnessError::NotPositiveDefinite {
            what: CLAMPED,
            smallest: f64::NAN,
        },
        LltError::Generic(_) => solver_failure("sparse Cholesky factorization of K_ff"),
    })?;
    let x = llt.solve(k_fc.as_ref());
    Ok(k_cc - transpose_product(k_fc.as_ref(), x.as_ref()))
}

/// `A^T B` for two `n x 6` matrices.
fn transpose_product(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|r, c| {
        a.col(r)
            .iter()
            .zip(b.col(c).iter())
            .map(|(u, v)| u * v)
            .sum()
    })
}

/// The error for a failure of faer that is not a property of the structure.
fn solver_failure(what: &'static str) -> StiffnessError {
    StiffnessError::SparseSolver {
        what,
        reason: "the sparse solver could not allocate or index the matrix",
    }
}
