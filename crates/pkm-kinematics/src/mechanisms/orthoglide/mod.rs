//! The Orthoglide 3-axis, a Delta-linear translational PKM (thesis sec. 3.1, 3.4.1, 4.3,
//! figs. 3.27-3.28, 4.6, Annex B).

mod leg;

use crate::ParameterError;
use std::f64::consts::FRAC_PI_4;

use nalgebra::Vector3;

use crate::error::{KinematicsError, Result, Singularity, ensure_finite, ensure_finite_result};
use crate::linalg::{Matrix, Vector};
use crate::mechanism::{CoordinateKind, Jacobians, JointLimits, Mechanism, WorkingMode};
use crate::parameter::{ensure_angle, ensure_length, ensure_length_or_zero};

pub use leg::{ElementJacobians, ElementMotion, LegElement, LegKinematics};

/// `1/sqrt(18) + 1/sqrt(6)`: the cube edge `L_workspace` per unit link length `L` (sec. 3.1).
const EDGE_PER_LENGTH: f64 = 0.235_702_260_395_515_8 + 0.408_248_290_463_863;

/// Geometry of one leg beyond the link length (Annex B, fig. 4.6, Table 4.3), used for the
/// positions of the leg elements; it does not change the kinematics (3.19).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct LegGeometry {
    /// Foot length `L_f` (m), >= 0.
    pub foot_length: f64,
    /// Foot angle `lambda` (rad) from the prismatic axis, in the leg's `y z` plane.
    pub foot_angle: f64,
    /// Width `d` of the parallelogram (length of its small sides M_2, M_5) (m), >= 0.
    pub parallelogram_width: f64,
    /// Length `e` of the link M_6 from the parallelogram to the end-effector (m), >= 0.
    pub platform_offset: f64,
}

impl LegGeometry {
    /// Table 4.3: `L_f = 0.150 m`, `lambda = 45 deg`, `d = 0.080 m`, `e = 0.031 m`.
    pub const ORTHOGLIDE_3AXIS: Self = Self {
        foot_length: 0.150,
        foot_angle: FRAC_PI_4,
        parallelogram_width: 0.080,
        platform_offset: 0.031,
    };

    fn validate(&self) -> Result<()> {
        for (name, value) in [
            ("L_f", self.foot_length),
            ("d", self.parallelogram_width),
            ("e", self.platform_offset),
        ] {
            ensure_length_or_zero(name, value)?;
        }
        ensure_angle("lambda", self.foot_angle)?;
        Ok(())
    }
}

/// The prescribed cubic workspace of sec. 3.1 (figs. 3.4-3.5, 4.4): the cube of diagonal
/// `Q- Q+` on the line `x = y = z`, with `Q+ = (L/sqrt 18)(1, 1, 1)` and
/// `Q- = -(L/sqrt 6)(1, 1, 1)`.
///
/// On that diagonal, `p = (t, t, t)`, the kinematic Jacobian of (3.19) is `I - k N`
/// (`N` = ones off the diagonal, `k = t / sqrt(L^2 - 2 t^2)`), so the velocity transmission
/// factors (singular values of `J^-1`) are `1/|1 - 2k|` and `1/|1 + k|` (twice). They are
/// bounded by 2 at `Q+` (`k = 1/4`) and reach 1/2 and 2 at `Q-` (`k = -1/2`): the points
/// "where the velocity transmission factor is 2 and 1/2" of sec. 3.1 (Chablat and Wenger
/// 2003). The edge is then `L (1/sqrt 18 + 1/sqrt 6) = 0.6440 L`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CubicWorkspace {
    /// Coordinate of `Q-` on each axis (m).
    pub min: f64,
    /// Coordinate of `Q+` on each axis (m).
    pub max: f64,
}

impl CubicWorkspace {
    /// Edge `L_workspace = max - min` (m).
    #[must_use]
    pub fn edge(&self) -> f64 {
        self.max - self.min
    }

    /// Centre `C` (m), the midpoint of `Q- Q+`.
    #[must_use]
    pub fn centre(&self) -> Vector3<f64> {
        Vector3::repeat(0.5 * (self.min + self.max))
    }

    /// `Q+` (m).
    #[must_use]
    pub fn q_plus(&self) -> Vector3<f64> {
        Vector3::repeat(self.max)
    }

    /// `Q-` (m).
    #[must_use]
    pub fn q_minus(&self) -> Vector3<f64> {
        Vector3::repeat(self.min)
    }

    /// Whether `p` lies in the closed cube.
    #[must_use]
    pub fn contains(&self, p: &Vector3<f64>) -> bool {
        p.iter().all(|c| (self.min..=self.max).contains(c))
    }
}

/// The Orthoglide 3-axis (fig. 3.27): three legs, leg `i` with an actuated prismatic joint
/// along the base axis `e_i` (`X`, `Y`, `Z`), the point `B_i = rho_i e_i`, and a
/// parallelogram of length `L` to the translating end-effector `P` (simplified model of
/// fig. 3.28: the foot `L_f` and the offset `e` of fig. 4.6 are absorbed in the position of
/// the actuator origin `A_i`, see [`Orthoglide::leg_kinematics`]).
///
/// * Operational coordinates `x = p = (p_x, p_y, p_z)` (m).
/// * Joint coordinates `q = rho = (rho_x, rho_y, rho_z)` (m).
/// * Inverse kinematics (3.19): `rho_i = p_i + sqrt(L^2 - |p|^2 + p_i^2)`.
/// * Loop closure: `f_i = (|p - rho_i e_i|^2 - L^2) / 2`, hence `A` has rows
///   `(p - B_i)^T` and `B = diag(p_i - rho_i)`.
/// * Forward kinematics: intersection of the three spheres of radius `L` centred on `B_i`.
///
/// # Working and assembly modes
/// Bit `i` of the [`WorkingMode`] selects the sign of the root of leg `i`: 0 for `+` (the
/// thesis' branch (3.19), where `B_i` lies beyond `P` on its axis), 1 for `-`. Forward
/// kinematics returns up to two poses, mirror images through the plane of `B_1 B_2 B_3`:
/// first the one on the side of the origin `O` (the machine's assembly mode, containing the
/// isotropic pose `p = 0`, `rho = (L, L, L)`), then the other.
///
/// # Example
/// The Orthoglide 3-axis of Tables 4.1-4.3 and its joint bounds on the cube (Table 4.2):
/// ```
/// use pkm_kinematics::{Mechanism, Orthoglide, WorkingMode};
///
/// let robot = Orthoglide::orthoglide_3axis()?;
/// let limits = robot.joint_limits();
/// assert!((limits.min[0] - 0.126).abs() < 1e-3 && (limits.max[0] - 0.383).abs() < 1e-3);
/// let c = robot.workspace().centre();
/// let rho = robot.inverse_kinematics_within_limits(&c, WorkingMode(0))?;
/// let poses = robot.forward_kinematics(&rho)?;
/// assert!((poses[0] - c).norm() < 1e-12);
/// # Ok::<(), pkm_kinematics::KinematicsError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "OrthoglideParams", into = "OrthoglideParams")
)]
pub struct Orthoglide {
    link_length: f64,
    leg: LegGeometry,
    limits: JointLimits<3>,
}

/// The defining parameters of an [`Orthoglide`] (its serialized form): deserializing one
/// validates them as [`Orthoglide::new`] and [`Orthoglide::with_joint_limits`] do.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OrthoglideParams {
    /// Link (parallelogram) length `L = L_b` (m), > 0.
    pub link_length: f64,
    /// Leg geometry of Annex B.
    pub leg: LegGeometry,
    /// Bounds of the prismatic joints (m), `min <= max`.
    pub limits: JointLimits<3>,
}

impl TryFrom<OrthoglideParams> for Orthoglide {
    type Error = KinematicsError;

    fn try_from(p: OrthoglideParams) -> Result<Self> {
        Orthoglide::new(p.link_length, p.leg)?.with_joint_limits(p.limits)
    }
}

impl From<Orthoglide> for OrthoglideParams {
    fn from(robot: Orthoglide) -> Self {
        Self {
            link_length: robot.link_length,
            leg: robot.leg,
            limits: robot.limits,
        }
    }
}

impl Orthoglide {
    /// An Orthoglide of link (parallelogram) length `L = L_b` (m) and leg geometry `leg`, with
    /// the joint bounds (3.20), `0 <= rho_i <= 2 L`.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for a length outside
    /// [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M), or an invalid leg (a length
    /// that is neither 0 nor in that domain, an angle outside
    /// [`ANGLE_DOMAIN_RAD`](crate::parameter::ANGLE_DOMAIN_RAD)).
    pub fn new(link_length: f64, leg: LegGeometry) -> Result<Self> {
        let link_length = ensure_length("L", link_length)?;
        leg.validate()?;
        Ok(Self {
            link_length,
            leg,
            limits: JointLimits {
                min: Vector::<3>::zeros(),
                max: Vector::<3>::repeat(2.0 * link_length),
            },
        })
    }

    /// The Orthoglide sized for a prescribed cubic workspace of edge `L_workspace` (m)
    /// (sec. 3.1, Pashkevich et al. 2009b): `L = L_workspace / (1/sqrt 18 + 1/sqrt 6)`, so that
    /// the cube of diagonal `Q- Q+` has edge `L_workspace` ([`Orthoglide::workspace`]).
    ///
    /// # Errors
    /// As [`Orthoglide::new`].
    pub fn from_workspace(l_workspace: f64, leg: LegGeometry) -> Result<Self> {
        Self::new(
            ensure_length("L_workspace", l_workspace)? / EDGE_PER_LENGTH,
            leg,
        )
    }

    /// The Orthoglide 5-axis arm of Table 3.11 (`L_workspace = 0.5 m`): `L = D_4i = 0.7765 m`,
    /// parallelogram width `d = R_2i = 0.200 m`, joint bounds (3.20). The thesis gives no
    /// foot or platform offset for this arm: `L_f = e = 0`, `lambda = 45 deg` (they do not
    /// enter the kinematics).
    ///
    /// # Errors
    /// None in practice (the parameters are valid).
    pub fn orthoglide_5axis() -> Result<Self> {
        Self::new(
            0.7765,
            LegGeometry {
                foot_length: 0.0,
                foot_angle: FRAC_PI_4,
                parallelogram_width: 0.200,
                platform_offset: 0.0,
            },
        )
    }

    /// The Orthoglide 3-axis of Tables 4.1-4.3 (`L_workspace = 0.2 m`): `L = L_b = 0.310 m`,
    /// the leg of Table 4.3, and the joint bounds of its cubic workspace
    /// ([`Orthoglide::cube_joint_limits`]: 0.1266 m and 0.3831 m, Table 4.2 prints 0.126 and
    /// 0.383).
    ///
    /// # Errors
    /// None in practice (the parameters are valid).
    pub fn orthoglide_3axis() -> Result<Self> {
        let robot = Self::new(0.310, LegGeometry::ORTHOGLIDE_3AXIS)?;
        robot.with_joint_limits(robot.cube_joint_limits())
    }

    /// The same mechanism with other joint bounds (m).
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] when a bound is NaN or `min > max`.
    pub fn with_joint_limits(mut self, limits: JointLimits<3>) -> Result<Self> {
        for i in 0..3 {
            let (lo, hi) = (limits.min[i], limits.max[i]);
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(KinematicsError::Parameter(ParameterError {
                    name: "rho_min",
                    value: lo,
                    reason: "joint bounds must satisfy rho_min <= rho_max",
                }));
            }
        }
        self.limits = limits;
        Ok(self)
    }

    /// Link (parallelogram) length `L = L_b` (m).
    #[must_use]
    pub fn link_length(&self) -> f64 {
        self.link_length
    }

    /// Leg geometry of Annex B.
    #[must_use]
    pub fn leg_geometry(&self) -> LegGeometry {
        self.leg
    }

    /// The prescribed cubic workspace (sec. 3.1, Tables 3.1 and 4.1).
    #[must_use]
    pub fn workspace(&self) -> CubicWorkspace {
        let l = self.link_length;
        CubicWorkspace {
            min: -l / 6f64.sqrt(),
            max: l / 18f64.sqrt(),
        }
    }

    /// Range of each prismatic joint over the cubic workspace, in the thesis' working mode
    /// (Table 4.2): `rho_min = Q- + L sqrt(1 - 2 (Q-/L)^2)` (at the corner `(Q-, Q+, Q+)`
    /// family: own axis at `Q-`, the two others at `|Q-|`), `rho_max = Q+ + L` (own axis at
    /// `Q+`, the two others at 0).
    #[must_use]
    pub fn cube_joint_limits(&self) -> JointLimits<3> {
        let (l, cube) = (self.link_length, self.workspace());
        // the transverse coordinates are farthest from 0 at |Q-| = L/sqrt(6) > Q+
        let far = cube.min.abs().max(cube.max.abs());
        JointLimits {
            min: Vector::<3>::repeat(cube.min + (l * l - 2.0 * far * far).sqrt()),
            max: Vector::<3>::repeat(cube.max + l),
        }
    }

    /// Unit vector `e_i` of prismatic joint `leg` (0: `X`, 1: `Y`, 2: `Z`).
    fn axis(leg: usize) -> Vector3<f64> {
        let mut e = Vector3::zeros();
        e[leg % 3] = 1.0;
        e
    }

    /// Velocity transmission factors at `p` in working mode 0: the singular values of
    /// `J^-1 = A^-1 B` (`|pdot| / |rhodot|` along the principal directions), sorted in
    /// decreasing order. They are 1 at the isotropic pose `p = 0`; the largest is 2 at `Q+`,
    /// the smallest 1/2 (and the largest 2) at `Q-` (sec. 3.1, see [`CubicWorkspace`]).
    ///
    /// # Errors
    /// Those of [`Mechanism::inverse_kinematics`] and [`Mechanism::jacobians`];
    /// [`KinematicsError::Singular`] at a parallel singularity.
    pub fn transmission_factors(&self, p: &Vector3<f64>) -> Result<[f64; 3]> {
        let rho = self.inverse_kinematics(p, WorkingMode(0))?;
        let j = self.jacobians(p, &rho)?.forward_kinematic()?;
        let s = crate::linalg::singular_values(&j);
        let mut out = [s[0], s[1], s[2]];
        out.sort_by(|a, b| b.total_cmp(a));
        Ok(out)
    }
}

impl Mechanism<3> for Orthoglide {
    fn operational_kinds(&self) -> [CoordinateKind; 3] {
        [CoordinateKind::Linear; 3]
    }

    fn joint_kinds(&self) -> [CoordinateKind; 3] {
        [CoordinateKind::Linear; 3]
    }

    fn working_mode_count(&self) -> u32 {
        8
    }

    /// Eq. (3.19), with the sign of each root chosen by the working mode.
    fn inverse_kinematics(&self, x: &Vector<3>, mode: WorkingMode) -> Result<Vector<3>> {
        ensure_finite("pose", x.as_slice())?;
        self.check_mode(mode)?;
        let l2 = self.link_length * self.link_length;
        let mut rho = Vector::<3>::zeros();
        for leg in 0..3 {
            let transverse2 = x.norm_squared() - x[leg] * x[leg];
            let radicand = l2 - transverse2;
            if radicand < 0.0 {
                return Err(KinematicsError::Unreachable {
                    leg,
                    deficit: transverse2.sqrt() - self.link_length,
                });
            }
            let sign = if mode.0 & (1 << leg) == 0 { 1.0 } else { -1.0 };
            rho[leg] = x[leg] + sign * radicand.sqrt();
        }
        Ok(rho)
    }

    /// Trilateration: the spheres `|p - rho_i e_i| = L` meet on the line through the
    /// circumcentre of `B_1 B_2 B_3` normal to their plane.
    ///
    /// Every assembly mode, in closed form: two poses, mirror images in the plane of the
    /// `B_i` (the one on the side of the origin first), one where they merge on that plane
    /// (a parallel singularity), none where the spheres do not meet;
    /// [`KinematicsError::Singular`] where two `B_i` coincide and the poses form a circle.
    fn forward_kinematics(&self, q: &Vector<3>) -> Result<Vec<Vector<3>>> {
        ensure_finite("joint position", q.as_slice())?;
        let b: [Vector3<f64>; 3] = std::array::from_fn(|i| Self::axis(i) * q[i]);
        let (a, c) = (b[0] - b[2], b[1] - b[2]);
        let n = a.cross(&c);
        let n2 = n.norm_squared();
        let scale = q.amax().max(self.link_length);
        if n2 <= (1e-12 * scale * scale).powi(2) {
            // two or three of the B_i coincide (at least two rho_i = 0): a continuum of poses
            return Err(KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: 0.0,
            });
        }
        let centre = b[2] + (c * a.norm_squared() - a * c.norm_squared()).cross(&n) / (2.0 * n2);
        let h2 = self.link_length * self.link_length - (centre - b[2]).norm_squared();
        if h2 < 0.0 {
            return Ok(Vec::new());
        }
        if h2 == 0.0 {
            // the two assembly modes meet on the plane of the B_i (parallel singularity)
            return Ok(vec![centre]);
        }
        let offset = n * (h2.sqrt() / n2.sqrt());
        // the assembly mode on the side of the origin first
        let inward = if n.dot(&(-centre)) >= 0.0 { 1.0 } else { -1.0 };
        Ok(vec![centre + offset * inward, centre - offset * inward])
    }

    fn loop_closure(&self, x: &Vector<3>, q: &Vector<3>) -> Vector<3> {
        Vector::<3>::from_fn(|i, _| {
            0.5 * ((x - Self::axis(i) * q[i]).norm_squared() - self.link_length.powi(2))
        })
    }

    fn jacobians(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Jacobians<3>> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let mut a = Matrix::<3>::zeros();
        let mut b = Matrix::<3>::zeros();
        for i in 0..3 {
            let link = x - Self::axis(i) * q[i];
            a.set_row(i, &link.transpose());
            b[(i, i)] = x[i] - q[i];
        }
        Ok(Jacobians { a, b })
    }

    fn joint_limits(&self) -> JointLimits<3> {
        self.limits
    }

    /// The link length `L` (m).
    fn characteristic_length(&self) -> f64 {
        self.link_length
    }

    /// Analytic: `B` is diagonal (3.19), so `(p_i - rho_i) rhodot_i = (p - rho_i e_i) . pdot`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`]; [`KinematicsError::Singular`] (serial) where
    /// `p_i = rho_i`; [`KinematicsError::Overflow`] for non-finite rates of finite inputs.
    fn joint_rates(&self, x: &Vector<3>, q: &Vector<3>, xdot: &Vector<3>) -> Result<Vector<3>> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        ensure_finite("operational velocity", xdot.as_slice())?;
        let pivots = Self::pivots(x, q)?;
        let qdot = Vector::<3>::from_fn(|i, _| (x - Self::axis(i) * q[i]).dot(xdot) / pivots[i]);
        ensure_finite_result("joint rates", qdot.as_slice())?;
        Ok(qdot)
    }

    /// Analytic: differentiating `|p - rho_i e_i|^2 = L^2` twice gives
    /// `(p_i - rho_i) rhoddot_i = (p - B_i) . pddot + |pdot - rhodot_i e_i|^2`.
    fn joint_accelerations_at_rates(
        &self,
        x: &Vector<3>,
        q: &Vector<3>,
        xdot: &Vector<3>,
        qdot: &Vector<3>,
        xddot: &Vector<3>,
    ) -> Result<Vector<3>> {
        for (name, v) in [
            ("pose", x),
            ("joint position", q),
            ("operational velocity", xdot),
            ("joint rate", qdot),
            ("operational acceleration", xddot),
        ] {
            ensure_finite(name, v.as_slice())?;
        }
        let pivots = Self::pivots(x, q)?;
        let qddot = Vector::<3>::from_fn(|i, _| {
            let e = Self::axis(i);
            ((x - e * q[i]).dot(xddot) + (xdot - e * qdot[i]).norm_squared()) / pivots[i]
        });
        ensure_finite_result("joint accelerations", qddot.as_slice())?;
        Ok(qddot)
    }
}

impl Orthoglide {
    /// The diagonal of `B` (3.19), `p_i - rho_i`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] (serial) where one of them is zero.
    fn pivots(x: &Vector<3>, q: &Vector<3>) -> Result<Vector<3>> {
        let pivots = x - q;
        if pivots.iter().any(|&p| p == 0.0) {
            return Err(KinematicsError::Singular {
                kind: Singularity::Serial,
                inverse_condition: 0.0,
            });
        }
        Ok(pivots)
    }
}
