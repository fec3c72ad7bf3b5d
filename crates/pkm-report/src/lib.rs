#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod drawing;
pub mod error;
pub mod explorer;
pub mod report;
pub mod svg;

pub use error::{ReportError, Result};
pub use report::{Report, ReportFile, markdown_table, relative_difference};
