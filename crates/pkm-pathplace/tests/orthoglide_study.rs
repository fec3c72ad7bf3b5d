//! The Orthoglide 3-axis study of sec. 4.4: the thesis' findings that our model reproduces,
//! as tests (see docs/validation/pathplace.md for those it does not).

use pkm_moo::LocalOptions;
use pkm_motors::Regeneration;
use pkm_pathplace::orthoglide::{
    FEED_RATE, SAMPLING_STEP, STUDY_REGENERATION, orthoglide_3axis_rectangle,
};
use pkm_pathplace::{Objective, PathSamples, Sense, place_mono, scan};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn options(max_evaluations: usize) -> LocalOptions {
    LocalOptions {
        max_evaluations,
        ..LocalOptions::default()
    }
}

/// The placements of Table 4.6 (0.03 m x 0.06 m at 0.66 m/s), re-evaluated with our model.
/// Reproduced: the shaking-force variation index `I_delta_f` nearly vanishes at the
/// placement where the thesis finds its minimum (0.034 N, `phi = 45 deg` near the isotropic
/// point) and is large at its maximum (2.445 N, `phi = 0.63 deg`); the maximum shaking force
/// `I_f` at the `I_f`-min placement is 2.164 N in the thesis.
#[test]
fn table_4_6_shaking_placements() {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let eval = |x: f64, y: f64, z: f64, phi: f64| {
        problem.evaluate(&[x, y, z, phi * DEG, 0.0, 0.0]).unwrap()
    };
    // every row of Table 4.6: placement (m, deg) and the thesis' value of its objective
    let rows: [(&str, [f64; 4], f64); 8] = [
        ("E_max", [-0.0276, -0.0348, -0.0789, 37.2], 56.49),
        ("E_min", [0.0141, -0.0044, 0.0097, 1.44], 22.94),
        ("I_df_max", [-0.0204, -0.0693, -0.0019, 0.63], 2.445),
        ("I_df_min", [0.0009, -0.0011, -0.0164, 45.0], 0.034),
        ("I_f_max", [0.0389, -0.0801, -0.1114, 40.1], 2.620),
        ("I_f_min", [0.0009, -0.0011, -0.0164, 45.0], 2.164),
        ("tau_max", [0.0381, -0.0056, 0.0714, 24.0], 1.135),
        ("tau_min", [0.0053, 0.0069, -0.1166, 42.0], 0.849),
    ];
    for (name, v, thesis) in rows {
        let r = eval(v[0], v[1], v[2], v[3]);
        let o = r.objectives(Regeneration::Recovered);
        println!(
            "{name}: thesis {thesis}; ours E_t = {:.4} J (dissipated {:.4}), I_df = {:.4} N, I_f = {:.4} N, tau_max = {:.4} N m, feasible {}",
            o[0],
            r.total_energy(Regeneration::Dissipated),
            o[1],
            o[2],
            o[3],
            r.is_feasible()
        );
    }
    let min = eval(0.0009, -0.0011, -0.0164, 45.0);
    let max = eval(-0.0204, -0.0693, -0.0019, 0.63);
    assert!(
        (min.shaking_variation - 0.034).abs() / 0.034 < 0.05,
        "{}",
        min.shaking_variation
    );
    assert!(
        (max.shaking_variation - 2.445).abs() / 2.445 < 0.01,
        "{}",
        max.shaking_variation
    );
    assert!(
        (min.shaking_max - 2.164).abs() / 2.164 < 0.01,
        "{}",
        min.shaking_max
    );
    let f_max = eval(0.0389, -0.0801, -0.1114, 40.1).shaking_max;
    assert!((f_max - 2.620).abs() / 2.620 < 0.01, "{f_max}");
    for r in [&min, &max] {
        assert!(r.is_feasible(), "{:?}", r.violations);
    }
}

/// Sec. 4.4.1 and Table 4.6: the energy grows from the isotropic region towards `Q-`
/// (Table 4.1) with the path turned by 45 deg, and the shaking-force variation is smallest
/// at `phi = 45 deg`.
#[test]
fn energy_and_shaking_trends_across_the_workspace() {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let e = |v: [f64; 4]| {
        problem
            .evaluate(&[v[0], v[1], v[2], v[3] * DEG, 0.0, 0.0])
            .unwrap()
    };
    let iso = e([0.0, 0.0, 0.0, 0.0]);
    let mut previous = iso.total_energy(Regeneration::Recovered);
    for t in [-0.04, -0.08, -0.1] {
        let r = e([t, t, t, 45.0]);
        let energy = r.total_energy(Regeneration::Recovered);
        assert!(energy > previous, "{t}: {energy} <= {previous}");
        previous = energy;
    }
    assert!(e([0.0, 0.0, 0.0, 45.0]).shaking_variation < 0.1 * iso.shaking_variation);
}

/// Table 4.4's trend: the gain between the worst and the best placement shrinks as the
/// rectangle grows (W = 0.02 m vs 0.08 m, L = 2W), found by multi-start local search.
#[test]
fn gain_shrinks_as_the_rectangle_grows() {
    let gain = |w: f64| {
        let problem = orthoglide_3axis_rectangle(w, 2.0 * w, FEED_RATE).unwrap();
        let best = place_mono(
            &problem,
            Objective::Energy,
            Sense::Minimize,
            3,
            options(150),
            1,
        )
        .unwrap()
        .best
        .unwrap();
        let worst = place_mono(
            &problem,
            Objective::Energy,
            Sense::Maximize,
            3,
            options(150),
            2,
        )
        .unwrap()
        .best
        .unwrap();
        assert!(best.is_feasible() && worst.is_feasible());
        let mode = problem.regeneration();
        let (lo, hi) = (best.total_energy(mode), worst.total_energy(mode));
        100.0 * (hi - lo) / hi
    };
    let (small, large) = (gain(0.02), gain(0.08));
    println!("gain W = 0.02: {small:.2} %, W = 0.08: {large:.2} %");
    assert!(small > large + 5.0, "{small} vs {large}");
}

/// Sec. 4.4.1 (figs. 4.10-4.11) and Table 4.6: with the energy read as drawn power
/// (regeneration dissipated, [`STUDY_REGENERATION`]), the minimum-energy placement of the
/// 0.03 m x 0.06 m rectangle lies near the isotropic point (the origin) with `phi` near 0
/// (or the equivalent 90 deg, the rectangle turned onto the other actuator), and the
/// maximum near `Q- = (-0.127, -0.127, -0.127)` with `phi` near 45 deg.
#[test]
fn energy_extremes_near_isotropic_point_and_q_minus() {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    assert_eq!(problem.regeneration(), STUDY_REGENERATION);
    let search = |sense, starts, seed| {
        place_mono(
            &problem,
            Objective::Energy,
            sense,
            starts,
            options(400),
            seed,
        )
        .unwrap()
        .best
        .unwrap()
    };
    // the placement (m) and phi (deg) of the best of `starts` searches in direction `sense`
    let placed = |sense, starts, seed| {
        let r = search(sense, starts, seed);
        println!(
            "{sense:?}: {:.4} J at {:?}",
            r.total_energy(STUDY_REGENERATION),
            r.placement
        );
        (r.placement, r.placement[3].to_degrees())
    };
    let (p, phi) = placed(Sense::Minimize, 3, 1);
    assert!(p[..3].iter().all(|v| v.abs() < 0.05), "{p:?}");
    assert!(phi.min(90.0 - phi) < 10.0, "phi = {phi}");
    let (p, phi) = placed(Sense::Maximize, 6, 2);
    assert!(p[..3].iter().all(|&v| v < -0.04), "{p:?}");
    assert!((phi - 45.0).abs() < 10.0, "phi = {phi}");
}

/// Beyond the thesis: the manipulability objective. The Orthoglide is isotropic at the
/// origin (Table 4.1), so the worst condition number along the path is smallest for a path
/// placed around it and grows towards `Q-`; minimizing it finds the isotropic region.
#[test]
fn conditioning_objective_prefers_the_isotropic_point() {
    let plain = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let r = plain.evaluate(&[0.0; 6]).unwrap();
    assert!(r.min_inverse_condition.is_none());
    assert!(
        Objective::Conditioning
            .value(&r, STUDY_REGENERATION)
            .is_err()
    );
    let problem = plain.with_conditioning(true);
    let kappa = |r: &pkm_pathplace::PlacementReport| {
        Objective::Conditioning
            .value(r, STUDY_REGENERATION)
            .unwrap()
    };
    let at = |v: f64| kappa(&problem.evaluate(&[v, v, v, 0.0, 0.0, 0.0]).unwrap());
    let (iso, mid, far) = (at(0.0), at(-0.05), at(-0.1));
    assert!(1.0 <= iso && iso < mid && mid < far, "{iso} {mid} {far}");
    let best = place_mono(
        &problem,
        Objective::Conditioning,
        Sense::Minimize,
        3,
        options(300),
        4,
    )
    .unwrap()
    .best
    .unwrap();
    let p = best.placement;
    println!("kappa_max {:.4} at {p:?}", kappa(&best));
    assert!(p[..3].iter().all(|v| v.abs() < 0.03), "{p:?}");
    assert!(kappa(&best) <= iso * (1.0 + 1e-6));
}

/// Sec. 4.4.1: "fmincon always converges to the same solution no matter the starting
/// point". With the energy drawn and 600 evaluations per start, every start of the
/// 0.03 m x 0.06 m minimization reaches the same energy (within 1 %) at the same `O_p`
/// (within 5 mm); `phi` may be 0 or 90 deg, two equivalent placements.
#[test]
fn multi_start_minimization_agrees() {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let r = place_mono(
        &problem,
        Objective::Energy,
        Sense::Minimize,
        4,
        options(600),
        1,
    )
    .unwrap();
    println!(
        "agreeing {}/{}, spread {:?}",
        r.n_agreeing, r.n_starts, r.spread
    );
    assert_eq!(r.n_agreeing, r.n_starts);
    let best = r.best.unwrap().placement;
    for x in &r.start_optima {
        assert!(
            (0..3).all(|k| (x[k] - best[k]).abs() < 5e-3),
            "{x:?} vs {best:?}"
        );
    }
}

/// Issue check: the optimizer never returns an infeasible placement as optimal. At 1.5 m/s
/// every placement exceeds the 1 m/s rate limit of Table 4.2.
#[test]
fn optimizer_never_returns_an_infeasible_placement() {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)
        .unwrap()
        .with_path(PathSamples::rectangle(0.06, 0.03, 1.5, SAMPLING_STEP).unwrap());
    let r = place_mono(
        &problem,
        Objective::Energy,
        Sense::Minimize,
        2,
        options(40),
        5,
    )
    .unwrap();
    assert!(r.best.is_none());
    assert!(r.start_optima.is_empty());
}

/// A scan evaluates every grid point in order, the first free variable varying slowest.
#[test]
fn scan_covers_the_grid() {
    let problem = orthoglide_3axis_rectangle(0.02, 0.04, FEED_RATE).unwrap();
    let grid = scan(&problem, &[3, 2, 1, 1]).unwrap();
    assert_eq!(grid.len(), 6);
    let cube = (-0.127_f64, 0.073_f64);
    assert!((grid[0].0[0] - problem.variables().decision_variables()[0].lower).abs() < 1e-12);
    assert!(
        (grid[1].0[1]
            - grid[0].0[1]
            - (problem.variables().decision_variables()[1].upper
                - problem.variables().decision_variables()[1].lower))
            .abs()
            < 1e-12
    );
    assert!(grid[0].0[0] < cube.1);
    assert!(scan(&problem, &[3, 2]).is_err());
}
