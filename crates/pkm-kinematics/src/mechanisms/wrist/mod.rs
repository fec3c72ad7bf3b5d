//! The 2-dof spherical wrist of the Orthoglide 5-axis (thesis sec. 3.3.1, figs. 3.3, 3.8-3.9),
//! a spherical five-bar derived from the Agile Eye.

mod motion;
mod pan_tilt;

pub use motion::{BodyRates, WristBody, WristMotion};
pub use pan_tilt::{DirectionMotion, direction, direction_motion, pan_tilt, pan_tilt_motion};

use crate::ParameterError;
use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::error::{KinematicsError, Result, Singularity, ensure_finite, ensure_finite_result};
use crate::indices::inverse_condition_number;
use crate::linalg::{Matrix, Vector};
use crate::mechanism::{CoordinateKind, Jacobians, JointLimits, Mechanism, WorkingMode};

use pan_tilt::{direction_jacobian, normalized};

/// The arc angles `alpha_0..alpha_4` (rad) that define a [`SphericalWrist`] (Table 3.3); its
/// serialized form.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SphericalWristParams {
    /// `alpha_0`: angle between the two actuated axes `e_1` and `e_2` (base link).
    pub alpha_0: f64,
    /// `alpha_1`: angle between `e_1` and `e_3` (proximal I).
    pub alpha_1: f64,
    /// `alpha_2`: angle between `e_2` and `e_4` (proximal II).
    pub alpha_2: f64,
    /// `alpha_3`: angle between `e_3` and `e_5` (terminal).
    pub alpha_3: f64,
    /// `alpha_4`: angle between `e_4` and `e_5` (distal).
    pub alpha_4: f64,
}

impl SphericalWristParams {
    /// Table 3.3: every arc is a right angle.
    pub const ORTHOGLIDE: Self = Self {
        alpha_0: FRAC_PI_2,
        alpha_1: FRAC_PI_2,
        alpha_2: FRAC_PI_2,
        alpha_3: FRAC_PI_2,
        alpha_4: FRAC_PI_2,
    };
}

/// One serial chain base - proximal - (terminal or distal), written in its own base frame
/// whose `Z` axis is the actuated axis: `e_mid = base Rz(theta) Rx(proximal) Z` (A.11-A.12).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Chain {
    /// Columns: the chain's base frame in `R_1` (identity for chain 1, `Q_0` of (A.2) for
    /// chain 2); its third column is the actuated axis `e_1` or `e_2`.
    base: Matrix3<f64>,
    /// Arc of the proximal link, `alpha_1` or `alpha_2` (rad).
    proximal: f64,
    /// Arc of the terminal or distal link, `alpha_3` or `alpha_4` (rad).
    distal: f64,
    /// Sign of `(e_base x e_mid) . v` on the branch Table 3.5 calls feasible.
    thesis_sign: f64,
}

impl Chain {
    fn base_axis(&self) -> Vector3<f64> {
        self.base.column(2).into_owned()
    }

    /// `e_3` (A.11) or `e_4` (A.12) for the actuated angle `theta` (rad).
    fn mid_axis(&self, theta: f64) -> Vector3<f64> {
        let (st, ct) = theta.sin_cos();
        let (sa, ca) = self.proximal.sin_cos();
        self.base * Vector3::new(st * sa, -ct * sa, ca)
    }

    /// The actuated angle that puts `e_mid` at the arc `distal` from the unit direction `v`,
    /// on the branch where `(e_base x e_mid) . v` has the sign `sign` (Table 3.4, solved as
    /// `P sin(theta) + Q cos(theta) = R` instead of through the half-angle tangent).
    fn actuated(&self, index: usize, v: &Vector3<f64>, sign: f64) -> Result<f64> {
        let l = self.base.transpose() * v;
        // reach: the angle from the base axis must be within [|a - b|, a + b] (mod 2 pi)
        let psi = l.x.hypot(l.y).atan2(l.z);
        let lowest = (self.proximal - self.distal).abs();
        let highest = (self.proximal + self.distal).min(2.0 * PI - self.proximal - self.distal);
        let deficit = (lowest - psi).max(psi - highest);
        if deficit > 0.0 {
            return Err(KinematicsError::DirectionUnreachable {
                chain: index,
                direction: [v.x, v.y, v.z],
                deficit,
            });
        }
        let (sa, ca) = self.proximal.sin_cos();
        let (p, q) = (sa * l.x, -sa * l.y);
        let r = self.distal.cos() - ca * l.z;
        let rho = p.hypot(q);
        if rho <= f64::EPSILON {
            // v on the base axis with matching arcs: every theta fits (gimbal lock)
            return Err(KinematicsError::Singular {
                kind: Singularity::Serial,
                inverse_condition: 0.0,
            });
        }
        Ok(wrap_angle(
            p.atan2(q) - sign * (r / rho).clamp(-1.0, 1.0).acos(),
        ))
    }

    /// The passive angle `theta_3` or `theta_4` (rad) of the link carrying `v` about
    /// `e_mid`, from `v = base Rz(theta) Rx(proximal) Rz(passive) Rx(distal) Z` (Table 3.4,
    /// `theta_3` with `beta_1 = beta_2 = 0`).
    fn passive(&self, v: &Vector3<f64>, theta: f64) -> f64 {
        let l = self.base.transpose() * v;
        let (st, ct) = theta.sin_cos();
        let (sa, ca) = self.proximal.sin_cos();
        let d = ct * l.x + st * l.y;
        let e = ca * (-st * l.x + ct * l.y) + sa * l.z;
        d.atan2(-e)
    }
}

/// The unit vectors `v` with `e_3 . v = c3` and `e_4 . v = c4` (`e_3`, `e_4` unit vectors):
/// the directions where two cones of common apex meet, first the one with
/// `det(e_3, e_4, v) > 0`. Empty when they do not meet.
///
/// # Errors
/// [`KinematicsError::Singular`] (parallel) when `e_3 = +-e_4` and the cones coincide, so
/// that `v` is free on a circle.
pub(crate) fn cone_intersection(
    e3: &Vector3<f64>,
    e4: &Vector3<f64>,
    c3: f64,
    c4: f64,
) -> Result<Vec<Vector3<f64>>> {
    let c = e3.dot(e4);
    let normal = e3.cross(e4);
    let s2 = normal.norm_squared();
    if s2 <= f64::EPSILON * f64::EPSILON {
        // e_3 = +-e_4: the cones are coaxial, they coincide or do not meet
        return if (c3 - c * c4).abs() <= 1e-12 {
            Err(KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: 0.0,
            })
        } else {
            Ok(Vec::new())
        };
    }
    let a = (c3 - c * c4) / s2;
    let b = (c4 - c * c3) / s2;
    let in_plane = e3 * a + e4 * b;
    let radicand = 1.0 - in_plane.norm_squared();
    if radicand < 0.0 {
        return Ok(Vec::new());
    }
    let t = (radicand / s2).sqrt();
    let mut out = vec![in_plane + normal * t];
    if t > 0.0 {
        out.push(in_plane - normal * t);
    }
    Ok(out)
}

/// `phi` wrapped to `(-pi, pi]`.
fn wrap_angle(phi: f64) -> f64 {
    let wrapped = (phi + PI).rem_euclid(2.0 * PI) - PI;
    if wrapped <= -PI {
        wrapped + 2.0 * PI
    } else {
        wrapped
    }
}

/// The general 2-dof spherical five-bar wrist of thesis sec. 3.3.1 (figs. 3.3, 3.8), of which
/// the Orthoglide 5-axis wrist is the case with all arcs at right angles (Table 3.3).
///
/// Five revolute axes meet at the wrist centre: the actuated axes `e_1` (proximal I) and
/// `e_2` (proximal II) fixed to the base at an angle `alpha_0`; `e_3` on proximal I at
/// `alpha_1` from `e_1`; `e_4` on proximal II at `alpha_2` from `e_2`; and `e_5`, the axis
/// shared by the terminal (at `alpha_3` from `e_3`) and the distal (at `alpha_4` from `e_4`).
/// The tool direction is `v = e_5` (sec. 3.3.1.3: `beta_1 = beta_2 = 0`).
///
/// Everything is expressed in the base frame `R_1` (DH convention of sec. 3.3.1.2): `Z_1 = e_1`
/// and `e_2 = Q_0 e_1 = (sin alpha_0, 0, cos alpha_0)` in the `X_1 Z_1` plane (A.2, A.10),
/// `e_3 = (sin theta_1 sin alpha_1, -cos theta_1 sin alpha_1, cos alpha_1)` (A.11), `e_4 = Q_0
/// (sin theta_2 sin alpha_2, -cos theta_2 sin alpha_2, cos alpha_2)` (A.12).
///
/// * Operational coordinates `x = (phi_1, phi_2)`: pan and tilt of `v` in `R_1` (rad), eqs.
///   (3.7)-(3.8). They are singular on the pole `v = +-e_1`; the direction-based methods
///   ([`inverse_kinematics_direction`](Self::inverse_kinematics_direction),
///   [`motion_of_direction`](Self::motion_of_direction)) have no such singularity.
/// * Joint coordinates `q = (theta_1, theta_2)` (rad), the actuated angles of Table 3.3,
///   returned in `(-pi, pi]`.
/// * Loop closure: `f = (e_3 . v - cos alpha_3, e_4 . v - cos alpha_4)`.
///
/// # Working modes
/// Each chain has two inverse-kinematics branches, told apart by the sign of
/// `(e_1 x e_3) . v` (chain 1) and `(e_2 x e_4) . v` (chain 2), which changes only at a
/// serial singularity. Bit `k` of the [`WorkingMode`] index is 0 for the branch of chain `k`
/// that Table 3.5 calls feasible (`theta_11` and `theta_22`, the ones containing the home
/// configuration `theta_1 = -pi/2`, `theta_2 = pi/2` of Table 3.3: there
/// `(e_1 x e_3) . v > 0` and `(e_2 x e_4) . v < 0`), 1 for the other one.
///
/// # Assembly modes
/// For given `theta_1`, `theta_2`, `v` lies on two cones about `e_3` and `e_4`: up to two
/// directions, the first returned by [`forward_kinematics`](Mechanism::forward_kinematics)
/// with `det(e_3, e_4, v) > 0` (the home configuration's), the second with `det < 0`.
///
/// # Example
/// ```
/// use pkm_kinematics::{Mechanism, SphericalWrist, WorkingMode};
/// use pkm_kinematics::na::{Vector2, Vector3};
///
/// let wrist = SphericalWrist::orthoglide();
/// // home: the tool points along -Y_1 (downwards, since gravity is -Y_1 in (A.1))
/// let q = wrist.inverse_kinematics_direction(&Vector3::new(0.0, -1.0, 0.0), WorkingMode(0))?;
/// assert!((q - Vector2::new(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2)).norm() < 1e-12);
/// let x = pkm_kinematics::mechanisms::wrist::pan_tilt(&Vector3::new(0.0, -1.0, 0.0))?;
/// assert!(wrist.forward_kinematics(&q)?.iter().any(|p| (p - x).norm() < 1e-12));
/// # Ok::<(), pkm_kinematics::KinematicsError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "SphericalWristParams", into = "SphericalWristParams")
)]
pub struct SphericalWrist {
    params: SphericalWristParams,
    chains: [Chain; 2],
}

impl TryFrom<SphericalWristParams> for SphericalWrist {
    type Error = KinematicsError;

    fn try_from(params: SphericalWristParams) -> Result<Self> {
        Self::new(params)
    }
}

impl From<SphericalWrist> for SphericalWristParams {
    fn from(wrist: SphericalWrist) -> Self {
        wrist.params
    }
}

impl SphericalWrist {
    /// A wrist with the arc angles `params` (rad).
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] if an arc is not finite or not in `(0, pi)`.
    pub fn new(params: SphericalWristParams) -> Result<Self> {
        let names = ["alpha_0", "alpha_1", "alpha_2", "alpha_3", "alpha_4"];
        let values = [
            params.alpha_0,
            params.alpha_1,
            params.alpha_2,
            params.alpha_3,
            params.alpha_4,
        ];
        for (name, value) in names.into_iter().zip(values) {
            if !(value.is_finite() && value > 0.0 && value < PI) {
                return Err(KinematicsError::Parameter(ParameterError {
                    name,
                    value,
                    reason: "an arc angle must be finite and in (0, pi) rad",
                }));
            }
        }
        Ok(Self::from_valid(params))
    }

    /// The wrist of already validated arcs.
    fn from_valid(params: SphericalWristParams) -> Self {
        let q0 = Rotation3::from_axis_angle(&Vector3::y_axis(), params.alpha_0).into_inner();
        Self {
            params,
            chains: [
                Chain {
                    base: Matrix3::identity(),
                    proximal: params.alpha_1,
                    distal: params.alpha_3,
                    thesis_sign: 1.0,
                },
                Chain {
                    base: q0,
                    proximal: params.alpha_2,
                    distal: params.alpha_4,
                    thesis_sign: -1.0,
                },
            ],
        }
    }

    /// The Orthoglide 5-axis wrist: all arcs `pi/2` (Table 3.3).
    #[must_use]
    pub fn orthoglide() -> Self {
        Self::from_valid(SphericalWristParams::ORTHOGLIDE)
    }

    /// The arc angles (rad).
    #[must_use]
    pub fn params(&self) -> SphericalWristParams {
        self.params
    }

    /// The rotation that maps a vector of the Orthoglide base frame `F_b` (`Z_b` upwards) to
    /// the wrist frame `R_1`: `v_1 = M v_b`, with `M = Rx(-pi/2)` (`X_b -> X_1`, `Y_b -> -Z_1`,
    /// `Z_b -> Y_1`).
    ///
    /// The thesis does not give this mounting (see ERRATA, gaps). This choice puts the
    /// vertical of `F_b` on `Y_1`, as the gravity vector `g = (0, -9.81, 0)` of (A.1) requires,
    /// and maps the downward tool `v_b = -Z_b` of Traj-II (3.5) with `gamma = 0` to the home
    /// direction `v_1 = -Y_1` of Table 3.3. A rotation about the vertical would only shift the
    /// phase of a Traj-II circle.
    #[must_use]
    pub fn orthoglide_mounting() -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Vector3::x_axis(), -FRAC_PI_2)
    }

    /// The actuated axes `e_1`, `e_2` (A.9-A.10) in `R_1`.
    #[must_use]
    pub fn base_axes(&self) -> [Vector3<f64>; 2] {
        [self.chains[0].base_axis(), self.chains[1].base_axis()]
    }

    /// The intermediate axes `e_3(theta_1)`, `e_4(theta_2)` (A.11-A.12) in `R_1`.
    #[must_use]
    pub fn intermediate_axes(&self, q: &Vector<2>) -> [Vector3<f64>; 2] {
        [self.chains[0].mid_axis(q[0]), self.chains[1].mid_axis(q[1])]
    }

    /// The sign of chain `chain`'s branch in working mode `mode`.
    fn branch_sign(&self, chain: usize, mode: WorkingMode) -> f64 {
        let flip = if mode.0 >> chain & 1 == 0 { 1.0 } else { -1.0 };
        self.chains[chain].thesis_sign * flip
    }

    /// Inverse kinematics for a tool direction `v` in `R_1` (any non-zero length; it is
    /// normalized): the actuated angles `(theta_1, theta_2)` (rad) of working mode `mode`
    /// (Tables 3.4-3.5).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], [`KinematicsError::InvalidDirection`] (zero vector),
    /// [`KinematicsError::InvalidMode`], [`KinematicsError::DirectionUnreachable`] naming the
    /// chain and the angular deficit, [`KinematicsError::Singular`] (serial) when `v` is on
    /// an actuated axis and every angle of that actuator fits.
    pub fn inverse_kinematics_direction(
        &self,
        v: &Vector3<f64>,
        mode: WorkingMode,
    ) -> Result<Vector<2>> {
        self.check_mode(mode)?;
        let v = normalized(v)?;
        let mut q = Vector::<2>::zeros();
        for (k, chain) in self.chains.iter().enumerate() {
            q[k] = chain.actuated(k, &v, self.branch_sign(k, mode))?;
        }
        Ok(q)
    }

    /// Forward kinematics as tool directions in `R_1`: every unit `v` with
    /// `e_3 . v = cos alpha_3` and `e_4 . v = cos alpha_4`, in assembly-mode order (see the
    /// type's doc). Empty when the two cones do not meet.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`]; [`KinematicsError::Singular`] (parallel) when
    /// `e_3 = +-e_4` and the cones coincide, so that `v` is free on a circle.
    pub fn forward_kinematics_directions(&self, q: &Vector<2>) -> Result<Vec<Vector3<f64>>> {
        ensure_finite("joint position", q.as_slice())?;
        let [e3, e4] = self.intermediate_axes(q);
        cone_intersection(
            &e3,
            &e4,
            self.params.alpha_3.cos(),
            self.params.alpha_4.cos(),
        )
    }

    /// The loop closure `(e_3 . v - cos alpha_3, e_4 . v - cos alpha_4)` of a direction `v`.
    fn closure(&self, v: &Vector3<f64>, q: &Vector<2>) -> Vector<2> {
        let [e3, e4] = self.intermediate_axes(q);
        Vector::<2>::new(
            e3.dot(v) - self.params.alpha_3.cos(),
            e4.dot(v) - self.params.alpha_4.cos(),
        )
    }

    /// `(e_1 x e_3) . v` and `(e_2 x e_4) . v`: the derivatives of the loop closure with
    /// respect to `theta_1`, `theta_2` (`-B` of the velocity model).
    fn actuation_gains(&self, v: &Vector3<f64>, q: &Vector<2>) -> [f64; 2] {
        std::array::from_fn(|k| {
            let chain = &self.chains[k];
            chain.base_axis().cross(&chain.mid_axis(q[k])).dot(v)
        })
    }

    /// The serial-singularity error for the gains of [`actuation_gains`](Self::actuation_gains).
    fn serial_singularity(gains: [f64; 2]) -> KinematicsError {
        KinematicsError::Singular {
            kind: Singularity::Serial,
            inverse_condition: inverse_condition_number(&Matrix::<2>::new(
                gains[0], 0.0, 0.0, gains[1],
            )),
        }
    }
}

impl Mechanism<2> for SphericalWrist {
    fn operational_kinds(&self) -> [CoordinateKind; 2] {
        [CoordinateKind::Angular; 2]
    }

    fn joint_kinds(&self) -> [CoordinateKind; 2] {
        [CoordinateKind::Angular; 2]
    }

    /// Two branches per chain: 4 (see the type's doc).
    fn working_mode_count(&self) -> u32 {
        4
    }

    /// [`inverse_kinematics_direction`](SphericalWrist::inverse_kinematics_direction) of the
    /// direction (3.7) of the pan/tilt angles `x`.
    fn inverse_kinematics(&self, x: &Vector<2>, mode: WorkingMode) -> Result<Vector<2>> {
        ensure_finite("pan/tilt angles", x.as_slice())?;
        self.inverse_kinematics_direction(&direction(x), mode)
    }

    /// [`forward_kinematics_directions`](SphericalWrist::forward_kinematics_directions) as
    /// pan/tilt angles (3.8).
    ///
    /// Every assembly mode, in closed form: the two cones `e_3 . v = cos alpha_3`,
    /// `e_4 . v = cos alpha_4` meet in at most two directions, each of which is one pan/tilt
    /// pair (at the pan/tilt pole `v = +-Z_1`, where the pan angle is undefined, it is returned
    /// as 0, as [`pan_tilt`] does). The cones coincide only
    /// when `e_3 = +-e_4`: [`KinematicsError::Singular`].
    fn forward_kinematics(&self, q: &Vector<2>) -> Result<Vec<Vector<2>>> {
        self.forward_kinematics_directions(q)?
            .iter()
            .map(pan_tilt)
            .collect()
    }

    /// `f = (e_3 . v - cos alpha_3, e_4 . v - cos alpha_4)`, with `v` from (3.7).
    fn loop_closure(&self, x: &Vector<2>, q: &Vector<2>) -> Vector<2> {
        self.closure(&direction(x), q)
    }

    /// Row `k` of `A` is `e_{k+3}^T dv/dx`; `B = -diag((e_1 x e_3) . v, (e_2 x e_4) . v)`.
    ///
    /// `A` is singular where `e_3`, `e_4` and `v` are coplanar (parallel singularity, the two
    /// assembly modes meet) and on the pan/tilt pole; `B` where `v` is coplanar with
    /// `e_1, e_3` or with `e_2, e_4` (serial singularity, two working modes meet).
    fn jacobians(&self, x: &Vector<2>, q: &Vector<2>) -> Result<Jacobians<2>> {
        ensure_finite("pan/tilt angles", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let v = direction(x);
        let dv = direction_jacobian(x);
        let [e3, e4] = self.intermediate_axes(q);
        let gains = self.actuation_gains(&v, q);
        let r3 = e3.transpose() * dv;
        let r4 = e4.transpose() * dv;
        Ok(Jacobians {
            a: Matrix::<2>::new(r3[0], r3[1], r4[0], r4[1]),
            b: Matrix::<2>::new(-gains[0], 0.0, 0.0, -gains[1]),
        })
    }

    /// The thesis gives no joint limits for the wrist: unbounded.
    fn joint_limits(&self) -> JointLimits<2> {
        JointLimits::unbounded()
    }

    /// 1 (dimensionless): every coordinate is an angle, so eq. (2.31) needs no length.
    fn characteristic_length(&self) -> f64 {
        1.0
    }

    /// Analytic accelerations from the second derivative of the loop closure (see
    /// [`SphericalWrist::motion_of_direction`]); the rates are not needed.
    fn joint_accelerations_at_rates(
        &self,
        x: &Vector<2>,
        q: &Vector<2>,
        xdot: &Vector<2>,
        _qdot: &Vector<2>,
        xddot: &Vector<2>,
    ) -> Result<Vector<2>> {
        ensure_finite("joint position", q.as_slice())?;
        let d = direction_motion(x, xdot, xddot)?;
        let m = self.motion_at_joints(&d, q)?;
        let qddot = Vector::<2>::new(m.theta_ddot[0], m.theta_ddot[1]);
        ensure_finite_result("joint accelerations", qddot.as_slice())?;
        Ok(qddot)
    }
}
