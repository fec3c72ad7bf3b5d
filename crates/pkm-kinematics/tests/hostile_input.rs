//! Hand-edited or hostile input: serialized values go through their checked constructors,
//! and sizes beyond the budget are refused before anything is allocated (issue 19).
#![cfg(feature = "serde")]

use pkm_kinematics::KinematicsError;
use pkm_kinematics::na::Vector3;
use pkm_kinematics::trajectory::{
    ConstantToolDirection, EulerAngles, MAX_SAMPLES, Path, PathPlacement, SpeedProfile,
    ToolTrajectory, Trajectory, TrajectoryI,
};

fn rectangle_trajectory() -> Trajectory {
    let path = Path::rectangle(0.10, 0.05).unwrap();
    Trajectory::new(path, SpeedProfile::constant(1.0).unwrap()).unwrap()
}

#[test]
fn valid_values_round_trip_through_json() {
    let traj = rectangle_trajectory();
    let json = serde_json::to_string(&traj).unwrap();
    let back: Trajectory = serde_json::from_str(&json).unwrap();
    assert_eq!(back, traj);
    let resting = Trajectory::stop_at_corners(
        traj.path().clone(),
        SpeedProfile::Trapezoidal {
            max_speed: 0.5,
            max_acceleration: 5.0,
        },
    )
    .unwrap();
    let back: Trajectory = serde_json::from_str(&serde_json::to_string(&resting).unwrap()).unwrap();
    assert_eq!(back, resting);
    let placement = PathPlacement::new(
        Vector3::new(0.1, -0.2, 0.3),
        EulerAngles {
            phi: 0.4,
            theta: -0.2,
            psi: 0.1,
        },
    )
    .unwrap();
    let back: PathPlacement =
        serde_json::from_str(&serde_json::to_string(&placement).unwrap()).unwrap();
    assert_eq!(back, placement);
}

#[test]
fn a_path_without_segments_does_not_deserialize() {
    let e = serde_json::from_str::<Path>(r#"{"segments": []}"#).unwrap_err();
    assert!(e.to_string().contains("segments"), "{e}");
}

#[test]
fn a_broken_arc_does_not_deserialize() {
    let arc = r#"{"segments": [{"Arc": {"centre": [0, 0, 0], "radius": -1.0,
        "u": [1, 0, 0], "w": [0, 1, 0], "start_angle": 0.0, "sweep": 1.0}}]}"#;
    let e = serde_json::from_str::<Path>(arc).unwrap_err();
    assert!(e.to_string().contains('R'), "{e}");
    let parallel = arc.replace("-1.0", "1.0").replace("[0, 1, 0]", "[2, 0, 0]");
    assert!(serde_json::from_str::<Path>(&parallel).is_err());
}

#[test]
fn a_trajectory_with_a_bad_speed_or_an_unknown_field_does_not_deserialize() {
    let json = serde_json::to_string(&rectangle_trajectory()).unwrap();
    let negative = json.replace(r#""speed":1.0"#, r#""speed":-1.0"#);
    assert_ne!(negative, json);
    assert!(serde_json::from_str::<Trajectory>(&negative).is_err());
    // the old internal form (a planned duration, here negative) is not accepted
    let internal = json.replace(r#""rest_at_corners":false"#, r#""duration":-2.0"#);
    assert_ne!(internal, json);
    let e = serde_json::from_str::<Trajectory>(&internal).unwrap_err();
    assert!(e.to_string().contains("duration"), "{e}");
}

#[test]
fn a_placement_is_rebuilt_from_its_angles() {
    let json = r#"{"origin": [0, 0, 0], "angles": {"phi": 0.5, "theta": 0, "psi": 0},
        "rotation": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]}"#;
    // a stored rotation is an unknown field: it cannot disagree with the angles
    assert!(serde_json::from_str::<PathPlacement>(json).is_err());
    let ok: PathPlacement = serde_json::from_str(
        r#"{"origin": [0, 0, 0], "angles": {"phi": 0.5, "theta": 0, "psi": 0}}"#,
    )
    .unwrap();
    let rotation = ok.rotation();
    let r = rotation.matrix();
    assert!((r.transpose() * r - nalgebra::Matrix3::identity()).norm() < 1e-15);
}

#[test]
fn a_zero_tool_direction_and_a_zero_radius_do_not_deserialize() {
    let tool = ConstantToolDirection::new(rectangle_trajectory(), Vector3::z()).unwrap();
    let json = serde_json::to_string(&tool).unwrap();
    let zero = json.replace(
        r#""direction":[0.0,0.0,1.0]"#,
        r#""direction":[0.0,0.0,0.0]"#,
    );
    assert_ne!(zero, json);
    assert!(serde_json::from_str::<ConstantToolDirection>(&zero).is_err());
    let traj = TrajectoryI::new(Vector3::zeros(), 0.05, 0.0, 0.5).unwrap();
    let json = serde_json::to_string(&traj).unwrap();
    let bad = json.replace(r#""radius":0.05"#, r#""radius":0.0"#);
    assert_ne!(bad, json);
    assert!(serde_json::from_str::<TrajectoryI>(&bad).is_err());
}

#[test]
fn a_tiny_time_step_is_refused_before_allocating() {
    let traj = rectangle_trajectory();
    for step in [1e-12, f64::MIN_POSITIVE, 5e-324] {
        match traj.sample_every(step) {
            Err(KinematicsError::OverBudget {
                estimate, limit, ..
            }) => {
                assert_eq!(limit, MAX_SAMPLES);
                assert!(estimate > MAX_SAMPLES as f64);
            }
            other => panic!("step {step}: {:?}", other.map(|s| s.len())),
        }
    }
    assert!(matches!(
        traj.sample(usize::MAX),
        Err(KinematicsError::OverBudget { .. })
    ));
    let tool = ConstantToolDirection::new(traj.clone(), Vector3::z()).unwrap();
    assert!(matches!(
        tool.sample_tool_every(1e-12),
        Err(KinematicsError::OverBudget { .. })
    ));
    // the limit can be raised where the size is meant
    assert_eq!(
        traj.sample_every_within(1e-6, 400_000).unwrap().len(),
        300_001
    );
    assert!(traj.sample_every_within(1e-6, 300_000).is_err());
}

#[test]
fn a_very_slow_speed_is_refused_where_it_enters_or_when_sampled() {
    // the issue's reproducer, `speed = 1e-300`, is outside the speed domain
    match SpeedProfile::constant(1e-300) {
        Err(KinematicsError::Parameter(e)) => assert_eq!(e.name, "V_p"),
        other => panic!("{other:?}"),
    }
    // the slowest speed of the domain is accepted, and its samples are budgeted
    let path = Path::rectangle(0.10, 0.05).unwrap();
    let traj = Trajectory::new(path, SpeedProfile::constant(1e-9).unwrap()).unwrap();
    match traj.sample_every(1e-3) {
        Err(e @ KinematicsError::OverBudget { .. }) => {
            assert!(e.to_string().contains("sample_every_within"), "{e}");
        }
        other => panic!("{:?}", other.map(|s| s.len())),
    }
}

/// Lengths, angles, speeds and accelerations of the Orthoglide, the paths, the speed
/// profiles, the thesis' trajectories and the tool composition are checked against their
/// documented domains where they enter, with their own names.
#[test]
fn physical_parameters_outside_their_domains_are_refused_with_their_names() {
    use pkm_kinematics::Orthoglide;
    use pkm_kinematics::mechanisms::LegGeometry;
    let name = |r: Result<(), KinematicsError>| match r {
        Err(KinematicsError::Parameter(e)) => e.name,
        other => panic!("{other:?}"),
    };
    let leg = LegGeometry::ORTHOGLIDE_3AXIS;
    let ortho = |l: f64, leg: LegGeometry| Orthoglide::new(l, leg).map(|_| ());
    assert_eq!(name(ortho(1e300, leg)), "L");
    assert_eq!(
        name(ortho(
            0.3,
            LegGeometry {
                foot_length: 1e300,
                ..leg
            }
        )),
        "L_f"
    );
    assert_eq!(
        name(ortho(
            0.3,
            LegGeometry {
                foot_angle: 1e300,
                ..leg
            }
        )),
        "lambda"
    );
    assert!(
        ortho(
            0.3,
            LegGeometry {
                foot_length: 0.0,
                ..leg
            }
        )
        .is_ok()
    );
    let profile = |p: SpeedProfile| p.validate();
    assert_eq!(
        name(profile(SpeedProfile::Constant { speed: 1e300 })),
        "V_p"
    );
    assert_eq!(
        name(profile(SpeedProfile::Trapezoidal {
            max_speed: 1.0,
            max_acceleration: 1e300,
        })),
        "a_max"
    );
    assert_eq!(name(Path::rectangle(1e300, 0.05).map(|_| ())), "L");
    assert_eq!(
        name(TrajectoryI::new(Vector3::zeros(), 0.05, 1e300, 0.5).map(|_| ())),
        "phi"
    );
    assert_eq!(
        name(TrajectoryI::new(Vector3::zeros(), 0.05, 0.0, 1e5).map(|_| ())),
        "V_p"
    );
}

#[test]
fn a_prr3_length_outside_its_domain_is_refused_with_its_name() {
    use pkm_kinematics::{ParameterError, Prr3};
    // the issue's reproducer: accepted before, with a non-finite Jacobian
    match Prr3::new(1.86, 1e300, 1.43) {
        Err(KinematicsError::Parameter(ParameterError { name: "r", .. })) => {}
        other => panic!("{other:?}"),
    }
    for (lengths, name) in [
        ([1e-12, 0.3, 0.6], "R"),
        ([1.4, 0.3, 2e6], "L_b"),
        ([1.4, f64::NAN, 0.6], "r"),
    ] {
        match Prr3::new(lengths[0], lengths[1], lengths[2]) {
            Err(KinematicsError::Parameter(e)) => assert_eq!(e.name, name),
            other => panic!("{lengths:?}: {other:?}"),
        }
    }
    assert!(Prr3::new(1e-9, 1e-9, 1e-9).is_ok());
    assert!(Prr3::new(1e6, 1e6, 1e6).is_ok());
}
