//! Stiffness of the Orthoglide 3-axis: a matrix-structural-analysis reference and a closed-form
//! virtual-joint model for placement and design loops.
//!
//! The thesis has no Orthoglide stiffness model (it is the "future work" of ch. 4); the model
//! here follows the lumped leg description of Pashkevich, Chablat and Wenger (2009, "Stiffness
//! analysis of overconstrained parallel manipulators", Mech. Mach. Theory 44) and Majou et al.
//! (2007, "Parametric stiffness analysis of the Orthoglide", Mech. Mach. Theory 42), on the
//! geometry of [`Orthoglide::leg_kinematics`] (Annex B, fig. 4.6, Table 4.3).
//!
//! # The model
//! Leg `i` is a P-R-Pa-R chain. In the leg frame of `pkm-kinematics` (`z` = the actuator axis
//! `e_i`, `y` = the axis of the parallelogram's small sides):
//!
//! * the slider `c_ai` moves along `e_i`, held by the actuator's axial spring `k_act` (ball
//!   screw and drive); its guide is rigid in the other five directions;
//! * the foot `M_1`, a beam of length `L_f` at the angle `lambda` from `e_i`, clamped to the
//!   slider, ends at `c_2i`;
//! * a revolute joint about `y` at `c_2i` carries the small side `M_2`: a beam of length `d`
//!   along `y`, centred on `c_2i` (its two halves are two beams);
//! * the long sides `M_3`, `M_4` (length `L`) are beams from the ends of `M_2` to the ends of
//!   `M_5`, with revolute joints about the parallelogram's normal `n` at the four corners;
//! * the small side `M_5` (centred on `c_5i`, along `y`) turns about `y` at `c_5i`, on the
//!   platform link `M_6` (length `e` along `e_i`) which, like the platform, is rigid.
//!
//! All beams are Euler-Bernoulli ([`Beam`], eq. 2.35 with erratum 9). The corners sit at
//! `c_2i -+ (d/2) y` and `c_5i -+ (d/2) y`: the parallelogram is symmetric about the line
//! `c_2i c_5i`, which is the line of the kinematic model (3.19) (`c_5i - c_2i = L u_i`).
//! (Annex B's (B.4)-(B.5), which `leg_kinematics` reproduces for the dynamics, place the centres
//! of `M_3`, `M_4` at `+d/2` and `+3d/2` from that line; this model does not use those two
//! points.) Sections: the foot's local `z` axis is the leg's `x` axis (normal to the foot's
//! plane); the sides' and bars' local `z` is the parallelogram normal `n`, so that a
//! [`crate::SectionShape::Rectangle`]'s `width` lies in the plane of its member.
//!
//! The legs are overconstrained (the six rotation constraints of the three legs span only the
//! three rotations), so every leg carries couples and the 6x6 Cartesian stiffness is regular
//! away from parallel singularities.
//!
//! # Two computations of the same matrix
//! * [`OrthoglideStiffness::msa_structure`]: the reference, matrix structural analysis
//!   ([`FrameStructure`]) of the whole machine (3 x 7 beams, 3 x 7 joints, 117 unknowns),
//!   condensed on the platform point `P`.
//! * [`OrthoglideStiffness::stiffness`]: the fast path, the virtual joint method (eq. 2.33, 2.36,
//!   2.37) in closed form, allocation-free. Per leg, the springs are the actuator, the foot's
//!   tip compliance (2.35, constant in the leg frame, computed once) and the parallelogram;
//!   the passive motions are the two revolute joints about `y` and the parallelogram's
//!   translation along `w = n x u_i`. The leg then transmits three wrenches: the force along
//!   `u_i` on the line `c_2i c_5i` and the two couples normal to `y`, so that
//!   `K_i = N (N^T S N)^-1 N^T` needs one 3x3 inverse. The parallelogram is solved in its own
//!   plane, where in-plane and out-of-plane loads decouple: in the plane each half
//!   (side-bar-side, pinned at both ends of the bar) transmits only the force along its bar, of
//!   compliance `c = L/(E A_b) + 2 [(u.y)^2 (d/2)/(E A_s) + (1 - (u.y)^2) (d/2)^3/(3 E I_s)]`,
//!   so the parallelogram's compliance at `c_5i` is `c/2` along `u_i` and `c/(2 h^2)` about
//!   `n` (`h = (d/2) cos q3`); out of the plane each half is three clamped beams in series and
//!   the two halves add as stiffnesses. It is the same beam model as the MSA: both agree to
//!   round-off (`tests/orthoglide.rs`, relative Frobenius error < 1e-6 required, below 1e-12
//!   observed).
//!
//! # What path placement uses
//! [`TranslationalStiffness`]: the compliance `C_t` of `P` under a force (the platform free to
//! rotate elastically: the 3x3 translational block of `K^-1`), its inverse `K_t`, the
//! smallest and largest eigenvalues of `K_t` (N/m) and the deflection `C_t f` (m) under a
//! force `f` (N).
//!
//! # Units and parameters
//! SI: m, N, Pa; `K` ordered `(rot_x, rot_y, rot_z, x, y, z)` ([`crate::six_vector`]) in base
//! axes at `P` (N m/rad, N/rad, N/m). The thesis gives the geometry (Table 4.3) and the masses of the leg members, but
//! no section, material or actuator stiffness: every such value is a parameter of
//! [`OrthoglideStiffnessSpec`], and [`OrthoglideStiffnessSpec::assumed_3axis`] documents the
//! **ASSUMED** defaults.
//!
//! # Example
//! The assumed Orthoglide 3-axis at its isotropic point and at `Q-`:
//! ```
//! use pkm_kinematics::{Mechanism, WorkingMode, na::Vector3};
//! use pkm_stiffness::OrthoglideStiffness;
//!
//! let model = OrthoglideStiffness::assumed_3axis()?;
//! let iso = model.translational_at(&Vector3::zeros(), WorkingMode(0))?;
//! // isotropic by the machine's symmetry
//! assert!((iso.max_stiffness / iso.min_stiffness - 1.0) < 1e-9);
//! let q_minus = model.robot().workspace().q_minus();
//! let corner = model.translational_at(&q_minus, WorkingMode(0))?;
//! assert!(corner.min_stiffness < iso.min_stiffness);
//! // deflection (m) under a 100 N force along x
//! let delta = corner.deflection(&Vector3::new(100.0, 0.0, 0.0));
//! assert!(delta.x > 0.0);
//! // the closed form equals matrix structural analysis of the same beams
//! let rho = model.robot().inverse_kinematics(&q_minus, WorkingMode(0))?;
//! let k = model.stiffness(&q_minus, &rho)?;
//! let (frame, platform) = model.msa_structure(&q_minus, &rho)?;
//! let k_msa = frame.condensed_stiffness(platform)?;
//! assert!((k - k_msa).norm() < 1e-6 * k_msa.norm());
//! # Ok::<(), pkm_stiffness::StiffnessError>(())
//! ```

use nalgebra::{Matrix3, Matrix6, SMatrix, Unit, Vector2, Vector3};
use pkm_kinematics::mechanisms::{LegElement, LegKinematics};
use pkm_kinematics::{KinematicsError, Mechanism, Orthoglide, Singularity, Vector, WorkingMode};

use crate::StiffnessModel;
use crate::beam::Beam;
use crate::error::{Result, StiffnessError, ensure_finite, ensure_positive};
use crate::material::Material;
use crate::msa::{FrameStructure, NodeId};
use crate::prr3::{ActuatorStiffness, carried_out_of_plane, out_of_plane_block, spd_inverse_3};
use crate::section::CrossSection;
use crate::six_vector::{ANGULAR, LINEAR};
use crate::vjm::{JointAxis, smallest_relative_eigenvalue};

/// Table 4.3: mass of the foot `M_1` (kg).
const MASS_FOOT: f64 = 0.248;
/// Table 4.3: mass of a small side `M_2`, `M_5` (kg).
const MASS_SIDE: f64 = 0.095;
/// Table 4.3: mass of a long side `M_3`, `M_4` (kg).
const MASS_BAR: f64 = 0.117;
/// Table 3.12: radius `r_bs` (m) and length `l_bs` (m) of the ball screw.
const BALL_SCREW: (f64, f64) = (0.0125, 0.800);

/// Ratio of the smallest to the largest eigenvalue of `K_t` at or under which
/// [`TranslationalStiffness::from_cartesian`] reports a singular posture (round-off level: at
/// an exact parallel singularity the ratio is about 1e-16).
const SINGULAR_RATIO: f64 = 1e-12;

/// The parameters of an [`OrthoglideStiffness`], as they are (de)serialized; validated on
/// conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OrthoglideStiffnessSpec {
    /// The kinematic model and its leg geometry (`L`, `L_f`, `lambda`, `d`, `e`); `d > 0`.
    pub robot: Orthoglide,
    /// Axial stiffness of each actuator (ball screw and drive), `k_act` (N/m).
    pub actuator: ActuatorStiffness,
    /// Section of the foot `M_1` (unused when `L_f = 0`).
    pub foot_section: CrossSection,
    /// Section of the small sides `M_2`, `M_5` of the parallelogram.
    pub side_section: CrossSection,
    /// Section of the long sides (bars) `M_3`, `M_4` of the parallelogram.
    pub bar_section: CrossSection,
    /// Material of foot and parallelogram.
    pub material: Material,
}

impl OrthoglideStiffnessSpec {
    /// The Orthoglide 3-axis of Tables 4.1-4.3 ([`Orthoglide::orthoglide_3axis`]) with
    /// **ASSUMED** stiffness parameters (the thesis gives none):
    ///
    /// * material: aluminium ([`Material::aluminium`], `E = 69 GPa`, `2700 kg/m^3`);
    /// * sections: solid circles whose mass equals Table 4.3's member masses at that density,
    ///   `r = sqrt(m / (pi rho l))`: foot `m_1 = 0.248 kg` over `L_f = 0.150 m` (`r = 13.96
    ///   mm`), small sides `m_2 = m_5 = 0.095 kg` over `d = 0.080 m` (`r = 11.83 mm`), bars
    ///   `m_3 = m_4 = 0.117 kg` over `L = 0.310 m` (`r = 6.67 mm`). The table's masses include
    ///   joints and fittings, so these sections are a reading, not a drawing;
    /// * actuator: the axial stiffness of the ball screw of Table 3.12 over its whole length,
    ///   `E_steel pi r_bs^2 / l_bs = 210 GPa x pi (12.5 mm)^2 / 0.8 m = 1.289e8 N/m` (nut,
    ///   bearings and motor taken as rigid; that screw is the 5-axis one, taken for the 3-axis).
    ///
    /// # Errors
    /// None in practice (the values are valid).
    pub fn assumed_3axis() -> Result<Self> {
        let robot = Orthoglide::orthoglide_3axis()?;
        let material = Material::aluminium();
        let geometry = robot.leg_geometry();
        let section = |mass: f64, length: f64| {
            CrossSection::solid_circle(
                (mass / (material.density() * std::f64::consts::PI * length)).sqrt(),
            )
        };
        let steel = Material::steel();
        let (r_bs, l_bs) = BALL_SCREW;
        Ok(Self {
            robot,
            actuator: ActuatorStiffness::Spring {
                stiffness: steel.youngs_modulus() * std::f64::consts::PI * r_bs * r_bs / l_bs,
            },
            foot_section: section(MASS_FOOT, geometry.foot_length)?,
            side_section: section(MASS_SIDE, geometry.parallelogram_width)?,
            bar_section: section(MASS_BAR, robot.link_length())?,
            material,
        })
    }
}

/// Compliances of the model that do not depend on the posture, computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Constants {
    /// `1 / k_act` (m/N), 0 for rigid actuators.
    actuator_compliance: f64,
    /// Tip compliance (2.35) of the foot at `c_2i`, in leg-frame axes (zero when `L_f = 0`).
    foot: Matrix6<f64>,
    /// `L / (E A_b)` (m/N): axial compliance of a bar.
    bar_axial: f64,
    /// `(d/2) / (E A_s)` (m/N): axial compliance of half a small side.
    side_axial: f64,
    /// `(d/2)^3 / (3 E I_z,s)` (m/N): in-plane bending compliance of half a small side.
    side_bending: f64,
    /// Out-of-plane block `(z, rot_x, rot_y)` of a bar's tip compliance (local axes).
    bar_out_of_plane: Matrix3<f64>,
    /// Out-of-plane block of half a small side's tip compliance (local axes).
    side_out_of_plane: Matrix3<f64>,
}

/// The stiffness model of an [`Orthoglide`] (see the [module documentation](self)).
///
/// # Example
/// A stiffer actuator and thicker bars than the assumed defaults:
/// ```
/// use pkm_kinematics::{WorkingMode, na::Vector3};
/// use pkm_stiffness::{
///     ActuatorStiffness, CrossSection, OrthoglideStiffness, OrthoglideStiffnessSpec,
/// };
///
/// let assumed = OrthoglideStiffnessSpec::assumed_3axis()?;
/// let stiffer = OrthoglideStiffness::new(OrthoglideStiffnessSpec {
///     actuator: ActuatorStiffness::Spring { stiffness: 3e8 },
///     bar_section: CrossSection::solid_circle(0.010)?,
///     ..assumed
/// })?;
/// let p = Vector3::new(0.02, -0.03, 0.01);
/// let k0 = OrthoglideStiffness::new(assumed)?.translational_at(&p, WorkingMode(0))?;
/// let k1 = stiffer.translational_at(&p, WorkingMode(0))?;
/// assert!(k1.min_stiffness > k0.min_stiffness);
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "OrthoglideStiffnessSpec", into = "OrthoglideStiffnessSpec")
)]
pub struct OrthoglideStiffness {
    spec: OrthoglideStiffnessSpec,
    constants: Constants,
}

impl TryFrom<OrthoglideStiffnessSpec> for OrthoglideStiffness {
    type Error = StiffnessError;
    fn try_from(spec: OrthoglideStiffnessSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<OrthoglideStiffness> for OrthoglideStiffnessSpec {
    fn from(model: OrthoglideStiffness) -> Self {
        model.spec
    }
}

/// The translational stiffness of the platform point `P` (the Orthoglide's platform only
/// translates; its rotations are elastic only).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TranslationalStiffness {
    /// `C_t` (m/N): the translation of `P` per unit force at `P`, the platform free to rotate
    /// elastically (no moment applied): the translational 3x3 block of `K^-1`.
    pub compliance: Matrix3<f64>,
    /// `K_t = C_t^-1 = K_tt - K_tr K_rr^-1 K_rt` (N/m), the Schur complement of the rotational
    /// block of the 6x6 `K`.
    pub stiffness: Matrix3<f64>,
    /// Smallest eigenvalue of `K_t` (N/m): the worst-case force per unit deflection,
    /// `min |f| / |C_t f|` over force directions.
    pub min_stiffness: f64,
    /// Largest eigenvalue of `K_t` (N/m).
    pub max_stiffness: f64,
}

impl TranslationalStiffness {
    /// The translational stiffness of a 6x6 Cartesian stiffness `K` ordered
    /// `(rot_x, rot_y, rot_z, x, y, z)` ([`crate::six_vector`]; N m/rad, N/rad, N/m).
    ///
    /// # Errors
    /// [`StiffnessError::NonFinite`] for a non-finite `K`;
    /// [`StiffnessError::NotPositiveDefinite`] if the rotational block or the translational
    /// stiffness is not positive definite, or if the smallest eigenvalue of `K_t` is at most
    /// `1e-12` times the largest (a parallel singularity, where round-off leaves a tiny
    /// positive eigenvalue).
    pub fn from_cartesian(k: &Matrix6<f64>) -> Result<Self> {
        ensure_finite("stiffness matrix", k.as_slice())?;
        let k_tt: Matrix3<f64> = k.fixed_view::<3, 3>(LINEAR, LINEAR).into_owned();
        let k_tr: Matrix3<f64> = k.fixed_view::<3, 3>(LINEAR, ANGULAR).into_owned();
        let k_rr: Matrix3<f64> = k.fixed_view::<3, 3>(ANGULAR, ANGULAR).into_owned();
        let c_rr =
            spd_inverse_3(&k_rr).ok_or_else(|| not_pd("rotational stiffness K_rr", &k_rr))?;
        let schur = k_tt - k_tr * c_rr * k_tr.transpose();
        let stiffness = 0.5 * (schur + schur.transpose());
        let compliance = spd_inverse_3(&stiffness)
            .ok_or_else(|| not_pd("translational stiffness K_t", &stiffness))?;
        let (min_stiffness, max_stiffness) = eigenvalue_range(&stiffness);
        if min_stiffness <= SINGULAR_RATIO * max_stiffness {
            return Err(StiffnessError::NotPositiveDefinite {
                what: "translational stiffness K_t",
                smallest: min_stiffness / max_stiffness,
            });
        }
        Ok(Self {
            compliance,
            stiffness,
            min_stiffness,
            max_stiffness,
        })
    }

    /// Deflection `C_t f` (m) of `P` under the force `f` (N).
    #[must_use]
    pub fn deflection(&self, force: &Vector3<f64>) -> Vector3<f64> {
        self.compliance * force
    }
}

/// Smallest and largest eigenvalues of a symmetric 3x3 matrix, in closed form (Smith 1961,
/// "Eigenvalues of a symmetric 3 x 3 matrix", Commun. ACM 4): with `q = tr(M)/3`,
/// `p = sqrt(|M - q I|_F^2 / 6)` and `r = det((M - q I)/p)/2`, they are
/// `q + 2 p cos(acos(r)/3 + 2 pi/3)` and `q + 2 p cos(acos(r)/3)`. Absolute accuracy is
/// round-off times `|M|`, as for an iterative solver.
fn eigenvalue_range(m: &Matrix3<f64>) -> (f64, f64) {
    let q = m.trace() / 3.0;
    let shifted = m - Matrix3::from_diagonal_element(q);
    let p = (shifted.norm_squared() / 6.0).sqrt();
    if p == 0.0 {
        return (q, q);
    }
    let r = ((shifted / p).determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    (
        q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos(),
        q + 2.0 * p * phi.cos(),
    )
}

/// The error for a 3x3 matrix that is not positive definite.
fn not_pd(what: &'static str, m: &Matrix3<f64>) -> StiffnessError {
    StiffnessError::NotPositiveDefinite {
        what,
        smallest: smallest_relative_eigenvalue(&nalgebra::DMatrix::from_column_slice(
            3,
            3,
            m.as_slice(),
        )),
    }
}

impl OrthoglideStiffness {
    /// A model from its parameters.
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] for a non-positive actuator stiffness (`k_act`) or
    /// a parallelogram width `d = 0` (the parallelogram would not resist rotation about its
    /// normal); the other parameters are valid by construction.
    pub fn new(spec: OrthoglideStiffnessSpec) -> Result<Self> {
        let actuator_compliance = match spec.actuator {
            ActuatorStiffness::Rigid => 0.0,
            ActuatorStiffness::Spring { stiffness } => {
                1.0 / pkm_kinematics::ensure_stiffness("k_act", stiffness)?
            }
        };
        let geometry = spec.robot.leg_geometry();
        let half_side = Beam::new(
            0.5 * ensure_positive("d", geometry.parallelogram_width)?,
            spec.side_section,
            spec.material,
        )?;
        let bar = Beam::new(spec.robot.link_length(), spec.bar_section, spec.material)?;
        let foot = if geometry.foot_length > 0.0 {
            let beam = Beam::new(geometry.foot_length, spec.foot_section, spec.material)?;
            // local axes in the leg frame: x along the foot, z = the leg's x axis
            let (s, c) = geometry.foot_angle.sin_cos();
            let r = Matrix3::new(0.0, 0.0, 1.0, s, -c, 0.0, c, s, 0.0);
            let mut t = Matrix6::zeros();
            t.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&r);
            t.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&r);
            t * beam.compliance() * t.transpose()
        } else {
            Matrix6::zeros()
        };
        let e = spec.material.youngs_modulus();
        let l_s = half_side.length();
        Ok(Self {
            spec,
            constants: Constants {
                actuator_compliance,
                foot,
                bar_axial: bar.length() / (e * spec.bar_section.area()),
                side_axial: l_s / (e * spec.side_section.area()),
                side_bending: l_s.powi(3) / (3.0 * e * spec.side_section.i_z()),
                bar_out_of_plane: out_of_plane_block(&bar.compliance()),
                side_out_of_plane: out_of_plane_block(&half_side.compliance()),
            },
        })
    }

    /// The Orthoglide 3-axis with the **ASSUMED** parameters of
    /// [`OrthoglideStiffnessSpec::assumed_3axis`].
    ///
    /// # Errors
    /// None in practice.
    pub fn assumed_3axis() -> Result<Self> {
        Self::new(OrthoglideStiffnessSpec::assumed_3axis()?)
    }

    /// The parameters.
    #[must_use]
    pub fn spec(&self) -> &OrthoglideStiffnessSpec {
        &self.spec
    }

    /// The kinematic model.
    #[must_use]
    pub fn robot(&self) -> &Orthoglide {
        &self.spec.robot
    }

    /// Checks that `(p, rho)` is finite and closes the loops (3.19).
    fn check_assembled(&self, p: &Vector3<f64>, rho: &Vector<3>) -> Result<()> {
        ensure_finite("pose", p.as_slice())?;
        ensure_finite("joint position", rho.as_slice())?;
        let l = self.spec.robot.link_length();
        for leg in 0..3 {
            let residual = ((p - Vector3::ith(leg, rho[leg])).norm() - l).abs();
            if residual.is_nan() || residual > 1e-8 * l {
                return Err(StiffnessError::NotAssembled { leg, residual });
            }
        }
        Ok(())
    }

    /// The configuration of every leg element at `(p, rho)`, checked to be assembled.
    fn assembled_legs(&self, p: &Vector3<f64>, rho: &Vector<3>) -> Result<[LegKinematics; 3]> {
        self.check_assembled(p, rho)?;
        let zero = Vector3::zeros();
        Ok(self
            .spec
            .robot
            .leg_kinematics_at_joints((p, &zero, &zero), (rho, &zero, &zero))?)
    }

    /// The 6x6 Cartesian stiffness `K` (eq. 2.37) at the assembled configuration `(p, rho)`
    /// (m, m): base axes, at `P`, ordered `(rot_x, rot_y, rot_z, x, y, z)`
    /// ([`crate::six_vector`]), in N m/rad, N/rad, N/m. Closed form, allocation-free (see the module documentation).
    ///
    /// The link directions are the rows of the parallel Jacobian `A` of
    /// [`Mechanism::jacobians`] (`L u_i^T`), expressed in the leg frames of
    /// [`LegKinematics::frame`] (leg axes `(x, y, z)` = base axes `(i+1, i+2, i)`); this skips
    /// the element motions of [`Orthoglide::leg_kinematics_at_joints`], which the MSA reference
    /// uses (the two agree, `tests/orthoglide.rs`).
    ///
    /// # Errors
    /// [`StiffnessError::NonFinite`] for non-finite inputs; [`StiffnessError::NotAssembled`] if
    /// `(p, rho)` does not close the loops (use [`OrthoglideStiffness::stiffness_at`] to solve
    /// them); [`StiffnessError::Kinematics`] (serial singularity, inverse condition
    /// `|cos q3|`) where a link is parallel to its small sides.
    pub fn stiffness(&self, p: &Vector3<f64>, rho: &Vector<3>) -> Result<Matrix6<f64>> {
        self.check_assembled(p, rho)?;
        let links = self.spec.robot.jacobians(p, rho)?.a / self.spec.robot.link_length();
        let mut k = Matrix6::zeros();
        for i in 0..3 {
            // leg axes (x, y, z) are the base axes (i+1, i+2, i), in each 3-block
            let axis = |a: usize| 3 * (a / 3) + (i + 1 + a % 3) % 3;
            let u = Vector3::from_fn(|a, _| links[(i, axis(a))]);
            let local = self.leg_stiffness(&u)?;
            for r in 0..6 {
                for c in 0..6 {
                    k[(axis(r), axis(c))] += local[(r, c)];
                }
            }
        }
        Ok(k)
    }

    /// Eq. (2.36) for one leg: its Cartesian stiffness at `P` in leg-frame axes, for the unit
    /// link direction `u` in the leg frame.
    fn leg_stiffness(&self, u: &Vector3<f64>) -> Result<Matrix6<f64>> {
        let c = &self.constants;
        let g = self.spec.robot.leg_geometry();
        let (half_width, length) = (0.5 * g.parallelogram_width, self.spec.robot.link_length());
        // parallelogram frame (u, w, n): n normal to the plane of y and u
        let cos_q3 = u.x.hypot(u.z);
        if cos_q3 <= 1e-12 {
            return Err(KinematicsError::Singular {
                kind: Singularity::Serial,
                inverse_condition: cos_q3,
            }
            .into());
        }
        let n = Vector3::new(-u.z, 0.0, u.x) / cos_q3;
        let w = n.cross(u);
        // the small sides' axis y in the plane's (u, w) coordinates
        let side = Vector2::new(u.y, w.y);

        // in-plane: each half transmits the force along its bar, compliance c_half
        let c_half =
            c.bar_axial + 2.0 * (side.x * side.x * c.side_axial + side.y * side.y * c.side_bending);
        let arm = half_width * side.y;
        let (c_axial, c_turn) = (0.5 * c_half, 0.5 * c_half / (arm * arm));

        // out of the plane: two halves of three clamped beams each, in parallel
        let mut k_out = Matrix3::zeros();
        for sign in [-1.0, 1.0] {
            let corner = side * (sign * half_width);
            let s = carried_out_of_plane(
                &c.side_out_of_plane,
                &(side * sign),
                &(Vector2::new(length, 0.0) - corner),
            ) + carried_out_of_plane(&c.bar_out_of_plane, &Vector2::x(), &(-corner))
                + carried_out_of_plane(&c.side_out_of_plane, &(-side * sign), &Vector2::zeros());
            k_out +=
                spd_inverse_3(&s).ok_or_else(|| not_pd("parallelogram half compliance", &s))?;
        }
        let c_out = spd_inverse_3(&k_out)
            .ok_or_else(|| not_pd("parallelogram out-of-plane stiffness", &k_out))?;

        // N^T S N over the transmitted wrenches: force u on the line c_2 c_5, couples x and z
        let foot_tt = c.foot.fixed_view::<3, 3>(LINEAR, LINEAR);
        let foot_tr = c.foot.fixed_view::<3, 3>(LINEAR, ANGULAR);
        let couples = [0, 2];
        let out_arm = |j: usize| Vector3::new(0.0, u[j], w[j]);
        let mut m = Matrix3::zeros();
        m[(0, 0)] = c.actuator_compliance * u.z * u.z + u.dot(&(foot_tt * u)) + c_axial;
        for (a, &ja) in couples.iter().enumerate() {
            let coupling = u.dot(&foot_tr.column(ja));
            m[(0, a + 1)] = coupling;
            m[(a + 1, 0)] = coupling;
            for (b, &jb) in couples.iter().enumerate() {
                m[(a + 1, b + 1)] = c.foot[(ANGULAR + ja, ANGULAR + jb)]
                    + n[ja] * n[jb] * c_turn
                    + out_arm(ja).dot(&(c_out * out_arm(jb)));
            }
        }
        let k_reduced =
            spd_inverse_3(&m).ok_or_else(|| not_pd("Orthoglide leg compliance N^T S N", &m))?;

        // K_i = N (N^T S N)^-1 N^T, wrenches at P (P = c_5 + e z, c_2 = c_5 - L u)
        let e = g.platform_offset;
        let mut basis = SMatrix::<f64, 6, 3>::zeros();
        basis.fixed_view_mut::<3, 1>(LINEAR, 0).copy_from(u);
        basis[(ANGULAR, 0)] = e * u.y;
        basis[(ANGULAR + 1, 0)] = -e * u.x;
        basis[(ANGULAR, 1)] = 1.0;
        basis[(ANGULAR + 2, 2)] = 1.0;
        let k = basis * k_reduced * basis.transpose();
        Ok(0.5 * (k + k.transpose()))
    }

    /// [`OrthoglideStiffness::stiffness`] at the pose `p` in working mode `mode` (inverse
    /// kinematics first).
    ///
    /// # Errors
    /// [`StiffnessError::Kinematics`] if the pose is unreachable or the mode invalid, and
    /// those of [`OrthoglideStiffness::stiffness`].
    pub fn stiffness_at(&self, p: &Vector3<f64>, mode: WorkingMode) -> Result<Matrix6<f64>> {
        let rho = self.spec.robot.inverse_kinematics(p, mode)?;
        self.stiffness(p, &rho)
    }

    /// The translational stiffness of `P` at the assembled configuration `(p, rho)`, from
    /// [`OrthoglideStiffness::stiffness`] by [`TranslationalStiffness::from_cartesian`].
    ///
    /// # Errors
    /// Those of [`OrthoglideStiffness::stiffness`] and
    /// [`TranslationalStiffness::from_cartesian`] (parallel singularity).
    pub fn translational(
        &self,
        p: &Vector3<f64>,
        rho: &Vector<3>,
    ) -> Result<TranslationalStiffness> {
        TranslationalStiffness::from_cartesian(&self.stiffness(p, rho)?)
    }

    /// [`OrthoglideStiffness::translational`] at the pose `p` in working mode `mode`.
    ///
    /// # Errors
    /// As [`OrthoglideStiffness::stiffness_at`] and [`TranslationalStiffness::from_cartesian`].
    pub fn translational_at(
        &self,
        p: &Vector3<f64>,
        mode: WorkingMode,
    ) -> Result<TranslationalStiffness> {
        TranslationalStiffness::from_cartesian(&self.stiffness_at(p, mode)?)
    }

    /// The matrix-structural-analysis model of the whole machine at `(p, rho)`, and the node of
    /// the platform point `P` to condense it on ([`FrameStructure::condensed_stiffness`]).
    ///
    /// Per leg, with the element positions of [`Orthoglide::leg_kinematics_at_joints`]: a ground
    /// node at the slider `c_ai`, a prismatic joint along `e_i` held by `k_act` (absent for
    /// rigid actuators), the foot beam to `c_2i` (absent when `L_f = 0`), a revolute joint about
    /// `y_i`, the two halves of `M_2` to the corners `c_2i -+ (d/2) y_i`, revolute joints about
    /// `n` there, the bars to the corners `c_5i -+ (d/2) y_i`, revolute joints about `n`, the
    /// two halves of `M_5` to `c_5i`, a revolute joint about `y_i`, and the platform link `M_6`
    /// as a rigid link to `P` ([`FrameStructure::rigid_link`]). 117 unknowns.
    ///
    /// # Errors
    /// As [`OrthoglideStiffness::stiffness`].
    pub fn msa_structure(
        &self,
        p: &Vector3<f64>,
        rho: &Vector<3>,
    ) -> Result<(FrameStructure, NodeId)> {
        let legs = self.assembled_legs(p, rho)?;
        let spec = &self.spec;
        let half_width = 0.5 * spec.robot.leg_geometry().parallelogram_width;
        let mut frame = FrameStructure::new();
        let platform = frame.free_node(*p)?;
        for leg in &legs {
            let axes = leg.frame.matrix();
            let (x_leg, y) = (axes.column(0).into_owned(), axes.column(1).into_owned());
            let actuator_axis = Unit::new_normalize(axes.column(2).into_owned());
            let u = leg.link_direction;
            let n = u.cross(&y).normalize();
            let at = |element: LegElement| leg.element(element).position;

            let mut slider = frame.ground(at(LegElement::Actuator))?;
            if let ActuatorStiffness::Spring { stiffness } = spec.actuator {
                slider =
                    frame.joint(slider, JointAxis::prismatic(actuator_axis), Some(stiffness))?;
            }
            let foot_end = if spec.robot.leg_geometry().foot_length > 0.0 {
                let end = frame.free_node(at(LegElement::FootSide))?;
                frame.beam(slider, end, spec.foot_section, spec.material, x_leg)?;
                end
            } else {
                slider
            };
            let y_axis = Unit::new_normalize(y);
            let n_axis = Unit::new_normalize(n);
            let foot_side = frame.joint(foot_end, JointAxis::revolute(y_axis), None)?;
            let link = frame.rigid_link(platform, at(LegElement::PlatformSide))?;
            let platform_side = frame.joint(link, JointAxis::revolute(y_axis), None)?;
            for sign in [-1.0, 1.0] {
                let offset = y * (sign * half_width);
                let near = frame.free_node(at(LegElement::FootSide) + offset)?;
                frame.beam(foot_side, near, spec.side_section, spec.material, n)?;
                let near_pin = frame.joint(near, JointAxis::revolute(n_axis), None)?;
                let far = frame.free_node(at(LegElement::PlatformSide) + offset)?;
                frame.beam(platform_side, far, spec.side_section, spec.material, n)?;
                let far_pin = frame.joint(far, JointAxis::revolute(n_axis), None)?;
                frame.beam(near_pin, far_pin, spec.bar_section, spec.material, n)?;
            }
        }
        Ok((frame, platform))
    }
}

impl StiffnessModel<3> for OrthoglideStiffness {
    fn cartesian_stiffness(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Matrix6<f64>> {
        self.stiffness(x, q)
    }
}
