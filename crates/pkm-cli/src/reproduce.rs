//! `pkm reproduce`: the three studies of the thesis with embedded defaults, in one report
//! (chapter 2: 3-PRR synthesis; chapter 3: motor selection; chapter 4: path placement), each
//! chapter's files in its own sub-folder.

use std::fmt::Write;
use std::time::Instant;

use clap::ValueEnum;
use pkm::design::Prr3StudyParams;
use pkm::kinematics::ResourceLimits;
use pkm_report::Report;
use pkm_thesis::motor_selection;
use pkm_thesis::path_placement::{self as place_study, StudyBudget, StudyParams};
use pkm_thesis::prr3_synthesis::{Budget as DesignBudget, prr3_report};

use crate::Settings;
use crate::error::Result;

/// How much computing `reproduce` spends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Budget {
    /// The thesis' budgets (Table 2.3: 30 x 200; Table 4.5: ~4000 evaluations; 400 samples).
    Full,
    /// Small budgets: every table and figure, in about a minute.
    Quick,
    /// Smallest budgets, for the command's own tests (seconds; the numbers mean little).
    Tiny,
}

/// The budgets of each chapter for `budget`.
struct Plan {
    design: (Prr3StudyParams, DesignBudget),
    samples: usize,
    place: StudyParams,
}

fn plan(budget: Budget, seed: u64, limits: ResourceLimits) -> Plan {
    let thesis = pkm::design::Prr3StudyParams {
        limits,
        ..Prr3StudyParams::default()
    };
    let widths = StudyParams::default().widths;
    match budget {
        Budget::Full => Plan {
            design: (thesis, DesignBudget::thesis()),
            samples: motor_selection::SAMPLES,
            place: StudyParams {
                budget: StudyBudget {
                    limits,
                    ..StudyBudget::THESIS
                },
                seed,
                widths,
            },
        },
        Budget::Quick => Plan {
            design: (
                thesis,
                DesignBudget {
                    population: 20,
                    generations: 15,
                },
            ),
            samples: 200,
            place: StudyParams {
                budget: StudyBudget {
                    limits,
                    ..StudyBudget::QUICK
                },
                seed,
                widths,
            },
        },
        Budget::Tiny => Plan {
            design: (
                Prr3StudyParams {
                    relative_step: 1.0 / 10.0,
                    orientation_samples: 3,
                    ..thesis
                },
                DesignBudget {
                    population: 8,
                    generations: 2,
                },
            ),
            samples: 40,
            place: StudyParams {
                budget: StudyBudget {
                    starts: 1,
                    evaluations_per_start: 20,
                    population: 56,
                    generations: 1,
                    map_resolution: 3,
                    limits,
                },
                seed,
                widths: widths.into_iter().take(1).collect(),
            },
        },
    }
}

/// `report` with every file moved into `dir/` and the Markdown links rewritten to match.
fn nest(report: Report, dir: &str) -> Result<Report> {
    let mut out = Report::new();
    out.markdown = report.markdown;
    for f in report.files {
        let nested = format!("{dir}/{}", f.name);
        out.markdown = out
            .markdown
            .replace(&format!("]({})", f.name), &format!("]({nested})"));
        out.add_file(nested, f.contents)?;
    }
    Ok(out)
}

/// Runs the three studies at `budget` with `settings`: the report and the JSON summary.
pub fn run(budget: Budget, settings: Settings) -> Result<(Report, serde_json::Value)> {
    let (seed, show_progress) = (settings.seed, settings.progress);
    let plan = plan(budget, seed, settings.limits);
    let mut seconds = Vec::new();

    let start = Instant::now();
    let (params, design_budget) = &plan.design;
    let outcome = crate::design::synthesis(params, *design_budget, seed, show_progress)?;
    let chapter2 = nest(prr3_report(&outcome)?, "chapter2")?;
    seconds.push(start.elapsed().as_secs_f64());

    let start = Instant::now();
    let motors = motor_selection::reproduce(plan.samples)?;
    let chapter3 = nest(motors.report()?, "chapter3")?;
    seconds.push(start.elapsed().as_secs_f64());

    let start = Instant::now();
    let placement = crate::place::placement(&plan.place, show_progress)?;
    let chapter4 = nest(place_study::report(&placement)?, "chapter4")?;
    seconds.push(start.elapsed().as_secs_f64());

    let mut report = Report::new();
    let _ = writeln!(
        report.markdown,
        "# pkm reproduce: the studies of Ur-Rehman (2009)\n\n\
         Budget `{budget:?}`, seed {seed}, {} worker threads. Each chapter puts our numbers \
         beside the thesis' tables; its data and figures are in `chapter2/`, `chapter3/` and \
         `chapter4/`.\n\n\
         | chapter | study | time [s] |\n|---|---|---|\n\
         | 2 | 3-PRR synthesis, NSGA-II {} x {} | {:.1} |\n\
         | 3 | motor selection, {} samples per trajectory | {:.1} |\n\
         | 4 | path placement, {} rectangles | {:.1} |\n",
        rayon::current_num_threads(),
        design_budget.population,
        design_budget.generations,
        seconds[0],
        plan.samples,
        seconds[1],
        plan.place.widths.len(),
        seconds[2],
    );
    report.append(chapter2)?;
    report.markdown.push('\n');
    report.append(chapter3)?;
    report.markdown.push('\n');
    report.append(chapter4)?;
    let summary = serde_json::json!({
        "budget": format!("{budget:?}").to_lowercase(),
        "seed": seed,
        "threads": rayon::current_num_threads(),
        "seconds": { "chapter2": seconds[0], "chapter3": seconds[1], "chapter4": seconds[2] },
        "chapter2": crate::design::summary(&outcome),
        "chapter3": {
            "choice_eq_3_22": motors.printed.selection.choice().map(|c| c.label.clone()),
            "payload_margin_kg": motors.margin.extra_mass,
        },
        "chapter4": crate::place::summary(&placement),
    });
    Ok((report, summary))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nesting_moves_files_and_rewrites_links() {
        let mut r = Report::new();
        r.markdown = "![a](a.svg) [b](data/b.csv) (a.svg)".into();
        r.add_file("a.svg", "<svg/>").unwrap();
        r.add_file("data/b.csv", "x").unwrap();
        let n = nest(r, "chapter2").unwrap();
        assert_eq!(
            n.markdown,
            "![a](chapter2/a.svg) [b](chapter2/data/b.csv) (a.svg)"
        );
        assert_eq!(n.files[1].name, "chapter2/data/b.csv");
    }
}
