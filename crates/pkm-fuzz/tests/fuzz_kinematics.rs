//! Fuzz of pkm-kinematics: every mechanism's constructors, inverse and forward kinematics,
//! Jacobians and joint rates; paths, speed profiles and trajectories; mechanism descriptions
//! from TOML strings. Each call: no panic, no hang, finite-or-error (see `pkm_fuzz::harness`).

use pkm_fuzz::strategies::{around, float, near, positive, size, vec3};
use pkm_fuzz::{check, config};
use pkm_kinematics::chain::ChainMechanism;
use pkm_kinematics::composition::{ComposedJoints, ComposedMode, Orthoglide5, ToolPose};
use pkm_kinematics::mechanisms::LegGeometry;
use pkm_kinematics::na::{Vector2, Vector3};
use pkm_kinematics::trajectory::{
    ConstantToolDirection, EulerAngles, Path, PathPlacement, SpeedProfile, ToolTrajectory,
    Trajectory, TrajectoryI, TrajectoryII,
};
use pkm_kinematics::{
    Mechanism, MechanismDescription, Orthoglide, Prr3, SphericalWrist, SphericalWristParams,
    WorkingMode, singularity_distance,
};
use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;

/// Inverse kinematics, Jacobians, joint rates and forward kinematics of `robot` at the pose
/// `x` in working mode `mode`, and at the arbitrary (not necessarily assembled) pair
/// `(x, q)`.
fn mechanism_calls<M, const N: usize>(
    name: &'static str,
    robot: &M,
    x: [f64; N],
    q: [f64; N],
    xdot: [f64; N],
    mode: u32,
) -> Result<(), TestCaseError>
where
    M: Mechanism<N> + Clone + 'static,
{
    let x = pkm_kinematics::Vector::<N>::from(x);
    let q_any = pkm_kinematics::Vector::<N>::from(q);
    let xdot = pkm_kinematics::Vector::<N>::from(xdot);
    let mode = WorkingMode(mode % robot.working_mode_count().max(1));
    let input = (x, mode);
    let r = robot.clone();
    check(&format!("{name}::inverse_kinematics"), &input, move || {
        r.inverse_kinematics(&x, mode)
    })?;
    let r = robot.clone();
    check(&format!("{name}::forward_kinematics"), &q_any, move || {
        r.forward_kinematics(&q_any)
    })?;
    let r = robot.clone();
    check(&format!("{name}::jacobians"), &(x, q_any), move || {
        r.jacobians(&x, &q_any)
    })?;
    // at an assembled configuration
    if let Ok(q) = robot.inverse_kinematics(&x, mode) {
        let r = robot.clone();
        check(
            &format!("{name}::normalized_jacobian"),
            &(x, q),
            move || r.normalized_jacobian(&x, &q),
        )?;
        let r = robot.clone();
        check(&format!("{name}::joint_rates"), &(x, q, xdot), move || {
            r.joint_rates(&x, &q, &xdot)
        })?;
        let r = robot.clone();
        check(
            &format!("{name}::joint_accelerations"),
            &(x, q, xdot),
            move || r.joint_accelerations(&x, &q, &xdot, &xdot),
        )?;
        let r = robot.clone();
        check(
            &format!("singularity_distance({name})"),
            &(x, q),
            move || singularity_distance(&r, &x, &q),
        )?;
        let r = robot.clone();
        check(
            &format!("{name}::forward_kinematics (assembled)"),
            &q,
            move || r.forward_kinematics(&q),
        )?;
    }
    Ok(())
}

/// Design I of Table 2.4, or lengths near it.
fn prr3() -> impl Strategy<Value = Prr3> {
    prop_oneof![
        Just([1.412, 0.319, 0.620]),
        [near(1.412), near(0.319), near(0.620)]
    ]
    .prop_filter_map("a valid 3-PRR", |l| Prr3::new(l[0], l[1], l[2]).ok())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn prr3_constructors(lengths in vec3(near(1.0)), rotation in float()) {
        check("Prr3::with_base_rotation", &(lengths, rotation), move || {
            Prr3::with_base_rotation(lengths[0], lengths[1], lengths[2], rotation)
                .map(|robot| robot.params())
        })?;
    }

    #[test]
    fn prr3_kinematics(
        robot in prr3(),
        x in vec3(around(-0.3, 0.3)),
        q in vec3(around(0.0, 2.0)),
        xdot in vec3(float()),
        mode in 0_u32..8,
    ) {
        mechanism_calls("Prr3", &robot, x, q, xdot, mode)?;
    }

    #[test]
    fn orthoglide_constructors(
        link in near(0.31),
        leg in ([near(0.150), near(0.080), near(0.031)], float()),
        l_workspace in near(0.2),
    ) {
        let ([foot_length, parallelogram_width, platform_offset], foot_angle) = leg;
        let geometry = LegGeometry { foot_length, foot_angle, parallelogram_width, platform_offset };
        check("Orthoglide::new", &(link, geometry), move || {
            Orthoglide::new(link, geometry).map(|o| (o.link_length(), o.workspace().edge()))
        })?;
        check("Orthoglide::from_workspace", &(l_workspace, geometry), move || {
            Orthoglide::from_workspace(l_workspace, geometry)
                .map(|o| (o.link_length(), o.cube_joint_limits()))
        })?;
    }

    #[test]
    fn orthoglide_kinematics(
        link in prop_oneof![Just(0.31), near(0.31)],
        x in vec3(around(-0.1, 0.1)),
        q in vec3(around(-0.3, 0.3)),
        xdot in vec3(float()),
        mode in 0_u32..8,
    ) {
        if let Ok(robot) = Orthoglide::new(link, LegGeometry::ORTHOGLIDE_3AXIS) {
            mechanism_calls("Orthoglide", &robot, x, q, xdot, mode)?;
            let p = Vector3::from(x);
            check("Orthoglide::transmission_factors", &p, move || {
                robot.transmission_factors(&p)
            })?;
        }
    }

    #[test]
    fn wrist_constructors_and_kinematics(
        alpha in [near(FRAC_PI_2), near(FRAC_PI_2), near(FRAC_PI_2), near(FRAC_PI_2), near(FRAC_PI_2)],
        x in [around(-3.0, 3.0), around(-1.5, 1.5)],
        q in [around(-3.0, 3.0), around(-3.0, 3.0)],
        xdot in [float(), float()],
        v in vec3(around(-1.0, 1.0)),
        mode in 0_u32..4,
    ) {
        let params = SphericalWristParams {
            alpha_0: alpha[0],
            alpha_1: alpha[1],
            alpha_2: alpha[2],
            alpha_3: alpha[3],
            alpha_4: alpha[4],
        };
        check("SphericalWrist::new", &params, move || {
            SphericalWrist::new(params).map(|w| w.params())
        })?;
        for wrist in [SphericalWrist::orthoglide()].into_iter().chain(SphericalWrist::new(params)) {
            mechanism_calls("SphericalWrist", &wrist, x, q, xdot, mode)?;
            let v = Vector3::from(v);
            let mode = WorkingMode(mode);
            check("SphericalWrist::inverse_kinematics_direction", &(v, mode), move || {
                wrist.inverse_kinematics_direction(&v, mode)
            })?;
            let q = Vector2::from(q);
            check("SphericalWrist::forward_kinematics_directions", &q, move || {
                wrist.forward_kinematics_directions(&q)
            })?;
        }
    }

    #[test]
    fn orthoglide_5axis(
        tip in vec3(around(-0.1, 0.1)),
        direction in vec3(around(-1.0, 1.0)),
        joints in [around(-0.3, 0.3), around(-0.3, 0.3), around(-0.3, 0.3), around(-3.0, 3.0), around(-3.0, 3.0)],
        modes in (0_u32..8, 0_u32..4),
    ) {
        let pose = ToolPose { tip: Vector3::from(tip), direction: Vector3::from(direction) };
        let mode = ComposedMode { positioner: WorkingMode(modes.0), orienter: WorkingMode(modes.1) };
        check("Orthoglide5::inverse_kinematics", &(pose, mode), move || {
            Orthoglide5::orthoglide_5axis()?.inverse_kinematics(&pose, mode)
        })?;
        let joints = ComposedJoints {
            positioner: Vector3::new(joints[0], joints[1], joints[2]),
            orienter: Vector2::new(joints[3], joints[4]),
        };
        check("Orthoglide5::forward_kinematics", &joints, move || {
            Orthoglide5::orthoglide_5axis()?.forward_kinematics(&joints)
        })?;
    }
}

/// A path from one of the constructors, with adversarial parameters.
#[derive(Clone, Debug)]
enum PathInput {
    Line([f64; 3], [f64; 3]),
    Arc([f64; 3], f64, [f64; 3], [f64; 3], f64, f64),
    Circle([f64; 3], f64, [f64; 3], [f64; 3]),
    Polyline(Vec<[f64; 3]>),
    Rectangle(f64, f64),
}

impl PathInput {
    fn build(&self) -> pkm_kinematics::Result<Path> {
        let v = |a: &[f64; 3]| Vector3::from(*a);
        match self {
            Self::Line(a, b) => Path::line(v(a), v(b)),
            Self::Arc(c, r, u, w, start, sweep) => Path::arc(v(c), *r, v(u), v(w), *start, *sweep),
            Self::Circle(c, r, u, w) => Path::circle(v(c), *r, v(u), v(w)),
            Self::Polyline(points) => Path::polyline(&points.iter().map(v).collect::<Vec<_>>()),
            Self::Rectangle(l, w) => Path::rectangle(*l, *w),
        }
    }
}

fn path_input() -> impl Strategy<Value = PathInput> {
    let point = || vec3(around(-0.2, 0.2));
    prop_oneof![
        (point(), point()).prop_map(|(a, b)| PathInput::Line(a, b)),
        (point(), positive(), point(), point(), float(), positive())
            .prop_map(|(c, r, u, w, s, sw)| PathInput::Arc(c, r, u, w, s, sw)),
        (point(), positive(), point(), point())
            .prop_map(|(c, r, u, w)| PathInput::Circle(c, r, u, w)),
        prop::collection::vec(point(), 0..6).prop_map(PathInput::Polyline),
        (positive(), positive()).prop_map(|(l, w)| PathInput::Rectangle(l, w)),
    ]
}

fn speed_profile() -> impl Strategy<Value = SpeedProfile> {
    prop_oneof![
        positive().prop_map(|speed| SpeedProfile::Constant { speed }),
        (positive(), positive()).prop_map(|(max_speed, max_acceleration)| {
            SpeedProfile::Trapezoidal {
                max_speed,
                max_acceleration,
            }
        }),
        (positive(), positive(), positive()).prop_map(|(max_speed, max_acceleration, max_jerk)| {
            SpeedProfile::JerkLimited {
                max_speed,
                max_acceleration,
                max_jerk,
            }
        }),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn paths_and_trajectories(
        path in path_input(),
        profile in speed_profile(),
        rest in any::<bool>(),
        t in around(0.0, 1.0),
        count in size(),
        step in positive(),
    ) {
        let p = path.clone();
        check("Path constructors", &path, move || p.build())?;
        let Ok(built) = path.build() else { return Ok(()) };
        let b = built.clone();
        check("Path::point", &(&path, t), move || b.point(t))?;
        let b = built.clone();
        check("SpeedProfile::plan", &(profile, b.length()), move || profile.plan(b.length()))?;
        let b = built.clone();
        check("Trajectory::new / stop_at_corners", &(&path, profile, rest), move || {
            if rest { Trajectory::stop_at_corners(b, profile) } else { Trajectory::new(b, profile) }
        })?;
        let traj = if rest {
            Trajectory::stop_at_corners(built, profile)
        } else {
            Trajectory::new(built, profile)
        };
        let Ok(traj) = traj else { return Ok(()) };
        let input = (&path, profile, rest);
        let tr = traj.clone();
        check("Trajectory::state_at", &(input, t), move || tr.state_at(t * tr.duration()))?;
        let tr = traj.clone();
        check("Trajectory::sample", &(input, count), move || tr.sample(count))?;
        let tr = traj.clone();
        check("Trajectory::sample_every", &(input, step), move || tr.sample_every(step))?;
        let tr = traj.clone();
        check("ConstantToolDirection::sample_tool", &(input, count), move || {
            ConstantToolDirection::new(tr, Vector3::z())?.sample_tool(count)
        })?;
    }

    #[test]
    fn thesis_trajectories_and_placements(
        centre in vec3(around(-0.1, 0.1)),
        radius in near(0.05),
        angle in float(),
        speed in near(0.5),
        t in around(0.0, 2.0),
        angles in vec3(float()),
    ) {
        let c = Vector3::from(centre);
        let input = (centre, radius, angle, speed);
        check("TrajectoryI::tool_state_at", &(input, t), move || {
            TrajectoryI::new(c, radius, angle, speed)?.tool_state_at(t)
        })?;
        check("TrajectoryI::with_tool_angles", &(input, angles), move || {
            TrajectoryI::new(c, radius, 0.0, speed)?
                .with_tool_angles(angles[0], angles[1])?
                .sample_tool(5)
        })?;
        check("TrajectoryII::tool_state_at", &(input, t), move || {
            TrajectoryII::new(c, radius, angle, speed)?.tool_state_at(t)
        })?;
        let euler = EulerAngles { phi: angles[0], theta: angles[1], psi: angles[2] };
        check("PathPlacement::new", &(centre, euler), move || {
            let p = PathPlacement::new(c, euler)?;
            // a point near the path's origin (the placement's own origin may be 1e308 m)
            let near_origin = Vector3::new(0.01, -0.02, 0.03);
            Ok::<_, pkm_kinematics::KinematicsError>((p.matrix(), p.vector_to_base(&near_origin)))
        })?;
    }
}

/// The example descriptions of the workspace, with their operational space's number of
/// coordinates.
const DESCRIPTIONS: [(&str, &str, usize); 8] = [
    (
        "prr3",
        include_str!("../../../examples/mechanisms/prr3.toml"),
        3,
    ),
    (
        "rpr3",
        include_str!("../../../examples/mechanisms/rpr3.toml"),
        3,
    ),
    (
        "rrr3",
        include_str!("../../../examples/mechanisms/rrr3.toml"),
        3,
    ),
    (
        "orthoglide",
        include_str!("../../../examples/mechanisms/orthoglide.toml"),
        3,
    ),
    (
        "delta",
        include_str!("../../../examples/mechanisms/delta.toml"),
        3,
    ),
    (
        "linear_delta",
        include_str!("../../../examples/mechanisms/linear_delta.toml"),
        3,
    ),
    (
        "upu3",
        include_str!("../../../examples/mechanisms/upu3.toml"),
        3,
    ),
    (
        "gough_stewart",
        include_str!("../../../examples/mechanisms/gough_stewart.toml"),
        6,
    ),
];

/// A text edit of a description: replace the byte range `at..at + len` (taken modulo the
/// text's length, on character boundaries) by `with`.
#[derive(Clone, Debug)]
struct Edit {
    at: usize,
    len: usize,
    with: String,
}

impl Edit {
    fn apply(&self, text: &str) -> String {
        let boundary = |mut i: usize| {
            i %= text.len() + 1;
            while !text.is_char_boundary(i) {
                i -= 1;
            }
            i
        };
        let start = boundary(self.at);
        let end = boundary(start + self.len).max(start);
        format!("{}{}{}", &text[..start], self.with, &text[end..])
    }
}

fn edit() -> impl Strategy<Value = Edit> {
    let replacement = prop_oneof![
        prop::sample::select(vec![
            "",
            "0",
            "-1",
            "1e308",
            "nan",
            "inf",
            "-inf",
            "1e-320",
            "\"",
            "[",
            "]",
            "=",
            "{",
            "(",
            ")",
            "*",
            "/0",
            "sqrt(-1)",
            "R*R*R*R*R*R",
            "copies = 1000000",
        ])
        .prop_map(str::to_owned),
        "[ -~]{0,12}",
    ];
    (any::<usize>(), 0_usize..12, replacement).prop_map(|(at, len, with)| Edit { at, len, with })
}

/// Checks a description and builds its model, and the chain mechanism's inverse kinematics
/// at its home pose, returning the joint positions.
fn home_joints(description: MechanismDescription, dof: usize) -> pkm_kinematics::Result<Vec<f64>> {
    fn at_home<const N: usize>(d: MechanismDescription) -> pkm_kinematics::Result<Vec<f64>> {
        let m = ChainMechanism::<N>::from_description(d)?;
        let Ok(home) = <[f64; N]>::try_from(m.model().home()) else {
            return Ok(Vec::new());
        };
        let home = pkm_kinematics::Vector::<N>::from(home);
        let q = m.inverse_kinematics(&home, WorkingMode(0))?;
        let j = m.jacobians(&home, &q)?;
        let mut values = q.as_slice().to_vec();
        values.extend(j.a.iter().chain(j.b.iter()));
        values.push(m.characteristic_length());
        Ok(values)
    }
    if dof == 6 {
        at_home::<6>(description)
    } else {
        at_home::<3>(description)
    }
}

proptest! {
    #![proptest_config(config())]

    /// Any parameter of a description set to an adversarial value.
    #[test]
    fn description_parameters(which in 0_usize..8, parameter in 0_usize..8, value in float()) {
        let (name, text, dof) = DESCRIPTIONS[which];
        let description = MechanismDescription::from_toml_str(text)
            .map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
        let names: Vec<String> = description.parameters.keys().cloned().collect();
        prop_assume!(!names.is_empty());
        let parameter = names[parameter % names.len()].clone();
        let set = parameter.clone();
        check("MechanismDescription::with_parameter", &(name, &parameter, value), move || {
            home_joints(description.with_parameter(&set, value)?, dof)
        })?;
    }

    /// Any edit of a description's text: a syntax or description error, or a mechanism.
    #[test]
    fn description_text(which in 0_usize..8, edits in prop::collection::vec(edit(), 1..4)) {
        let (name, text, dof) = DESCRIPTIONS[which];
        let edited = edits.iter().fold(text.to_owned(), |t, e| e.apply(&t));
        check("MechanismDescription::from_toml_str", &(name, &edits), move || {
            home_joints(MechanismDescription::from_toml_str(&edited)?, dof)
        })?;
    }
}
