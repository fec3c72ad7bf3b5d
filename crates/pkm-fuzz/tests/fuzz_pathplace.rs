//! Fuzz of pkm-pathplace: path samples, placement variables, the Orthoglide 3-axis and
//! 5-axis placement problems evaluated at adversarial placements, scans and the mono-objective
//! search on tiny budgets. Each call: no panic, no hang, finite-or-error.
//!
//! The scans run within a work limit of 64 placements, so that a grid of any size (up to
//! `usize::MAX` points per variable, whose product overflows) is refused before it is
//! allocated or stays small enough for the time box.

// the closures return the crate's own (large) error type, as its entry points do
#![allow(clippy::result_large_err)]

mod common;

use pkm_fuzz::strategies::{around, float, near, positive, small_size, vec3};
use pkm_fuzz::{check, config};
use pkm_kinematics::ResourceLimits;
use pkm_kinematics::na::Vector3;
use pkm_pathplace::orthoglide::{orthoglide_3axis_rectangle, orthoglide_5axis_problem};
use pkm_pathplace::{
    ActuatorLimits, Bound, Objective, PathSamples, Placement, PlacementVariables, Sense, ToolPath,
    place_mono, scan,
};
use proptest::prelude::*;

/// A placement `(x, y, z, phi, theta, psi)` inside the Orthoglide's cube most of the time.
fn placement() -> impl Strategy<Value = [f64; 6]> {
    [
        around(-0.1, 0.1),
        around(-0.1, 0.1),
        around(-0.1, 0.1),
        around(-3.0, 3.0),
        around(-0.5, 0.5),
        around(-0.5, 0.5),
    ]
}

fn bound() -> impl Strategy<Value = Bound> {
    prop_oneof![
        (float(), positive()).prop_map(|(lower, width)| Bound::Free {
            lower,
            upper: lower + width
        }),
        (float(), float()).prop_map(|(lower, upper)| Bound::Free { lower, upper }),
        float().prop_map(Bound::Fixed),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn path_samples_and_variables(
        size in [near(0.06), near(0.03), near(0.66), near(1e-3)],
        point in vec3(float()),
        duration in positive(),
        bounds in [bound(), bound(), bound(), bound(), bound(), bound()],
        free in prop::collection::vec(float(), 0..7),
        limits in [vec3(positive()), vec3(positive())],
    ) {
        check("PathSamples::rectangle", &size, move || {
            PathSamples::rectangle(size[0], size[1], size[2], size[3]).map(|p| p.duration())
        })?;
        check("PathSamples::hold", &(point, duration, size[3]), move || {
            PathSamples::hold(Vector3::from(point), duration, size[3]).map(|p| p.duration())
        })?;
        let input = (bounds, free.clone());
        check("PlacementVariables::new / full / placement", &input, move || {
            let v = PlacementVariables::new(bounds)?;
            let full = v.full(&free)?;
            let placement = v.placement(&free)?;
            Ok::<_, pkm_pathplace::PathPlaceError>((v.decision_variables(), full, placement))
        })?;
        check("ActuatorLimits::new", &limits, move || ActuatorLimits::new(limits[0], limits[1]))?;
    }

    #[test]
    fn orthoglide_3axis_placement(
        size in [near(0.03), near(0.06), near(0.66)],
        at in placement(),
    ) {
        check("orthoglide_3axis_rectangle + evaluate", &(size, at), move || {
            orthoglide_3axis_rectangle(size[0], size[1], size[2])?.evaluate(&at)
        })?;
    }

    #[test]
    fn orthoglide_5axis_placement(
        direction in vec3(around(-1.0, 1.0)),
        tool_length in near(0.1),
        at in placement(),
    ) {
        check("orthoglide_5axis_problem + evaluate", &(direction, tool_length, at), move || {
            let path = PathSamples::rectangle(0.06, 0.03, 0.66, 2e-3)?;
            let tool = ToolPath::with_direction(&path, Vector3::from(direction))?;
            orthoglide_5axis_problem(tool, tool_length)?.evaluate(&at)
        })?;
    }

    #[test]
    fn scans_and_mono_placement(
        counts in prop::collection::vec(
            prop_oneof![4 => small_size(2), 1 => Just(65536_usize), 1 => any::<usize>()],
            0..6,
        ),
        objective in 0_usize..4,
        starts in small_size(2),
        options in common::local_options(20, 3),
    ) {
        let reports = |grid: Vec<(Vec<f64>, pkm_pathplace::Result<pkm_pathplace::PlacementReport>)>| {
            grid.into_iter().filter_map(|(x, r)| r.ok().map(|r| (x, r))).collect::<Vec<_>>()
        };
        let c = counts.clone();
        check("scan", &counts, move || {
            let limits = ResourceLimits { max_work: 64, ..ResourceLimits::DEFAULT };
            let problem = orthoglide_3axis_rectangle(0.03, 0.06, 0.66)?.with_resource_limits(limits);
            scan(&problem, &c).map(reports)
        })?;
        let objective = Objective::ALL[objective];
        check("place_mono", &(objective, starts, options), move || {
            let problem = orthoglide_3axis_rectangle(0.03, 0.06, 0.66)?;
            let result = place_mono(&problem, objective, Sense::Minimize, starts, options, 1)?;
            Ok::<_, pkm_pathplace::PathPlaceError>((result, problem.actuator_count()))
        })?;
    }
}
