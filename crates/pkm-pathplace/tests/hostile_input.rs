//! Hostile input (issue 19): sizes beyond the resource limits are refused before anything
//! is allocated, physical parameters outside their domains are refused with their names,
//! and serialized values go through their checked constructors.

use pkm_dynamics::CuttingForces;
use pkm_dynamics::WristDynamics;
use pkm_kinematics::WorkingMode;
use pkm_kinematics::{KinematicsError, ResourceLimits};
use pkm_moo::{LocalOptions, Sense};
use pkm_pathplace::orthoglide::{
    FEED_RATE, orthoglide_3axis_rectangle, orthoglide_5axis_wrist_drive,
};
use pkm_pathplace::{
    ActuatorLimits, CuttingLoad, Objective, Orienter, PathPlaceError, Placement, PlacementProblem,
    place_mono, scan,
};

fn problem() -> PlacementProblem<pkm_dynamics::OrthoglideDynamics> {
    // the thesis' placement variables: x, y, z and phi free
    orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap()
}

/// The estimate in an over-budget error, or a panic naming what came instead.
fn over_budget<T>(r: pkm_pathplace::Result<T>) -> f64 {
    match r {
        Err(PathPlaceError::Kinematics(e @ KinematicsError::OverBudget { .. })) => {
            assert!(e.to_string().contains("--limits"), "{e}");
            let KinematicsError::OverBudget { estimate, .. } = e else {
                unreachable!()
            };
            estimate
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn a_scan_whose_point_count_overflows_is_refused() {
    let p = problem();
    assert_eq!(p.variables().free().len(), 4);
    // the issue's reproducer: 65536^4 = 2^64 overflowed a multiplication
    let estimate = over_budget(scan(&p, &[65536; 4]));
    assert_eq!(estimate, 2f64.powi(64));
    // a huge map (map_resolution = 100000 on two axes) is refused by the work limit
    assert_eq!(over_budget(scan(&p, &[100_000, 100_000, 1, 1])), 1e10);
}

#[test]
fn a_scan_beyond_the_memory_limit_is_refused_and_the_limits_can_be_raised() {
    let tight = ResourceLimits {
        max_memory_bytes: 10_000,
        max_work: 1_000_000,
    };
    let p = problem().with_resource_limits(tight);
    assert_eq!(p.resource_limits(), tight);
    // 1000 points of at least 16 bytes (two empty vectors) each exceed 10 kB
    assert!(over_budget(scan(&p, &[10, 10, 10, 1])) > 10_000.0);
    let one = ResourceLimits {
        max_work: 1,
        ..ResourceLimits::DEFAULT
    };
    let p = problem().with_resource_limits(one);
    assert_eq!(over_budget(scan(&p, &[2, 1, 1, 1])), 2.0);
    // within the limits, the scan runs
    assert_eq!(scan(&p, &[1, 1, 1, 1]).unwrap().len(), 1);
}

#[test]
fn a_multi_start_search_with_too_many_starts_is_refused_before_drawing_them() {
    let p = problem();
    let options = LocalOptions {
        max_evaluations: 600,
        ..LocalOptions::default()
    };
    // the issue's reproducer, `starts = 1e11`, aborted on a failed allocation
    let estimate = over_budget(place_mono(
        &p,
        Objective::Energy,
        Sense::Minimize,
        100_000_000_000,
        options,
        1,
    ));
    assert_eq!(estimate, 6e13);
    // the memory of the starts is checked too
    let roomy = ResourceLimits {
        max_memory_bytes: 1000,
        max_work: usize::MAX,
    };
    let estimate = over_budget(place_mono(
        &p.with_resource_limits(roomy),
        Objective::Energy,
        Sense::Minimize,
        100,
        options,
        1,
    ));
    assert!(estimate > 1000.0);
}

#[test]
fn limits_and_loads_outside_their_domains_are_refused_with_their_names() {
    let name = |e: PathPlaceError| match e {
        PathPlaceError::Parameter(p) => p.name,
        e => panic!("{e}"),
    };
    for (rate, torque, refused) in [
        (1e300, 1.0, "joint rate limit"),
        (1.0, 1e300, "motor torque limit"),
        (1.0, -1.0, "motor torque limit"),
    ] {
        let e = ActuatorLimits::new([rate; 3], [torque; 3]).unwrap_err();
        assert_eq!(name(e), refused);
    }
    let huge = CuttingForces {
        feed: 1e300,
        ..CuttingForces::SEC_4_3_2
    };
    let load = CuttingLoad::new(huge, 0, nalgebra::Vector3::zeros(), nalgebra::Vector3::z());
    assert_eq!(name(load.unwrap_err()), "cutting force");
}

#[test]
fn orienter_limits_outside_their_domains_are_refused_with_their_names() {
    let drive = orthoglide_5axis_wrist_drive().unwrap();
    // the name of the limit refused, or "" if the orienter is built
    let refused_name = |rate, torque| match Orienter::new(
        WristDynamics::orthoglide().unwrap(),
        WorkingMode(0),
        [drive.clone(), drive.clone()],
        [rate, 1.0],
        [torque, 1.0],
    ) {
        Err(PathPlaceError::Parameter(p)) => p.name,
        Err(e) => panic!("{e}"),
        Ok(_) => "",
    };
    // beyond the speed and force domains the limits were accepted (finite and > 0)
    for (rate, torque, refused) in [
        (1e300, 1.0, "orienter joint rate limit"),
        (1e-300, 1.0, "orienter joint rate limit"),
        (1.0, 1e300, "orienter motor torque limit"),
        (1.0, -1.0, "orienter motor torque limit"),
    ] {
        assert_eq!(refused_name(rate, torque), refused, "{rate} {torque}");
    }
    assert_eq!(refused_name(1e4, 1e9), "");
}

#[cfg(feature = "serde")]
mod serialized {
    use super::*;
    use pkm_pathplace::{Bound, PathSamples, PlacementVariables};

    #[test]
    fn placement_variables_deserialize_through_their_constructor() {
        let v = PlacementVariables::planar(-0.1, 0.1, -0.5, 0.5).unwrap();
        let json = serde_json::to_string(&v).unwrap();
        let back: PlacementVariables = serde_json::from_str(&json).unwrap();
        assert_eq!(back, v);
        assert_eq!(back.free(), &[0, 1, 2, 3]);
        // the issue's reproducer: `n_free: 9` panicked when used; the free variables now
        // follow from the bounds, and the derived fields are not accepted
        let free = r#"{"bounds":[{"Fixed":0.0},{"Fixed":0.0},{"Fixed":0.0},{"Fixed":0.0},{"Fixed":0.0},{"Fixed":0.0}],"free":[0,0,0,0,0,0],"n_free":9}"#;
        assert!(serde_json::from_str::<PlacementVariables>(free).is_err());
        let inverted = json.replacen(r#""lower":-0.1"#, r#""lower":0.2"#, 1);
        assert_ne!(inverted, json);
        let e = serde_json::from_str::<PlacementVariables>(&inverted).unwrap_err();
        assert!(e.to_string().contains("x_Op"), "{e}");
        let typo = json.replacen("lower", "lowr", 1);
        assert!(serde_json::from_str::<PlacementVariables>(&typo).is_err());
        // a fixed variable is kept as fixed
        let fixed = PlacementVariables::new([Bound::Fixed(0.0); 6]).unwrap();
        let back: PlacementVariables =
            serde_json::from_str(&serde_json::to_string(&fixed).unwrap()).unwrap();
        assert!(back.free().is_empty());
    }

    #[test]
    fn limits_loads_and_paths_deserialize_through_their_constructors() {
        let limits = ActuatorLimits::ORTHOGLIDE_3AXIS;
        let json = serde_json::to_string(&limits).unwrap();
        assert_eq!(
            serde_json::from_str::<ActuatorLimits>(&json).unwrap(),
            limits
        );
        let negative = json.replacen("1.274", "-1.274", 1);
        assert_ne!(negative, json);
        assert!(serde_json::from_str::<ActuatorLimits>(&negative).is_err());

        let load = CuttingLoad::ORTHOGLIDE_SEC_4_3_2;
        let json = serde_json::to_string(&load).unwrap();
        assert_eq!(serde_json::from_str::<CuttingLoad>(&json).unwrap(), load);
        let no_axis = json.replace(
            r#""tool_axis":[0.0,0.0,1.0]"#,
            r#""tool_axis":[0.0,0.0,0.0]"#,
        );
        assert_ne!(no_axis, json);
        assert!(serde_json::from_str::<CuttingLoad>(&no_axis).is_err());

        let path = PathSamples::rectangle(0.06, 0.03, FEED_RATE, 0.05).unwrap();
        let json = serde_json::to_string(&path).unwrap();
        assert_eq!(serde_json::from_str::<PathSamples>(&json).unwrap(), path);
        assert!(serde_json::from_str::<PathSamples>(r#"{"states":[]}"#).is_err());
    }
}

/// The estimate in an optimizer budget error, whose message says how to raise the limit.
fn moo_over_budget<T>(r: pkm_pathplace::Result<T>) -> f64 {
    match r {
        Err(PathPlaceError::Moo(e @ pkm_moo::MooError::Budget { .. })) => {
            assert!(e.to_string().contains("--limits"), "{e}");
            let pkm_moo::MooError::Budget { estimate, .. } = e else {
                unreachable!()
            };
            estimate
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn the_multiobjective_run_is_held_to_the_problems_limits() {
    use pkm_pathplace::{check_multi, place_multi};
    // 60 evaluations of a population of 12 (at most 72 with the overshoot of one generation)
    // against a work limit of 50: refused before any evaluation, by the check and by the run
    let tight = ResourceLimits {
        max_work: 50,
        ..ResourceLimits::DEFAULT
    };
    let p = problem().with_resource_limits(tight);
    assert_eq!(moo_over_budget(check_multi(&p, 12, 60)), 72.0);
    assert_eq!(moo_over_budget(place_multi(&p, 12, 60, 1)), 72.0);
    // a population whose memory exceeds the default limit of 1 GiB
    assert!(moo_over_budget(check_multi(&problem(), 10_000_000, 60)) > 1e9);
    // scaled by 2, the same run fits and spends its evaluations
    let p = problem().with_resource_limits(tight.scaled(2.0));
    assert!(check_multi(&p, 12, 60).is_ok());
    let res = place_multi(&p, 12, 60, 1).unwrap();
    assert_eq!(res.n_evaluations, 60);
}
