#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod analyze;
mod config;
mod design;
mod error;
mod evaluate;
mod motors;
mod place;
mod progress;
mod reproduce;
mod trajectory;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use pkm_report::Report;

use crate::error::{CliError, Result};

/// Design, analysis and optimal use of parallel kinematic machines.
#[derive(Debug, Parser)]
#[command(name = "pkm", version, about, long_about = None)]
struct Cli {
    /// Seed of every random choice (runs are reproducible for a given seed).
    #[arg(long, global = true, default_value_t = 1)]
    seed: u64,
    /// Worker threads of the parallel evaluations (default: one per core).
    #[arg(long, global = true, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Print a machine-readable JSON summary on standard output (and no progress bars).
    #[arg(long, global = true)]
    json: bool,
    /// Multiply the resource limits of every search by FACTOR (default 1: 1 GiB of memory
    /// and 1e9 model evaluations per search). A study whose estimate exceeds them is refused
    /// before it starts, with the estimate; raise them only for a size that is meant.
    #[arg(long, global = true, value_name = "FACTOR", default_value_t = 1.0,
          value_parser = limits_factor)]
    limits: f64,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run the three studies of the thesis with embedded defaults and write one report.
    Reproduce {
        /// Output folder (must not exist or be empty).
        #[arg(long, default_value = "pkm-report")]
        out: PathBuf,
        /// Small budgets (about a minute) instead of the thesis' budgets.
        #[arg(long)]
        quick: bool,
        /// Budget by name (overrides --quick); `tiny` is for tests.
        #[arg(long, hide = true, value_enum)]
        budget: Option<reproduce::Budget>,
    },
    /// 3-PRR dimensional synthesis (chapter 2) from a TOML file.
    Design(FileArgs),
    /// Orthoglide 3-axis path placement (chapter 4) from a TOML file.
    Place(FileArgs),
    /// Motor selection for the Orthoglide 5-axis arm (chapter 3) from a TOML file.
    Motors(FileArgs),
    /// Joint motion and actuator forces of an Orthoglide along a path, from a TOML file.
    Trajectory(FileArgs),
    /// Workspace, conditioning, joint ranges and assembly modes of any mechanism, from its
    /// description file (TOML, see `examples/mechanisms/`).
    Analyze(AnalyzeArgs),
    /// Evaluate 3-PRR designs and Orthoglide placements given as JSON lines (one request
    /// per line, on standard input or `--input`), one JSON line out per request: for job
    /// arrays and distributed engines (see `docs/guide/distributed.md`).
    Evaluate(evaluate::EvaluateArgs),
}

#[derive(Debug, clap::Args)]
struct AnalyzeArgs {
    #[command(flatten)]
    file: FileArgs,
    #[command(flatten)]
    settings: analyze::options::AnalyzeFlags,
}

#[derive(Debug, clap::Args)]
struct FileArgs {
    /// The study file (TOML).
    file: PathBuf,
    /// Output folder (must not exist or be empty); default `pkm-out/<file stem>`.
    #[arg(long)]
    out: Option<PathBuf>,
}

impl Command {
    /// The output folder of the command.
    fn out(&self) -> PathBuf {
        match self {
            Command::Reproduce { out, .. } => out.clone(),
            Command::Design(a)
            | Command::Place(a)
            | Command::Motors(a)
            | Command::Trajectory(a) => a.out(),
            Command::Analyze(a) => a.file.out(),
            Command::Evaluate(_) => PathBuf::new(),
        }
    }
}

impl FileArgs {
    fn out(&self) -> PathBuf {
        self.out.clone().unwrap_or_else(|| {
            let stem = self
                .file
                .file_stem()
                .map_or_else(|| "study".into(), |s| s.to_string_lossy().into_owned());
            Path::new("pkm-out").join(stem)
        })
    }
}

/// What every study takes from the command line: the seed, the resource limits of its
/// searches and whether progress bars are shown.
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// Seed of every random choice.
    pub seed: u64,
    /// Memory and work each search may spend (`--limits` times the defaults).
    pub limits: pkm::kinematics::ResourceLimits,
    /// Whether progress bars are drawn.
    pub progress: bool,
}

/// A `--limits` factor: a finite number `> 0`.
fn limits_factor(text: &str) -> std::result::Result<f64, String> {
    let factor: f64 = text.parse().map_err(|e| format!("{e}"))?;
    config::positive(factor).map_err(|reason| reason.to_owned())
}

fn execute(cli: &Cli) -> Result<()> {
    let settings = Settings {
        seed: cli.seed,
        limits: pkm::kinematics::ResourceLimits::DEFAULT.scaled(cli.limits),
        progress: !cli.json,
    };
    if let Some(threads) = cli.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(usize::from(threads))
            .build_global()
            .map_err(|e| CliError::Threads {
                threads: usize::from(threads),
                message: e.to_string(),
            })?;
    }
    // JSON lines on standard output, no report
    if let Command::Evaluate(a) = &cli.command {
        return evaluate::run(a, settings);
    }
    // the output folder is checked before the computation, which may take minutes
    let out = cli.command.out();
    for stale in Report::check_destination(&out)? {
        eprintln!(
            "pkm: removed {}, left by a run that was stopped while writing",
            stale.display()
        );
    }
    let (name, (report, summary)) = match &cli.command {
        Command::Reproduce { quick, budget, .. } => {
            let budget = budget.unwrap_or(if *quick {
                reproduce::Budget::Quick
            } else {
                reproduce::Budget::Full
            });
            ("reproduce", reproduce::run(budget, settings)?)
        }
        Command::Design(a) => ("design", design::run(&a.file, settings)?),
        Command::Place(a) => ("place", place::run(&a.file, settings)?),
        Command::Motors(a) => ("motors", motors::run(&a.file)?),
        Command::Trajectory(a) => ("trajectory", trajectory::run(&a.file)?),
        Command::Analyze(a) => ("analyze", analyze::run(&a.file.file, &a.settings)?),
        Command::Evaluate(_) => return Ok(()),
    };
    report.write_atomically(&out, "report.md")?;
    if cli.json {
        let files: Vec<&str> = report.files.iter().map(|f| f.name.as_str()).collect();
        let json = serde_json::json!({
            "command": name,
            "out": out.display().to_string(),
            "report": "report.md",
            "files": files,
            "summary": summary,
        });
        println!("{}", serde_json::to_string_pretty(&json)?);
    } else {
        println!(
            "pkm {name}: report written to {} ({} files)",
            out.join("report.md").display(),
            report.files.len() + 1
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match execute(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pkm: error: {e}");
            let mut source = std::error::Error::source(&e);
            while let Some(s) = source {
                eprintln!("  caused by: {s}");
                source = s.source();
            }
            ExitCode::FAILURE
        }
    }
}
