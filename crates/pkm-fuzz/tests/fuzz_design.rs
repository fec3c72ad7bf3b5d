//! Fuzz of pkm-design: the 3-PRR study's parameters, the evaluation of adversarial design
//! vectors, the synthesis' assessment and a tiny NSGA-II run. Each call: no panic, no hang,
//! finite-or-error (an evaluation is never an error: its values are checked whole).
//!
//! The resolutions (`relative_step`, `orientation_samples`) range down to `1e-9` and up to
//! `1e9`; the studies run within a work limit of one evaluation at `relative_step = 0.05`
//! and 8 orientation samples, so that a finer one is refused by the study's budget check
//! before it runs, and an accepted one stays within the time box.

use pkm_design::{HomePosture, Prr3Objective, Prr3Study, Prr3StudyParams, Synthesis};
use pkm_fuzz::strategies::{around, float, near, positive};
use pkm_fuzz::{check, check_value, config};
use pkm_kinematics::ResourceLimits;
use proptest::prelude::*;

/// Study parameters with adversarial physical values and a bounded amount of work.
fn params() -> impl Strategy<Value = Prr3StudyParams> {
    (
        near(0.34),
        near(0.1),
        near(0.35),
        prop_oneof![4 => 1_usize..=8, 1 => 9_usize..=1_000_000_000],
        prop_oneof![4 => 0.05..0.5_f64, 1 => 1e-9..0.05_f64],
        prop::option::of((around(-0.1, 0.1), around(-0.1, 0.1), float())),
        any::<bool>(),
    )
        .prop_map(
            |(
                slider_mass,
                min_inverse_condition,
                orientation_range,
                orientation_samples,
                relative_step,
                home,
                all,
            )| {
                Prr3StudyParams {
                    slider_mass,
                    min_inverse_condition,
                    orientation_range,
                    orientation_samples,
                    relative_step,
                    home: match home {
                        Some((x, y, phi)) => HomePosture::Fixed { x, y, phi },
                        None => HomePosture::default(),
                    },
                    objectives: if all {
                        vec![
                            Prr3Objective::MovingMass,
                            Prr3Objective::WorkspaceRadius,
                            Prr3Objective::GlobalConditioning,
                            Prr3Objective::WorstStiffness,
                            Prr3Objective::PeakActuatorForce,
                        ]
                    } else {
                        vec![Prr3Objective::MovingMass, Prr3Objective::WorkspaceRadius]
                    },
                    limits: work_limit(),
                    ..Prr3StudyParams::default()
                }
            },
        )
}

/// The work of one evaluation at the coarsest resolution the tests accept
/// (`relative_step = 0.05`, 8 orientation samples, the default home search).
fn work_limit() -> ResourceLimits {
    let coarsest = Prr3StudyParams {
        relative_step: 0.05,
        orientation_samples: 8,
        ..Prr3StudyParams::default()
    };
    let (_, work) = coarsest.evaluation_estimate();
    ResourceLimits {
        max_work: work.ceil() as usize,
        ..ResourceLimits::DEFAULT
    }
}

/// A design vector `[R, r, L_b, r_j, r_p]` near design I of Table 2.4 (r_j = 0.026 m,
/// r_p = 0.023 m), with adversarial components, and sometimes too short or too long.
fn design() -> impl Strategy<Value = Vec<f64>> {
    prop_oneof![
        4 => [near(1.412), near(0.319), near(0.620), near(0.026), near(0.023)].prop_map(|x| x.to_vec()),
        1 => prop::collection::vec(positive(), 0..8),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn prr3_study(params in params(), x in design()) {
        let p = params.clone();
        check("Prr3Study::new", &params, move || Prr3Study::new(p).map(|s| s.dimension()))?;
        let Ok(study) = Prr3Study::new(params.clone()) else { return Ok(()) };
        let (s, design) = (study.clone(), x.clone());
        check_value("Prr3Study::evaluate", &(&params, &x), move || {
            // what it computed: the design vector is echoed as given, and an infeasibility
            // names the offending value as an error does
            let e = s.evaluate(&design);
            (e.moving_mass, e.workspace_radius, e.home, e.constraints, e.global_conditioning,
             e.worst_stiffness, e.first_frequency, e.peak_actuator_force, e.limited_by)
        })?;
        let (synthesis, design) = (Synthesis::new(study), x.clone());
        check_value("Synthesis::assess", &(&params, &x), move || {
            let r = synthesis.assess(&design);
            (r.objectives, r.constraints, r.feasible)
        })?;
    }

    #[test]
    fn tiny_synthesis(params in params(), pop in 1_usize..6, generations in 0_usize..3) {
        let params = Prr3StudyParams { relative_step: params.relative_step.max(0.2), ..params };
        let input = (params.clone(), pop, generations);
        check("Synthesis::run_nsga2", &input, move || {
            Synthesis::new(Prr3Study::new(params)?).run_nsga2(pop, generations, 1).map(|r| r.front)
        })?;
    }
}
