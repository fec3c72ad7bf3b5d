//! `pkm evaluate`: evaluations in batch, JSON lines in, JSON lines out, for job arrays
//! (SLURM and the like) and other engines that farm out evaluations.
//!
//! Each input line is one request `{"kind": ..., "x": [...], "id": ...}` (`id` optional, any
//! JSON value, copied to the output):
//!
//! * `"prr3_design"`: the 3-PRR design `x = [R, r, L_b, r_j, r_p]` (m) of the study (2.55)
//!   with its default parameters, assessed as the optimizers see it
//!   (`Synthesis::assess`): `objectives` `[m_t (kg), R_w (m)]`, normalized `constraints`
//!   g1-g6, `feasible`, `infeasibility`;
//! * `"orthoglide_placement"`: the placement `x = [x, y, z, phi]` (m, rad) of the 3 cm x 6 cm
//!   rectangle of sec. 4.3.2 by the Orthoglide 3-axis at the feed rate
//!   (`Placement::evaluate_free`): `ok`, `objectives` `[E_t (J), I_delta_f (N), I_f (N),
//!   tau_max (N m)]`, the 12 `constraints` of (4.20), `feasible`, or `error` when the
//!   placement cannot be evaluated.
//!
//! Each output line carries `line` (the input line number, from 1), `kind`, `id` and `x`. A
//! line that is not a valid request gives an output line with `error` naming the problem;
//! the command then exits with an error after writing every line. `--shard K/N` keeps the
//! lines whose index (from 0) is `K` modulo `N`, so that `N` jobs share one input file.

use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};

use pkm::design::{Prr3Study, Prr3StudyParams, Synthesis};
use pkm::dynamics::OrthoglideDynamics;
use pkm::pathplace::orthoglide::{FEED_RATE, orthoglide_3axis_rectangle};
use pkm::pathplace::{Placement, PlacementProblem};
use rayon::prelude::*;
use serde::Deserialize;
use serde_json::{Value, json};

use crate::Settings;
use crate::error::{CliError, Result};

/// Lines evaluated together (in parallel) before their results are written.
const CHUNK: usize = 256;

/// The arguments of `pkm evaluate`.
#[derive(Debug, clap::Args)]
pub struct EvaluateArgs {
    /// File of JSON lines to evaluate (default: standard input).
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// Only the lines of shard K of N (line index modulo N equals K), e.g.
    /// `$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`.
    #[arg(long, value_name = "K/N", value_parser = shard)]
    pub shard: Option<(usize, usize)>,
}

/// A `--shard K/N` value: `N >= 1`, `K < N`.
fn shard(text: &str) -> std::result::Result<(usize, usize), String> {
    let (k, n) = text
        .split_once('/')
        .ok_or_else(|| "expected K/N, e.g. 3/16".to_owned())?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|e| format!("K: {e}"))?,
        n.trim().parse().map_err(|e| format!("N: {e}"))?,
    );
    if n == 0 || k >= n {
        return Err(format!("needs 0 <= K < N, got {k}/{n}"));
    }
    Ok((k, n))
}

/// One request line.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    kind: Kind,
    x: Vec<f64>,
    #[serde(default)]
    id: Value,
}

/// What a request evaluates.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Kind {
    Prr3Design,
    OrthoglidePlacement,
}

/// The evaluators, built once.
struct Evaluators {
    design: Synthesis<Prr3Study>,
    placement: PlacementProblem<OrthoglideDynamics>,
}

impl Evaluators {
    /// The output line of input line `line` (from 1) with the text `text`.
    fn answer(&self, line: usize, text: &str) -> (Value, bool) {
        let request: Request = match serde_json::from_str(text) {
            Ok(r) => r,
            Err(e) => {
                return (
                    json!({ "line": line, "error": format!("line {line}: {e}") }),
                    false,
                );
            }
        };
        let mut out = match request.kind {
            Kind::Prr3Design => {
                let r = self.design.assess(&request.x);
                json!({ "kind": "prr3_design", "objectives": r.objectives,
                        "constraints": r.constraints, "feasible": r.feasible,
                        "infeasibility": r.infeasibility })
            }
            Kind::OrthoglidePlacement => match self.placement.evaluate_free(&request.x) {
                Ok(r) => json!({ "kind": "orthoglide_placement", "ok": true,
                                 "objectives": r.objectives(self.placement.regeneration()),
                                 "constraints": r.constraints, "feasible": r.is_feasible() }),
                Err(e) => json!({ "kind": "orthoglide_placement", "ok": false,
                                  "feasible": false, "error": e.to_string() }),
            },
        };
        if let Value::Object(map) = &mut out {
            map.insert("line".into(), json!(line));
            map.insert("id".into(), request.id);
            map.insert("x".into(), json!(request.x));
        }
        (out, true)
    }
}

/// Runs `pkm evaluate`: reads the requests of `args`, writes one JSON line per request on
/// standard output.
///
/// # Errors
/// [`CliError::Read`] if the input cannot be read or the output written,
/// [`CliError::Malformed`] after writing every line if some were not valid requests, and the
/// errors of building the evaluators.
pub fn run(args: &EvaluateArgs, settings: Settings) -> Result<()> {
    let evaluators = Evaluators {
        design: Synthesis::new(Prr3Study::new(Prr3StudyParams {
            limits: settings.limits,
            ..Prr3StudyParams::default()
        })?),
        placement: orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?
            .with_resource_limits(settings.limits),
    };
    let name = args
        .input
        .clone()
        .unwrap_or_else(|| PathBuf::from("(standard input)"));
    let read_error = |file: &Path| {
        let file = file.to_path_buf();
        move |source| CliError::Read { file, source }
    };
    let reader: Box<dyn BufRead> = match &args.input {
        Some(path) => Box::new(std::io::BufReader::new(
            std::fs::File::open(path).map_err(read_error(path))?,
        )),
        None => Box::new(std::io::stdin().lock()),
    };
    let (k, n) = args.shard.unwrap_or((0, 1));
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let (mut total, mut malformed) = (0usize, 0usize);
    let mut chunk: Vec<(usize, String)> = Vec::with_capacity(CHUNK);
    let mut lines = reader.lines().enumerate();
    loop {
        let next = lines.next();
        let done = next.is_none();
        if let Some((index, line)) = next {
            let line = line.map_err(read_error(&name))?;
            if index % n == k && !line.trim().is_empty() {
                chunk.push((index + 1, line));
            }
            if chunk.len() < CHUNK {
                continue;
            }
        }
        let answers: Vec<(Value, bool)> = chunk
            .par_iter()
            .map(|(line, text)| evaluators.answer(*line, text))
            .collect();
        for (value, valid) in answers {
            total += 1;
            malformed += usize::from(!valid);
            writeln!(out, "{value}").map_err(read_error(Path::new("(standard output)")))?;
        }
        chunk.clear();
        if done {
            break;
        }
    }
    out.flush()
        .map_err(read_error(Path::new("(standard output)")))?;
    if malformed > 0 {
        return Err(CliError::Malformed {
            file: name,
            count: malformed,
            total,
        });
    }
    Ok(())
}
