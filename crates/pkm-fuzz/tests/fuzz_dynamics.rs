//! Fuzz of pkm-dynamics: rigid bodies, the thesis mechanisms' mass models and every method
//! of `InverseDynamics` at adversarial motion states and loads, the wrist's dynamics along
//! a tool direction, the cutting wrench. Each call: no panic, no hang, finite-or-error.

use pkm_dynamics::{
    CuttingForces, ExternalWrench, Gravity, InverseDynamics, MotionState, OrthoglideDynamics,
    OrthoglideMasses, Prr3Dynamics, Prr3Masses, RigidBody, WristDynamics, cutting_wrench,
};
use pkm_fuzz::strategies::{around, float, near, positive, vec3};
use pkm_fuzz::{check, config};
use pkm_kinematics::mechanisms::wrist::direction_motion;
use pkm_kinematics::na::{Isometry3, Matrix3, Vector2, Vector3};
use pkm_kinematics::{Mechanism, Orthoglide, Prr3, WorkingMode};
use proptest::prelude::*;

/// Every method of [`InverseDynamics`] at the state of `mechanism` at `(x, xdot, xddot)` in
/// mode `mode` (when inverse kinematics reaches it), under `wrenches`.
fn dynamics_calls<D, M, const N: usize>(
    name: &'static str,
    model: &D,
    mechanism: &M,
    motion: [[f64; N]; 3],
    mode: u32,
    wrenches: Vec<ExternalWrench>,
) -> Result<(), TestCaseError>
where
    D: InverseDynamics<N> + Clone + 'static,
    M: Mechanism<N> + Clone + 'static,
{
    let [x, xdot, xddot] = motion.map(pkm_kinematics::Vector::<N>::from);
    let mode = WorkingMode(mode % mechanism.working_mode_count());
    let m = mechanism.clone();
    check(
        &format!("MotionState::from_operational({name})"),
        &(motion, mode),
        move || MotionState::from_operational(&m, x, xdot, xddot, mode),
    )?;
    let Ok(state) = MotionState::from_operational(mechanism, x, xdot, xddot, mode) else {
        return Ok(());
    };
    let input = (motion, mode, &wrenches);
    let (d, s, w) = (model.clone(), state, wrenches.clone());
    check(&format!("{name}::evaluate"), &input, move || {
        d.evaluate(&s, &w)
    })?;
    let (d, s, w) = (model.clone(), state, wrenches.clone());
    check(&format!("{name}::actuator_forces"), &input, move || {
        d.actuator_forces(&s, &w)
    })?;
    let (d, s) = (model.clone(), state);
    check(&format!("{name}::kinetic_energy"), &input, move || {
        d.kinetic_energy(&s)
    })?;
    let (d, s) = (model.clone(), state);
    check(&format!("{name}::potential_energy"), &input, move || {
        d.potential_energy(&s)
    })?;
    let (d, s) = (model.clone(), state);
    check(&format!("{name}::shaking_force"), &input, move || {
        d.shaking_force(&s)
    })?;
    let (d, s) = (model.clone(), state);
    check(&format!("{name}::joint_mass_matrix"), &input, move || {
        d.joint_mass_matrix(&s)
    })?;
    let (d, s) = (model.clone(), state);
    check(
        &format!("{name}::operational_mass_matrix"),
        &input,
        move || d.operational_mass_matrix(&s),
    )?;
    Ok(())
}

/// A position within `reach` of the origin most of the time, with any velocity and
/// acceleration.
fn motion(reach: f64) -> impl Strategy<Value = [[f64; 3]; 3]> {
    (vec3(around(-reach, reach)), vec3(float()), vec3(float())).prop_map(|(x, v, a)| [x, v, a])
}

fn wrench(bodies: usize) -> impl Strategy<Value = Option<ExternalWrench>> {
    (
        0..bodies + 1,
        vec3(around(-0.5, 0.5)),
        vec3(float()),
        vec3(float()),
    )
        .prop_map(|(body, p, f, m)| {
            ExternalWrench::new(body, Vector3::from(p), Vector3::from(f), Vector3::from(m)).ok()
        })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn rigid_bodies(
        mass in positive(),
        com in vec3(float()),
        inertia in prop::array::uniform9(float()),
        cylinder in (positive(), positive(), 0_usize..4),
        pose in vec3(float()),
    ) {
        let (c, i) = (Vector3::from(com), Matrix3::from_row_slice(&inertia));
        let summary = |b: RigidBody| (b.mass(), b.centre_of_mass(), b.inertia(), b.principal_moments());
        check("RigidBody::new", &(mass, com, inertia), move || RigidBody::new(mass, c, i).map(summary))?;
        check("RigidBody::point_mass", &(mass, com), move || RigidBody::point_mass(mass, c).map(summary))?;
        let (radius, length, axis) = cylinder;
        check("RigidBody::cylinder", &(mass, cylinder, com), move || {
            RigidBody::cylinder(mass, radius, length, c, axis).map(summary)
        })?;
        check("RigidBody::cylinder_from_density", &(mass, cylinder, com), move || {
            RigidBody::cylinder_from_density(mass, radius, length, c, axis).map(summary)
        })?;
        let t = Vector3::from(pose);
        check("RigidBody::assembled", &(mass, com, pose), move || {
            let part = RigidBody::point_mass(mass, c)?;
            let moved = Isometry3::new(t, t);
            RigidBody::assembled(&[(part, Isometry3::identity()), (part, moved)]).map(summary)
        })?;
    }

    #[test]
    fn prr3_dynamics(
        masses in [near(0.026), near(0.023), near(7850.0), near(0.34)],
        gravity in vec3(float()),
        motion in motion(0.3),
        mode in 0_u32..8,
        w in wrench(4),
    ) {
        let robot = Prr3::new(1.412, 0.319, 0.620).map_err(|e| TestCaseError::fail(e.to_string()))?;
        check("Prr3Masses::new / Prr3Dynamics::new", &masses, move || {
            let m = Prr3Masses::new(masses[0], masses[1], masses[2], masses[3])?;
            Prr3Dynamics::new(robot, m).map(|d| d.moving_mass())
        })?;
        let g = Vector3::from(gravity);
        check("Gravity::new", &gravity, move || Gravity::new(g).map(|g| g.vector()))?;
        let Ok(m) = Prr3Masses::new(masses[0], masses[1], masses[2], masses[3]) else { return Ok(()) };
        let Ok(model) = Prr3Dynamics::new(robot, m) else { return Ok(()) };
        let model = match Gravity::new(g) { Ok(g) => model.with_gravity(g), Err(_) => model };
        dynamics_calls("Prr3Dynamics", &model, &robot, motion, mode, w.into_iter().collect())?;
    }

    #[test]
    fn orthoglide_dynamics(
        masses in ([near(0.300), near(0.248), near(0.095), near(0.117), near(0.095), near(0.010), near(0.932)], float()),
        motion in motion(0.1),
        w in wrench(20),
    ) {
        let (m, side_gyration_radius) = masses;
        let masses = OrthoglideMasses {
            actuator: m[0],
            foot: m[1],
            foot_side: m[2],
            bar: m[3],
            platform_side: m[4],
            platform_link: m[5],
            platform: m[6],
            side_gyration_radius,
        };
        let robot = Orthoglide::orthoglide_3axis().map_err(|e| TestCaseError::fail(e.to_string()))?;
        let r = robot;
        check("OrthoglideDynamics::new", &masses, move || {
            OrthoglideDynamics::new(r, masses).map(|d| *d.masses())
        })?;
        let Ok(model) = OrthoglideDynamics::new(robot, masses) else { return Ok(()) };
        dynamics_calls("OrthoglideDynamics", &model, &robot, motion, 0, w.into_iter().collect())?;
        let [x, xdot, xddot] = motion.map(Vector3::from);
        check("OrthoglideDynamics::evaluate_with_leg_forces", &motion, move || {
            let state = MotionState::from_operational(&robot, x, xdot, xddot, WorkingMode(0))?;
            model.evaluate_with_leg_forces(&state, &[])
        })?;
    }

    #[test]
    fn wrist_dynamics(
        angles in [around(-3.0, 3.0), around(-1.5, 1.5)],
        rates in [float(), float()],
        accelerations in [float(), float()],
        mode in 0_u32..4,
    ) {
        let input = (angles, rates, accelerations, mode);
        check("WristDynamics::evaluate_direction", &input, move || {
            let d = direction_motion(
                &Vector2::from(angles),
                &Vector2::from(rates),
                &Vector2::from(accelerations),
            )?;
            WristDynamics::orthoglide()?.evaluate_direction(&d, WorkingMode(mode), &[])
        })?;
    }

    #[test]
    fn cutting_wrenches(
        forces in vec3(float()),
        axis in vec3(around(-1.0, 1.0)),
        feed in vec3(around(-1.0, 1.0)),
        point in vec3(float()),
    ) {
        let f = CuttingForces { feed: forces[0], axial: forces[1], radial: forces[2] };
        let input = (forces, axis, feed, point);
        check("cutting_wrench", &input, move || {
            cutting_wrench(0, Vector3::from(point), &Vector3::from(axis), &Vector3::from(feed), &f)
                .map(|w| (w.point(), w.force(), w.moment()))
        })?;
    }
}
