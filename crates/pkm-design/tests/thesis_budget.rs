//! The thesis-budget run (30 x 200 = 6000 evaluations), ignored by default because it is a
//! timing run, not a check: `cargo test -p pkm-design --test thesis_budget -- --ignored --nocapture`.
//! `examples/prr3_synthesis.rs` does the same and also writes the results and figures.

use pkm_design::{Prr3Study, Prr3StudyParams, Synthesis};

#[test]
#[ignore = "timing run of the thesis budget; see examples/prr3_synthesis.rs"]
fn thesis_budget_run() {
    let study = Prr3Study::new(Prr3StudyParams::default()).unwrap();
    let problem = Synthesis::new(study.clone());
    let start = std::time::Instant::now();
    let result = problem.run_nsga2(30, 200, 1).unwrap();
    let elapsed = start.elapsed().as_secs_f64();
    let verified = result
        .front
        .iter()
        .filter(|d| study.verify(&d.x, 2))
        .count();
    let ours: Vec<[f64; 2]> = result
        .front
        .iter()
        .map(|d| [d.objectives[0], -d.objectives[1]])
        .collect();
    let thesis: Vec<[f64; 2]> = [
        [1.412, 0.319, 0.620, 0.026, 0.023],
        [3.066, 1.283, 1.896, 0.036, 0.056],
        [3.872, 1.947, 1.977, 0.039, 0.096],
    ]
    .iter()
    .filter_map(|x| {
        let e = study.evaluate(x);
        Some([e.moving_mass?, -e.workspace_radius?])
    })
    .collect();
    let hv = |p: &[[f64; 2]]| pkm_moo::hypervolume(p, &[2000.0, 0.0]).unwrap();
    println!(
        "{} evaluations in {elapsed:.2} s, front {} designs, {verified} verified on the 2x grid, HV ours {:.2} vs Table 2.4 {:.2}",
        result.optimization.n_evaluations,
        result.front.len(),
        hv(&ours),
        hv(&thesis)
    );
    for d in &result.front {
        println!(
            "{:?} -> m_t {:.2} kg, R_w {:.3} m",
            d.x, d.objectives[0], d.objectives[1]
        );
    }
    // the checks at the thesis budget
    let fraction = verified as f64 / result.front.len() as f64;
    assert!(
        fraction >= 0.95,
        "only {verified} of {} verified",
        result.front.len()
    );
    assert!(hv(&ours) >= hv(&thesis));
}
