//! Tests of the 3-PRR synthesis study (thesis sec. 2.5).

use pkm_design::{
    CollisionSettings, DesignFamily, HomePosture, Infeasibility, Prr3Objective, Prr3Study,
    Prr3StudyParams, Synthesis, WorkingModeChoice,
};
use pkm_kinematics::Mechanism;
use pkm_kinematics::na::Vector3;
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Design I of Table 2.4.
const DESIGN_I: [f64; 5] = [1.412, 0.319, 0.620, 0.026, 0.023];

/// A coarse study for fast tests.
fn coarse() -> Prr3StudyParams {
    Prr3StudyParams {
        relative_step: 1.0 / 25.0,
        orientation_samples: 3,
        ..Default::default()
    }
}

fn study(params: Prr3StudyParams) -> Prr3Study {
    Prr3Study::new(params).unwrap()
}

#[test]
fn moving_mass_brackets_table_2_4_designs_ii_and_iii() {
    // Table 2.4 prints r_j, r_p to the millimetre: the thesis mass must lie between the masses
    // of the radii rounded down and up by half a millimetre. Design I fixed m_s, so it is not
    // an independent check; designs II and III are.
    let s = study(Prr3StudyParams::default());
    for (design, m_thesis) in [
        ([3.066, 1.283, 1.896, 0.036, 0.056], 484.8),
        ([3.872, 1.947, 1.977, 0.039, 0.096], 1545.6),
    ] {
        let mass = |delta: f64| {
            let mut x = design;
            x[3] += delta;
            x[4] += delta;
            s.evaluate(&x).moving_mass.unwrap()
        };
        let (lo, hi) = (mass(-0.0005), mass(0.0005));
        assert!(
            lo <= m_thesis && m_thesis <= hi,
            "{lo} <= {m_thesis} <= {hi}"
        );
    }
    let m1 = s.evaluate(&DESIGN_I).moving_mass.unwrap();
    assert!((m1 - 44.5).abs() < 0.05, "{m1}");
}

#[test]
fn infeasible_designs_have_reasons_and_finite_values() {
    let s = study(coarse());
    let e = s.evaluate(&[5.0, 0.3, 0.6, 0.02, 0.02]);
    assert!(matches!(
        e.infeasibility,
        Some(Infeasibility::OutOfBounds { variable: "R", .. })
    ));
    let e = s.evaluate(&[1.0, 0.3, 0.6]);
    assert!(matches!(
        e.infeasibility,
        Some(Infeasibility::Malformed { .. })
    ));
    let e = s.evaluate(&[f64::NAN, 0.3, 0.6, 0.02, 0.02]);
    assert!(matches!(
        e.infeasibility,
        Some(Infeasibility::OutOfBounds { .. })
    ));
    // g1 (2.49): L_b + r = 0.4 < R/2 = 1.5
    let e = s.evaluate(&[3.0, 0.2, 0.2, 0.02, 0.02]);
    assert!(
        matches!(e.infeasibility, Some(Infeasibility::Assembly { margin }) if (margin + 1.1).abs() < 1e-12)
    );
    assert!(e.constraints[0] > 0.0 && e.constraints.iter().all(|g| g.is_finite()));
    // zero bar radius: no stiffness model, infeasible with the model's reason
    let e = s.evaluate(&[1.0, 0.3, 0.6, 0.0, 0.02]);
    assert!(
        matches!(e.infeasibility, Some(Infeasibility::Model { .. })),
        "{:?}",
        e.infeasibility
    );
    // the optimizer sees finite values or a failure with the reason, never NaN
    let p = Synthesis::new(s);
    for x in [
        vec![3.0, 0.2, 0.2, 0.02, 0.02],
        vec![1.0, 0.3, 0.6, 0.0, 0.02],
    ] {
        let ind = pkm_moo::evaluate_one(&p, x);
        assert!(!ind.is_feasible());
        assert!(ind.f.iter().chain(&ind.g).all(|v| !v.is_nan()));
        assert!(p.record(&ind).infeasibility.is_some());
    }
    let out = pkm_moo::evaluate_one(&p, vec![5.0, 0.3, 0.6, 0.02, 0.02]);
    assert!(
        out.failure
            .as_deref()
            .is_some_and(|r| r.contains("outside"))
    );
}

#[test]
fn feasibility_matches_the_constraint_signs() {
    let s = study(coarse());
    let family = Synthesis::new(study(coarse()));
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let vars = s.variables();
    for _ in 0..40 {
        let x: Vec<f64> = vars
            .iter()
            .map(|v| v.lower + (v.upper - v.lower) * rng.random::<f64>())
            .collect();
        let e = s.evaluate(&x);
        let all_ok = e.constraints.iter().all(|&g| g <= 0.0);
        assert_eq!(
            e.is_feasible(),
            all_ok && !e.constraints.is_empty(),
            "{x:?}: {e:?}"
        );
        assert_eq!(e.workspace_radius.is_some(), e.is_feasible());
        assert_eq!(family.assess(&x).feasible, e.is_feasible());
    }
}

/// Brute force: the distance from the centre to the nearest failing pose of a dense grid
/// (half the step, twice the orientation samples: the grid the reported `R_w` is made robust
/// on) over a box around the found workspace.
fn nearest_failure(s: &Prr3Study, x: &[f64], radius: f64) -> f64 {
    let models = s.models_of(x).unwrap();
    let home = Vector3::from(s.evaluate(x).home.unwrap());
    let search = s.search(&models, &home, 2);
    let h = search.step;
    let extent = radius + 6.0 * h;
    let n = (extent / h).ceil() as i64;
    let phis = pkm_kinematics::workspace::range_samples(
        -search.orientations[0].half_range,
        search.orientations[0].half_range,
        search.orientations[0].samples,
    );
    let mut best = f64::INFINITY;
    for i in -n..=n {
        for j in -n..=n {
            let (dx, dy) = (i as f64 * h, j as f64 * h);
            let d = dx.hypot(dy);
            if d >= best {
                continue;
            }
            if phis.iter().any(|&phi| {
                s.check_pose(&models, &(home + Vector3::new(dx, dy, phi)))
                    .is_err()
            }) {
                best = d;
            }
        }
    }
    best
}

#[test]
fn regular_workspace_agrees_with_brute_force_within_one_step() {
    let s = study(coarse());
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut checked = 0;
    while checked < 4 {
        // designs around the thesis' front, so that most are feasible
        let scale = 0.5 + 3.0 * rng.random::<f64>();
        let x = [
            scale,
            scale * (0.2 + 0.3 * rng.random::<f64>()),
            scale * (0.4 + 0.3 * rng.random::<f64>()),
            0.02 + 0.03 * rng.random::<f64>(),
            0.02 + 0.08 * rng.random::<f64>(),
        ];
        let e = s.evaluate(&x);
        let Some(radius) = e.workspace_radius else {
            continue;
        };
        let step = s.params().relative_step * x[0];
        let d = nearest_failure(&s, &x, radius);
        assert!(
            (radius - d).abs() <= step + 1e-9,
            "{x:?}: R_w = {radius}, nearest failure {d}, step {step}"
        );
        checked += 1;
    }
}

#[test]
fn collision_constraint_never_enlarges_the_workspace() {
    let plain = study(coarse());
    let with = study(Prr3StudyParams {
        collisions: Some(CollisionSettings {
            clearance: 0.01,
            slider: None,
        }),
        ..coarse()
    });
    assert_eq!(with.constraint_names().len(), 7);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut reduced = 0;
    for _ in 0..30 {
        let x = [
            0.3 + 1.5 * rng.random::<f64>(),
            0.05 + 0.5 * rng.random::<f64>(),
            0.2 + 1.0 * rng.random::<f64>(),
            0.01 + 0.09 * rng.random::<f64>(),
            0.01 + 0.09 * rng.random::<f64>(),
        ];
        let (a, b) = (
            plain.evaluate(&x).workspace_radius,
            with.evaluate(&x).workspace_radius,
        );
        match (a, b) {
            (Some(a), Some(b)) => {
                assert!(b <= a + 1e-12);
                reduced += usize::from(b < a);
            }
            (None, Some(_)) => panic!("collisions made {x:?} feasible"),
            (Some(_), None) => reduced += 1,
            (None, None) => {}
        }
    }
    // thick links on small platforms do interfere somewhere in this sample
    assert!(reduced > 0);
}

#[test]
fn working_mode_as_a_design_variable() {
    let s = study(Prr3StudyParams {
        working_mode: WorkingModeChoice::DesignVariable,
        ..coarse()
    });
    assert_eq!(s.variables().len(), 6);
    let mut x = DESIGN_I.to_vec();
    x.push(3.0);
    assert_eq!(s.evaluate(&x).working_mode, 3);
    x[5] = 2.5;
    assert!(matches!(
        s.evaluate(&x).infeasibility,
        Some(Infeasibility::OutOfBounds { .. })
    ));
}

#[test]
fn run_is_deterministic_whatever_the_thread_count() {
    let problem = Synthesis::new(study(coarse()));
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| problem.run_nsga2(10, 3, 42).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.population, b.population);
    assert_eq!(a.front, b.front);
}

#[test]
fn pareto_designs_stay_feasible_on_a_grid_twice_as_fine() {
    let s = study(coarse());
    let problem = Synthesis::new(study(coarse()));
    let result = problem.run_nsga2(20, 10, 5).unwrap();
    assert!(!result.front.is_empty());
    let kept = result.front.iter().filter(|d| s.verify(&d.x, 2)).count();
    let fraction = kept as f64 / result.front.len() as f64;
    assert!(
        fraction >= 0.95,
        "{kept} of {} stay feasible",
        result.front.len()
    );
}

#[test]
fn max_regular_workspace_home_beats_every_grid_orientation() {
    // the race's winner against plain searches at each orientation of its grid
    let s = study(coarse());
    let step = 5f64.to_radians();
    for x in [
        [1.412, 0.319, 0.620, 0.026, 0.023],
        [3.066, 1.283, 1.896, 0.036, 0.056],
        [1.0, 0.3, 0.6, 0.03, 0.05],
    ] {
        let e = s.evaluate(&x);
        let (Some(rw), Some(home)) = (e.workspace_radius, e.home) else {
            panic!("{x:?} has no workspace: {e:?}");
        };
        let fixed = |phi: f64| {
            study(Prr3StudyParams {
                home: HomePosture::Fixed {
                    x: 0.0,
                    y: 0.0,
                    phi,
                },
                ..coarse()
            })
            .evaluate(&x)
            .workspace_radius
        };
        // the reported radius is the plain search's at the chosen posture
        assert_eq!(fixed(home[2]), Some(rw), "{x:?}");
        let h = s.params().relative_step * x[0];
        let mut best_grid = 0.0f64;
        for k in 0..72 {
            let phi = -std::f64::consts::PI + f64::from(k) * step;
            if let Some(r) = fixed(phi) {
                best_grid = best_grid.max(r);
            }
        }
        // the robust shrink of the winner may cost it at most one step against a loser
        assert!(
            rw + h + 1e-12 >= best_grid,
            "{x:?}: R_w {rw} < grid best {best_grid}"
        );
        assert!(rw > 0.0, "{x:?}");
    }
}

#[test]
fn public_types_are_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<Prr3Study>();
    check::<Synthesis<Prr3Study>>();
    check::<pkm_design::Prr3Evaluation>();
    check::<pkm_design::DesignError>();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(48)))]

    /// The short-circuit predicate of the workspace search and the constraint values agree.
    #[test]
    fn check_pose_agrees_with_pose_constraints(
        big_r in 0.3f64..3.0, r in 0.05f64..1.0, l_b in 0.2f64..2.0, r_j in 0.005f64..0.1, r_p in 0.005f64..0.1,
        px in -0.5f64..0.5, py in -0.5f64..0.5, phi in -3.0f64..3.0, collide in any::<bool>(),
    ) {
        let collisions = collide.then_some(CollisionSettings { clearance: 0.005, slider: Some(pkm_design::SliderShape { half_length: 0.05, radius: 0.03 }) });
        let s = study(Prr3StudyParams { collisions, ..coarse() });
        let x = [big_r, r, l_b, r_j, r_p];
        let models = s.models_of(&x).unwrap();
        let pose = Vector3::new(px * big_r, py * big_r, phi);
        let ok = s.check_pose(&models, &pose).is_ok();
        let g = s.pose_constraints(&models, &pose);
        prop_assert!(g.iter().all(|v| v.is_finite()));
        prop_assert_eq!(ok, g.iter().all(|&v| v <= 0.0));
    }
}

/// Poses of the regular workspace of design II of Table 2.4 (default home posture, coarse).
fn design_ii_poses() -> (Prr3Study, pkm_design::Prr3Models, Vec<Vector3<f64>>) {
    let s = study(coarse());
    let x = [3.066, 1.283, 1.896, 0.036, 0.056];
    let e = s.evaluate(&x);
    let models = s.models_of(&x).unwrap();
    let home = Vector3::from(e.home.unwrap());
    let poses = s
        .search(&models, &home, 1)
        .poses_within(e.workspace_radius.unwrap());
    let picked = poses.iter().step_by(poses.len() / 7 + 1).copied().collect();
    (s, models, picked)
}

#[test]
fn peak_actuator_force_matches_finite_difference_virtual_work() {
    let (_, models, poses) = design_ii_poses();
    let robot = models.robot();
    let mode = models.mode;
    let [f, t] = pkm_design::prr3::THESIS_WRENCH;
    for x in poses {
        let q = robot.inverse_kinematics(&x, mode).unwrap();
        let peak = pkm_design::prr3::peak_actuator_force(robot, &x, &q).unwrap();
        // dq/dx by central differences of the inverse kinematics, then dx/dq = its inverse:
        // virtual work tau . dq = w . dx gives tau = (dx/dq)^T w
        let h = 1e-6;
        let mut dq_dx = pkm_kinematics::na::Matrix3::zeros();
        for c in 0..3 {
            let mut e = Vector3::zeros();
            e[c] = h;
            let dq = robot.inverse_kinematics(&(x + e), mode).unwrap()
                - robot.inverse_kinematics(&(x - e), mode).unwrap();
            dq_dx.set_column(c, &(dq / (2.0 * h)));
        }
        let dx_dq = dq_dx.try_inverse().unwrap();
        // brute force over the wrench set: force direction on a 0.25 deg grid, both moment signs
        let mut brute: f64 = 0.0;
        for k in 0..1440 {
            let a = f64::from(k) * 0.25f64.to_radians();
            for sign in [-1.0, 1.0] {
                let w = Vector3::new(f * a.cos(), f * a.sin(), sign * t);
                brute = brute.max((dx_dq.transpose() * w).amax());
            }
        }
        assert!(
            (peak - brute).abs() <= 1e-4 * peak,
            "{x:?}: closed form {peak} N, brute force {brute} N"
        );
    }
}

#[test]
fn first_frequency_agrees_with_an_independent_eigen_computation() {
    use pkm_dynamics::InverseDynamics;
    let (s, models, poses) = design_ii_poses();
    let d = [3.066, 1.283, 1.896, 0.036, 0.056];
    let dynamics = pkm_dynamics::Prr3Dynamics::new(
        *models.robot(),
        pkm_dynamics::Prr3Masses::new(d[3], d[4], 7850.0, s.params().slider_mass).unwrap(),
    )
    .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for x in poses {
        let q = models.robot().inverse_kinematics(&x, models.mode).unwrap();
        let f1 = s.first_frequency(&models, &d, &x, &q).unwrap();
        let lambda = (2.0 * std::f64::consts::PI * f1).powi(2);
        let k6 = models.stiffness.stiffness(&x, &q).unwrap();
        let idx = pkm_stiffness::Prr3Stiffness::IN_PLANE;
        let k = pkm_kinematics::na::Matrix3::from_fn(|r, c| k6[(idx[r], idx[c])]);
        let zero = Vector3::zeros();
        let state = pkm_dynamics::MotionState::new(x, zero, zero, q, zero, zero).unwrap();
        let m = dynamics.operational_mass_matrix(&state).unwrap();
        // lambda is a root of det(K - lambda M) ...
        let scale = k.determinant().abs();
        assert!(
            (k - m * lambda).determinant().abs() <= 1e-6 * scale,
            "{x:?}: det(K - lambda M) = {}",
            (k - m * lambda).determinant()
        );
        // ... and the smallest one: every Rayleigh quotient is at least lambda
        for _ in 0..200 {
            let v = Vector3::new(
                rng.random::<f64>() - 0.5,
                rng.random::<f64>() - 0.5,
                rng.random::<f64>() - 0.5,
            );
            let quotient = (v.transpose() * k * v)[0] / (v.transpose() * m * v)[0];
            assert!(quotient >= lambda * (1.0 - 1e-9), "{quotient} < {lambda}");
        }
    }
    // the objective is the lowest frequency over the workspace
    let with = study(Prr3StudyParams {
        objectives: vec![
            Prr3Objective::MovingMass,
            Prr3Objective::FirstNaturalFrequency,
            Prr3Objective::PeakActuatorForce,
        ],
        ..coarse()
    });
    let e = with.evaluate(&d);
    let home = Vector3::from(e.home.unwrap());
    let q = models
        .robot()
        .inverse_kinematics(&home, models.mode)
        .unwrap();
    let at_home = with.first_frequency(&models, &d, &home, &q).unwrap();
    let lowest = e.first_frequency.unwrap();
    assert!(lowest > 0.0 && lowest <= at_home, "{lowest} vs {at_home}");
    let peak = e.peak_actuator_force.unwrap();
    let at_home_force = pkm_design::prr3::peak_actuator_force(models.robot(), &home, &q).unwrap();
    assert!(peak >= at_home_force && peak.is_finite());
    let assessed = with.assess(&d);
    assert_eq!(
        assessed.objectives,
        vec![e.moving_mass.unwrap(), lowest, peak]
    );
}
