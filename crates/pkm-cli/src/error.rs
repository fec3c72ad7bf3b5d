//! The one error type of the `pkm` command.

use std::path::PathBuf;

/// Everything that makes a `pkm` run fail. Each message names what to fix: the file, the
/// field and the value for a bad configuration, the folder for an output problem.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// The configuration file cannot be read.
    #[error("{}: cannot read the file: {source}", file.display())]
    Read {
        /// The file.
        file: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The configuration file is larger than any study file needs (a wrong path, e.g. a
    /// device or a data file): it is not read past the limit.
    #[error("{}: larger than {limit} bytes, not a study file", file.display())]
    TooLarge {
        /// The file.
        file: PathBuf,
        /// The limit (bytes).
        limit: u64,
    },
    /// A field of a configuration file has a bad value (wrong type, out of range, unknown
    /// field, missing field).
    #[error("{}: field `{field}` = {value}: {reason}", file.display())]
    Field {
        /// The file.
        file: PathBuf,
        /// Dotted path of the field (`study.population`).
        field: String,
        /// The value as written (or `(missing)`).
        value: String,
        /// What is wrong, and what is expected.
        reason: String,
    },
    /// The file is not valid TOML.
    #[error("{}: line {line}: {message}", file.display())]
    Syntax {
        /// The file.
        file: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// The parser's message.
        message: String,
    },
    /// A command-line flag has a bad value.
    #[error("{flag} {value}: {reason}")]
    Flag {
        /// The flag (`--resolution`).
        flag: String,
        /// The value given.
        value: String,
        /// What is wrong, and what is expected.
        reason: String,
    },
    /// A mechanism description is valid but cannot be analysed as asked (e.g. its home pose
    /// is unreachable, or a working mode set does not reach it).
    #[error("{}: cannot be analysed: {reason}", file.display())]
    Analysis {
        /// The description file.
        file: PathBuf,
        /// Why.
        reason: String,
    },
    /// The thread pool of `--threads` cannot be built.
    #[error("--threads {threads}: {message}")]
    Threads {
        /// The requested number of threads.
        threads: usize,
        /// Why it failed.
        message: String,
    },
    /// A study of the thesis failed (`pkm-thesis`).
    #[error(transparent)]
    Thesis(#[from] pkm_thesis::ThesisError),
    /// A kinematic computation failed (e.g. a path that leaves the workspace).
    #[error(transparent)]
    Kinematics(#[from] pkm::kinematics::KinematicsError),
    /// A dynamic computation failed.
    #[error(transparent)]
    Dynamics(#[from] pkm::dynamics::DynamicsError),
    /// A motor computation failed (e.g. an unknown motor name or a bad catalogue file).
    #[error(transparent)]
    Motors(#[from] pkm::motors::MotorsError),
    /// The 3-PRR synthesis failed.
    #[error(transparent)]
    Design(#[from] pkm::design::DesignError),
    /// The path placement study failed. Boxed: the placement error is the largest of the
    /// sources, and every `Result` of the command would carry its size.
    #[error(transparent)]
    PathPlace(Box<pkm::pathplace::PathPlaceError>),
    /// The report could not be written (e.g. the output folder is not empty).
    #[error(transparent)]
    Report(#[from] pkm_report::ReportError),
    /// Lines of a `pkm evaluate` input are not valid requests (their output lines say why).
    #[error("{}: {count} of {total} lines are not valid requests (see their output lines)", file.display())]
    Malformed {
        /// The input.
        file: PathBuf,
        /// Lines that are not valid requests.
        count: usize,
        /// Lines read (of this shard).
        total: usize,
    },
    /// The JSON summary could not be written.
    #[error("JSON summary: {0}")]
    Json(#[from] serde_json::Error),
}

impl From<pkm::pathplace::PathPlaceError> for CliError {
    fn from(e: pkm::pathplace::PathPlaceError) -> Self {
        Self::PathPlace(Box::new(e))
    }
}

/// Result of the command's functions.
pub type Result<T, E = CliError> = std::result::Result<T, E>;
