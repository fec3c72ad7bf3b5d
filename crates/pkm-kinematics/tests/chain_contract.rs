//! Every shipped description (`examples/mechanisms/*.toml`) passes the contract checks of
//! `pkm_kinematics::validation` at random poses around its home, in every working mode that
//! reaches them, and the forward kinematics recovers each pose; the generic numeric path
//! agrees with the closed-form sub-solvers.
#![cfg(feature = "serde")]

use std::path::PathBuf;

use pkm_kinematics::validation::{
    inverse_kinematics_derivative, loop_closure_contract, relative_deviation,
};
use std::f64::consts::{PI, TAU};

use pkm_kinematics::chain::LegCoordinates;
use pkm_kinematics::{
    ChainMechanism, ChainModel, CoordinateKind, Mechanism, Vector, WorkingMode,
    singularity_distance,
};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn model(name: &str) -> ChainModel {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../examples/mechanisms/{name}.toml"));
    ChainModel::from_toml_file(&path).unwrap()
}

/// A pose near home: linear coordinates within `spread * l_ch`, angles within `spread` rad.
fn pose<const N: usize>(robot: &ChainMechanism<N>, u: &[f64], spread: f64) -> Vector<N> {
    let m = robot.model();
    let l = m.characteristic_length();
    Vector::<N>::from_fn(|j, _| {
        let scale = if robot.operational_kinds()[j] == pkm_kinematics::CoordinateKind::Linear {
            l
        } else {
            1.0
        };
        m.home()[j] + spread * scale * u[j]
    })
}

/// The contract checks at `x` in every mode that reaches it; returns how many modes did.
fn check<const N: usize>(
    robot: &ChainMechanism<N>,
    x: &Vector<N>,
    forward: bool,
) -> Result<usize, TestCaseError> {
    let l = robot.characteristic_length();
    let mut reached = 0;
    for mode in (0..robot.working_mode_count()).map(WorkingMode) {
        let Ok(q) = robot.inverse_kinematics(x, mode) else {
            continue;
        };
        let dist = singularity_distance(robot, x, &q).unwrap();
        if dist.serial < 1e-3 || dist.parallel < 1e-3 {
            continue;
        }
        reached += 1;
        let h = 1e-6 * l;
        let c = loop_closure_contract(robot, x, &q, h).unwrap();
        prop_assert!(
            c.residual < 1e-10 * l,
            "mode {mode:?}: residual {}",
            c.residual
        );
        prop_assert!(c.a < 1e-6 && c.b < 1e-6, "mode {mode:?}: contract {c:?}");
        prop_assert_eq!(robot.working_mode_of(x, &q).unwrap(), mode);
        let fd = inverse_kinematics_derivative(robot, x, mode, h).unwrap();
        let j = robot.jacobian(x, &q).unwrap();
        let dev = relative_deviation(&j, &fd, 1.0);
        prop_assert!(dev < 1e-6, "mode {mode:?}: J {j} vs {fd}");
        // passive joints may switch between equivalent solutions (a universal joint's two
        // crosses) outside the physical range: motions are checked within the joint limits
        if robot.joint_limits().check(&q).is_ok() {
            motion_of_every_joint(robot, x, mode)?;
        }
        if forward {
            let poses = robot.forward_kinematics(&q).unwrap();
            let nearest = poses
                .iter()
                .map(|p| (p - x).norm())
                .fold(f64::INFINITY, f64::min);
            prop_assert!(
                nearest < 1e-8 * l.max(1.0),
                "mode {mode:?}: FK {poses:?} misses {x}"
            );
        }
    }
    Ok(reached)
}

/// The largest gap between two sets of leg coordinates (angles modulo 2 pi), relative to
/// `scale`.
fn gap<const N: usize>(
    robot: &ChainMechanism<N>,
    a: &[LegCoordinates; N],
    b: &[LegCoordinates; N],
    wrap_angles: bool,
) -> f64 {
    let mut worst = 0.0_f64;
    for (i, leg) in robot.model().legs().iter().enumerate() {
        for k in 0..leg.coordinate_count() {
            let mut d = a[i][k] - b[i][k];
            if wrap_angles && leg.is_angular(k) {
                d = (d + PI).rem_euclid(TAU) - PI;
            }
            worst = worst.max(d.abs());
        }
    }
    worst
}

/// The rates and accelerations of every joint against central differences of the joint
/// positions and of the rates along a motion through `x`.
fn motion_of_every_joint<const N: usize>(
    robot: &ChainMechanism<N>,
    x: &Vector<N>,
    mode: WorkingMode,
) -> Result<(), TestCaseError> {
    let l = robot.characteristic_length();
    let kinds = robot.operational_kinds();
    let unit = |j: usize, s: f64| {
        if kinds[j] == CoordinateKind::Linear {
            s * l
        } else {
            s
        }
    };
    let xdot = Vector::<N>::from_fn(|j, _| unit(j, 0.3 * (1.0 + j as f64).sin()));
    let xddot = Vector::<N>::from_fn(|j, _| unit(j, 0.2 * (2.0 + j as f64).cos()));
    let h = 1e-5;
    let at = |t: f64| x + xdot * t + xddot * (0.5 * t * t);
    let q = robot.inverse_kinematics(x, mode).unwrap();
    let coords = |t: f64| robot.leg_coordinates_in_mode(&at(t), mode).unwrap();
    let rates = robot.leg_rates(x, &q, &xdot).unwrap();
    let (plus, minus) = (coords(h), coords(-h));
    let fd_rates: [LegCoordinates; N] = std::array::from_fn(|i| {
        let n = plus[i].len();
        let d: Vec<f64> = (0..n)
            .map(|k| {
                let mut d = plus[i][k] - minus[i][k];
                if robot.model().legs()[i].is_angular(k) {
                    d = (d + PI).rem_euclid(TAU) - PI;
                }
                d / (2.0 * h)
            })
            .collect();
        robot.model().legs()[i].coordinates_of(&d)
    });
    let dev = gap(robot, &rates, &fd_rates, false);
    prop_assert!(
        dev < 1e-5,
        "mode {mode:?}: rates off by {dev}: {rates:?} vs {fd_rates:?}"
    );
    let rates_at = |t: f64| {
        let xt = at(t);
        let qt = robot.inverse_kinematics(&xt, mode).unwrap();
        robot.leg_rates(&xt, &qt, &(xdot + xddot * t)).unwrap()
    };
    let (plus, minus) = (rates_at(h), rates_at(-h));
    let fd_acc: [LegCoordinates; N] = std::array::from_fn(|i| {
        let d: Vec<f64> = (0..plus[i].len())
            .map(|k| (plus[i][k] - minus[i][k]) / (2.0 * h))
            .collect();
        robot.model().legs()[i].coordinates_of(&d)
    });
    let acc = robot.leg_accelerations(x, &q, &xdot, &xddot).unwrap();
    let dev = gap(robot, &acc, &fd_acc, false);
    prop_assert!(
        dev < 1e-5,
        "mode {mode:?}: accelerations off by {dev}: {acc:?} vs {fd_acc:?}"
    );
    Ok(())
}

/// The closed-form and the generic numeric path give the same IK, A, B and loop closure.
fn same_paths<const N: usize>(
    robot: &ChainMechanism<N>,
    generic: &ChainMechanism<N>,
    x: &Vector<N>,
    two_crosses: bool,
) -> Result<(), TestCaseError> {
    for mode in (0..robot.working_mode_count()).map(WorkingMode) {
        let Ok(q) = robot.inverse_kinematics(x, mode) else {
            continue;
        };
        let dist = singularity_distance(robot, x, &q).unwrap();
        if dist.serial < 1e-3 {
            continue;
        }
        let qg = generic.inverse_kinematics(x, mode).unwrap();
        prop_assert!((q - qg).norm() < 1e-9 * (1.0 + q.norm()), "IK {q} vs {qg}");
        let (a, b) = (
            robot.jacobians(x, &q).unwrap(),
            generic.jacobians(x, &q).unwrap(),
        );
        prop_assert!(
            relative_deviation(&a.a, &b.a, 1e-3) < 1e-9,
            "A {} vs {}",
            a.a,
            b.a
        );
        prop_assert!(
            relative_deviation(&a.b, &b.b, 1e-3) < 1e-9,
            "B {} vs {}",
            a.b,
            b.b
        );
        // the passive joints: the closed form (Paden-Kahan) closes every leg, and gives the
        // numeric solver's solution, but for a universal joint at the pivot of a leg whose
        // strut must turn by about pi (the Gough-Stewart's modes with a negative extension),
        // where the two crosses are both far from the numeric solver's zero start and each
        // may pick the other one
        let (closed, numeric) = (
            robot.leg_coordinates(x, &q).unwrap(),
            generic.leg_coordinates(x, &q).unwrap(),
        );
        let pose = robot.model().space().pose(x.as_slice());
        for (i, leg) in robot.model().legs().iter().enumerate() {
            let e = leg
                .closure_error(&closed[i], &(pose * leg.attachment()))
                .norm();
            prop_assert!(
                e < 1e-12 * robot.characteristic_length().max(1.0),
                "leg {i}: closure {e}"
            );
        }
        let dev = gap(robot, &closed, &numeric, true);
        prop_assert!(
            dev < 1e-9 || two_crosses,
            "passive joints {closed:?} vs {numeric:?}"
        );
        // off the assembly, both closures are first-order equal
        let dq = Vector::<N>::repeat(1e-7 * robot.characteristic_length());
        let (f, g) = (
            robot.loop_closure(x, &(q + dq)),
            generic.loop_closure(x, &(q + dq)),
        );
        prop_assert!(
            (f - g).norm() < 1e-11 * robot.characteristic_length(),
            "f {f} vs {g}"
        );
    }
    Ok(())
}

macro_rules! description_checks {
    ($name:ident, $file:literal, $n:literal, $spread:expr, $min_modes:expr) => {
        mod $name {
            use super::*;

            #[test]
            fn home_is_reached_in_enough_modes() {
                let robot = ChainMechanism::<$n>::new(model($file)).unwrap();
                let home = Vector::<$n>::from_column_slice(robot.model().home());
                let reached = check(&robot, &home, true).unwrap();
                assert!(reached >= $min_modes, "only {reached} modes reach home");
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(12)))]

                #[test]
                fn contract(u in proptest::collection::vec(-1.0..1.0f64, $n)) {
                    let robot = ChainMechanism::<$n>::new(model($file)).unwrap();
                    let x = pose(&robot, &u, $spread);
                    let reached = check(&robot, &x, true)?;
                    prop_assume!(reached > 0, "no working mode reaches the pose");
                }

                #[test]
                fn generic_path_agrees(u in proptest::collection::vec(-1.0..1.0f64, $n)) {
                    let robot = ChainMechanism::<$n>::new(model($file)).unwrap();
                    let generic = ChainMechanism::<$n>::new(model($file).without_closed_forms()).unwrap();
                    prop_assert!(robot.model().legs().iter().all(|l| l.has_closed_form()));
                    prop_assert!(robot.model().legs().iter().all(|l| l.has_closed_form_passive()));
                    prop_assert!(generic.model().legs().iter().all(|l| !l.has_closed_form_passive()));
                    let x = pose(&robot, &u, $spread);
                    same_paths(&robot, &generic, &x, $file == "gough_stewart")?;
                }
            }
        }
    };
}

description_checks!(prr3, "prr3", 3, 0.3, 8);
description_checks!(rpr3, "rpr3", 3, 0.2, 1);
description_checks!(orthoglide, "orthoglide", 3, 0.3, 1);
description_checks!(rrr3, "rrr3", 3, 0.2, 8);
description_checks!(delta, "delta", 3, 0.2, 8);
description_checks!(linear_delta, "linear_delta", 3, 0.2, 8);
description_checks!(gough_stewart, "gough_stewart", 6, 0.1, 1);
description_checks!(upu3, "upu3", 3, 0.2, 1);
description_checks!(wrist, "wrist", 2, 1.0, 4);
// the descriptions with bodies (pkm-dynamics): their kinematics too
description_checks!(prr3_dynamics, "prr3_dynamics", 3, 0.3, 8);
description_checks!(orthoglide_dynamics, "orthoglide_dynamics", 3, 0.3, 1);
description_checks!(rrr3_dynamics, "rrr3_dynamics", 3, 0.2, 8);
description_checks!(delta_dynamics, "delta_dynamics", 3, 0.2, 8);
// the descriptions with sections (pkm-stiffness): their kinematics too
description_checks!(prr3_stiffness, "prr3_stiffness", 3, 0.3, 8);
description_checks!(orthoglide_stiffness, "orthoglide_stiffness", 3, 0.3, 1);
description_checks!(rrr3_stiffness, "rrr3_stiffness", 3, 0.2, 8);

/// The model of `file` with the named parameters set.
fn with(file: &str, values: &[(&str, f64)]) -> ChainModel {
    values.iter().fold(model(file), |m, (name, v)| {
        m.with_parameter(name, *v).unwrap()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(12)))]

    /// The contract holds over the design parameters too (a design vector sets them by name).
    #[test]
    fn contract_over_designs(
        l1 in 0.2..0.3f64, l2 in 0.25..0.35f64, r in 0.1..0.2f64,
        la in 0.2..0.3f64, lf in 0.5..0.7f64,
        rp in 0.2..0.4f64, beta in 0.5..1.0f64,
        u in proptest::collection::vec(-1.0..1.0f64, 6),
    ) {
        let rrr = ChainMechanism::<3>::new(with("rrr3", &[("l1", l1), ("l2", l2), ("r", r)])).unwrap();
        let x = pose(&rrr, &u, 0.2);
        check(&rrr, &x, true)?;
        let delta = ChainMechanism::<3>::new(with("delta", &[("la", la), ("lf", lf)])).unwrap();
        let x = pose(&delta, &u, 0.2);
        check(&delta, &x, true)?;
        let gs = ChainMechanism::<6>::new(with("gough_stewart", &[("rp", rp), ("beta", beta)])).unwrap();
        let x = pose(&gs, &u, 0.1);
        let reached = check(&gs, &x, false)?;
        prop_assert!(reached >= 1, "no mode of the Gough-Stewart reaches {x}");
    }

    /// The wrist over its arcs (rad), at poses within 0.4 rad of home (modes near a
    /// singularity are skipped by `check`).
    #[test]
    fn wrist_contract_over_arcs(
        alpha in proptest::collection::vec(1.3..1.8f64, 5),
        u in proptest::collection::vec(-1.0..1.0f64, 2),
    ) {
        let names = ["alpha_0", "alpha_1", "alpha_2", "alpha_3", "alpha_4"];
        let values: Vec<(&str, f64)> = names.into_iter().zip(alpha).collect();
        let wrist = ChainMechanism::<2>::new(with("wrist", &values)).unwrap();
        let x = pose(&wrist, &u, 0.4);
        let reached = check(&wrist, &x, true)?;
        prop_assert!(reached >= 1, "no mode of the wrist reaches {x}");
    }
}

/// The descriptions checked above: every file of `examples/mechanisms/` (a new file without
/// its `description_checks!` line fails here).
const CHECKED: [&str; 16] = [
    "delta",
    "delta_dynamics",
    "gough_stewart",
    "linear_delta",
    "orthoglide",
    "orthoglide_dynamics",
    "orthoglide_stiffness",
    "prr3",
    "prr3_dynamics",
    "prr3_stiffness",
    "rpr3",
    "rrr3",
    "rrr3_dynamics",
    "rrr3_stiffness",
    "upu3",
    "wrist",
];

#[test]
fn every_shipped_description_is_checked() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/mechanisms");
    let mut shipped: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    shipped.sort();
    assert_eq!(shipped, CHECKED);
}
