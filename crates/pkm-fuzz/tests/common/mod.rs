//! Strategies shared by several fuzz test files, for types of crates that the library part of
//! pkm-fuzz does not depend on.

use pkm_fuzz::strategies::float;
use pkm_moo::LocalOptions;
use proptest::prelude::*;

/// [`LocalOptions`] with fewer than `evaluations` evaluations and `outer` outer iterations, and
/// adversarial tolerances and initial step.
pub fn local_options(evaluations: usize, outer: usize) -> impl Strategy<Value = LocalOptions> {
    (0..evaluations, float(), float(), float(), 0..outer).prop_map(
        |(max_evaluations, feasibility_tol, tol, initial_step, outer_iterations)| LocalOptions {
            max_evaluations,
            feasibility_tol,
            tol,
            initial_step,
            outer_iterations,
        },
    )
}
