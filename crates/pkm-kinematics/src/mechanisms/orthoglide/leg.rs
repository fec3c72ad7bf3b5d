//! Configuration and motion of every element of an Orthoglide leg (Annex B, fig. 4.6).

use nalgebra::{Matrix3, Rotation3, Vector3};

use super::Orthoglide;
use crate::error::{KinematicsError, Result, ensure_finite};
use crate::linalg::Vector;
use crate::mechanism::{Mechanism, WorkingMode};

/// The moving elements of one leg (sec. 4.3.1.2, fig. 4.6), in the order of Annex B.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LegElement {
    /// `M_a`: moving part of the prismatic actuator, centre `c_ai` (B.1).
    Actuator,
    /// `M_1`: foot of length `L_f`, centre `c_1i` (B.2).
    Foot,
    /// `M_2`: small side of the parallelogram on the foot, centre `c_2i` (B.3).
    FootSide,
    /// `M_3`: first long side of the parallelogram, centre `c_3i` (B.4).
    FirstBar,
    /// `M_4`: second long side, centre `c_4i = c_3i + d y_i` (B.5).
    SecondBar,
    /// `M_5`: small side of the parallelogram on the end-effector, centre `c_5i` (B.6).
    PlatformSide,
    /// `M_6`: link of length `e` from `M_5` to the end-effector, centre `c_6i` (B.7).
    PlatformLink,
    /// End-effector point `P` as reached through this leg, `c_pi` (B.8).
    EndEffector,
}

impl LegElement {
    /// All elements, in the order of [`LegKinematics::elements`].
    pub const ALL: [Self; 8] = [
        Self::Actuator,
        Self::Foot,
        Self::FootSide,
        Self::FirstBar,
        Self::SecondBar,
        Self::PlatformSide,
        Self::PlatformLink,
        Self::EndEffector,
    ];
}

/// Motion of one element: centre of mass (m, m/s, m/s^2) and angular velocity (rad/s) and
/// acceleration (rad/s^2), all in the base frame `F_b`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ElementMotion {
    /// Centre of mass `c_ji` (m).
    pub position: Vector3<f64>,
    /// Its velocity (m/s).
    pub velocity: Vector3<f64>,
    /// Its acceleration (m/s^2) (B.9-B.16).
    pub acceleration: Vector3<f64>,
    /// Angular velocity of the element (rad/s); zero for the translating elements.
    pub angular_velocity: Vector3<f64>,
    /// Angular acceleration of the element (rad/s^2).
    pub angular_acceleration: Vector3<f64>,
}

/// Full configuration of leg `i` of the Orthoglide at an operational state (Annex B).
///
/// The leg frame (fig. 4.5) has its origin at `A_i` and its `z` axis along the prismatic
/// joint `e_i`; its `x, y` axes are the two next base axes in cyclic order (leg `X`:
/// `(Y, Z, X)`, leg `Y`: `(Z, X, Y)`, leg `Z`: `(X, Y, Z)`), which is the map of eq. (4.26)
/// with the thesis' legs 1, 2, 3 = our `Z`, `X`, `Y`. In that frame the link direction is
/// `u = (cos q3 cos q2, -sin q3, cos q3 sin q2)` (B.4-B.6): `q2` turns about the leg `y`
/// axis (the axis of the small sides), `q3` is the angle of the parallelogram.
///
/// `A_i = -(L_f cos(lambda) + e) e_i - L_f sin(lambda) y_i` is chosen so that
/// `q_1i = rho_i` and `c_pi = P`: the kinematics of (3.19) hold exactly with `L = L_b`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LegKinematics {
    /// Rotation from the leg frame to `F_b` (columns: the leg's `x`, `y`, `z` axes).
    pub frame: Rotation3<f64>,
    /// Origin `A_i` of the leg frame in `F_b` (m).
    pub origin: Vector3<f64>,
    /// Joint values `(q_1i, q_2i, q_3i)`: prismatic position (m), passive angles (rad).
    pub q: Vector3<f64>,
    /// Their rates (m/s, rad/s).
    pub qdot: Vector3<f64>,
    /// Their accelerations (m/s^2, rad/s^2).
    pub qddot: Vector3<f64>,
    /// Unit link direction `u = (P - B_i) / L_b` in `F_b`.
    pub link_direction: Vector3<f64>,
    /// Motion of every element, indexed like [`LegElement::ALL`].
    pub elements: [ElementMotion; 8],
}

impl LegKinematics {
    /// The motion of one element.
    #[must_use]
    pub fn element(&self, element: LegElement) -> &ElementMotion {
        &self.elements[element as usize]
    }

    /// A base-frame vector expressed in the leg frame (as Annex B writes them).
    #[must_use]
    pub fn to_leg_frame(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.frame.inverse_transform_vector(v)
    }
}

/// Velocity Jacobians of one element with respect to the actuated joint rates `rho_dot`:
/// `velocity = linear * rho_dot` (m/s per m/s) and `angular_velocity = angular * rho_dot`
/// (rad/s per m/s), in `F_b`. With them, the principle of virtual work gives the actuator
/// forces of any inertial or external load on the element.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ElementJacobians {
    /// Jacobian of the centre-of-mass velocity.
    pub linear: Matrix3<f64>,
    /// Jacobian of the angular velocity.
    pub angular: Matrix3<f64>,
}

/// Position, velocity, acceleration of a point (one `ElementMotion` without rotation).
type PointMotion = (Vector3<f64>, Vector3<f64>, Vector3<f64>);

impl Orthoglide {
    /// Rotation from the frame of leg `leg` to `F_b`: columns `e_{i+1}, e_{i+2}, e_i`.
    fn leg_frame(leg: usize) -> Rotation3<f64> {
        let m = nalgebra::Matrix3::from_columns(&[
            Self::axis(leg + 1),
            Self::axis(leg + 2),
            Self::axis(leg),
        ]);
        Rotation3::from_matrix_unchecked(m)
    }

    /// The configuration of every leg (Annex B, B.1-B.16) at the operational state
    /// `(p, pdot, pddot)` (m, m/s, m/s^2), in working mode `mode`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], those of [`Mechanism::inverse_kinematics`],
    /// [`KinematicsError::Singular`] (serial) where the joint rates are undefined, and
    /// [`KinematicsError::Singular`] (serial, inverse condition = `|cos q3|`) where the link
    /// is parallel to the leg's `y` axis (`cos q3 = 0`) and `q2` is undefined.
    pub fn leg_kinematics(
        &self,
        p: &Vector3<f64>,
        pdot: &Vector3<f64>,
        pddot: &Vector3<f64>,
        mode: WorkingMode,
    ) -> Result<[LegKinematics; 3]> {
        ensure_finite("operational velocity", pdot.as_slice())?;
        ensure_finite("operational acceleration", pddot.as_slice())?;
        let rho = self.inverse_kinematics(p, mode)?;
        let rhodot = self.joint_rates(p, &rho, pdot)?;
        let rhoddot = self.joint_accelerations_at_rates(p, &rho, pdot, &rhodot, pddot)?;
        self.leg_kinematics_at_joints((p, pdot, pddot), (&rho, &rhodot, &rhoddot))
    }

    /// [`leg_kinematics`](Self::leg_kinematics) when the joint positions, rates and
    /// accelerations `(rho, rhodot, rhoddot)` (m, m/s, m/s^2) of the operational state
    /// `(p, pdot, pddot)` are already known (e.g. from a motion state): no inverse
    /// kinematics, no linear solve. That they satisfy the loop closure (3.19) and its time
    /// derivatives is the caller's responsibility.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], and [`KinematicsError::Singular`] (serial, inverse
    /// condition = `|cos q3|`) where `q2` is undefined, as [`leg_kinematics`](Self::leg_kinematics).
    pub fn leg_kinematics_at_joints(
        &self,
        (p, pdot, pddot): (&Vector3<f64>, &Vector3<f64>, &Vector3<f64>),
        (rho, rhodot, rhoddot): (&Vector<3>, &Vector<3>, &Vector<3>),
    ) -> Result<[LegKinematics; 3]> {
        for (name, v) in [
            ("pose", p),
            ("operational velocity", pdot),
            ("operational acceleration", pddot),
            ("joint position", rho),
            ("joint velocity", rhodot),
            ("joint acceleration", rhoddot),
        ] {
            ensure_finite(name, v.as_slice())?;
        }
        let leg = |i: usize| self.one_leg(i, (p, pdot, pddot), (rho[i], rhodot[i], rhoddot[i]));
        Ok([leg(0)?, leg(1)?, leg(2)?])
    }

    /// Velocity Jacobians of every element of every leg at the pose `p` (m), in working mode
    /// `mode`, indexed `[leg][element]` like [`LegKinematics::elements`]. The velocities of
    /// [`leg_kinematics`](Self::leg_kinematics) are linear in `pdot = J^-1 rho_dot`, so
    /// column `k` is the motion for a unit rate of actuator `k`.
    ///
    /// # Errors
    /// Those of [`leg_kinematics`](Self::leg_kinematics), and [`KinematicsError::Singular`]
    /// (parallel) where `pdot` is not determined by `rho_dot`.
    pub fn element_jacobians(
        &self,
        p: &Vector3<f64>,
        mode: WorkingMode,
    ) -> Result<[[ElementJacobians; 8]; 3]> {
        let rho = self.inverse_kinematics(p, mode)?;
        let forward = self.jacobians(p, &rho)?.forward_kinematic()?;
        let zero = Vector3::zeros();
        let mut out = [[ElementJacobians::default(); 8]; 3];
        for k in 0..3 {
            let pdot: Vector3<f64> = forward.column(k).into_owned();
            // only the velocities are read: the accelerations may stay zero
            let legs = self.leg_kinematics_at_joints(
                (p, &pdot, &zero),
                (&rho, &Vector::<3>::ith(k, 1.0), &zero),
            )?;
            for (leg, jacobians) in legs.iter().zip(out.iter_mut()) {
                for (element, jac) in leg.elements.iter().zip(jacobians.iter_mut()) {
                    jac.linear.set_column(k, &element.velocity);
                    jac.angular.set_column(k, &element.angular_velocity);
                }
            }
        }
        Ok(out)
    }

    fn one_leg(
        &self,
        leg: usize,
        (p, pdot, pddot): (&Vector3<f64>, &Vector3<f64>, &Vector3<f64>),
        (rho, rhodot, rhoddot): (f64, f64, f64),
    ) -> Result<LegKinematics> {
        let g = self.leg;
        let (l_b, d, e) = (self.link_length, g.parallelogram_width, g.platform_offset);
        let frame = Self::leg_frame(leg);
        let (axis, side) = (Self::axis(leg), Self::axis(leg + 2));
        let (sl, cl) = g.foot_angle.sin_cos();
        let origin = -axis * (g.foot_length * cl + e) - side * (g.foot_length * sl);

        // Link direction and its derivatives, from P - B_i = L_b u.
        let u = (p - axis * rho) / l_b;
        let udot = (pdot - axis * rhodot) / l_b;
        let uddot = (pddot - axis * rhoddot) / l_b;
        let (ul, udl, uddl) = (
            frame.inverse_transform_vector(&u),
            frame.inverse_transform_vector(&udot),
            frame.inverse_transform_vector(&uddot),
        );
        let c3 = ul.x.hypot(ul.z);
        if c3 <= 1e-12 {
            return Err(KinematicsError::Singular {
                kind: crate::error::Singularity::Serial,
                inverse_condition: c3,
            });
        }
        let s3 = -ul.y;
        let q3 = s3.atan2(c3);
        let q2 = ul.z.atan2(ul.x);
        let q3dot = -udl.y / c3;
        let q2dot = (ul.x * udl.z - ul.z * udl.x) / (c3 * c3);
        let q3ddot = (s3 * q3dot * q3dot - uddl.y) / c3;
        let q2ddot = (ul.x * uddl.z - ul.z * uddl.x) / (c3 * c3)
            - 2.0 * q2dot * (ul.x * udl.x + ul.z * udl.z) / (c3 * c3);

        // Angular motion: the small sides turn about y_i at -q2dot; the long sides also turn
        // about n = R_y(-q2) z = (-sin q2, 0, cos q2) (leg frame) at -q3dot.
        let (s2, c2) = q2.sin_cos();
        let y = side;
        let n = frame * Vector3::new(-s2, 0.0, c2);
        let ndot = frame * Vector3::new(-c2, 0.0, -s2) * q2dot;
        let omega_side = -y * q2dot;
        let alpha_side = -y * q2ddot;
        let omega_bar = omega_side - n * q3dot;
        let alpha_bar = alpha_side - n * q3ddot - ndot * q3dot;

        // Centres of mass (B.1-B.8) as points of the base frame.
        let slider: PointMotion = (axis * rho, axis * rhodot, axis * rhoddot);
        let along = |point: &PointMotion, offset: Vector3<f64>, k: f64| -> PointMotion {
            (
                point.0 + offset + u * k,
                point.1 + udot * k,
                point.2 + uddot * k,
            )
        };
        let foot_end = (frame * Vector3::new(0.0, g.foot_length * sl, g.foot_length * cl)) + origin;
        let ca = along(&slider, origin, 0.0);
        let c1 = along(&slider, origin + (foot_end - origin) * 0.5, 0.0);
        let c2_ = along(&slider, foot_end, 0.0);
        let c3_ = along(&c2_, y * (0.5 * d), 0.5 * l_b);
        let c4 = along(&c3_, y * d, 0.0);
        let c5 = along(&c2_, Vector3::zeros(), l_b);
        let c6 = along(&c5, axis * (0.5 * e), 0.0);
        let cp = along(&c5, axis * e, 0.0);
        let motion = |c: PointMotion, omega: Vector3<f64>, alpha: Vector3<f64>| ElementMotion {
            position: c.0,
            velocity: c.1,
            acceleration: c.2,
            angular_velocity: omega,
            angular_acceleration: alpha,
        };
        let zero = Vector3::zeros();
        Ok(LegKinematics {
            frame,
            origin,
            q: Vector::<3>::new(rho, q2, q3),
            qdot: Vector::<3>::new(rhodot, q2dot, q3dot),
            qddot: Vector::<3>::new(rhoddot, q2ddot, q3ddot),
            link_direction: u,
            elements: [
                motion(ca, zero, zero),
                motion(c1, zero, zero),
                motion(c2_, omega_side, alpha_side),
                motion(c3_, omega_bar, alpha_bar),
                motion(c4, omega_bar, alpha_bar),
                motion(c5, omega_side, alpha_side),
                motion(c6, zero, zero),
                motion(cp, zero, zero),
            ],
        })
    }
}
