//! Stiffness along the path (issue 9, item 6) on the Orthoglide 3-axis with the closed-form
//! stiffness model of pkm-stiffness (ASSUMED sections): the per-path indices equal a direct
//! recomputation over the placed samples, they are reported only when asked for, and the
//! compliance objective steers the placement away from the corners of the cube.

use pkm_dynamics::CuttingForces;
use pkm_kinematics::{Mechanism, WorkingMode};
use pkm_moo::LocalOptions;
use pkm_pathplace::orthoglide::{FEED_RATE, STUDY_REGENERATION, orthoglide_3axis_rectangle};
use pkm_pathplace::{Objective, PlacementReport, Sense, place_mono, placement_of};
use pkm_stiffness::OrthoglideStiffness;

fn model() -> OrthoglideStiffness {
    OrthoglideStiffness::assumed_3axis().unwrap()
}

#[test]
fn path_indices_equal_a_direct_recomputation() {
    let plain = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let values = [0.02, -0.04, 0.01, 0.5, 0.1, -0.2];
    let without = plain.evaluate(&values).unwrap();
    assert!(without.stiffness.is_none());
    for objective in [Objective::Compliance, Objective::Deflection] {
        assert!(objective.value(&without, STUDY_REGENERATION).is_err());
    }
    let problem = plain.with_stiffness(model());
    let with = problem.evaluate(&values).unwrap();
    // the stiffness changes nothing else
    assert_eq!(with.energy, without.energy);
    assert_eq!(with.constraints, without.constraints);
    let s = with.stiffness.unwrap();

    // direct: place every sample, solve the inverse kinematics, evaluate the model, and
    // recompute the cutting force of sec. 4.3.2 (tool axis Z_p placed, feed = tip velocity)
    let placement = placement_of(&values).unwrap();
    let m = model();
    let axis = placement.vector_to_base(&nalgebra::Vector3::z());
    let (mut k_min, mut delta_max) = (f64::INFINITY, 0.0f64);
    for state in problem.path().states() {
        let b = placement.state_to_base(state);
        let q = m.robot().inverse_kinematics(&b.x, WorkingMode(0)).unwrap();
        let t = m.translational(&b.x, &q).unwrap();
        k_min = k_min.min(t.min_stiffness);
        let f = CuttingForces::SEC_4_3_2.force(&axis, &b.xdot).unwrap();
        delta_max = delta_max.max(t.deflection(&f).norm());
    }
    assert!((s.min_stiffness / k_min - 1.0).abs() < 1e-12);
    assert!((s.max_deflection / delta_max - 1.0).abs() < 1e-12);
    // 215 N radial against a few 1e6 N/m: tens of micrometres
    println!("{s:?}");
    assert!((1e-5..1e-3).contains(&s.max_deflection), "{s:?}");
    assert_eq!(
        Objective::Compliance
            .value(&with, STUDY_REGENERATION)
            .unwrap(),
        1.0 / s.min_stiffness
    );
}

#[test]
fn compliance_objective_avoids_the_cube_corners() {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)
        .unwrap()
        .with_stiffness(model());
    let compliance =
        |r: &PlacementReport| Objective::Compliance.value(r, STUDY_REGENERATION).unwrap();
    let at = |v: f64| compliance(&problem.evaluate(&[v, v, v, 0.0, 0.0, 0.0]).unwrap());
    // along the diagonal: stiffer at the isotropic point than near Q- or towards Q+
    let (iso, low, high) = (at(0.0), at(-0.1), at(0.05));
    assert!(iso < low && iso < high, "{iso} {low} {high}");
    let options = LocalOptions {
        max_evaluations: 300,
        ..LocalOptions::default()
    };
    let best = place_mono(
        &problem,
        Objective::Compliance,
        Sense::Minimize,
        3,
        options,
        5,
    )
    .unwrap()
    .best
    .unwrap();
    assert!(best.is_feasible());
    assert!(compliance(&best) <= iso * (1.0 + 1e-9));
    // the optimum stays inside the cube, away from its Q+ and Q- corners
    let p = best.placement;
    println!(
        "1/k_min: iso {iso:.4e}, (-0.1)^3 {low:.4e}, (0.05)^3 {high:.4e}, optimum {:.4e} at {p:?}",
        compliance(&best)
    );
    assert!(p[..3].iter().all(|v| (-0.1..0.05).contains(v)), "{p:?}");
}
