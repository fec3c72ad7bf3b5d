//! The 3-PRR planar parallel manipulator (thesis sec. 2.3, figs. 2.2-2.3).

use crate::ParameterError;
use nalgebra::{Rotation2, Vector2};

use crate::error::{KinematicsError, Result, Singularity, ensure_finite, ensure_finite_result};
use crate::linalg::{Matrix, Vector};
use crate::mechanism::{CoordinateKind, Jacobians, JointLimits, Mechanism, WorkingMode};
use crate::mechanisms::Rpr3Loop;
use crate::parameter::ensure_length;

/// Angles (rad) of the base vertices `A_i = R r_ai` seen from `O`: 210, 330 and 90 deg.
const BASE_ANGLES: [f64; 3] = [
    7.0 * std::f64::consts::PI / 6.0,
    11.0 * std::f64::consts::PI / 6.0,
    std::f64::consts::FRAC_PI_2,
];
/// Directions of the prismatic actuators `a_i`: 0, 120 and 240 deg (sec. 2.3.1).
const ACTUATOR_ANGLES: [f64; 3] = [
    0.0,
    2.0 * std::f64::consts::PI / 3.0,
    4.0 * std::f64::consts::PI / 3.0,
];
/// Angles of `e_i = (C_i - P) / r` at `phi = 0`: 180, 300 and 60 deg.
const PLATFORM_ANGLES: [f64; 3] = [
    std::f64::consts::PI,
    5.0 * std::f64::consts::PI / 3.0,
    std::f64::consts::FRAC_PI_3,
];

/// The 3-PRR planar parallel manipulator of thesis chapter 2.
///
/// Three PRR legs move an equilateral platform `C1 C2 C3` (circumradius `r`, centre `P`) in
/// the plane. Leg `i` has an actuated prismatic joint sliding from the base vertex
/// `A_i = R r_ai` along the unit vector `a_i` (the sides of the base triangle, at 0, 120,
/// 240 deg), a revolute joint at `B_i = A_i + rho_i a_i`, a bar `B_i C_i` of length `L_b`,
/// and a revolute joint at `C_i = P + r e_i(phi)`.
///
/// * Operational coordinates `x = (x_p, y_p, phi)` (m, m, rad), eq. (2.13).
/// * Joint coordinates `q = (rho_1, rho_2, rho_3)` (m).
/// * Loop closure (2.18): `p = R r_ai + rho_i a_i + L_b b_i - r e_i`.
///
/// The unit vectors are those that reproduce the quadratics (2.15) once erratum 1 is
/// applied: `r_ai` at 210, 330, 90 deg, `a_i` at 0, 120, 240 deg and `e_i` at
/// `phi + 180, phi + 300, phi + 60` deg. Leg `i` then reads
/// `rho_i^2 - 2 (a_i . w_i) rho_i + |w_i|^2 - L_b^2 = 0` with `w_i = p + r e_i - R r_ai`,
/// whose two roots give `2^3 = 8` working modes.
///
/// # Working modes
/// Bit `i` of the [`WorkingMode`] index selects the root of leg `i`: 0 for
/// `rho_i = a_i.w_i + sqrt(...)` (then `a_i . b_i < 0`), 1 for the minus sign
/// (`a_i . b_i > 0`).
///
/// # Example
/// ```
/// use pkm_kinematics::{Mechanism, Prr3, WorkingMode, inverse_condition_number};
/// use pkm_kinematics::na::Vector3;
///
/// let robot = Prr3::new(1.412, 0.319, 0.620)?; // design I of Table 2.4
/// let x = Vector3::new(0.05, -0.02, 1.0);
/// let q = robot.inverse_kinematics(&x, WorkingMode(0))?;
/// let j = robot.normalized_jacobian(&x, &q)?;
/// assert!(inverse_condition_number(&j) > 0.0);
/// # Ok::<(), pkm_kinematics::KinematicsError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "Prr3Params", into = "Prr3Params")
)]
pub struct Prr3 {
    params: Prr3Params,
    /// `A_i = R r_ai`, rotated by the base rotation.
    base_vertices: [Vector2<f64>; 3],
    /// `a_i`, rotated by the base rotation.
    actuator_dirs: [Vector2<f64>; 3],
    /// `e_i` at `phi = 0` (`phi` is measured from the base frame axis, whatever the base rotation).
    platform_dirs: [Vector2<f64>; 3],
}

/// The defining parameters of a [`Prr3`] (its serialized form).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Prr3Params {
    /// Base circumradius `R = |OA_i|` (m).
    pub base_radius: f64,
    /// Platform circumradius `r = |PC_i|` (m).
    pub platform_radius: f64,
    /// Bar length `L_b = |B_i C_i|` (m).
    pub bar_length: f64,
    /// Rotation of the whole base about `O` (rad); 0 for the thesis layout of fig. 2.2.
    pub base_rotation: f64,
}

impl TryFrom<Prr3Params> for Prr3 {
    type Error = KinematicsError;

    fn try_from(p: Prr3Params) -> Result<Self> {
        Prr3::with_base_rotation(
            p.base_radius,
            p.platform_radius,
            p.bar_length,
            p.base_rotation,
        )
    }
}

impl From<Prr3> for Prr3Params {
    fn from(robot: Prr3) -> Self {
        robot.params
    }
}

/// Positions and unit vectors of one 3-PRR leg at an assembled configuration (fig. 2.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prr3Leg {
    /// Base vertex `A_i` (m), origin of the prismatic joint.
    pub a_point: Vector2<f64>,
    /// Revolute joint `B_i = A_i + rho_i a_i` (m).
    pub b_point: Vector2<f64>,
    /// Platform joint `C_i = P + r e_i` (m).
    pub c_point: Vector2<f64>,
    /// Actuator direction `a_i`.
    pub a: Vector2<f64>,
    /// Bar direction `b_i = (C_i - B_i) / L_b` (eq. 2.19).
    pub b: Vector2<f64>,
    /// Platform direction `e_i = (C_i - P) / r`.
    pub e: Vector2<f64>,
}

fn unit(angle: f64) -> Vector2<f64> {
    Vector2::new(angle.cos(), angle.sin())
}

impl Prr3 {
    /// A 3-PRR with base circumradius `R`, platform circumradius `r` and bar length `L_b` (m),
    /// in the layout of fig. 2.2.
    ///
    /// The assembly condition (2.49) is not enforced here, since a synthesis problem treats it
    /// as a constraint: see [`Prr3::assembly_margin`].
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] if a length is outside
    /// [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M) (1e-9 m to 1e6 m).
    pub fn new(base_radius: f64, platform_radius: f64, bar_length: f64) -> Result<Self> {
        Self::with_base_rotation(base_radius, platform_radius, bar_length, 0.0)
    }

    /// As [`Prr3::new`], with the whole base (and the platform's reference orientation)
    /// rotated by `base_rotation` (rad) about `O`. A pose `(Rot(t) p, phi + t)` of the
    /// rotated mechanism has the joint positions of the pose `(p, phi)` of the unrotated one.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] if a length is outside
    /// [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M) (1e-9 m to 1e6 m) or the
    /// rotation is not finite.
    pub fn with_base_rotation(
        base_radius: f64,
        platform_radius: f64,
        bar_length: f64,
        base_rotation: f64,
    ) -> Result<Self> {
        let params = Prr3Params {
            base_radius: ensure_length("R", base_radius)?,
            platform_radius: ensure_length("r", platform_radius)?,
            bar_length: ensure_length("L_b", bar_length)?,
            base_rotation,
        };
        if !base_rotation.is_finite() {
            return Err(KinematicsError::Parameter(ParameterError {
                name: "base_rotation",
                value: base_rotation,
                reason: "must be finite",
            }));
        }
        Ok(Self {
            params,
            base_vertices: BASE_ANGLES.map(|t| unit(t + base_rotation) * base_radius),
            actuator_dirs: ACTUATOR_ANGLES.map(|t| unit(t + base_rotation)),
            platform_dirs: PLATFORM_ANGLES.map(unit),
        })
    }

    /// The defining parameters.
    #[must_use]
    pub fn params(&self) -> Prr3Params {
        self.params
    }

    /// Base circumradius `R` (m).
    #[must_use]
    pub fn base_radius(&self) -> f64 {
        self.params.base_radius
    }

    /// Platform circumradius `r` (m).
    #[must_use]
    pub fn platform_radius(&self) -> f64 {
        self.params.platform_radius
    }

    /// Bar length `L_b` (m).
    #[must_use]
    pub fn bar_length(&self) -> f64 {
        self.params.bar_length
    }

    /// Margin of the assembly condition (2.49), `L_b + r - R/2` (m): non-negative when met.
    #[must_use]
    pub fn assembly_margin(&self) -> f64 {
        self.bar_length() + self.platform_radius() - 0.5 * self.base_radius()
    }

    /// Base vertex `A_i = R r_ai` (m), `leg` in `0..3`.
    #[must_use]
    pub fn base_vertex(&self, leg: usize) -> Vector2<f64> {
        self.base_vertices[leg % 3]
    }

    /// Actuator direction `a_i`, `leg` in `0..3`.
    #[must_use]
    pub fn actuator_direction(&self, leg: usize) -> Vector2<f64> {
        self.actuator_dirs[leg % 3]
    }

    /// Platform direction `e_i(phi) = (C_i - P) / r`, `leg` in `0..3`.
    #[must_use]
    pub fn platform_direction(&self, leg: usize, phi: f64) -> Vector2<f64> {
        Rotation2::new(phi) * self.platform_dirs[leg % 3]
    }

    /// The three `e_i(phi)` with one evaluation of `cos`/`sin`.
    fn platform_directions(&self, phi: f64) -> [Vector2<f64>; 3] {
        let rot = Rotation2::new(phi);
        self.platform_dirs.map(|e| rot * e)
    }

    /// `w_i = p + r e_i - R r_ai`, the vector from `A_i` to `C_i`, for every leg.
    fn ws(&self, x: &Vector<3>) -> [Vector2<f64>; 3] {
        let p = Vector2::new(x[0], x[1]);
        let e = self.platform_directions(x[2]);
        std::array::from_fn(|leg| p + e[leg] * self.platform_radius() - self.base_vertices[leg])
    }

    /// Every point and unit vector of the three legs at the configuration `(x, q)`.
    #[must_use]
    pub fn legs(&self, x: &Vector<3>, q: &Vector<3>) -> [Prr3Leg; 3] {
        let e = self.platform_directions(x[2]);
        let p = Vector2::new(x[0], x[1]);
        std::array::from_fn(|leg| {
            let a_point = self.base_vertices[leg];
            let a = self.actuator_dirs[leg];
            let b_point = a_point + a * q[leg];
            let c_point = p + e[leg] * self.platform_radius();
            Prr3Leg {
                a_point,
                b_point,
                c_point,
                a,
                b: (c_point - b_point) / self.bar_length(),
                e: e[leg],
            }
        })
    }

    /// Coefficients `(a_i, b_i, c_i)` of the quadratic (2.14) of every leg, derived from the
    /// loop closure (2.18) and scaled as (2.15) (`a_i = 4`), i.e. with erratum 1 applied.
    #[must_use]
    pub fn quadratics(&self, x: &Vector<3>) -> [[f64; 3]; 3] {
        let ws = self.ws(x);
        let l2 = self.bar_length() * self.bar_length();
        std::array::from_fn(|leg| {
            let aw = self.actuator_dirs[leg].dot(&ws[leg]);
            [4.0, -8.0 * aw, 4.0 * (ws[leg].norm_squared() - l2)]
        })
    }
}

impl Mechanism<3> for Prr3 {
    fn operational_kinds(&self) -> [CoordinateKind; 3] {
        [
            CoordinateKind::Linear,
            CoordinateKind::Linear,
            CoordinateKind::Angular,
        ]
    }

    fn joint_kinds(&self) -> [CoordinateKind; 3] {
        [CoordinateKind::Linear; 3]
    }

    fn working_mode_count(&self) -> u32 {
        8
    }

    /// Closed-form inverse kinematics: the root of each leg's quadratic selected by `mode`.
    fn inverse_kinematics(&self, x: &Vector<3>, mode: WorkingMode) -> Result<Vector<3>> {
        ensure_finite("pose", x.as_slice())?;
        self.check_mode(mode)?;
        let ws = self.ws(x);
        let l2 = self.bar_length() * self.bar_length();
        let mut q = Vector::<3>::zeros();
        for (leg, w) in ws.iter().enumerate() {
            let aw = self.actuator_dirs[leg].dot(w);
            // squared distance from C_i to the actuator line
            let perp2 = (w.norm_squared() - aw * aw).max(0.0);
            let disc = l2 - perp2;
            if disc < 0.0 {
                return Err(KinematicsError::Unreachable {
                    leg,
                    deficit: perp2.sqrt() - self.bar_length(),
                });
            }
            let sign = if mode.0 >> leg & 1 == 0 { 1.0 } else { -1.0 };
            q[leg] = aw + sign * disc.sqrt();
        }
        Ok(q)
    }

    /// Every assembly mode, at most six: with the sliders fixed, the 3-PRR is a planar 3-RPR
    /// loop with fixed joints `B_i = A_i + rho_i a_i`, platform points `r e_i(0)` and legs of
    /// length `L_b`, whose modes are the real roots of one polynomial of degree 6 (see
    /// [`Rpr3Loop`](crate::mechanisms::Rpr3Loop) for the method and what it guarantees).
    /// `phi` is returned in `(-pi, pi]`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] on a non-finite `q`.
    fn forward_kinematics(&self, q: &Vector<3>) -> Result<Vec<Vector<3>>> {
        ensure_finite("joint position", q.as_slice())?;
        let b_points: [Vector2<f64>; 3] =
            std::array::from_fn(|leg| self.base_vertices[leg] + self.actuator_dirs[leg] * q[leg]);
        let platform = self.platform_dirs.map(|e| e * self.platform_radius());
        Rpr3Loop::new(b_points, platform, [self.bar_length(); 3])?.assembly_modes()
    }

    /// `f_i = (|C_i - B_i|^2 - L_b^2) / (2 L_b)`: its gradient in `p` is `b_i`, so that its
    /// Jacobians are exactly `A` and `B` of (2.28).
    fn loop_closure(&self, x: &Vector<3>, q: &Vector<3>) -> Vector<3> {
        let ws = self.ws(x);
        let l = self.bar_length();
        Vector::<3>::from_fn(|leg, _| {
            let bar = ws[leg] - self.actuator_dirs[leg] * q[leg];
            (bar.norm_squared() - l * l) / (2.0 * l)
        })
    }

    /// `A` and `B` of eq. (2.28): row `i` of `A` is `(b_i^T, r b_i^T E e_i)` and
    /// `B = diag(b_i^T a_i)`, with `b_i` from (2.19).
    ///
    /// Note that (2.30) writes the last column as `r k.(b_i x e_i)`, which is
    /// `-r b_i^T E e_i`; (2.26) and the finite-difference tests agree with the sign used here.
    fn jacobians(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Jacobians<3>> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let mut a = Matrix::<3>::zeros();
        let mut b = Matrix::<3>::zeros();
        let ws = self.ws(x);
        let e = self.platform_directions(x[2]);
        for leg in 0..3 {
            let ai = self.actuator_dirs[leg];
            let bi = (ws[leg] - ai * q[leg]) / self.bar_length();
            // b_i^T E e_i with E the quarter-turn matrix (2.22)
            let b_e_ei = bi.y * e[leg].x - bi.x * e[leg].y;
            a[(leg, 0)] = bi.x;
            a[(leg, 1)] = bi.y;
            a[(leg, 2)] = self.platform_radius() * b_e_ei;
            b[(leg, leg)] = bi.dot(&ai);
        }
        // joint positions far beyond the bars' reach (1e308 m) overflow the entries
        ensure_finite_result("Jacobian A", a.as_slice())?;
        ensure_finite_result("Jacobian B", b.as_slice())?;
        Ok(Jacobians { a, b })
    }

    /// `J = B^-1 A` (2.30): `B` is diagonal, so row `i` of `A` is divided by `b_i . a_i`.
    fn jacobian(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Matrix<3>> {
        let Jacobians { mut a, b } = self.jacobians(x, q)?;
        for leg in 0..3 {
            let pivot = b[(leg, leg)];
            // |b_i . a_i| <= 1; a zero (or denormal) pivot is the serial singularity
            if pivot.abs() < f64::EPSILON {
                return Err(KinematicsError::Singular {
                    kind: Singularity::Serial,
                    inverse_condition: crate::indices::inverse_condition_number(&b),
                });
            }
            for col in 0..3 {
                a[(leg, col)] /= pivot;
            }
        }
        Ok(a)
    }

    /// `0 <= rho_i <= sqrt(3) R` (2.50): the slider stays on its side of the base triangle.
    fn joint_limits(&self) -> JointLimits<3> {
        JointLimits {
            min: Vector::<3>::zeros(),
            max: Vector::<3>::repeat(3f64.sqrt() * self.base_radius()),
        }
    }

    /// `l_ch = sqrt(2) r sin(gamma)` with `gamma = pi/2` (sec. 2.3.4, Chablat et al. 2002).
    fn characteristic_length(&self) -> f64 {
        std::f64::consts::SQRT_2 * self.platform_radius()
    }
}
