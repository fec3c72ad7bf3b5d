//! The failures the fuzz suite found, one case each, now a typed error naming the quantity or
//! a finite result (each failed before its fix: `inf`/NaN inside `Ok`, a panic, or an endless
//! loop).

use pkm_dynamics::{DynamicsError, RigidBody};
use pkm_fuzz::harness::non_finite_in_text;
use pkm_kinematics::na::{Matrix3, Matrix6, Vector3};
use pkm_kinematics::trajectory::SpeedProfile;
use pkm_kinematics::{KinematicsError, Mechanism, Prr3, WorkingMode};
use pkm_moo::MooError;
use pkm_moo::decision::correlation_matrix;
use pkm_moo::indicators::gd;
use pkm_motors::{MotorsError, power_growth_rate};
use pkm_pathplace::{PathPlaceError, PathSamples};
use pkm_report::relative_difference;
use pkm_report::svg::{HeatMap, Plot, Series, Style};
use pkm_stiffness::{StiffnessError, planar_stiffness};

#[test]
fn joint_rates_of_huge_velocities_are_an_overflow() {
    // design I of Table 2.4 at a pose every working mode reaches (README example)
    let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
    let x = Vector3::new(0.05, -0.02, 1.0);
    let q = robot.inverse_kinematics(&x, WorkingMode(0)).unwrap();
    let xdot = Vector3::new(1e308, 1e308, 0.0);
    match robot.joint_rates(&x, &q, &xdot) {
        Err(KinematicsError::Overflow { what, .. }) => assert_eq!(what, "joint rates"),
        other => panic!("{other:?}"),
    }
    // an ordinary velocity still gives finite rates
    assert!(
        robot
            .joint_rates(&x, &q, &Vector3::new(0.1, 0.0, 0.0))
            .is_ok()
    );
}

#[test]
fn a_speed_whose_duration_overflowed_is_refused_where_it_enters() {
    // planned over 60.8 m, this speed gave an infinite duration; it is now outside the
    // speed domain
    match SpeedProfile::constant(1.310654625576681e-308) {
        Err(KinematicsError::Parameter(p)) => assert_eq!(p.name, "V_p"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_inertia_near_the_largest_float_is_refused_where_it_enters() {
    // its principal moments overflowed; it is now outside the inertia domain
    match RigidBody::new(
        1.0,
        Vector3::zeros(),
        Matrix3::from_diagonal_element(f64::MAX),
    ) {
        Err(DynamicsError::Parameter(p)) => assert_eq!(p.name, "inertia"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_stiffness_of_extreme_scale_is_an_overflow() {
    match planar_stiffness(&(Matrix6::identity() * 1e-320)) {
        Err(StiffnessError::Overflow { what, .. }) => assert_eq!(what, "planar stiffness"),
        other => panic!("{other:?}"),
    }
    assert!(planar_stiffness(&(Matrix6::identity() * 1e6)).is_ok());
}

#[test]
fn indicators_of_points_near_the_largest_float_are_overflows() {
    let a = [vec![f64::MAX, 0.0]];
    let b = [vec![-f64::MAX, 0.0]];
    assert!(matches!(gd(&a, &b), Err(MooError::Overflow { .. })));
    let rows = [vec![f64::MAX, 1.0], vec![-f64::MAX, 2.0], vec![0.0, 4.0]];
    assert!(matches!(
        correlation_matrix(&rows),
        Err(MooError::Overflow { .. })
    ));
}

#[test]
fn a_power_slope_that_overflows_is_an_error() {
    match power_growth_rate(&[0.0, 1.0], &[f64::MAX, -f64::MAX]) {
        Err(MotorsError::Overflow { what, .. }) => assert_eq!(what, "power growth rate"),
        other => panic!("{other:?}"),
    }
}

/// It panicked with `capacity overflow`.
#[test]
fn holding_for_an_enormous_number_of_samples_is_refused() {
    match PathSamples::hold(Vector3::zeros(), 1e300, 1e-3) {
        Err(PathPlaceError::Kinematics(KinematicsError::OverBudget { .. })) => {}
        other => panic!("{:?}", other.map(|p| p.states().len())),
    }
}

#[test]
fn figures_never_write_non_finite_numbers() {
    let plot = Plot {
        title: "t".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![Series {
            name: "s".into(),
            points: vec![[0.0, f64::MAX], [1.0, -f64::MAX], [f64::NAN, 0.0]],
            style: Style::Markers,
        }],
    };
    let svg = plot.to_svg(640.0, 480.0);
    assert_eq!(non_finite_in_text(&svg), None, "{svg}");
    let map = |xs: Vec<f64>| HeatMap {
        title: "t".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        value_label: "v".into(),
        xs,
        ys: vec![0.0, 1.0],
        values: vec![vec![Some(1.0), Some(f64::MAX)], vec![None, Some(-1.0)]],
    };
    // infinite grid coordinates, and a grid spaced 1e-320 apart (an endless list of ticks)
    for xs in [vec![f64::NEG_INFINITY, f64::INFINITY], vec![0.0, 1e-320]] {
        let svg = map(xs).to_svg(640.0, 480.0);
        assert_eq!(non_finite_in_text(&svg), None, "{svg}");
    }
    assert_eq!(relative_difference(1.7e308, 1.0), "n/a");
    assert_eq!(relative_difference(1.1, 1.0), "+10.0 %");
}

/// Forward kinematics at joint positions far beyond the machine (the Schur iteration of the
/// assembly sextic ran forever on overflowed coefficients): an error or finite poses, within
/// the deadline.
#[test]
fn forward_kinematics_of_huge_joint_positions_ends() {
    for q in [
        [1e154, -1e154, 1e154],
        [1e308, 0.0, -1e308],
        [1e200, 1e200, 1e200],
    ] {
        let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
        let q = Vector3::from(q);
        pkm_fuzz::check("Prr3::forward_kinematics", &q, move || {
            robot.forward_kinematics(&q)
        })
        .unwrap();
    }
}
