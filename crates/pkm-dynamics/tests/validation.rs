//! The contract checks of `pkm_dynamics::validation` (issue 15 item 5): they pass for the
//! hand-written models and for every shipped description with bodies, and each fails on a
//! deliberately broken model.

use std::path::PathBuf;

use nalgebra::Vector3;
use pkm_dynamics::inverse::virtual_work;
use pkm_dynamics::mechanisms::wrist::WristDynamics;
use pkm_dynamics::validation::{
    BodyKinematicsReport, StateAt, Worst, body_kinematics, energy_balance,
};
use pkm_dynamics::{
    BodyKinematics, BodyMotion, ChainDynamics, DynamicsSample, ExternalWrench, Gravity,
    InverseDynamics, MotionState, OrthoglideDynamics, Prr3Dynamics, Prr3Masses, Result, RigidBody,
};
use pkm_kinematics::chain::{ChainMechanism, ChainModel};
use pkm_kinematics::mechanisms::wrist::DirectionMotion;
use pkm_kinematics::trajectory::{ToolTrajectory, TrajectoryII};
use pkm_kinematics::{Mechanism, Prr3, SphericalWrist, Vector, WorkingMode};

/// Finite-difference step (s) and tolerance of every check here.
const H: f64 = 1e-5;
const TOLERANCE: f64 = 1e-6;

fn chain<const N: usize>(name: &str, gravity: Gravity) -> ChainDynamics<N> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../examples/mechanisms/{name}.toml"));
    let model = ChainModel::from_toml_file(&path).unwrap();
    ChainDynamics::new(ChainMechanism::new(model).unwrap(), gravity).unwrap()
}

/// A smooth motion about `centre`: coordinate `j` is `centre_j + amplitude_j sin(w_j t + j)`.
fn lissajous<const N: usize>(
    centre: Vector<N>,
    amplitude: Vector<N>,
) -> impl Fn(f64) -> (Vector<N>, Vector<N>, Vector<N>) {
    move |t| {
        let w = |j: usize| 2.0 + j as f64;
        let x = Vector::<N>::from_fn(|j, _| centre[j] + amplitude[j] * (w(j) * t + j as f64).sin());
        let xd = Vector::<N>::from_fn(|j, _| amplitude[j] * w(j) * (w(j) * t + j as f64).cos());
        let xdd =
            Vector::<N>::from_fn(|j, _| -amplitude[j] * w(j) * w(j) * (w(j) * t + j as f64).sin());
        (x, xd, xdd)
    }
}

/// The states of `mechanism` along `path` in working mode `mode`.
fn along<'a, const N: usize, M: Mechanism<N>>(
    mechanism: &'a M,
    path: impl Fn(f64) -> (Vector<N>, Vector<N>, Vector<N>) + 'a,
    mode: WorkingMode,
) -> impl Fn(f64) -> Result<MotionState<N>> + 'a {
    move |t| {
        let (x, xd, xdd) = path(t);
        MotionState::from_operational(mechanism, x, xd, xdd, mode)
    }
}

fn times() -> Vec<f64> {
    (0..12).map(|k| 0.083 * k as f64 + 0.01).collect()
}

/// Runs both checks, asserts they pass and prints the worst errors for the record.
fn assert_contract<const N: usize, D: InverseDynamics<N>>(
    name: &str,
    model: &D,
    motion: StateAt<'_, N>,
) {
    let kin = body_kinematics(model, motion, &times(), H).unwrap();
    let energy = energy_balance(model, motion, &times(), H, &[]).unwrap();
    assert!(kin.passes(TOLERANCE), "{name}: {kin:?}");
    assert!(energy.passes(TOLERANCE), "{name}: {energy:?}");
    println!(
        "{name}: twist {:.1e}, acceleration {:.1e}, jacobian {:.1e}, energy {:.1e}",
        kin.twist.error, kin.acceleration.error, kin.jacobian.error, energy.balance.error
    );
}

/// `ChainDynamics::evaluate` (the spatial recursion per leg coordinate) against the generic
/// virtual work over its body motions, with a wrench (force off the body origin and a
/// moment) on every body, at the states of `motion`: every term of the sample to 1e-10
/// relative to the largest of its kind.
fn assert_fused_is_the_virtual_work<const N: usize>(
    name: &str,
    model: &ChainDynamics<N>,
    motion: StateAt<'_, N>,
) {
    let wrenches = (0..model.bodies().len())
        .map(|b| {
            let k = b as f64;
            ExternalWrench::new(
                b,
                Vector3::new(0.01 * k, -0.02, 0.03),
                Vector3::new(1.0 + k, -2.0, 0.5 * k),
                Vector3::new(0.1, 0.2 * k, -0.3),
            )
            .unwrap()
        })
        .collect::<Vec<_>>();
    for t in times() {
        let state = motion(t).unwrap();
        for loads in [&[][..], &wrenches[..]] {
            let fused = model.evaluate(&state, loads).unwrap();
            let generic = virtual_work(model, &state, loads).unwrap();
            let energy = generic
                .kinetic_energy
                .abs()
                .max(generic.potential_energy.abs());
            let power = generic.energy_rate.abs().max(generic.external_power.abs());
            let pairs = [
                (
                    (fused.actuator_forces - generic.actuator_forces).amax(),
                    generic.actuator_forces.amax(),
                ),
                (
                    (fused.kinetic_energy - generic.kinetic_energy).abs(),
                    energy,
                ),
                (
                    (fused.potential_energy - generic.potential_energy).abs(),
                    energy,
                ),
                ((fused.energy_rate - generic.energy_rate).abs(), power),
                ((fused.external_power - generic.external_power).abs(), power),
                (
                    (fused.shaking_force - generic.shaking_force).amax(),
                    generic.shaking_force.amax(),
                ),
                (
                    (fused.linear_momentum - generic.linear_momentum).amax(),
                    generic.linear_momentum.amax(),
                ),
            ];
            for (k, (d, scale)) in pairs.into_iter().enumerate() {
                assert!(
                    d <= 1e-10 * scale.max(1e-9),
                    "{name}, t = {t}, term {k}: {fused:?}\n{generic:?}"
                );
            }
        }
    }
}

fn vertical() -> Gravity {
    Gravity::new(Vector3::new(0.0, -9.81, 0.0)).unwrap()
}

fn prr3_hand() -> Prr3Dynamics {
    let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
    Prr3Dynamics::new(robot, Prr3Masses::new(0.026, 0.023, 7850.0, 0.34).unwrap())
        .unwrap()
        .with_gravity(vertical())
}

/// A motion of the 3-PRR of design I about its home pose.
fn prr3_path() -> impl Fn(f64) -> (Vector<3>, Vector<3>, Vector<3>) {
    lissajous(Vector3::new(-0.1, 0.0, 1.0), Vector3::new(0.04, 0.04, 0.05))
}

#[test]
fn hand_models_pass() {
    let prr3 = prr3_hand();
    let motion = along(prr3.mechanism(), prr3_path(), WorkingMode(0));
    assert_contract("3-PRR", &prr3, &motion);

    for model in [
        OrthoglideDynamics::orthoglide_3axis().unwrap(),
        OrthoglideDynamics::orthoglide_5axis().unwrap(),
    ] {
        let c = model.mechanism().workspace().centre();
        let radius = 0.15 * model.mechanism().link_length();
        let path = lissajous(c, Vector3::repeat(radius));
        let motion = along(model.mechanism(), path, WorkingMode(0));
        assert_contract("Orthoglide", &model, &motion);
    }

    let wrist = WristDynamics::orthoglide().unwrap();
    let traj = TrajectoryII::new(Vector3::zeros(), 0.15, 45f64.to_radians(), 1.0).unwrap();
    let mounting = SphericalWrist::orthoglide_mounting();
    let motion = |t: f64| {
        let s = traj.tool_state_at(t).unwrap();
        let direction = DirectionMotion {
            v: mounting * s.direction,
            v_dot: mounting * s.direction_rate,
            v_ddot: mounting * s.direction_acceleration,
        };
        wrist.state(&direction, WorkingMode(0))
    };
    assert_contract("wrist", &wrist, &motion);
}

#[test]
fn shipped_descriptions_with_bodies_pass() {
    let prr3 = chain::<3>("prr3_dynamics", vertical());
    let motion = along(prr3.mechanism(), prr3_path(), WorkingMode(0));
    assert_contract("prr3_dynamics", &prr3, &motion);
    assert_fused_is_the_virtual_work("prr3_dynamics", &prr3, &motion);

    let ortho = chain::<3>("orthoglide_dynamics", Gravity::down_z());
    let hand = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let c = hand.mechanism().workspace().centre();
    let motion = along(
        ortho.mechanism(),
        lissajous(c, Vector3::repeat(0.04)),
        WorkingMode(0),
    );
    assert_contract("orthoglide_dynamics", &ortho, &motion);
    assert_fused_is_the_virtual_work("orthoglide_dynamics", &ortho, &motion);

    let rrr3 = chain::<3>("rrr3_dynamics", vertical());
    let path = lissajous(Vector3::zeros(), Vector3::new(0.03, 0.03, 0.2));
    let motion = along(rrr3.mechanism(), path, WorkingMode(0));
    assert_contract("rrr3_dynamics", &rrr3, &motion);
    assert_fused_is_the_virtual_work("rrr3_dynamics", &rrr3, &motion);

    let delta = chain::<3>("delta_dynamics", Gravity::down_z());
    let path = lissajous(
        Vector3::new(0.0, 0.0, -0.45),
        Vector3::new(0.08, 0.08, 0.05),
    );
    let motion = along(delta.mechanism(), path, WorkingMode(0));
    assert_contract("delta_dynamics", &delta, &motion);
    assert_fused_is_the_virtual_work("delta_dynamics", &delta, &motion);
}

/// What a [`Broken`] model gets wrong about one body.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Fault {
    /// Drops the centripetal term `omega x (omega x r_c)` of the body's centre of mass.
    Centripetal,
    /// Reports the body frame without its turn (identity orientation).
    StaleFrame,
    /// Scales the angular rows of the body's Jacobian by 1.1.
    Jacobian,
    /// Forces from a doubled inertia of the body, energies from the right one (a specialized
    /// `evaluate` with a wrong inertia term).
    InertiaInForces,
}

/// The 3-PRR of design I with one fault on body `body` (a bar: it turns and its centre of
/// mass is off its frame's origin).
struct Broken {
    model: Prr3Dynamics,
    bodies: Vec<RigidBody>,
    body: usize,
    fault: Fault,
}

impl Broken {
    fn new(fault: Fault) -> Self {
        let model = prr3_hand();
        let body = 4;
        let mut bodies = model.bodies().to_vec();
        if fault == Fault::InertiaInForces {
            let b = bodies[body];
            bodies[body] = RigidBody::new(b.mass(), b.centre_of_mass(), b.inertia() * 2.0).unwrap();
        }
        Self {
            model,
            bodies,
            body,
            fault,
        }
    }
}

impl BodyKinematics<3> for Broken {
    type Mechanism = Prr3;
    fn mechanism(&self) -> &Prr3 {
        self.model.mechanism()
    }
    fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }
    fn for_each_body_motion(
        &self,
        state: &MotionState<3>,
        visit: &mut dyn FnMut(usize, &BodyMotion<3>),
    ) -> Result<()> {
        let centre = self.bodies[self.body].centre_of_mass();
        self.model
            .for_each_body_motion(state, &mut |index, motion| {
                let mut m = *motion;
                if index == self.body {
                    let (w, r) = (m.angular_velocity, m.rotation * centre);
                    match self.fault {
                        Fault::Centripetal => m.linear_acceleration -= w.cross(&w.cross(&r)),
                        Fault::StaleFrame => m.rotation = nalgebra::Rotation3::identity(),
                        Fault::Jacobian => {
                            let angular = m.jacobian.fixed_rows::<3>(0) * 1.1;
                            m.jacobian.fixed_rows_mut::<3>(0).copy_from(&angular);
                        }
                        Fault::InertiaInForces => {}
                    }
                }
                visit(index, &m);
            })
    }
}

impl InverseDynamics<3> for Broken {
    fn gravity(&self) -> Gravity {
        self.model.gravity()
    }
    fn evaluate(
        &self,
        state: &MotionState<3>,
        wrenches: &[ExternalWrench],
    ) -> Result<DynamicsSample<3>> {
        let mut sample = virtual_work(self, state, wrenches)?;
        if self.fault == Fault::InertiaInForces {
            let right = self.model.evaluate(state, wrenches)?;
            sample.kinetic_energy = right.kinetic_energy;
            sample.energy_rate = right.energy_rate;
        }
        Ok(sample)
    }
}

#[test]
fn each_check_fails_on_a_broken_model() {
    let ok = Broken::new(Fault::Jacobian);
    let motion = along(ok.mechanism(), prr3_path(), WorkingMode(0));
    let check = |fault| {
        let model = Broken::new(fault);
        (
            body_kinematics(&model, &motion, &times(), H).unwrap(),
            energy_balance(&model, &motion, &times(), H, &[]).unwrap(),
        )
    };

    // the motivation of issue 15: without the centripetal term the power balance of one
    // sample still holds to rounding, the energy difference does not
    let (kin, energy) = check(Fault::Centripetal);
    let broken = Broken::new(Fault::Centripetal);
    let mut balance = 0.0f64;
    for &t in &times() {
        let state = motion(t).unwrap();
        let s = broken.evaluate(&state, &[]).unwrap();
        balance = balance.max((s.actuator_power(&state) - s.energy_rate).abs());
    }
    println!("centripetal dropped: one-sample balance {balance:e} W, {energy:?}");
    assert!(balance < 1e-9, "{balance}");
    assert!(!energy.passes(TOLERANCE), "{energy:?}");
    assert!(!kin.acceleration.passes(TOLERANCE) && kin.acceleration.body == Some(4));
    assert!(kin.twist.passes(TOLERANCE) && kin.jacobian.passes(TOLERANCE));

    let (kin, _) = check(Fault::StaleFrame);
    assert!(
        !kin.twist.passes(TOLERANCE) && kin.twist.body == Some(4),
        "{kin:?}"
    );

    let (kin, energy) = check(Fault::Jacobian);
    assert!(
        !kin.jacobian.passes(TOLERANCE) && kin.jacobian.body == Some(4),
        "{kin:?}"
    );
    assert!(!energy.passes(TOLERANCE), "{energy:?}");

    let (kin, energy) = check(Fault::InertiaInForces);
    assert!(kin.passes(TOLERANCE));
    assert!(!energy.passes(TOLERANCE), "{energy:?}");
}

#[test]
fn a_nan_error_fails() {
    let nan = Worst {
        error: f64::NAN,
        ..Worst::default()
    };
    assert!(!nan.passes(1.0));
    assert!(
        !BodyKinematicsReport {
            jacobian: nan,
            ..BodyKinematicsReport::default()
        }
        .passes(1.0)
    );
}
