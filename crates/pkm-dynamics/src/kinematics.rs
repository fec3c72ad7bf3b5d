//! The [`BodyKinematics`] capability: the motion of every moving body of a mechanism.

use nalgebra::{Matrix3, Rotation3, SMatrix, Vector3};
use pkm_kinematics::Mechanism;

use crate::body::RigidBody;
use crate::error::Result;
use crate::state::MotionState;

/// Pose, twist, acceleration and velocity Jacobian of one body, in the base frame.
///
/// The twist is that of the body-frame origin `O_b`: angular velocity `omega` and linear
/// velocity `v_O`. The Jacobian maps the actuated joint rates onto it:
/// `[omega; v_O] = jacobian * qdot` (rows 0-2 angular, rows 3-5 linear).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyMotion<const N: usize> {
    /// Orientation of the body frame in the base frame (body to base).
    pub rotation: Rotation3<f64>,
    /// Position of the body-frame origin in the base frame (m).
    pub origin: Vector3<f64>,
    /// Angular velocity (rad/s, base frame).
    pub angular_velocity: Vector3<f64>,
    /// Velocity of the body-frame origin (m/s, base frame).
    pub linear_velocity: Vector3<f64>,
    /// Angular acceleration (rad/s^2, base frame).
    pub angular_acceleration: Vector3<f64>,
    /// Acceleration of the body-frame origin (m/s^2, base frame).
    pub linear_acceleration: Vector3<f64>,
    /// Velocity Jacobian with respect to the actuated rates (rows: angular, then linear).
    pub jacobian: SMatrix<f64, 6, N>,
}

impl<const N: usize> BodyMotion<N> {
    /// A body in pure translation (identity orientation, zero angular motion) whose origin is
    /// at `origin` with velocity `velocity`, acceleration `acceleration` and linear velocity
    /// Jacobian `linear_jacobian` (`v_O = linear_jacobian * qdot`).
    #[must_use]
    pub fn translating(
        origin: Vector3<f64>,
        velocity: Vector3<f64>,
        acceleration: Vector3<f64>,
        linear_jacobian: SMatrix<f64, 3, N>,
    ) -> Self {
        let mut jacobian = SMatrix::<f64, 6, N>::zeros();
        jacobian.fixed_rows_mut::<3>(3).copy_from(&linear_jacobian);
        Self {
            rotation: Rotation3::identity(),
            origin,
            angular_velocity: Vector3::zeros(),
            linear_velocity: velocity,
            angular_acceleration: Vector3::zeros(),
            linear_acceleration: acceleration,
            jacobian,
        }
    }

    /// A body turning about the base origin, which it keeps fixed (a spherical wrist, the
    /// first link of a serial arm): orientation `rotation`, angular velocity
    /// `angular_velocity`, acceleration `angular_acceleration` and angular velocity Jacobian
    /// `angular_jacobian` (`omega = angular_jacobian * qdot`); the body-frame origin is the
    /// base origin.
    #[must_use]
    pub fn rotating(
        rotation: Rotation3<f64>,
        angular_velocity: Vector3<f64>,
        angular_acceleration: Vector3<f64>,
        angular_jacobian: SMatrix<f64, 3, N>,
    ) -> Self {
        let zero = Vector3::zeros();
        let mut motion = Self::translating(zero, zero, zero, SMatrix::zeros());
        motion.rotation = rotation;
        motion.angular_velocity = angular_velocity;
        motion.angular_acceleration = angular_acceleration;
        motion
            .jacobian
            .fixed_rows_mut::<3>(0)
            .copy_from(&angular_jacobian);
        motion
    }

    /// Angular rows of the Jacobian: `omega = J_omega qdot`.
    #[must_use]
    pub fn angular_jacobian(&self) -> SMatrix<f64, 3, N> {
        self.jacobian.fixed_rows::<3>(0).into_owned()
    }

    /// Position in the base frame of the point `p` given in the body frame (m).
    #[must_use]
    pub fn point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.origin + self.rotation * p
    }

    /// Velocity (m/s) of the point `p` fixed to the body (body frame).
    #[must_use]
    pub fn point_velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.linear_velocity + self.angular_velocity.cross(&(self.rotation * p))
    }

    /// Acceleration (m/s^2) of the point `p` fixed to the body (body frame):
    /// `a_O + alpha x r + omega x (omega x r)`.
    #[must_use]
    pub fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let r = self.rotation * p;
        let w = self.angular_velocity;
        self.linear_acceleration + self.angular_acceleration.cross(&r) + w.cross(&w.cross(&r))
    }

    /// Velocity Jacobian of the point `p` fixed to the body (body frame):
    /// `J_p = J_v - [r]x J_omega` with `r = R p`.
    #[must_use]
    pub fn point_jacobian(&self, p: &Vector3<f64>) -> SMatrix<f64, 3, N> {
        let r = self.rotation * p;
        self.jacobian.fixed_rows::<3>(3) - r.cross_matrix() * self.jacobian.fixed_rows::<3>(0)
    }

    /// The same motion seen from a base frame rotated by `rotation` (new = rotation * old).
    #[must_use]
    pub fn rotated(&self, rotation: &Rotation3<f64>) -> Self {
        let r = rotation.matrix();
        let mut jacobian = self.jacobian;
        let angular = r * self.jacobian.fixed_rows::<3>(0);
        let linear = r * self.jacobian.fixed_rows::<3>(3);
        jacobian.fixed_rows_mut::<3>(0).copy_from(&angular);
        jacobian.fixed_rows_mut::<3>(3).copy_from(&linear);
        Self {
            rotation: rotation * self.rotation,
            origin: rotation * self.origin,
            angular_velocity: rotation * self.angular_velocity,
            linear_velocity: rotation * self.linear_velocity,
            angular_acceleration: rotation * self.angular_acceleration,
            linear_acceleration: rotation * self.linear_acceleration,
            jacobian,
        }
    }

    /// Inertia tensor of `body` about its centre of mass, in base axes: `R I R^T`.
    #[must_use]
    pub fn world_inertia(&self, body: &RigidBody) -> Matrix3<f64> {
        let r = self.rotation.matrix();
        r * body.inertia() * r.transpose()
    }
}

/// The motion of every moving body of a mechanism for a given motion state: what lets one
/// generic inverse-dynamics routine serve every mechanism (see
/// [`InverseDynamics`](crate::InverseDynamics)).
///
/// # Contract
/// * [`for_each_body_motion`](Self::for_each_body_motion) calls `visit(index, motion)` exactly
///   once per body, for `index` in `0..bodies().len()`, in order.
/// * The Jacobian is consistent with the twist: `[omega; v_O] = jacobian * qdot`, and the
///   accelerations are the time derivatives of the twist along the motion. The tests of this
///   crate check both (power balance against the time derivative of the energy).
/// * Actuator rotors that spin with a reduction ratio are bodies like the others (angular
///   velocity `eta qdot_i` about their axis), so that their inertia enters every result.
pub trait BodyKinematics<const N: usize>: Send + Sync {
    /// The kinematic model the bodies belong to.
    type Mechanism: Mechanism<N>;

    /// The kinematic model.
    fn mechanism(&self) -> &Self::Mechanism;

    /// Mass properties of the moving bodies, in their body frames; the index of a body in
    /// this slice is the one used by [`ExternalWrench`](crate::ExternalWrench).
    fn bodies(&self) -> &[RigidBody];

    /// Computes the motion of every body at `state` and hands it to `visit` (see the
    /// contract). Allocates nothing.
    ///
    /// # Errors
    /// Whatever the mechanism's models report (non-finite input, unreachable pose...).
    fn for_each_body_motion(
        &self,
        state: &MotionState<N>,
        visit: &mut dyn FnMut(usize, &BodyMotion<N>),
    ) -> Result<()>;

    /// The motion of every body at `state`, collected in a vector (a convenience that
    /// allocates).
    ///
    /// # Errors
    /// Those of [`for_each_body_motion`](Self::for_each_body_motion).
    fn body_motions(&self, state: &MotionState<N>) -> Result<Vec<BodyMotion<N>>> {
        let mut motions = Vec::with_capacity(self.bodies().len());
        self.for_each_body_motion(state, &mut |_, motion| motions.push(*motion))?;
        Ok(motions)
    }
}
