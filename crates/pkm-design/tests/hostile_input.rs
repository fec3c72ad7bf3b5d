//! Hostile input (issue 19): study parameters outside their domains are refused with their
//! names, and resolutions beyond the resource limits are refused before a design is
//! evaluated.

use pkm_design::{DesignError, HomePosture, Prr3Study, Prr3StudyParams};
use pkm_kinematics::{KinematicsError, ResourceLimits};

/// The name of the parameter a study refuses.
fn refused_name(params: Prr3StudyParams) -> &'static str {
    match Prr3Study::new(params) {
        Err(DesignError::Parameter(p)) => p.name,
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    }
}

/// The estimate of the budget a study exceeds.
fn over_budget(params: Prr3StudyParams) -> f64 {
    match Prr3Study::new(params) {
        Err(DesignError::Kinematics(KinematicsError::OverBudget { estimate, .. })) => estimate,
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn a_huge_slider_mass_is_refused_naming_it() {
    // the issue's reproducer gave `moving_mass = inf` though the docs say never NaN
    for m in [f64::MAX, 1e308, 2e6, -1.0, f64::NAN] {
        let params = Prr3StudyParams {
            slider_mass: m,
            ..Prr3StudyParams::default()
        };
        assert_eq!(refused_name(params), "slider_mass", "{m}");
    }
    let heavy = Prr3StudyParams {
        slider_mass: 1e6,
        ..Prr3StudyParams::default()
    };
    let e = Prr3Study::new(heavy)
        .unwrap()
        .evaluate(&[1.412, 0.319, 0.620, 0.026, 0.023]);
    let m_t = e.moving_mass.unwrap();
    assert!(m_t.is_finite() && m_t > 3e6, "{m_t}");
}

#[test]
fn a_vanishing_threshold_or_a_far_home_is_refused_naming_it() {
    // g3 divides by the threshold: 1e-300 made it -inf (found by the fuzz suite)
    for c in [1e-300, 5e-324, 0.0, 1.5, f64::NAN] {
        let params = Prr3StudyParams {
            min_inverse_condition: c,
            ..Prr3StudyParams::default()
        };
        assert_eq!(refused_name(params), "min_inverse_condition", "{c}");
    }
    // a fixed home at y = 1e308 m made g2 inf
    for (x, y, phi) in [(0.0, 1e308, 0.0), (-2e6, 0.0, 0.0), (0.0, 0.0, 1e308)] {
        let params = Prr3StudyParams {
            home: HomePosture::Fixed { x, y, phi },
            ..Prr3StudyParams::default()
        };
        assert_eq!(refused_name(params), "home", "{x} {y} {phi}");
    }
    let params = Prr3StudyParams {
        min_inverse_condition: 1e-6,
        home: HomePosture::Fixed {
            x: 0.0,
            y: -1e6,
            phi: 0.0,
        },
        ..Prr3StudyParams::default()
    };
    assert!(Prr3Study::new(params).is_ok());
}

#[test]
fn resolutions_beyond_the_limits_are_refused_before_any_evaluation() {
    // relative_step = 1e-9: 1e9 shells of 6e9 points each
    let fine = Prr3StudyParams {
        relative_step: 1e-9,
        ..Prr3StudyParams::default()
    };
    assert!(over_budget(fine.clone()) > 1e9);
    // orientation_samples = 1e9: 24 GB of orientations
    let many = Prr3StudyParams {
        orientation_samples: 1_000_000_000,
        ..Prr3StudyParams::default()
    };
    assert!(over_budget(many) > 2e10);
    // a home search every 1e-12 rad: 6e12 candidates
    let homes = Prr3StudyParams {
        home: HomePosture::BestConditioned {
            x: 0.0,
            y: 0.0,
            step: 1e-12,
        },
        ..Prr3StudyParams::default()
    };
    assert!(over_budget(homes) > 6e12);
    // the thesis' resolution is far within the default limits
    let (bytes, work) = Prr3StudyParams::default().evaluation_estimate();
    assert!(bytes < 1e6 && work < 1e5, "{bytes} {work}");
}

#[test]
fn the_limits_can_be_raised_for_a_resolution_that_is_meant() {
    // step R/10000: about 2.8e9 poses per workspace search, above the default 1e9
    let fine = Prr3StudyParams {
        relative_step: 1e-4,
        ..Prr3StudyParams::default()
    };
    let estimate = over_budget(fine.clone());
    assert!((2e9..4e9).contains(&estimate), "{estimate}");
    let raised = Prr3StudyParams {
        limits: ResourceLimits::DEFAULT.scaled(10.0),
        ..fine
    };
    assert!(Prr3Study::new(raised).is_ok());
}

#[cfg(feature = "serde")]
#[test]
fn study_parameters_reject_unknown_fields() {
    let params = Prr3StudyParams::default();
    let json = serde_json::to_string(&params).unwrap();
    let back: Prr3StudyParams = serde_json::from_str(&json).unwrap();
    assert_eq!(back, params);
    // a typo would silently keep the default step
    let typo = json.replacen("relative_step", "relative_stepp", 1);
    assert_ne!(typo, json);
    assert!(serde_json::from_str::<Prr3StudyParams>(&typo).is_err());
    // files written before the limits existed still read, with the default limits
    let old = json.replacen(
        &format!(
            r#","limits":{}"#,
            serde_json::to_string(&ResourceLimits::DEFAULT).unwrap()
        ),
        "",
        1,
    );
    assert_ne!(old, json);
    assert_eq!(
        serde_json::from_str::<Prr3StudyParams>(&old).unwrap(),
        params
    );
}

#[test]
fn the_synthesis_is_held_to_the_studys_limits() {
    use pkm_design::Synthesis;
    // 8 x 30 = 240 evaluations against a work limit of 200 (one design evaluation checks
    // about 150 poses at this resolution, within it): refused before any evaluation, with the
    // flag that raises the limits in the message
    let tight = Prr3StudyParams {
        relative_step: 0.25,
        orientation_samples: 1,
        limits: ResourceLimits {
            max_work: 200,
            ..ResourceLimits::DEFAULT
        },
        ..Prr3StudyParams::default()
    };
    let study = Synthesis::new(Prr3Study::new(tight.clone()).unwrap());
    match study.run_nsga2(8, 30, 1) {
        Err(DesignError::Moo(e @ pkm_moo::MooError::Budget { estimate, .. })) => {
            assert_eq!(estimate, 240.0);
            assert!(e.to_string().contains("--limits"), "{e}");
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    }
    // with the limits scaled by 2 the same run spends its 240 evaluations
    let raised = Prr3StudyParams {
        limits: tight.limits.scaled(2.0),
        ..tight
    };
    let run = Synthesis::new(Prr3Study::new(raised).unwrap())
        .run_nsga2(8, 30, 1)
        .unwrap();
    assert_eq!(run.optimization.n_evaluations, 240);
}
