#![doc = include_str!("../README.md")]
//!
//! # Maturity
//!
//! * `kinematics`: the `Mechanism` trait, indices, workspace search and the 3-PRR are complete
//!   and tested against finite differences and the thesis equations.
//! * The other crates are being built; each crate's documentation says what it holds.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod thesis;

pub use pkm_design as design;
pub use pkm_dynamics as dynamics;
pub use pkm_kinematics as kinematics;
pub use pkm_moo as moo;
pub use pkm_motors as motors;
pub use pkm_pathplace as pathplace;
pub use pkm_report as report;
pub use pkm_stiffness as stiffness;
