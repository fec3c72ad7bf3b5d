#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod beyond;
pub mod drawings;
pub mod error;
pub mod fitted_motor;
pub mod motor_selection;
pub mod path_placement;
pub mod presets;
pub mod prr3_synthesis;
pub mod trajectory;

pub use error::{Result, ThesisError};
