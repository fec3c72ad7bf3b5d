//! The reference mechanisms as descriptions (`examples/mechanisms/*.toml`) against their
//! hand-written models: IK, A, B, J, 1/kappa of the normalized Jacobian, FK in every working
//! mode, at random poses.
#![cfg(feature = "serde")]

use std::path::PathBuf;

use pkm_kinematics::na::{Vector2, Vector3};
use pkm_kinematics::validation::relative_deviation;
use pkm_kinematics::{
    ChainMechanism, ChainModel, CoordinateKind, Matrix, Mechanism, Orthoglide, Prr3,
    SphericalWrist, SphericalWristParams, Vector, WorkingMode, inverse_condition_number,
    singularity_distance,
};
use proptest::prelude::*;

fn description(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/mechanisms/{name}.toml"))
}

fn chain<const N: usize>(name: &str) -> ChainMechanism<N> {
    let model = ChainModel::from_toml_file(&description(name)).unwrap();
    ChainMechanism::new(model).unwrap()
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * scale.max(b.abs())
}

/// Gap between two poses or joint vectors: angles modulo 2 pi, lengths relative to `scale`.
fn gap<const N: usize>(
    a: &Vector<N>,
    b: &Vector<N>,
    kinds: &[CoordinateKind; N],
    scale: f64,
) -> f64 {
    (0..N)
        .map(|j| match kinds[j] {
            CoordinateKind::Angular => angle_gap(a[j], b[j]),
            CoordinateKind::Linear => (a[j] - b[j]).abs() / scale.max(b[j].abs()),
        })
        .fold(0.0, f64::max)
}

/// IK, A, B (row `i` of the chain's scaled by `row_scale[i]`), J and 1/kappa agree to 1e-9
/// relative, and the chain's forward kinematics finds exactly the hand model's assembly modes.
fn assert_same<const N: usize>(
    hand: &impl Mechanism<N>,
    chain: &ChainMechanism<N>,
    x: &Vector<N>,
    hand_mode: WorkingMode,
    chain_mode: WorkingMode,
    row_scale: &Vector<N>,
) -> Result<(), TestCaseError> {
    let q = hand.inverse_kinematics(x, hand_mode).unwrap();
    let q_chain = chain.inverse_kinematics(x, chain_mode).unwrap();
    let joints = hand.joint_kinds();
    prop_assert!(
        gap(&q_chain, &q, &joints, 1.0) < 1e-9,
        "IK {q_chain} vs {q}"
    );
    let (h, c) = (
        hand.jacobians(x, &q).unwrap(),
        chain.jacobians(x, &q).unwrap(),
    );
    let rows = Matrix::<N>::from_diagonal(row_scale);
    prop_assert!(
        relative_deviation(&(rows * c.a), &h.a, 1e-3) < 1e-9,
        "A {} vs {}",
        c.a,
        h.a
    );
    prop_assert!(
        relative_deviation(&(rows * c.b), &h.b, 1e-3) < 1e-9,
        "B {} vs {}",
        c.b,
        h.b
    );
    let dist = singularity_distance(hand, x, &q).unwrap();
    if dist.serial > 1e-6 {
        let (jh, jc) = (
            hand.jacobian(x, &q).unwrap(),
            chain.jacobian(x, &q).unwrap(),
        );
        prop_assert!(relative_deviation(&jc, &jh, 1e-3) < 1e-9, "J {jc} vs {jh}");
        let (kh, kc) = (
            inverse_condition_number(&hand.normalized_jacobian(x, &q).unwrap()),
            inverse_condition_number(&chain.normalized_jacobian(x, &q).unwrap()),
        );
        prop_assert!(close(kc, kh, 1e-6), "1/kappa {kc} vs {kh}");
    }
    if dist.parallel > 1e-3 {
        // the chain's forward kinematics finds the hand model's assembly modes, and no other
        let poses = chain.forward_kinematics(&q).unwrap();
        let hand_poses = hand.forward_kinematics(&q).unwrap();
        let kinds = hand.operational_kinds();
        let l = chain.characteristic_length();
        let within =
            |p: &Vector<N>, set: &[Vector<N>]| set.iter().any(|c| gap(c, p, &kinds, l) < 1e-8);
        for p in &hand_poses {
            prop_assert!(within(p, &poses), "assembly mode {p} not among {poses:?}");
        }
        for p in &poses {
            prop_assert!(
                within(p, &hand_poses),
                "{p} is not an assembly mode of {hand_poses:?}"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(16)))]

    #[test]
    fn prr3_description_is_the_hand_model(px in -0.3..0.3f64, py in -0.3..0.3f64, phi in -1.0..1.0f64) {
        let hand = Prr3::new(1.412, 0.319, 0.620).unwrap();
        let chain = chain::<3>("prr3");
        let x = Vector3::new(px * 0.5, py * 0.5, phi);
        for mode in 0..8 {
            if hand.inverse_kinematics(&x, WorkingMode(mode)).is_err() {
                continue;
            }
            // hand bit 0: a_i . b_i < 0, i.e. B_ii < 0: the chain's bit 0 too
            assert_same(&hand, &chain, &x, WorkingMode(mode), WorkingMode(mode), &Vector3::repeat(1.0))?;
        }
    }

    #[test]
    fn orthoglide_description_is_the_hand_model(px in -1.0..1.0f64, py in -1.0..1.0f64, pz in -1.0..1.0f64) {
        let hand = Orthoglide::orthoglide_3axis().unwrap();
        let chain = chain::<3>("orthoglide");
        let cube = hand.workspace();
        let half = 0.5 * cube.edge();
        let x = cube.centre() + Vector3::new(px, py, pz) * half;
        for mode in 0..8 {
            // the hand model's rows are those of |p - B_i|^2 / 2: L times the unit force
            assert_same(&hand, &chain, &x, WorkingMode(mode), WorkingMode(mode), &Vector3::repeat(hand.link_length()))?;
        }
    }
}

/// Angle difference modulo 2 pi, in `[0, pi]`.
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(16)))]

    /// The passive joints of the chain Orthoglide are those of Annex B
    /// (`Orthoglide::leg_kinematics`): the chain's leg coordinates are `(rho, t1, t_pa, t4)`
    /// with the link direction `u = Ry(t1) (cos t_pa, sin t_pa, 0)` in the leg frame, and
    /// Annex B's `u = (cos q3 cos q2, -sin q3, cos q3 sin q2)`, so `q2 = -t1`, `q3 = -t_pa`
    /// (and `t4 = -t1` keeps the platform's orientation); rates and accelerations likewise.
    #[test]
    fn orthoglide_passive_joints_are_annex_b(
        p in proptest::collection::vec(-1.0..1.0f64, 3),
        v in proptest::collection::vec(-1.0..1.0f64, 3),
        a in proptest::collection::vec(-1.0..1.0f64, 3),
    ) {
        let hand = Orthoglide::orthoglide_3axis().unwrap();
        let chain = chain::<3>("orthoglide");
        let cube = hand.workspace();
        let x = cube.centre() + Vector3::new(p[0], p[1], p[2]) * (0.4 * cube.edge());
        let (xdot, xddot) = (Vector3::new(v[0], v[1], v[2]) * 0.2, Vector3::new(a[0], a[1], a[2]) * 2.0);
        let mode = WorkingMode(0);
        let legs = hand.leg_kinematics(&x, &xdot, &xddot, mode).unwrap();
        let q = chain.inverse_kinematics(&x, mode).unwrap();
        let coords = chain.leg_coordinates_in_mode(&x, mode).unwrap();
        let rates = chain.leg_rates(&x, &q, &xdot).unwrap();
        let acc = chain.leg_accelerations(&x, &q, &xdot, &xddot).unwrap();
        for i in 0..3 {
            let (c, r, d) = (coords[i].as_slice(), rates[i].as_slice(), acc[i].as_slice());
            let leg = &legs[i];
            prop_assert!((c[0] - leg.q[0]).abs() < 1e-12);
            prop_assert!(angle_gap(-c[1], leg.q[1]) < 1e-9 && angle_gap(-c[2], leg.q[2]) < 1e-9, "{c:?} vs {}", leg.q);
            prop_assert!(angle_gap(c[3], -c[1]) < 1e-9, "t4 {} vs -t1 {}", c[3], -c[1]);
            for (k, sign) in [(0, 1.0), (1, -1.0), (2, -1.0)] {
                prop_assert!((sign * r[k] - leg.qdot[k]).abs() < 1e-9 * (1.0 + leg.qdot.amax()), "rate {k}: {r:?} vs {}", leg.qdot);
                prop_assert!((sign * d[k] - leg.qddot[k]).abs() < 1e-9 * (1.0 + leg.qddot.amax()), "acceleration {k}: {d:?} vs {}", leg.qddot);
            }
        }
    }

    /// The chain 3-PRR's bar angles are those of `Prr3::legs`: leg `i`'s bar points at
    /// `120 i deg + t_B` (the mount turns the slider axis), `t_B` its first passive angle.
    #[test]
    fn prr3_bars_are_the_hand_models(px in -0.15..0.15f64, py in -0.15..0.15f64, phi in 0.8..1.2f64) {
        let hand = Prr3::new(1.412, 0.319, 0.620).unwrap();
        let chain = chain::<3>("prr3");
        let x = Vector3::new(px, py, phi);
        for mode in (0..8).map(WorkingMode) {
            let Ok(q) = hand.inverse_kinematics(&x, mode) else { continue };
            let coords = chain.leg_coordinates_in_mode(&x, mode).unwrap();
            for (i, leg) in hand.legs(&x, &q).iter().enumerate() {
                let angle = (120.0 * i as f64).to_radians() + coords[i][1];
                prop_assert!(angle_gap(angle, leg.b.y.atan2(leg.b.x)) < 1e-9);
            }
        }
    }
}

/// The wrist description with the arcs `alpha` (rad, `alpha_0..alpha_4`), and the hand model
/// of the same arcs.
fn wrists(alpha: [f64; 5]) -> (SphericalWrist, ChainMechanism<2>) {
    let names = ["alpha_0", "alpha_1", "alpha_2", "alpha_3", "alpha_4"];
    let model = names.iter().zip(alpha).fold(
        ChainModel::from_toml_file(&description("wrist")).unwrap(),
        |m, (name, a)| m.with_parameter(name, a).unwrap(),
    );
    let [alpha_0, alpha_1, alpha_2, alpha_3, alpha_4] = alpha;
    let params = SphericalWristParams {
        alpha_0,
        alpha_1,
        alpha_2,
        alpha_3,
        alpha_4,
    };
    (
        SphericalWrist::new(params).unwrap(),
        ChainMechanism::new(model).unwrap(),
    )
}

/// A pan/tilt pose within `spread` rad of the wrist's home `(-pi/2, 0)` (Table 3.3).
fn wrist_pose(u: &[f64], spread: f64) -> Vector2<f64> {
    Vector2::new(-std::f64::consts::FRAC_PI_2 + spread * u[0], spread * u[1])
}

/// The wrist description against the hand model at `x` in every working mode: the chain's
/// mode is the hand's with bit 0 flipped (see `ChainMechanism`), and its rows of `A` and `B`
/// are the unit couples `(e_3 x v) / sin alpha_3`, `(e_4 x v) / sin alpha_4` where the hand's
/// are the gradients `v x e_3`, `v x e_4` of `e_k . v - cos alpha`: row `k` times
/// `-sin alpha_{k+3}`.
fn wrist_agrees(
    hand: &SphericalWrist,
    chain: &ChainMechanism<2>,
    x: &Vector2<f64>,
) -> Result<(), TestCaseError> {
    let p = hand.params();
    let rows = Vector2::new(-p.alpha_3.sin(), -p.alpha_4.sin());
    for mode in 0..4 {
        let (hand_mode, chain_mode) = (WorkingMode(mode), WorkingMode(mode ^ 1));
        if hand.inverse_kinematics(x, hand_mode).is_err() {
            prop_assert!(
                chain.inverse_kinematics(x, chain_mode).is_err(),
                "mode {mode}: only the chain reaches {x}"
            );
            continue;
        }
        assert_same(hand, chain, x, hand_mode, chain_mode, &rows)?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(16)))]

    /// The Orthoglide wrist (Table 3.3, right angles) within 1.2 rad of home in pan and tilt,
    /// through the arc legs' closed forms and through the generic numeric path (couples
    /// oriented by the legs' axes, multistart forward kinematics).
    #[test]
    fn wrist_description_is_the_hand_model(u in proptest::collection::vec(-1.0..1.0f64, 2)) {
        let (hand, chain) = wrists([std::f64::consts::FRAC_PI_2; 5]);
        prop_assert!(chain.model().legs().iter().all(|l| l.has_closed_form()));
        let x = wrist_pose(&u, 1.2);
        wrist_agrees(&hand, &chain, &x)?;
        let generic = ChainMechanism::new(chain.model().clone().without_closed_forms()).unwrap();
        wrist_agrees(&hand, &generic, &x)?;
        // the two cones with the closed forms, the multistart without
        let q = chain.inverse_kinematics(&x, WorkingMode(1)).unwrap();
        prop_assert!(chain.forward_kinematics_is_exact(&q) && !generic.forward_kinematics_is_exact(&q));
    }

    /// Wrists of other arcs, set through the description's parameters.
    #[test]
    fn wrist_description_is_the_hand_model_for_any_arcs(
        alpha in proptest::collection::vec(1.0..2.1f64, 5),
        u in proptest::collection::vec(-1.0..1.0f64, 2),
    ) {
        let (hand, chain) = wrists([alpha[0], alpha[1], alpha[2], alpha[3], alpha[4]]);
        wrist_agrees(&hand, &chain, &wrist_pose(&u, 1.0))?;
    }

    /// The passive joints of the chain wrist are those of Table 3.3 and Annex A: leg `k`'s
    /// coordinates are `(theta_k, theta_{k+2}, spin)` with `e_5 = base Rz(theta_k)
    /// Rx(alpha_k) Rz(theta_{k+2}) Rx(alpha_{k+2}) Z`, the hand model's passive angle; rates
    /// and accelerations likewise (`WristMotion`).
    #[test]
    fn wrist_passive_joints_are_annex_a(
        u in proptest::collection::vec(-1.0..1.0f64, 2),
        v in proptest::collection::vec(-1.0..1.0f64, 2),
        a in proptest::collection::vec(-1.0..1.0f64, 2),
    ) {
        let (hand, chain) = wrists([std::f64::consts::FRAC_PI_2; 5]);
        let x = wrist_pose(&u, 1.0);
        let (xdot, xddot) = (Vector2::new(v[0], v[1]), Vector2::new(a[0], a[1]) * 3.0);
        for mode in 0..4 {
            let motion = hand.motion(&x, &xdot, &xddot, WorkingMode(mode)).unwrap();
            let chain_mode = WorkingMode(mode ^ 1);
            let q = chain.inverse_kinematics(&x, chain_mode).unwrap();
            let coords = chain.leg_coordinates_in_mode(&x, chain_mode).unwrap();
            let rates = chain.leg_rates(&x, &q, &xdot).unwrap();
            let acc = chain.leg_accelerations(&x, &q, &xdot, &xddot).unwrap();
            for k in 0..2 {
                for (j, hand_index) in [(0, k), (1, k + 2)] {
                    let tol = |value: f64| 1e-9 * (1.0 + value.abs());
                    prop_assert!(angle_gap(coords[k][j], motion.theta[hand_index]) < 1e-9, "mode {mode}, leg {k}: {:?} vs {}", coords[k], motion.theta);
                    prop_assert!((rates[k][j] - motion.theta_dot[hand_index]).abs() < tol(motion.theta_dot[hand_index]), "mode {mode}, rate: {:?} vs {}", rates[k], motion.theta_dot);
                    prop_assert!((acc[k][j] - motion.theta_ddot[hand_index]).abs() < tol(motion.theta_ddot[hand_index]), "mode {mode}, acceleration: {:?} vs {}", acc[k], motion.theta_ddot);
                }
            }
        }
    }
}
