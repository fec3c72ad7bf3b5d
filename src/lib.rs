#![doc = include_str!("../README.md")]
//!
//! # What is mature
//!
//! "Mature" here means: the model is complete for the thesis' studies, checked against an
//! independent computation (finite differences, energy balance, a second method, analytic
//! fronts), compared with the thesis' tables where the thesis gives numbers, and every
//! difference is explained in `docs/validation.md`. The performance targets of the issues are
//! tracked in `docs/performance.md`; the ones not met are listed below as open.
//!
//! * [`kinematics`]: **mature.** The [`Mechanism`](kinematics::Mechanism) trait and its
//!   finite-difference checks ([`kinematics::validation`]), conditioning indices, the regular
//!   workspace search, the 3-PRR (eqs. 2.13-2.31, with the errors of (2.15) and (2.30)
//!   documented), the Orthoglide 3-axis (Tables 3.1, 3.10, 4.1-4.3 reproduced, with one new
//!   erratum in Table 3.1), the 2-dof
//!   spherical wrist (Tables 3.3-3.5, 3.8; Annex A re-derived where damaged), their
//!   composition into the Orthoglide 5-axis, and the test trajectories. The 3-PRR hot path
//!   (IK, normalized Jacobian, 1/kappa) meets its target (< 0.5 us per pose).
//! * [`stiffness`]: **mature.** VJM and MSA agree to round-off on the same beam model; the
//!   3-PRR stiffness meets its target (< 2 us per pose; 0.47 us measured). The Orthoglide
//!   3-axis model (closed-form VJM, 0.7-0.9 us per pose, equal to an MSA of the whole
//!   machine) has ASSUMED sections and actuator stiffness. The thesis prints no stiffness
//!   value, so there is no table to compare with; which reading of the g6 threshold (erratum 11) the
//!   Table 2.4 designs satisfy is open.
//! * [`dynamics`]: **mature.** Virtual work = Lagrangian, power balance to 1e-9, wrist
//!   Newton-Euler = virtual work to 1e-8, the 3-PRR masses of Table 2.4 within the rounding of
//!   the printed radii; the Orthoglide inverse dynamics plus total and per-leg shaking forces at
//!   one sample meets its target (< 2 us; 0.58 us measured idle, one fused pass).
//!   The dynamics of any description with bodies (`ChainDynamics`) is **experimental**: it
//!   equals the 3-PRR and Orthoglide hand models to 1e-9 and passes the contract checks of
//!   `dynamics::validation`, but takes about 40 times the fused Orthoglide model per sample
//!   (numerical passive joints).
//! * [`motors`]: **mature.** Table 3.12 within 0.1 %, the catalogue of Tables 3.7 and 3.13,
//!   sizing checks, the electric energy model. The chapter-3 selection reaches the thesis'
//!   choice (M3 with `eta = 4/3`) with eq. (3.22) as printed; eq. (3.22) lacks a factor
//!   `eta^2`; with the energy-consistent form the same motor ranks first but is 1 % short of
//!   power (`docs/validation/motor_selection.md`).
//! * [`moo`]: **mature in quality** (ZDT1 and DTLZ2 at pymoo's budgets meet the HV and IGD
//!   bounds; runs are deterministic for a seed on any number of threads; checkpoints resume
//!   exactly); exact hypervolume in any dimension (4-D sweep, WFG beyond) and fast
//!   non-dominated sorting meet their time targets; ZDT1 NSGA-II on one core takes 21 ms,
//!   38.6 times less than pymoo 0.6.2 on the same machine (target 45 ms, 20x).
//! * [`design`]: **mature.** The 3-PRR study of problem (2.55) runs at the thesis' budget in
//!   25 s on 2 cores; its front dominates the Table 2.4 designs under our model (hypervolume
//!   3315 against 2094 kg m), and every Pareto design stays feasible on a grid twice as fine;
//!   one evaluation of a large design takes 10 ms. Our `R_w` of the Table 2.4 designs is within
//!   4 % of the thesis' for II and III but 80 % above it for design I (the thesis' home posture
//!   is unknown: `docs/validation/design.md`).
//! * [`pathplace`]: **working, illustrative energies.** The chapter-4 placement problems run
//!   and meet their search, 4-objective and map time targets; the shaking-force cells of Table
//!   4.6 are reproduced to 0.4 %. The motors' electric constants are not in the thesis
//!   (assumed), so energies compare with Tables 4.4 and 4.6 by ranking and ratio only.
//!   One evaluation takes 1.5 times the bare inverse dynamics (0.13 ms on the session-3
//!   machine, target 0.3 ms). Beyond the thesis: manipulability and stiffness along the
//!   path as objectives (the Orthoglide stiffness model of [`stiffness`] has ASSUMED
//!   sections), and 5-axis placement on the Orthoglide 5-axis with its wrist
//!   (`FiveAxisProblem`, assumed motor constants; `docs/validation/pathplace.md`).
//! * the thesis' studies, tables and reports (crate `pkm-thesis`) and the `pkm` command
//!   (crate `pkm-cli`) are not part of the facade: they assemble the crates above into the
//!   reports of `pkm reproduce`.
//!
//! The [`prelude`] gathers the traits and types most programs use.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod prelude;

pub use pkm_design as design;
pub use pkm_dynamics as dynamics;
pub use pkm_kinematics as kinematics;
pub use pkm_moo as moo;
pub use pkm_motors as motors;
pub use pkm_pathplace as pathplace;
pub use pkm_stiffness as stiffness;

/// The guide's pages that hold Rust code, compiled and run as doctests so that their examples
/// stay correct (the tutorial's blocks are quotes of `examples/tutorial_3rpr.rs`, checked by
/// `tests/tutorial.rs`).
#[cfg(doctest)]
mod guide {
    #[doc = include_str!("../docs/guide/getting-started.md")]
    struct GettingStarted;

    #[doc = include_str!("../docs/guide/concepts.md")]
    struct Concepts;
}
