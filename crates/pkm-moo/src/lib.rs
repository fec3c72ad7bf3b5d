#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod algorithm;
mod association;
pub mod decision;
pub mod error;
pub mod indicators;
pub mod limits;
pub mod local;
mod mating;
pub mod moead;
pub mod nsga;
pub mod operators;
pub mod problem;
pub mod problems;
pub mod refdirs;
pub mod run;
pub mod sampling;
pub mod sense;
#[cfg(feature = "serde")]
mod serde_float;
pub mod smsemoa;
pub mod sobol;
pub mod sorting;
mod survival;
pub mod termination;

pub use algorithm::{Algorithm, Selection};
pub use error::{MooError, Result};
pub use indicators::hypervolume;
pub use limits::Limits;
pub use local::{LocalOptimizer, LocalOptions, LocalResult};
pub use moead::{Decomposition, Moead, MoeadState};
pub use nsga::{Nsga2, Nsga3};
pub use operators::{PolynomialMutation, Sbx};
pub use problem::{
    Evaluation, EvaluationError, Individual, Problem, Variable, VariableKind, evaluate_batch,
    evaluate_one,
};
pub use refdirs::das_dennis;
pub use run::{Checkpoint, OptimizationResult, Run, minimize};
pub use sampling::Sampling;
pub use sense::Sense;
pub use smsemoa::SmsEmoa;
pub use sobol::Sobol;
pub use survival::Normalization;
pub use termination::Termination;
