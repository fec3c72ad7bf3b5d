//! Pan and tilt angles of a tool direction (eqs. 3.7-3.8) and their time derivatives.

use nalgebra::{Matrix3x2, Vector3};

use crate::error::{Result, ensure_direction, ensure_finite};
use crate::linalg::Vector;

/// A tool direction and its first two time derivatives, all expressed in the wrist frame
/// `R_1`.
///
/// `v` is a unit vector, so `v . v_dot = 0` and `v . v_ddot = -|v_dot|^2`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DirectionMotion {
    /// Unit tool direction `v` (dimensionless).
    pub v: Vector3<f64>,
    /// Its time derivative `v_dot` (1/s).
    pub v_dot: Vector3<f64>,
    /// Its second time derivative `v_ddot` (1/s^2).
    pub v_ddot: Vector3<f64>,
}

/// Unit tool direction of the pan angle `x[0] = phi_1` and tilt angle `x[1] = phi_2` (rad),
/// eq. (3.7): `v_1 = (cos phi_1 cos phi_2, sin phi_1 cos phi_2, sin phi_2)`.
#[must_use]
pub fn direction(x: &Vector<2>) -> Vector3<f64> {
    let (s1, c1) = x[0].sin_cos();
    let (s2, c2) = x[1].sin_cos();
    Vector3::new(c1 * c2, s1 * c2, s2)
}

/// Pan and tilt angles (rad) of a direction `v` (any non-zero length), eq. (3.8) written
/// with `atan2`: pan in `(-pi, pi]`, tilt in `[-pi/2, pi/2]`. Along the pole `v = +-Z_1` the
/// pan angle is undefined and returned as 0.
///
/// # Errors
/// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite) or [`KinematicsError::InvalidDirection`](crate::KinematicsError::InvalidDirection) for a zero vector.
pub fn pan_tilt(v: &Vector3<f64>) -> Result<Vector<2>> {
    let v = normalized(v)?;
    let horizontal = v.x.hypot(v.y);
    Ok(Vector::<2>::new(v.y.atan2(v.x), v.z.atan2(horizontal)))
}

/// The unit vector along `v` ([`ensure_direction`] named for the wrist).
///
/// # Errors
/// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite) or [`KinematicsError::InvalidDirection`](crate::KinematicsError::InvalidDirection) for a zero vector.
pub(crate) fn normalized(v: &Vector3<f64>) -> Result<Vector3<f64>> {
    ensure_direction("direction", v)
}

/// `dv/dx`, the 3x2 derivative of (3.7) with respect to `(phi_1, phi_2)`.
pub(crate) fn direction_jacobian(x: &Vector<2>) -> Matrix3x2<f64> {
    let (s1, c1) = x[0].sin_cos();
    let (s2, c2) = x[1].sin_cos();
    Matrix3x2::new(-s1 * c2, -c1 * s2, c1 * c2, -s1 * s2, 0.0, c2)
}

/// The tool direction and its time derivatives for pan/tilt angles `x` (rad), rates `xdot`
/// (rad/s) and accelerations `xddot` (rad/s^2): the chain rule on eq. (3.7).
///
/// # Errors
/// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite) on non-finite input.
pub fn direction_motion(
    x: &Vector<2>,
    xdot: &Vector<2>,
    xddot: &Vector<2>,
) -> Result<DirectionMotion> {
    ensure_finite("pan/tilt angles", x.as_slice())?;
    ensure_finite("pan/tilt rates", xdot.as_slice())?;
    ensure_finite("pan/tilt accelerations", xddot.as_slice())?;
    let v = direction(x);
    let jac = direction_jacobian(x);
    let (s1, c1) = x[0].sin_cos();
    let (s2, c2) = x[1].sin_cos();
    // second partial derivatives of (3.7)
    let d11 = Vector3::new(-c1 * c2, -s1 * c2, 0.0);
    let d12 = Vector3::new(s1 * s2, -c1 * s2, 0.0);
    let d22 = -v;
    let curvature =
        d11 * (xdot[0] * xdot[0]) + d12 * (2.0 * xdot[0] * xdot[1]) + d22 * (xdot[1] * xdot[1]);
    Ok(DirectionMotion {
        v,
        v_dot: jac * xdot,
        v_ddot: jac * xddot + curvature,
    })
}

/// The inverse of [`direction_motion`]: pan/tilt angles (3.8) with their first and second
/// time derivatives for a motion `d` of the unit direction `v` (with `rho^2 = v_x^2 + v_y^2`,
/// `pan_dot = (v_x v_y_dot - v_y v_x_dot) / rho^2`, `tilt_dot = v_z_dot / cos(tilt)`, and
/// their derivatives).
///
/// # Errors
/// [`KinematicsError::InvalidDirection`](crate::KinematicsError::InvalidDirection) on the
/// poles `v = +-Z_1`, where the pan angle is undefined; those of [`pan_tilt`].
pub fn pan_tilt_motion(d: &DirectionMotion) -> Result<(Vector<2>, Vector<2>, Vector<2>)> {
    let (v, vd, vdd) = (d.v, d.v_dot, d.v_ddot);
    let rho2 = v.x * v.x + v.y * v.y;
    if rho2 <= 1e-16 {
        return Err(crate::KinematicsError::InvalidDirection {
            direction: [v.x, v.y, v.z],
            norm: v.norm(),
            reason: "pan/tilt angles are singular on the poles v = +-Z_1",
        });
    }
    let x = pan_tilt(&v)?;
    let cross = v.x * vd.y - v.y * vd.x;
    let pan_rate = cross / rho2;
    let pan_accel = (v.x * vdd.y - v.y * vdd.x) / rho2
        - cross * 2.0 * (v.x * vd.x + v.y * vd.y) / (rho2 * rho2);
    let c2 = 1.0 - v.z * v.z;
    let c = c2.sqrt();
    let tilt_rate = vd.z / c;
    let tilt_accel = vdd.z / c + vd.z * vd.z * v.z / (c2 * c);
    Ok((
        x,
        Vector::<2>::new(pan_rate, tilt_rate),
        Vector::<2>::new(pan_accel, tilt_accel),
    ))
}
