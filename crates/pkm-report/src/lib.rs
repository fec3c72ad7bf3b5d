//! Reports of pkm's studies: dependency-free SVG plots ([`svg`]: line and scatter plots,
//! scatter matrices with correlation coefficients) and study reports ([`report`]: a Markdown
//! section with its data and figure files, written all-or-nothing).
//!
//! Every plotted series is one `<g class="series">` group, so a test can parse an SVG file
//! and count its series and points.
//!
//! # Example
//! ```
//! use pkm_report::svg::{Plot, Series, Style};
//! use pkm_report::{Report, markdown_table};
//!
//! let plot = Plot {
//!     title: "Pareto front".into(),
//!     x_label: "m_t [kg]".into(),
//!     y_label: "R_w [m]".into(),
//!     series: vec![Series {
//!         name: "NSGA-II".into(),
//!         points: vec![[10.0, 0.2], [100.0, 0.9], [400.0, 1.3]],
//!         style: Style::Markers,
//!     }],
//! };
//! let mut report = Report::new();
//! report.markdown = markdown_table(&["design", "R_w [m]"], &[vec!["I", "0.110"]]);
//! report.markdown.push_str("\n![front](front.svg)\n");
//! report.add_file("front.svg", plot.to_svg(640.0, 480.0))?;
//! assert_eq!(report.files[0].contents.matches("class=\"series\"").count(), 1);
//! # Ok::<(), pkm_report::ReportError>(())
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod error;
pub mod report;
pub mod svg;

pub use error::{ReportError, Result};
pub use report::{Report, ReportFile, markdown_table, relative_difference};
