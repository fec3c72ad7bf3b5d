#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod collision;
pub mod described;
pub mod error;
pub mod export;
pub mod prr3;
pub mod synthesis;

pub use collision::{CollisionSettings, SliderShape};
pub use error::{DesignError, Result};
/// The direction of an objective (defined in `pkm-moo`, re-exported for the studies here).
pub use pkm_moo::Sense;
pub use prr3::{
    HomePosture, Infeasibility, MIN_INVERSE_CONDITION_DOMAIN, PoseFailure, Prr3Bounds,
    Prr3Evaluation, Prr3Models, Prr3Objective, Prr3Study, Prr3StudyParams, WorkingModeChoice,
};
pub use synthesis::{
    Assessment, DesignFamily, DesignRecord, ObjectiveSpec, Synthesis, SynthesisResult,
};
