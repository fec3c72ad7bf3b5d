//! Test fixtures shared by the integration tests: a planar 2R arm with a closed-form
//! Lagrangian model, a frame-rotation wrapper, and generic checks that any
//! `InverseDynamics` implementation must pass.
#![allow(dead_code)]

use nalgebra::{Matrix2, Rotation3, SMatrix, Vector2, Vector3};
use pkm_dynamics::OrthoglideDynamics;
use pkm_dynamics::{
    BodyKinematics, BodyMotion, ExternalWrench, Gravity, InverseDynamics, MotionState, Result,
    RigidBody,
};
use pkm_kinematics::trajectory::{ToolTrajectory, TrajectoryI, TrajectoryII};
use pkm_kinematics::{
    CoordinateKind, Jacobians, JointLimits, KinematicsError, Matrix, Mechanism, NewtonSettings,
    Vector, WorkingMode,
};

/// A planar serial 2R arm seen as a 2-dof "mechanism": `x` = end point, `q` = joint angles,
/// loop closure `f = x - fk(q)` (so `A = 1`, `B = J_serial`).
#[derive(Clone, Copy, Debug)]
pub struct Arm2R {
    pub l1: f64,
    pub l2: f64,
}

impl Arm2R {
    pub fn fk(&self, q: &Vector<2>) -> Vector<2> {
        Vector2::new(
            self.l1 * q[0].cos() + self.l2 * (q[0] + q[1]).cos(),
            self.l1 * q[0].sin() + self.l2 * (q[0] + q[1]).sin(),
        )
    }

    pub fn serial_jacobian(&self, q: &Vector<2>) -> Matrix<2> {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        Matrix2::new(
            -self.l1 * s1 - self.l2 * s12,
            -self.l2 * s12,
            self.l1 * c1 + self.l2 * c12,
            self.l2 * c12,
        )
    }

    /// `Jdot qdot` (m/s^2), so that `xddot = J qddot + Jdot qdot`.
    pub fn jdot_qdot(&self, q: &Vector<2>, qdot: &Vector<2>) -> Vector<2> {
        let w1 = qdot[0];
        let w12 = qdot[0] + qdot[1];
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        Vector2::new(
            -self.l1 * c1 * w1 * w1 - self.l2 * c12 * w12 * w12,
            -self.l1 * s1 * w1 * w1 - self.l2 * s12 * w12 * w12,
        )
    }

    /// A consistent motion state from joint values.
    pub fn state(&self, q: Vector<2>, qdot: Vector<2>, qddot: Vector<2>) -> MotionState<2> {
        let j = self.serial_jacobian(&q);
        MotionState::new(
            self.fk(&q),
            j * qdot,
            j * qddot + self.jdot_qdot(&q, &qdot),
            q,
            qdot,
            qddot,
        )
        .unwrap()
    }
}

impl Mechanism<2> for Arm2R {
    fn operational_kinds(&self) -> [CoordinateKind; 2] {
        [CoordinateKind::Linear; 2]
    }
    fn joint_kinds(&self) -> [CoordinateKind; 2] {
        [CoordinateKind::Angular; 2]
    }
    fn working_mode_count(&self) -> u32 {
        2
    }
    fn inverse_kinematics(
        &self,
        x: &Vector<2>,
        mode: WorkingMode,
    ) -> pkm_kinematics::Result<Vector<2>> {
        let d2 = x.norm_squared();
        let c2 = (d2 - self.l1 * self.l1 - self.l2 * self.l2) / (2.0 * self.l1 * self.l2);
        if c2.abs() > 1.0 {
            return Err(KinematicsError::Unreachable {
                leg: 0,
                deficit: c2.abs() - 1.0,
            });
        }
        let sign = if mode.0 == 0 { 1.0 } else { -1.0 };
        let q2 = sign * c2.acos();
        let q1 = x.y.atan2(x.x) - (self.l2 * q2.sin()).atan2(self.l1 + self.l2 * q2.cos());
        Ok(Vector2::new(q1, q2))
    }
    fn forward_kinematics(&self, q: &Vector<2>) -> pkm_kinematics::Result<Vec<Vector<2>>> {
        Ok(vec![self.fk(q)])
    }
    fn loop_closure(&self, x: &Vector<2>, q: &Vector<2>) -> Vector<2> {
        x - self.fk(q)
    }
    fn jacobians(&self, _x: &Vector<2>, q: &Vector<2>) -> pkm_kinematics::Result<Jacobians<2>> {
        Ok(Jacobians {
            a: Matrix2::identity(),
            b: self.serial_jacobian(q),
        })
    }
    fn joint_limits(&self) -> JointLimits<2> {
        JointLimits::unbounded()
    }
    fn characteristic_length(&self) -> f64 {
        self.l1 + self.l2
    }
}

/// The 2R arm with two slender rods (radius `radius`) and a gravity field in its plane.
pub struct ArmDynamics {
    pub arm: Arm2R,
    pub m1: f64,
    pub m2: f64,
    pub bodies: [RigidBody; 2],
    pub gravity: Gravity,
}

impl ArmDynamics {
    pub fn new(arm: Arm2R, m1: f64, m2: f64, radius: f64, g: f64) -> Self {
        let rod = |m: f64, l: f64| {
            RigidBody::cylinder(m, radius, l, Vector3::new(0.5 * l, 0.0, 0.0), 0).unwrap()
        };
        Self {
            arm,
            m1,
            m2,
            bodies: [rod(m1, arm.l1), rod(m2, arm.l2)],
            gravity: Gravity::new(Vector3::new(0.0, -g, 0.0)).unwrap(),
        }
    }

    /// Closed-form Lagrangian inverse dynamics of the planar 2R arm (rods, gravity `-y`):
    /// `tau = M(q) qddot + C(q, qdot) qdot + G(q)`.
    pub fn lagrangian_torques(
        &self,
        q: &Vector<2>,
        qdot: &Vector<2>,
        qddot: &Vector<2>,
    ) -> Vector<2> {
        let (l1, l2) = (self.arm.l1, self.arm.l2);
        let (lc1, lc2) = (0.5 * l1, 0.5 * l2);
        let i1 = self.bodies[0].inertia()[(2, 2)];
        let i2 = self.bodies[1].inertia()[(2, 2)];
        let (m1, m2) = (self.m1, self.m2);
        let g = -self.gravity.vector().y;
        let (s2, c2) = q[1].sin_cos();
        let m11 = m1 * lc1 * lc1 + i1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i2;
        let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
        let m22 = m2 * lc2 * lc2 + i2;
        let h = m2 * l1 * lc2 * s2;
        let c1 = q[0].cos();
        let c12 = (q[0] + q[1]).cos();
        let g1 = (m1 * lc1 + m2 * l1) * g * c1 + m2 * lc2 * g * c12;
        let g2 = m2 * lc2 * g * c12;
        Vector2::new(
            m11 * qddot[0] + m12 * qddot[1] - h * (2.0 * qdot[0] * qdot[1] + qdot[1] * qdot[1])
                + g1,
            m12 * qddot[0] + m22 * qddot[1] + h * qdot[0] * qdot[0] + g2,
        )
    }
}

fn about_z(angle: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), angle)
}

impl BodyKinematics<2> for ArmDynamics {
    type Mechanism = Arm2R;
    fn mechanism(&self) -> &Arm2R {
        &self.arm
    }
    fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }
    fn for_each_body_motion(
        &self,
        state: &MotionState<2>,
        visit: &mut dyn FnMut(usize, &BodyMotion<2>),
    ) -> Result<()> {
        let (q, qd, qdd) = (state.q(), state.qdot(), state.qddot());
        let (s1, c1) = q[0].sin_cos();
        let l1 = self.arm.l1;
        let mut j1 = SMatrix::<f64, 3, 2>::zeros();
        j1[(2, 0)] = 1.0;
        visit(
            0,
            &BodyMotion::rotating(
                about_z(q[0]),
                Vector3::new(0.0, 0.0, qd[0]),
                Vector3::new(0.0, 0.0, qdd[0]),
                j1,
            ),
        );
        let mut j2 = SMatrix::<f64, 6, 2>::zeros();
        j2[(2, 0)] = 1.0;
        j2[(2, 1)] = 1.0;
        j2[(3, 0)] = -l1 * s1;
        j2[(4, 0)] = l1 * c1;
        visit(
            1,
            &BodyMotion {
                rotation: about_z(q[0] + q[1]),
                origin: Vector3::new(l1 * c1, l1 * s1, 0.0),
                angular_velocity: Vector3::new(0.0, 0.0, qd[0] + qd[1]),
                linear_velocity: Vector3::new(-l1 * s1, l1 * c1, 0.0) * qd[0],
                angular_acceleration: Vector3::new(0.0, 0.0, qdd[0] + qdd[1]),
                linear_acceleration: Vector3::new(-l1 * s1, l1 * c1, 0.0) * qdd[0]
                    - Vector3::new(l1 * c1, l1 * s1, 0.0) * (qd[0] * qd[0]),
                jacobian: j2,
            },
        );
        Ok(())
    }
}

impl InverseDynamics<2> for ArmDynamics {
    fn gravity(&self) -> Gravity {
        self.gravity
    }
}

/// Any model seen from a base frame rotated by `rotation`, gravity rotated with it.
pub struct Rotated<'a, D> {
    pub inner: &'a D,
    pub rotation: Rotation3<f64>,
}

impl<const N: usize, D: InverseDynamics<N>> BodyKinematics<N> for Rotated<'_, D> {
    type Mechanism = D::Mechanism;
    fn mechanism(&self) -> &D::Mechanism {
        self.inner.mechanism()
    }
    fn bodies(&self) -> &[RigidBody] {
        self.inner.bodies()
    }
    fn for_each_body_motion(
        &self,
        state: &MotionState<N>,
        visit: &mut dyn FnMut(usize, &BodyMotion<N>),
    ) -> Result<()> {
        self.inner
            .for_each_body_motion(state, &mut |i, m| visit(i, &m.rotated(&self.rotation)))
    }
}

impl<const N: usize, D: InverseDynamics<N>> InverseDynamics<N> for Rotated<'_, D> {
    fn gravity(&self) -> Gravity {
        Gravity::new(self.rotation * self.inner.gravity().vector()).unwrap()
    }
}

/// Rotates the force and moment of wrenches (points are in body frames and do not change).
pub fn rotate_wrenches(
    wrenches: &[ExternalWrench],
    rotation: &Rotation3<f64>,
) -> Vec<ExternalWrench> {
    wrenches
        .iter()
        .map(|w| {
            ExternalWrench::new(
                w.body(),
                w.point(),
                rotation * w.force(),
                rotation * w.moment(),
            )
            .unwrap()
        })
        .collect()
}

/// Relative difference `|a - b| / max(|b|, floor)`.
pub fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

/// The power balance at `state`: `tau . qdot = dE/dt - P_ext`, relative to the largest term.
pub fn power_balance_error<const N: usize, D: InverseDynamics<N>>(
    model: &D,
    state: &MotionState<N>,
    wrenches: &[ExternalWrench],
) -> f64 {
    let s = model.evaluate(state, wrenches).unwrap();
    let lhs = s.actuator_power(state);
    let rhs = s.energy_rate - s.external_power;
    let scale = lhs
        .abs()
        .max(s.energy_rate.abs())
        .max(s.external_power.abs())
        .max(1e-12);
    (lhs - rhs).abs() / scale
}

/// A trajectory: time to `(x, xdot, xddot)`.
pub type Path<'a, const N: usize> = &'a dyn Fn(f64) -> (Vector<N>, Vector<N>, Vector<N>);

/// Central finite differences in time of the total energy and of the linear momentum at `t`,
/// against the analytic energy rate and shaking force. Returns the two relative errors.
pub fn time_derivative_errors<const N: usize, D: InverseDynamics<N>>(
    model: &D,
    path: Path<'_, N>,
    mode: WorkingMode,
    t: f64,
    h: f64,
) -> (f64, f64) {
    let state_at = |t: f64| {
        let (x, xd, xdd) = path(t);
        MotionState::from_operational(model.mechanism(), x, xd, xdd, mode).unwrap()
    };
    let (plus, minus, now) = (state_at(t + h), state_at(t - h), state_at(t));
    let sp = model.evaluate(&plus, &[]).unwrap();
    let sm = model.evaluate(&minus, &[]).unwrap();
    let s = model.evaluate(&now, &[]).unwrap();
    let energy = |s: &pkm_dynamics::DynamicsSample<N>| s.kinetic_energy + s.potential_energy;
    let rate_fd = (energy(&sp) - energy(&sm)) / (2.0 * h);
    let momentum_fd = (sp.linear_momentum - sm.linear_momentum) / (2.0 * h);
    let power_terms: f64 = s
        .actuator_forces
        .iter()
        .zip(now.qdot().iter())
        .map(|(f, v)| (f * v).abs())
        .sum();
    let e_scale = s.energy_rate.abs().max(power_terms).max(1e-9);
    let f_scale = s.shaking_force.norm().max(1e-9);
    (
        (rate_fd - s.energy_rate).abs() / e_scale,
        (momentum_fd - s.shaking_force).norm() / f_scale,
    )
}

/// At rest, the actuator forces equal the gradient of the potential energy with respect to
/// the actuated coordinates (central differences, forward kinematics by Newton from `x`).
/// Returns the relative error.
pub fn statics_error<const N: usize, D: InverseDynamics<N>>(
    model: &D,
    state: &MotionState<N>,
    h: f64,
) -> f64 {
    let rest = state.at_rest();
    let tau = model.actuator_forces(&rest, &[]).unwrap();
    let mech = model.mechanism();
    let potential = |q: Vector<N>| {
        let x = mech
            .forward_kinematics_near(&q, rest.x(), NewtonSettings::default())
            .unwrap();
        let s = MotionState::new(
            x,
            Vector::<N>::zeros(),
            Vector::<N>::zeros(),
            q,
            Vector::<N>::zeros(),
            Vector::<N>::zeros(),
        )
        .unwrap();
        model.potential_energy(&s).unwrap()
    };
    let mut grad = Vector::<N>::zeros();
    for i in 0..N {
        let mut dq = Vector::<N>::zeros();
        dq[i] = h;
        grad[i] = (potential(rest.q() + dq) - potential(rest.q() - dq)) / (2.0 * h);
    }
    (tau - grad).norm() / tau.norm().max(1e-12)
}

/// `T = qdot^T M_q qdot / 2` and `T = xdot^T M_x xdot / 2`; returns the two relative errors.
pub fn mass_matrix_errors<const N: usize, D: InverseDynamics<N>>(
    model: &D,
    state: &MotionState<N>,
) -> (f64, f64) {
    let t = model.kinetic_energy(state).unwrap();
    let mq = model.joint_mass_matrix(state).unwrap();
    let mx = model.operational_mass_matrix(state).unwrap();
    let tq = 0.5 * state.qdot().dot(&(mq * state.qdot()));
    let tx = 0.5 * state.xdot().dot(&(mx * state.xdot()));
    (rel(tq, t, 1e-12), rel(tx, t, 1e-12))
}

/// Traj-I phi = 90 and 45 deg and Traj-II gamma = 45 deg (fig. 3.33) of radius `radius`
/// about the workspace centre of `model`.
pub fn orthoglide_trajectories(
    model: &OrthoglideDynamics,
    radius: f64,
) -> Vec<Box<dyn ToolTrajectory>> {
    let c = model.mechanism().workspace().centre();
    vec![
        Box::new(TrajectoryI::new(c, radius, 90f64.to_radians(), 1.0).unwrap()),
        Box::new(TrajectoryI::new(c, radius, 45f64.to_radians(), 1.0).unwrap()),
        Box::new(TrajectoryII::new(c, radius, 45f64.to_radians(), 1.0).unwrap()),
    ]
}

/// `count` motion states of `model` along `traj` in working mode 0.
pub fn orthoglide_states(
    model: &OrthoglideDynamics,
    traj: &dyn ToolTrajectory,
    count: usize,
) -> Vec<MotionState<3>> {
    traj.sample_tool(count)
        .unwrap()
        .iter()
        .map(|s| {
            MotionState::from_operational(
                model.mechanism(),
                s.tip.x,
                s.tip.xdot,
                s.tip.xddot,
                WorkingMode(0),
            )
            .unwrap()
        })
        .collect()
}
