//! Platform pose and twists of each [`OperationalSpace`].

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};

use super::description::OperationalSpace;

/// A twist `(omega; v)`: angular velocity (rad/s) and the velocity (m/s) of the point it is
/// taken at, in base-frame components.
pub(crate) type Twist = Vector6<f64>;

fn rz(a: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a)
}

fn ry(a: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a)
}

fn rx(a: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), a)
}

impl OperationalSpace {
    /// Pose of the platform frame in the base frame at the operational coordinates `x` (as
    /// many as the space has: 3 planar, 3 translational, 2 pointing, 6 for a pose).
    #[must_use]
    pub fn pose(self, x: &[f64]) -> Isometry3<f64> {
        let (position, rotation) = match self {
            Self::Planar => (Vector3::new(x[0], x[1], 0.0), rz(x[2])),
            Self::Translational => (Vector3::new(x[0], x[1], x[2]), UnitQuaternion::identity()),
            Self::Pointing => (Vector3::zeros(), rz(x[0]) * ry(-x[1])),
            Self::Pose => (
                Vector3::new(x[0], x[1], x[2]),
                rz(x[5]) * ry(x[4]) * rx(x[3]),
            ),
        };
        Isometry3::from_parts(Translation3::from(position), rotation)
    }

    /// Angular velocity (rad/s) and velocity of the platform origin (m/s) per unit rate of
    /// coordinate `j`, at `x`.
    pub(crate) fn rates(self, x: &[f64], j: usize) -> (Vector3<f64>, Vector3<f64>) {
        let zero = Vector3::zeros();
        match self {
            Self::Planar => match j {
                0 => (zero, Vector3::x()),
                1 => (zero, Vector3::y()),
                _ => (Vector3::z(), zero),
            },
            Self::Translational => (zero, Vector3::ith(j, 1.0)),
            Self::Pointing => match j {
                0 => (Vector3::z(), zero),
                _ => (rz(x[0]) * -Vector3::y(), zero),
            },
            Self::Pose => match j {
                0..=2 => (zero, Vector3::ith(j, 1.0)),
                3 => (rz(x[5]) * ry(x[4]) * Vector3::x(), zero),
                4 => (rz(x[5]) * Vector3::y(), zero),
                _ => (Vector3::z(), zero),
            },
        }
    }

    /// The platform twist at `point` (base frame) per unit rate of coordinate `j`, at `x`.
    pub(crate) fn twist(self, x: &[f64], j: usize, point: &Vector3<f64>) -> Twist {
        let origin = self.pose(x).translation.vector;
        let (omega, v) = self.rates(x, j);
        let v_point = v + omega.cross(&(point - origin));
        Twist::new(omega.x, omega.y, omega.z, v_point.x, v_point.y, v_point.z)
    }

    /// Time derivative of the angular velocity per unit rate of coordinate `j` (the first
    /// element of [`rates`](Self::rates)) along the motion `xdot`, at `x`.
    pub(crate) fn rate_derivative(self, x: &[f64], xdot: &[f64], j: usize) -> Vector3<f64> {
        let (omega_j, _) = self.rates(x, j);
        // the frame in which omega_j is fixed turns at `turn`
        let turn = match (self, j) {
            (Self::Pointing, 1) => Vector3::z() * xdot[0],
            (Self::Pose, 3) => Vector3::z() * xdot[5] + rz(x[5]) * Vector3::y() * xdot[4],
            (Self::Pose, 4) => Vector3::z() * xdot[5],
            _ => Vector3::zeros(),
        };
        turn.cross(&omega_j)
    }

    /// Whether coordinate `j` is an angle.
    pub(crate) fn is_angular(self, j: usize) -> bool {
        match self {
            Self::Planar => j == 2,
            Self::Translational => false,
            Self::Pointing => true,
            Self::Pose => j >= 3,
        }
    }
}
