//! Joint angles, joint axes and body rates of the spherical wrist for a motion of the tool
//! direction (thesis Annex A, eqs. A.7-A.22).

use nalgebra::{Rotation3, SMatrix, Vector3, Vector4};

use super::SphericalWrist;
use super::pan_tilt::{DirectionMotion, direction_motion};
use crate::error::{KinematicsError, Result, Singularity, ensure_finite};
use crate::linalg::Vector;
use crate::mechanism::WorkingMode;

/// Largest accepted `| |v| - 1 |` of a [`DirectionMotion`].
const UNIT_TOLERANCE: f64 = 1e-9;
/// Largest accepted loop-closure residual (cosines, dimensionless) of [`SphericalWrist::motion_at_joints`].
const ASSEMBLY_TOLERANCE: f64 = 1e-8;

/// A moving body of the wrist (fig. 3.8), with the two joint axes fixed in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WristBody {
    /// Proximal I: turns about `e_1` (actuator 1), carries `e_3`.
    ProximalI,
    /// Proximal II: turns about `e_2` (actuator 2), carries `e_4`.
    ProximalII,
    /// Terminal: turns about `e_3` on proximal I, carries `e_5` and the tool `v = e_5`.
    Terminal,
    /// Distal: turns about `e_4` on proximal II, carries `e_5`.
    Distal,
}

impl WristBody {
    /// The four bodies.
    pub const ALL: [Self; 4] = [
        Self::ProximalI,
        Self::ProximalII,
        Self::Terminal,
        Self::Distal,
    ];

    /// 0-based indices `(i, j)` into [`WristMotion::e`] of the two axes fixed in the body:
    /// `(e_1, e_3)`, `(e_2, e_4)`, `(e_3, e_5)`, `(e_4, e_5)`. They are the first two
    /// directions of the body coordinates `(e_i, e_j, e_i x e_j)` of Table 3.6 and (A.23-A.42).
    #[must_use]
    pub fn axes(self) -> (usize, usize) {
        match self {
            Self::ProximalI => (0, 2),
            Self::ProximalII => (1, 3),
            Self::Terminal => (2, 4),
            Self::Distal => (3, 4),
        }
    }
}

/// Angular velocity and acceleration of one body, in `R_1`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BodyRates {
    /// Angular velocity `omega` (rad/s).
    pub omega: Vector3<f64>,
    /// Angular acceleration `omega_dot` (rad/s^2).
    pub omega_dot: Vector3<f64>,
}

/// The complete first- and second-order kinematics of the wrist for a motion of the tool
/// direction: what the Newton-Euler and virtual-work dynamic models (3.9-3.18) are built on.
///
/// All vectors are in `R_1`. Array index `i` holds `e_{i+1}`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WristMotion {
    /// `(theta_1, theta_2, theta_3, theta_4)` (rad): the actuated angles of proximal I and II,
    /// then the passive angles of the terminal about `e_3` and of the distal about `e_4`
    /// (Table 3.3). The actuated ones are those given (inverse kinematics returns them in
    /// `(-pi, pi]`), the passive ones are in `(-pi, pi]`.
    pub theta: Vector4<f64>,
    /// Their rates (rad/s).
    pub theta_dot: Vector4<f64>,
    /// Their accelerations (rad/s^2).
    pub theta_ddot: Vector4<f64>,
    /// The joint axes `e_1..e_5` (A.9-A.13); `e_5 = v`.
    pub e: [Vector3<f64>; 5],
    /// Their time derivatives (1/s), (A.18-A.22).
    pub e_dot: [Vector3<f64>; 5],
    /// Their second time derivatives (1/s^2).
    pub e_ddot: [Vector3<f64>; 5],
    /// Proximal I: `omega = theta_1_dot e_1` (A.16).
    pub proximal_1: BodyRates,
    /// Proximal II: `omega = theta_2_dot e_2` (A.17).
    pub proximal_2: BodyRates,
    /// Terminal: `omega = theta_1_dot e_1 + theta_3_dot e_3` (A.14).
    pub terminal: BodyRates,
    /// Distal: `omega = theta_2_dot e_2 + theta_4_dot e_4` (A.15).
    pub distal: BodyRates,
}

impl WristMotion {
    /// The angular velocity Jacobians of the four links, in the order of [`WristBody::ALL`]:
    /// column `k` of each is the link's angular velocity (rad/s, `R_1`) for a unit rate of
    /// actuator `k` and none of the other, so that `omega = J (theta_1_dot, theta_2_dot)`.
    /// They depend on the posture only (the velocity model of
    /// [`SphericalWrist::motion_at_joints`] is linear in the rates): for a unit rate of
    /// actuator `j` the tool direction moves at the `v_dot` with `e_3 . v_dot = -g_1
    /// delta_1j`, `e_4 . v_dot = -g_2 delta_2j` and `v . v_dot = 0` (`g_k = (e_k x
    /// e_{k+2}) . v`), and each passive rate is the component of `v_dot - (e_k x v)
    /// delta_kj` along `e_{k+2} x v` over its squared length, as in `motion_at_joints`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] (parallel) where `e_3`, `e_4` and `v` are coplanar: the
    /// direction's rate is then not determined by the actuated rates.
    pub fn angular_jacobians(&self) -> Result<[SMatrix<f64, 3, 2>; 4]> {
        let v = self.e[4];
        let mid = [self.e[2], self.e[3]];
        // the rows of the system are mid[0], mid[1], v: its inverse's columns are cross
        // products over the determinant
        let det = mid[0].dot(&mid[1].cross(&v));
        if det.abs() <= 1e-12 {
            return Err(KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: det.abs(),
            });
        }
        let columns = [mid[1].cross(&v) / det, v.cross(&mid[0]) / det];
        let mut jacobians = [SMatrix::<f64, 3, 2>::zeros(); 4];
        for (j, column) in columns.iter().enumerate() {
            let v_dot = -column * self.e[j].cross(&mid[j]).dot(&v);
            // proximal j turns about e_j; the other proximal does not move
            jacobians[j].set_column(j, &self.e[j]);
            // terminal (chain 0) and distal (chain 1): actuated rate delta_kj plus the
            // passive rate about e_{k+2}
            for k in 0..2 {
                let rate = if k == j { 1.0 } else { 0.0 };
                let lever = mid[k].cross(&v);
                let passive =
                    (v_dot - self.e[k].cross(&v) * rate).dot(&lever) / lever.norm_squared();
                jacobians[2 + k].set_column(j, &(self.e[k] * rate + mid[k] * passive));
            }
        }
        Ok(jacobians)
    }

    /// The rates of `body`.
    #[must_use]
    pub fn body(&self, body: WristBody) -> BodyRates {
        match body {
            WristBody::ProximalI => self.proximal_1,
            WristBody::ProximalII => self.proximal_2,
            WristBody::Terminal => self.terminal,
            WristBody::Distal => self.distal,
        }
    }

    /// An orthonormal frame fixed in `body` (its columns in `R_1`): `x` along its first axis
    /// `e_i` (see [`WristBody::axes`]), `z` along `e_i x e_j`, `y = z x x`. With right-angle
    /// arcs (Table 3.3) this is `(e_i, e_j, e_i x e_j)`, the frame of Table 3.6.
    #[must_use]
    pub fn body_frame(&self, body: WristBody) -> Rotation3<f64> {
        let (i, j) = body.axes();
        let x = self.e[i];
        // |e_i x e_j| is the sine of an arc in (0, pi), validated at construction
        let z = x.cross(&self.e[j]).normalize();
        Rotation3::from_basis_unchecked(&[x, z.cross(&x), z])
    }
}

impl SphericalWrist {
    /// Kinematics of the wrist in working mode `mode` for pan/tilt angles `x` (rad), rates
    /// `xdot` (rad/s) and accelerations `xddot` (rad/s^2) of the tool direction (3.7).
    ///
    /// # Errors
    /// Those of [`motion_of_direction`](Self::motion_of_direction).
    pub fn motion(
        &self,
        x: &Vector<2>,
        xdot: &Vector<2>,
        xddot: &Vector<2>,
        mode: WorkingMode,
    ) -> Result<WristMotion> {
        self.motion_of_direction(&direction_motion(x, xdot, xddot)?, mode)
    }

    /// Kinematics of the wrist in working mode `mode` for a motion of the tool direction
    /// (`v` must be a unit vector within `1e-9`).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], [`KinematicsError::InvalidDirection`] if `|v| != 1`,
    /// those of [`inverse_kinematics_direction`](Self::inverse_kinematics_direction) and of
    /// [`motion_at_joints`](Self::motion_at_joints).
    pub fn motion_of_direction(
        &self,
        d: &DirectionMotion,
        mode: WorkingMode,
    ) -> Result<WristMotion> {
        ensure_finite("direction", d.v.as_slice())?;
        let norm = d.v.norm();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(KinematicsError::InvalidDirection {
                direction: [d.v.x, d.v.y, d.v.z],
                norm,
                reason: "the direction of a motion must be a unit vector",
            });
        }
        let q = self.inverse_kinematics_direction(&d.v, mode)?;
        self.motion_at_joints(d, &q)
    }

    /// Kinematics of the wrist for a motion of the unit tool direction `d.v` assembled with
    /// the actuated angles `q` (rad), e.g. tracked along a trajectory.
    ///
    /// Differentiating `e_3 . v = cos alpha_3` with `e_3_dot = theta_1_dot e_1 x e_3` (A.20)
    /// gives `theta_1_dot = -(e_3 . v_dot) / ((e_1 x e_3) . v)`, and once more
    /// `theta_1_ddot`; likewise for `theta_2` with `e_4` (A.21). The terminal's
    /// `omega_t = theta_1_dot e_1 + theta_3_dot e_3` (A.14) must give `v_dot = omega_t x v`,
    /// whose component along `e_3 x v` is `theta_3_dot`; `v_ddot = omega_t_dot x v + omega_t x
    /// (omega_t x v)` gives `theta_3_ddot`. The distal is handled in the same way (A.15).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`]; [`KinematicsError::NotAssembled`] when `q` and `d.v`
    /// do not close the loop within `1e-8`; [`KinematicsError::Singular`] (serial) where
    /// `(e_1 x e_3) . v = 0` or `(e_2 x e_4) . v = 0`, the rates being undefined there.
    pub fn motion_at_joints(&self, d: &DirectionMotion, q: &Vector<2>) -> Result<WristMotion> {
        ensure_finite("direction", d.v.as_slice())?;
        ensure_finite("direction rate", d.v_dot.as_slice())?;
        ensure_finite("direction acceleration", d.v_ddot.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let residual = self.closure(&d.v, q).norm();
        if residual > ASSEMBLY_TOLERANCE {
            return Err(KinematicsError::NotAssembled {
                residual,
                tolerance: ASSEMBLY_TOLERANCE,
            });
        }
        let gains = self.actuation_gains(&d.v, q);
        let scale = gains[0].abs().max(gains[1].abs()).max(1.0);
        if gains.iter().any(|g| g.abs() <= 1e-12 * scale) {
            return Err(Self::serial_singularity(gains));
        }
        let zero = Vector3::zeros();
        let mut m = WristMotion {
            theta: Vector4::zeros(),
            theta_dot: Vector4::zeros(),
            theta_ddot: Vector4::zeros(),
            e: [zero; 5],
            e_dot: [zero; 5],
            e_ddot: [zero; 5],
            proximal_1: BodyRates {
                omega: zero,
                omega_dot: zero,
            },
            proximal_2: BodyRates {
                omega: zero,
                omega_dot: zero,
            },
            terminal: BodyRates {
                omega: zero,
                omega_dot: zero,
            },
            distal: BodyRates {
                omega: zero,
                omega_dot: zero,
            },
        };
        let (v, v_dot, v_ddot) = (d.v, d.v_dot, d.v_ddot);
        let mut proximal = [m.proximal_1; 2];
        let mut outer = [m.terminal; 2];
        for (k, chain) in self.chains.iter().enumerate() {
            let base = chain.base_axis();
            let mid = chain.mid_axis(q[k]);
            let tangent = base.cross(&mid); // d e_mid / d theta
            let rate = -mid.dot(&v_dot) / gains[k];
            let mid_dot = tangent * rate;
            let normal = base.cross(&tangent); // d^2 e_mid / d theta^2
            let accel =
                -(rate * rate * normal.dot(&v) + 2.0 * mid_dot.dot(&v_dot) + mid.dot(&v_ddot))
                    / gains[k];
            let mid_ddot = tangent * accel + normal * (rate * rate);
            // passive joint about e_mid, from v_dot = omega x v
            let lever = mid.cross(&v);
            let lever2 = lever.norm_squared();
            let passive_rate = (v_dot - base.cross(&v) * rate).dot(&lever) / lever2;
            let omega = base * rate + mid * passive_rate;
            let partial = base * accel + mid_dot * passive_rate;
            let passive_accel =
                (v_ddot - omega.cross(&omega.cross(&v)) - partial.cross(&v)).dot(&lever) / lever2;
            m.theta[k] = q[k];
            m.theta[k + 2] = chain.passive(&v, q[k]);
            m.theta_dot[k] = rate;
            m.theta_dot[k + 2] = passive_rate;
            m.theta_ddot[k] = accel;
            m.theta_ddot[k + 2] = passive_accel;
            m.e[k] = base;
            m.e[k + 2] = mid;
            m.e_dot[k + 2] = mid_dot;
            m.e_ddot[k + 2] = mid_ddot;
            proximal[k] = BodyRates {
                omega: base * rate,
                omega_dot: base * accel,
            };
            outer[k] = BodyRates {
                omega,
                omega_dot: partial + mid * passive_accel,
            };
        }
        m.e[4] = v;
        m.e_dot[4] = v_dot;
        m.e_ddot[4] = v_ddot;
        [m.proximal_1, m.proximal_2] = proximal;
        [m.terminal, m.distal] = outer;
        Ok(m)
    }
}
