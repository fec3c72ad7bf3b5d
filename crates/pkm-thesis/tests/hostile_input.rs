//! Hostile input to the thesis' studies (issue 19): an added mass outside the mass domain is
//! refused naming it, and a sample count beyond the sampling budget is refused before
//! anything is allocated.

use pkm_kinematics::KinematicsError;
use pkm_thesis::ThesisError;
use pkm_thesis::motor_selection::{all_duty_cycles, arm};

#[test]
fn a_huge_added_mass_is_refused_naming_it() {
    // the reproducer was reported as `force[0] = NaN`
    for m in [1e308, -1e308, f64::NAN, f64::INFINITY] {
        match arm(m) {
            Err(ThesisError::Parameter(p)) => assert_eq!(p.name, "extra_mass"),
            other => panic!("{m}: {other:?}"),
        }
    }
    assert!(arm(1.5).is_ok());
}

#[test]
fn a_huge_sample_count_is_refused_before_allocating() {
    // the reproducer, `samples = 1e11`, aborted on a failed allocation
    match all_duty_cycles(0.0, 100_000_000_000) {
        Err(ThesisError::Kinematics(KinematicsError::OverBudget { estimate, .. })) => {
            assert_eq!(estimate, 1e11);
        }
        other => panic!("{:?}", other.map(|c| c.len())),
    }
}

#[test]
fn a_map_resolution_beyond_the_limits_is_refused_before_table_4_4() {
    use pkm_thesis::path_placement::{StudyBudget, StudyParams, run};
    // 1e11 starts would be refused by Table 4.4's first search: the maps' check comes first
    let params = StudyParams {
        budget: StudyBudget {
            starts: 100_000_000_000,
            map_resolution: 100_000,
            ..StudyBudget::QUICK
        },
        widths: vec![0.03],
        ..StudyParams::default()
    };
    match run(&params, None) {
        Err(ThesisError::PathPlace(e)) => match *e {
            pkm_pathplace::PathPlaceError::Kinematics(KinematicsError::OverBudget {
                what,
                estimate,
                ..
            }) => {
                assert_eq!(what, "placements of the scan");
                assert_eq!(estimate, 1e10);
            }
            e => panic!("{e}"),
        },
        other => panic!("{other:?}"),
    }
    // within the limits, the check passes
    let b = StudyBudget::THESIS;
    assert!(pkm_thesis::path_placement::check_maps(b.map_resolution, b.limits).is_ok());
}
