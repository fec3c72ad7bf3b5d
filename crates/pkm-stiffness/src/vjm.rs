//! The generic virtual joint method (VJM) of Pashkevich et al. (2009), sec. 2.2.6.
//!
//! A leg is a serial chain, from the base to the platform reference point, of rigid
//! transforms, actuated joints (locked in statics), passive joints and virtual springs
//! (eq. 2.32). Its Jacobians `J_theta` (springs) and `J_q` (passive joints) of eq. (2.6) are
//! built from screw axes, and the kinetostatic system (2.33) is solved for the leg's
//! Cartesian stiffness (2.36); the legs are summed (2.37).
//!
//! # Conventions
//! Angular first ([`crate::six_vector`]): twists and deflections are `(rotation; translation)`,
//! wrenches `(moment; force)`, all in base-frame axes at the leg's end point (the platform
//! reference point `P`); the Jacobians' rows follow the same order.
//!
//! # Solving (2.33)
//! The second row of (2.33), `J_q^T f = 0`, says that the leg only transmits wrenches that do
//! no work on its passive joints: `f = N lambda` with `N` a basis of the null space of
//! `J_q^T`. The first row then gives `lambda = (N^T S_theta N)^-1 N^T delta_t`, so
//!
//! `K_i = N (N^T S_theta N)^-1 N^T`,
//!
//! which is the upper-left block of the inverse of the matrix of (2.33) whenever that matrix
//! is regular, and still holds when `S_theta` is singular (a leg with springs in only a few
//! directions) or when `J_q` loses rank (a leg at a singular posture). `K_i` is singular as soon
//! as the leg has a passive joint, as the method intends: only the sum over legs is regular.

use nalgebra::{
    DMatrix, Isometry3, Matrix6, Matrix6xX, SymmetricEigen, Translation3, Unit, UnitQuaternion,
    Vector3, Vector6,
};

use crate::error::{Result, StiffnessError, ensure_finite};
use crate::six_vector::{ANGULAR, LINEAR, from_parts};

/// Relative tolerance under which a direction of a leg's passive motion is taken as absent.
const RANK_TOLERANCE: f64 = 1e-10;

/// The type of a 1-dof joint or spring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum JointKind {
    /// Rotation about the axis (rad).
    Revolute,
    /// Translation along the axis (m).
    Prismatic,
}

/// A 1-dof joint axis, through the origin of the current frame of a chain, in its axes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct JointAxis {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Unit direction of the axis in the current frame.
    pub axis: Unit<Vector3<f64>>,
}

impl JointAxis {
    /// A revolute axis.
    #[must_use]
    pub fn revolute(axis: Unit<Vector3<f64>>) -> Self {
        Self {
            kind: JointKind::Revolute,
            axis,
        }
    }

    /// A prismatic axis.
    #[must_use]
    pub fn prismatic(axis: Unit<Vector3<f64>>) -> Self {
        Self {
            kind: JointKind::Prismatic,
            axis,
        }
    }

    /// The rigid motion of the joint at coordinate `value` (rad or m).
    #[must_use]
    pub fn motion(&self, value: f64) -> Isometry3<f64> {
        match self.kind {
            JointKind::Revolute => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&self.axis, value),
            ),
            JointKind::Prismatic => Isometry3::translation(
                self.axis.x * value,
                self.axis.y * value,
                self.axis.z * value,
            ),
        }
    }

    /// The unit twist `(omega; v)`, at the point `end` in base axes, of the joint placed at
    /// `frame`.
    #[must_use]
    pub fn screw(&self, frame: &Isometry3<f64>, end: &Vector3<f64>) -> Vector6<f64> {
        let u = frame.rotation * self.axis.into_inner();
        match self.kind {
            JointKind::Revolute => from_parts(&u, &u.cross(&(end - frame.translation.vector))),
            JointKind::Prismatic => from_parts(&Vector3::zeros(), &u),
        }
    }
}

/// One element of a leg's chain (eq. 2.32), from the base towards the platform.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[allow(
    clippy::large_enum_variant,
    reason = "a leg has a handful of elements; boxing the 6x6 compliance would allocate per spring"
)]
pub enum LegElement {
    /// A rigid link: constant transform from the current frame to the next (`T_Base`,
    /// `T_L`, `T_r` of eq. 2.32).
    Fixed(Isometry3<f64>),
    /// An actuated joint at coordinate `value` (`V_a(q_0)`): locked in statics (its
    /// compliance, if any, is a following [`LegElement::Spring1`] on the same axis).
    Actuated {
        /// Joint axis.
        joint: JointAxis,
        /// Joint coordinate (rad or m).
        value: f64,
    },
    /// A passive joint at coordinate `value` (`V_r(q)`): free in statics, a column of `J_q`.
    Passive {
        /// Joint axis.
        joint: JointAxis,
        /// Joint coordinate (rad or m).
        value: f64,
    },
    /// A 1-dof virtual spring (`V_s1(theta_0)`), e.g. an actuator's stiffness.
    Spring1 {
        /// Axis of the spring's deflection.
        joint: JointAxis,
        /// Stiffness (N/m for prismatic, N m/rad for revolute).
        stiffness: f64,
    },
    /// A 6-dof virtual spring (`V_s2`, `V_s3`) with its 6x6 compliance matrix: the
    /// deflection `(rad; m)` of the following frame relative to the current one under a unit
    /// wrench `(N m; N)` at the current frame's origin, both in the current frame's axes.
    /// Placed at the tip of a beam, [`crate::Beam::compliance`] (2.35) fits it exactly.
    Spring6 {
        /// Symmetric positive definite compliance (m/N, rad/(N m), ...).
        compliance: Matrix6<f64>,
    },
}

/// The Jacobians and spring compliance of a leg (eq. 2.6, 2.34).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LegJacobians {
    /// `J_theta` (6 x n_theta): end-point twist `(omega; v)` per unit spring deflection.
    pub j_theta: Matrix6xX<f64>,
    /// `K_theta^-1` (n_theta x n_theta): block-diagonal spring compliance (2.34).
    pub k_theta_inv: DMatrix<f64>,
    /// `J_q` (6 x n_q): end-point twist `(omega; v)` per unit passive joint motion.
    pub j_q: Matrix6xX<f64>,
}

/// One leg of a mechanism at one configuration, for the virtual joint method.
///
/// # Example
/// A cantilever described as a chain reproduces (2.35):
/// ```
/// use pkm_stiffness::{Beam, CrossSection, Leg, LegElement, Material};
/// use nalgebra::Isometry3;
/// let beam = Beam::new(0.5, CrossSection::solid_circle(0.01)?, Material::steel())?;
/// let leg = Leg::new(vec![
///     LegElement::Fixed(Isometry3::translation(0.5, 0.0, 0.0)),
///     LegElement::Spring6 { compliance: beam.compliance() },
/// ])?;
/// let k = leg.cartesian_stiffness()?;
/// assert!((k - beam.stiffness()).norm() < 1e-9 * beam.stiffness().norm());
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "LegFields", into = "LegFields")
)]
pub struct Leg {
    elements: Vec<LegElement>,
}

/// The stored fields of a [`Leg`], checked by [`Leg::new`] on deserialization.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LegFields {
    elements: Vec<LegElement>,
}

#[cfg(feature = "serde")]
impl TryFrom<LegFields> for Leg {
    type Error = StiffnessError;
    fn try_from(f: LegFields) -> Result<Self> {
        Self::new(f.elements)
    }
}

#[cfg(feature = "serde")]
impl From<Leg> for LegFields {
    fn from(leg: Leg) -> Self {
        Self {
            elements: leg.elements,
        }
    }
}

impl Leg {
    /// A leg from its chain of elements, base first.
    ///
    /// # Errors
    /// * [`StiffnessError::NonFinite`] for a non-finite transform, coordinate or compliance;
    /// * [`StiffnessError::Parameter`] for a non-positive 1-dof stiffness;
    /// * [`StiffnessError::NotPositiveDefinite`] for a 6-dof compliance that is not symmetric
    ///   positive definite.
    pub fn new(elements: Vec<LegElement>) -> Result<Self> {
        for element in &elements {
            match element {
                LegElement::Fixed(iso) => {
                    ensure_finite(
                        "fixed transform translation",
                        iso.translation.vector.as_slice(),
                    )?;
                    ensure_finite("fixed transform rotation", iso.rotation.coords.as_slice())?;
                }
                LegElement::Actuated { joint, value } | LegElement::Passive { joint, value } => {
                    ensure_finite("joint axis", joint.axis.as_slice())?;
                    ensure_finite("joint coordinate", &[*value])?;
                }
                LegElement::Spring1 { joint, stiffness } => {
                    ensure_finite("joint axis", joint.axis.as_slice())?;
                    pkm_kinematics::ensure_stiffness("spring stiffness", *stiffness)?;
                }
                LegElement::Spring6 { compliance } => {
                    ensure_finite("spring compliance", compliance.as_slice())?;
                    let asym = (compliance - compliance.transpose()).norm();
                    if asym > 1e-9 * compliance.norm() || compliance.cholesky().is_none() {
                        return Err(StiffnessError::NotPositiveDefinite {
                            what: "6-dof spring compliance",
                            smallest: smallest_relative_eigenvalue(&DMatrix::from_column_slice(
                                6,
                                6,
                                compliance.as_slice(),
                            )),
                        });
                    }
                }
            }
        }
        Ok(Self { elements })
    }

    /// The chain's elements, base first.
    #[must_use]
    pub fn elements(&self) -> &[LegElement] {
        &self.elements
    }

    /// Nominal pose of the chain's end frame (all springs undeflected), in the base frame.
    #[must_use]
    pub fn end_frame(&self) -> Isometry3<f64> {
        self.elements
            .iter()
            .fold(Isometry3::identity(), |frame, element| match element {
                LegElement::Fixed(iso) => frame * iso,
                LegElement::Actuated { joint, value } | LegElement::Passive { joint, value } => {
                    frame * joint.motion(*value)
                }
                LegElement::Spring1 { .. } | LegElement::Spring6 { .. } => frame,
            })
    }

    /// `J_theta`, `K_theta^-1` and `J_q` (eq. 2.6, 2.34), from the screw axes of the springs
    /// and passive joints, at the chain's end point.
    #[must_use]
    pub fn jacobians(&self) -> LegJacobians {
        let end = self.end_frame().translation.vector;
        let mut theta_columns: Vec<Vector6<f64>> = Vec::new();
        let mut compliance_blocks: Vec<DMatrix<f64>> = Vec::new();
        let mut q_columns: Vec<Vector6<f64>> = Vec::new();
        let mut frame = Isometry3::identity();
        for element in &self.elements {
            match element {
                LegElement::Fixed(iso) => frame *= iso,
                LegElement::Actuated { joint, value } => frame *= joint.motion(*value),
                LegElement::Passive { joint, value } => {
                    q_columns.push(joint.screw(&frame, &end));
                    frame *= joint.motion(*value);
                }
                LegElement::Spring1 { joint, stiffness } => {
                    theta_columns.push(joint.screw(&frame, &end));
                    compliance_blocks.push(DMatrix::from_element(1, 1, 1.0 / stiffness));
                }
                LegElement::Spring6 { compliance } => {
                    let block = spring_jacobian(&frame, &end);
                    theta_columns.extend(block.column_iter().map(|c| c.into_owned()));
                    compliance_blocks.push(DMatrix::from_column_slice(6, 6, compliance.as_slice()));
                }
            }
        }
        let n = theta_columns.len();
        let mut k_theta_inv = DMatrix::zeros(n, n);
        let mut at = 0;
        for block in compliance_blocks {
            let size = block.nrows();
            k_theta_inv
                .view_mut((at, at), (size, size))
                .copy_from(&block);
            at += size;
        }
        LegJacobians {
            j_theta: from_columns(&theta_columns),
            k_theta_inv,
            j_q: from_columns(&q_columns),
        }
    }

    /// `S_theta = J_theta K_theta^-1 J_theta^T` (eq. 2.33): the compliance of the springs seen
    /// at the end point, passive joints locked.
    #[must_use]
    pub fn spring_compliance(&self) -> Matrix6<f64> {
        let j = self.jacobians();
        let s = &j.j_theta * &j.k_theta_inv * j.j_theta.transpose();
        Matrix6::from_fn(|r, c| 0.5 * (s[(r, c)] + s[(c, r)]))
    }

    /// Eq. (2.36): the leg's Cartesian stiffness `K_i`, solving (2.33) as
    /// `K_i = N (N^T S_theta N)^-1 N^T` with `N` a basis of the wrenches the passive joints
    /// cannot absorb (see the module documentation). Singular when the leg has passive joints.
    ///
    /// # Errors
    /// [`StiffnessError::NotPositiveDefinite`] when the leg has no spring in a direction it
    /// constrains (it would be infinitely stiff there).
    pub fn cartesian_stiffness(&self) -> Result<Matrix6<f64>> {
        let j = self.jacobians();
        let s = &j.j_theta * &j.k_theta_inv * j.j_theta.transpose();
        let n = constrained_wrench_basis(&j.j_q);
        let reduced = n.transpose() * s * &n;
        let k =
            if reduced.nrows() == 0 {
                DMatrix::zeros(6, 6)
            } else {
                let chol = reduced.clone().cholesky().ok_or_else(|| {
                    StiffnessError::NotPositiveDefinite {
                        what: "leg compliance N^T S_theta N",
                        smallest: smallest_relative_eigenvalue(&reduced),
                    }
                })?;
                &n * chol.solve(&n.transpose())
            };
        Ok(Matrix6::from_fn(|r, c| 0.5 * (k[(r, c)] + k[(c, r)])))
    }
}

/// A 6 x n matrix from its columns (`Matrix6xX::from_columns` panics on an empty slice).
fn from_columns(columns: &[Vector6<f64>]) -> Matrix6xX<f64> {
    let mut m = Matrix6xX::zeros(columns.len());
    for (i, c) in columns.iter().enumerate() {
        m.set_column(i, c);
    }
    m
}

/// Basis `N` (6 x k, orthonormal columns) of the null space of `J_q^T`.
fn constrained_wrench_basis(j_q: &Matrix6xX<f64>) -> DMatrix<f64> {
    let mut gram = Matrix6::zeros();
    for column in j_q.column_iter() {
        let norm = column.norm();
        if norm > 0.0 {
            gram += column * column.transpose() / (norm * norm);
        }
    }
    let eigen = SymmetricEigen::new(gram);
    let largest = eigen.eigenvalues.max().max(1.0);
    let null: Vec<Vector6<f64>> = (0..6)
        .filter(|&i| eigen.eigenvalues[i] <= RANK_TOLERANCE * largest)
        .map(|i| eigen.eigenvectors.column(i).into_owned())
        .collect();
    let mut n = DMatrix::zeros(6, null.len());
    for (i, v) in null.iter().enumerate() {
        n.column_mut(i).copy_from(v);
    }
    n
}

/// Jacobian (6x6) of a 6-dof spring at `frame`: end-point twist `(omega; v)` per local
/// deflection `(delta_theta; delta_p)`, `[[R, 0], [-[p_e - p]x R, R]]`.
pub(crate) fn spring_jacobian(frame: &Isometry3<f64>, end: &Vector3<f64>) -> Matrix6<f64> {
    let r = frame.rotation.to_rotation_matrix().into_inner();
    let arm = end - frame.translation.vector;
    let mut j = Matrix6::zeros();
    j.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&r);
    j.fixed_view_mut::<3, 3>(LINEAR, ANGULAR)
        .copy_from(&(-arm.cross_matrix() * r));
    j.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&r);
    j
}

/// Smallest eigenvalue of a symmetric matrix divided by its largest absolute eigenvalue
/// (reported in errors).
pub(crate) fn smallest_relative_eigenvalue(m: &DMatrix<f64>) -> f64 {
    let sym = 0.5 * (m + m.transpose());
    let values = sym.symmetric_eigenvalues();
    let largest = values.amax();
    if largest > 0.0 {
        values.min() / largest
    } else {
        0.0
    }
}

/// A mechanism as parallel legs joining at one point, for the virtual joint method.
///
/// # Example
/// Two collinear cantilevers clamped at both ends of a segment hold its midpoint:
/// ```
/// use pkm_stiffness::{Beam, CrossSection, Leg, LegElement, Material, VjmModel};
/// use nalgebra::{Isometry3, Vector3};
/// let beam = Beam::new(0.5, CrossSection::solid_circle(0.01)?, Material::steel())?;
/// let leg = |start: Isometry3<f64>| Leg::new(vec![
///     LegElement::Fixed(start),
///     LegElement::Fixed(Isometry3::translation(0.5, 0.0, 0.0)),
///     LegElement::Spring6 { compliance: beam.compliance() },
/// ]);
/// let left = leg(Isometry3::translation(-0.5, 0.0, 0.0))?;
/// let right = leg(Isometry3::new(Vector3::new(0.5, 0.0, 0.0), Vector3::new(0.0, 0.0, std::f64::consts::PI)))?;
/// let k = VjmModel::new(vec![left, right])?.cartesian_stiffness()?;
/// // lateral stiffness of a clamped-clamped beam of span 1 m at mid-span: 2 x 12 E I / (0.5 m)^3
/// let ei = 210e9 * std::f64::consts::PI * 0.01f64.powi(4) / 4.0;
/// let y = pkm_stiffness::six_vector::LINEAR + 1;
/// assert!((k[(y, y)] / (24.0 * ei / 0.125) - 1.0).abs() < 1e-9);
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "VjmModelFields", into = "VjmModelFields")
)]
pub struct VjmModel {
    legs: Vec<Leg>,
}

/// The stored fields of a [`VjmModel`], checked by [`VjmModel::new`] on deserialization
/// (each leg by [`Leg::new`]).
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct VjmModelFields {
    legs: Vec<Leg>,
}

#[cfg(feature = "serde")]
impl TryFrom<VjmModelFields> for VjmModel {
    type Error = StiffnessError;
    fn try_from(f: VjmModelFields) -> Result<Self> {
        Self::new(f.legs)
    }
}

#[cfg(feature = "serde")]
impl From<VjmModel> for VjmModelFields {
    fn from(model: VjmModel) -> Self {
        Self { legs: model.legs }
    }
}

impl VjmModel {
    /// A model from legs that all end at the same point (the platform reference point).
    ///
    /// # Errors
    /// [`StiffnessError::LegsDisconnected`] if a leg ends farther than `1e-9` (relative to the
    /// size of the chains) from leg 0; [`StiffnessError::DimensionMismatch`] for no legs.
    pub fn new(legs: Vec<Leg>) -> Result<Self> {
        let Some(first) = legs.first() else {
            return Err(StiffnessError::DimensionMismatch {
                what: "number of legs",
                expected: 1,
                found: 0,
            });
        };
        let end = first.end_frame().translation.vector;
        let scale = legs
            .iter()
            .map(chain_size)
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        for (leg, l) in legs.iter().enumerate() {
            let distance = (l.end_frame().translation.vector - end).norm();
            if distance > 1e-9 * scale {
                return Err(StiffnessError::LegsDisconnected { leg, distance });
            }
        }
        Ok(Self { legs })
    }

    /// The legs.
    #[must_use]
    pub fn legs(&self) -> &[Leg] {
        &self.legs
    }

    /// The common end point (m), where the stiffness is expressed.
    #[must_use]
    pub fn end_point(&self) -> Vector3<f64> {
        self.legs
            .first()
            .map_or_else(Vector3::zeros, |l| l.end_frame().translation.vector)
    }

    /// Eq. (2.37): `K = sum_i K_i`, in base axes at the end point.
    ///
    /// # Errors
    /// As [`Leg::cartesian_stiffness`].
    pub fn cartesian_stiffness(&self) -> Result<Matrix6<f64>> {
        self.legs.iter().try_fold(
            Matrix6::zeros(),
            |k, leg| Ok(k + leg.cartesian_stiffness()?),
        )
    }
}

/// Sum of the lengths of a chain's translations (m), the scale of its geometry.
fn chain_size(leg: &Leg) -> f64 {
    leg.elements
        .iter()
        .map(|e| match e {
            LegElement::Fixed(iso) => iso.translation.vector.norm(),
            LegElement::Actuated { joint, value } | LegElement::Passive { joint, value }
                if joint.kind == JointKind::Prismatic =>
            {
                value.abs()
            }
            _ => 0.0,
        })
        .sum()
}
