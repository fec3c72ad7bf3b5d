//! The stiffness model of the 3-PRR of fig. 2.5 and eq. (2.32)-(2.37).

use nalgebra::{DMatrix, Isometry3, Matrix2, Matrix3, Matrix6, Vector2, Vector3};
use pkm_kinematics::{Mechanism, Prr3, Prr3Leg, Vector, WorkingMode};

use crate::StiffnessModel;
use crate::accuracy::PlanarStiffness;
use crate::beam::Beam;
use crate::error::{Result, StiffnessError, ensure_finite};
use crate::material::Material;
use crate::msa::{FrameStructure, NodeId};
use crate::section::CrossSection;
use crate::six_vector::{ANGULAR, LINEAR};
use crate::vjm::{JointAxis, Leg, LegElement, VjmModel, smallest_relative_eigenvalue};

/// Stiffness of the actuated prismatic joints, `K_act` of eq. (2.34).
///
/// The thesis does not give it (ERRATA, gaps); the default is [`ActuatorStiffness::Rigid`],
/// which drops the 1-dof spring `V_s1` from the chain (2.32).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum ActuatorStiffness {
    /// Infinitely stiff actuators.
    #[default]
    Rigid,
    /// Axial stiffness of each actuator (N/m), e.g. a ball-screw drive's.
    Spring {
        /// Stiffness (N/m).
        stiffness: f64,
    },
}

/// The parameters of a [`Prr3Stiffness`], as they are (de)serialized; validated on conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Prr3StiffnessSpec {
    /// The kinematic model (`R`, `r`, `L_b`).
    pub robot: Prr3,
    /// Section of the legs `B_i C_i` (the thesis: solid circle of radius `r_j`).
    pub leg_section: CrossSection,
    /// Section of the platform links `C_i P` (the thesis: solid circle of radius `r_p`).
    pub platform_section: CrossSection,
    /// Material of legs and platform (the thesis: steel, sec. 2.5.5).
    pub material: Material,
    /// Actuator stiffness `K_act`.
    pub actuator: ActuatorStiffness,
}

/// Compliances of the model, computed once at construction.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Constants {
    leg: Beam,
    link: Beam,
    /// `1 / K_act` (m/N), 0 for rigid actuators.
    actuator_compliance: f64,
    /// `L_b / (E A_j)` (m/N).
    leg_axial: f64,
    /// `r / (E A_p)` (m/N).
    link_axial: f64,
    /// `r^3 / (3 E I_z,p)` (m/N): in-plane bending of a platform link.
    link_bending: f64,
    /// Out-of-plane block `(z, rot_x, rot_y)` of (2.35) for a leg, local axes.
    leg_out_of_plane: Matrix3<f64>,
    /// Out-of-plane block `(z, rot_x, rot_y)` of (2.35) for a platform link, local axes.
    link_out_of_plane: Matrix3<f64>,
}

/// The out-of-plane block `(z, rot_x, rot_y)` of a 6x6 matrix.
pub(crate) fn out_of_plane_block(c: &Matrix6<f64>) -> Matrix3<f64> {
    let idx = Prr3Stiffness::OUT_OF_PLANE;
    Matrix3::from_fn(|r, s| c[(idx[r], idx[s])])
}

/// The 3-PRR stiffness model of fig. 2.5: per leg, an actuator spring `K_act`, a passive
/// revolute joint at `B_i`, the leg `B_i C_i` (beam of length `L_b`, radius `r_j`) as a 6-dof
/// spring, a passive revolute joint at `C_i`, and the platform link `C_i P` (length `r`,
/// radius `r_p`) as a 6-dof spring, the springs following the cantilever model (2.35).
///
/// The mechanism is planar but its stiffness is 6-D (sec. 2.5.3.3 needs `F_z`): the legs are
/// spatial beams. Three ways compute the same 6x6 matrix `K` (base axes, at the platform
/// centre `P`, ordered `(rot_x, rot_y, rot_z, x, y, z)` as in [`crate::six_vector`]):
///
/// * [`Prr3Stiffness::stiffness`]: the fast path (about 0.8 us measured, no allocation). All beams lie
///   in the plane with a principal axis along its normal, so `K` splits into an in-plane block
///   `(x, y, rot_z)` and an out-of-plane block `(z, rot_x, rot_y)`. In the plane the two
///   passive joints leave leg `i` one constrained wrench, the force along `b_i` through
///   `C_i`, whose line coordinates are row `i` of `A` (2.28); then `K_in = A^T diag(k_i) A`
///   with `1/k_i = (a_i.b_i)^2 / K_act + L_b/(E A_j) + r (b_i.e_i)^2/(E A_p) +
///   r^3 (b_i x e_i)^2/(3 E I_z,p)`: this is the solution of (2.33) in closed form. Out of
///   the plane no passive joint acts and each leg contributes the inverse of its two springs'
///   out-of-plane compliance carried to `P`.
/// * [`Prr3Stiffness::vjm_model`]: the generic virtual joint method on the chain (2.32).
/// * [`Prr3Stiffness::msa_structure`]: matrix structural analysis of the same beams.
///
/// # Example
/// The indices (2.54) of design I of Table 2.4 at `P = O`, `phi = 0.7 rad` (at `phi = 0` the
/// legs of this design cannot reach `O`):
/// ```
/// use pkm_kinematics::{Prr3, WorkingMode, na::Vector3};
/// use pkm_stiffness::Prr3Stiffness;
/// let model = Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620)?, 0.026, 0.023)?;
/// let k = model.stiffness_at(&Vector3::new(0.0, 0.0, 0.7), WorkingMode(0))?;
/// assert!((k - k.transpose()).norm() < 1e-9 * k.norm());
/// let indices = model.planar_stiffness_at(&Vector3::new(0.0, 0.0, 0.7), WorkingMode(0))?;
/// assert!(indices.k_xy_min > 0.0 && indices.k_z > 0.0 && indices.k_phi_z > 0.0);
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "Prr3StiffnessSpec", into = "Prr3StiffnessSpec")
)]
pub struct Prr3Stiffness {
    spec: Prr3StiffnessSpec,
    constants: Constants,
}

impl TryFrom<Prr3StiffnessSpec> for Prr3Stiffness {
    type Error = StiffnessError;
    fn try_from(spec: Prr3StiffnessSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<Prr3Stiffness> for Prr3StiffnessSpec {
    fn from(model: Prr3Stiffness) -> Self {
        model.spec
    }
}

impl Prr3Stiffness {
    /// Rows/columns of the in-plane block `(x, y, rot_z)` of a 6-D twist, wrench or matrix
    /// ([`crate::six_vector`] order): the block the planar mechanism's own motion lives in.
    pub const IN_PLANE: [usize; 3] = [LINEAR, LINEAR + 1, ANGULAR + 2];

    /// Rows/columns of the out-of-plane block `(z, rot_x, rot_y)`, in the same order.
    pub const OUT_OF_PLANE: [usize; 3] = [LINEAR + 2, ANGULAR, ANGULAR + 1];

    /// A model from its parameters.
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] for a non-positive actuator stiffness (`K_act`);
    /// the other parameters are valid by construction.
    pub fn new(spec: Prr3StiffnessSpec) -> Result<Self> {
        let actuator_compliance = match spec.actuator {
            ActuatorStiffness::Rigid => 0.0,
            ActuatorStiffness::Spring { stiffness } => {
                1.0 / pkm_kinematics::ensure_stiffness("K_act", stiffness)?
            }
        };
        let robot = spec.robot;
        let leg = Beam::new(robot.bar_length(), spec.leg_section, spec.material)?;
        let link = Beam::new(
            robot.platform_radius(),
            spec.platform_section,
            spec.material,
        )?;
        let e = spec.material.youngs_modulus();
        let r = link.length();
        Ok(Self {
            spec,
            constants: Constants {
                leg,
                link,
                actuator_compliance,
                leg_axial: leg.length() / (e * spec.leg_section.area()),
                link_axial: r / (e * spec.platform_section.area()),
                link_bending: r.powi(3) / (3.0 * e * spec.platform_section.i_z()),
                leg_out_of_plane: out_of_plane_block(&leg.compliance()),
                link_out_of_plane: out_of_plane_block(&link.compliance()),
            },
        })
    }

    /// The thesis' model (sec. 2.3.5, 2.5.5): steel, solid circular legs of radius `r_j` and
    /// platform links of radius `r_p` (m), rigid actuators.
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] if a radius is not finite and positive.
    pub fn thesis(robot: Prr3, r_j: f64, r_p: f64) -> Result<Self> {
        Self::new(Prr3StiffnessSpec {
            robot,
            leg_section: CrossSection::solid_circle(r_j)?,
            platform_section: CrossSection::solid_circle(r_p)?,
            material: Material::steel(),
            actuator: ActuatorStiffness::Rigid,
        })
    }

    /// The parameters.
    #[must_use]
    pub fn spec(&self) -> &Prr3StiffnessSpec {
        &self.spec
    }

    /// The kinematic model.
    #[must_use]
    pub fn robot(&self) -> &Prr3 {
        &self.spec.robot
    }

    /// The legs of the configuration `(x, q)`, checked to be assembled.
    fn assembled_legs(&self, x: &Vector<3>, q: &Vector<3>) -> Result<[Prr3Leg; 3]> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let legs = self.spec.robot.legs(x, q);
        let l_b = self.constants.leg.length();
        for (leg, l) in legs.iter().enumerate() {
            let residual = ((l.c_point - l.b_point).norm() - l_b).abs();
            if residual.is_nan() || residual > 1e-8 * l_b {
                return Err(StiffnessError::NotAssembled { leg, residual });
            }
        }
        Ok(legs)
    }

    /// The Cartesian stiffness matrix `K` (2.37) at the assembled configuration `(x, q)`
    /// (`x = (x_p, y_p, phi)` in m, m, rad; `q = rho` in m): 6x6, base axes, at `P`, ordered
    /// `(rot_x, rot_y, rot_z, x, y, z)` ([`crate::six_vector`]), units N m/rad, N/rad, N/m.
    /// Allocation-free.
    ///
    /// # Errors
    /// [`StiffnessError::NonFinite`] for non-finite inputs, [`StiffnessError::NotAssembled`] if
    /// `(x, q)` does not close the loops (use [`Prr3Stiffness::stiffness_at`] to solve them).
    pub fn stiffness(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Matrix6<f64>> {
        let (k_in, k_out) = self.blocks(x, q)?;
        let mut k = Matrix6::zeros();
        for (blocks, idx) in [(&k_in, Self::IN_PLANE), (&k_out, Self::OUT_OF_PLANE)] {
            for r in 0..3 {
                for s in 0..3 {
                    k[(idx[r], idx[s])] = 0.5 * (blocks[(r, s)] + blocks[(s, r)]);
                }
            }
        }
        Ok(k)
    }

    /// The two decoupled blocks of [`Prr3Stiffness::stiffness`]: in-plane `(x, y, rot_z)` and
    /// out-of-plane `(z, rot_x, rot_y)` (the mechanism is planar, so the Cartesian stiffness
    /// couples no in-plane with any out-of-plane coordinate).
    fn blocks(&self, x: &Vector<3>, q: &Vector<3>) -> Result<(Matrix3<f64>, Matrix3<f64>)> {
        let c = &self.constants;
        let r = c.link.length();
        let mut k_in = Matrix3::zeros();
        let mut k_out = Matrix3::zeros();
        for leg in &self.assembled_legs(x, q)? {
            let (a, b, e) = (leg.a, leg.b, leg.e);
            let cross = e.perp(&b);
            let line = Vector3::new(b.x, b.y, r * cross);
            let compliance = c.actuator_compliance * a.dot(&b).powi(2)
                + c.leg_axial
                + c.link_axial * b.dot(&e).powi(2)
                + c.link_bending * cross * cross;
            k_in += line * line.transpose() / compliance;
            let s_out = carried_out_of_plane(&c.leg_out_of_plane, &b, &(-e * r))
                + carried_out_of_plane(&c.link_out_of_plane, &(-e), &Vector2::zeros());
            k_out += spd_inverse_3(&s_out).ok_or_else(|| StiffnessError::NotPositiveDefinite {
                what: "out-of-plane leg compliance",
                smallest: smallest_relative_eigenvalue(&DMatrix::from_column_slice(
                    3,
                    3,
                    s_out.as_slice(),
                )),
            })?;
        }
        Ok((k_in, k_out))
    }

    /// [`Prr3Stiffness::stiffness`] at the pose `x` in working mode `mode` (inverse
    /// kinematics first).
    ///
    /// # Errors
    /// [`StiffnessError::Kinematics`] if the pose is unreachable or the mode invalid.
    pub fn stiffness_at(&self, x: &Vector<3>, mode: WorkingMode) -> Result<Matrix6<f64>> {
        let q = self.spec.robot.inverse_kinematics(x, mode)?;
        self.stiffness(x, &q)
    }

    /// The accuracy indices (2.54) at the configuration `(x, q)`: see
    /// [`crate::planar_stiffness`].
    ///
    /// # Errors
    /// As [`Prr3Stiffness::stiffness`], and [`StiffnessError::NotPositiveDefinite`] at a
    /// parallel singularity.
    ///
    /// Equal to `planar_stiffness(&self.stiffness(x, q)?)`, computed on the two decoupled 3x3
    /// blocks in closed form (this runs at every pose of a regular-workspace search).
    pub fn planar_stiffness(&self, x: &Vector<3>, q: &Vector<3>) -> Result<PlanarStiffness> {
        let (k_in, k_out) = self.blocks(x, q)?;
        let singular = |k: &Matrix3<f64>| StiffnessError::NotPositiveDefinite {
            what: "Cartesian stiffness",
            smallest: smallest_relative_eigenvalue(&DMatrix::from_column_slice(3, 3, k.as_slice())),
        };
        // in-plane compliance (x, y, rot_z) and out-of-plane compliance (z, rot_x, rot_y)
        let c_in = spd_inverse_3(&k_in).ok_or_else(|| singular(&k_in))?;
        let c_out = spd_inverse_3(&k_out).ok_or_else(|| singular(&k_out))?;
        Ok(PlanarStiffness::from_compliances(
            [c_in[(0, 0)], c_in[(0, 1)], c_in[(1, 1)]],
            c_out[(0, 0)],
            c_in[(2, 2)],
        ))
    }

    /// [`Prr3Stiffness::planar_stiffness`] at the pose `x` in working mode `mode`.
    ///
    /// # Errors
    /// As [`Prr3Stiffness::stiffness_at`] and [`crate::planar_stiffness`].
    pub fn planar_stiffness_at(&self, x: &Vector<3>, mode: WorkingMode) -> Result<PlanarStiffness> {
        let q = self.spec.robot.inverse_kinematics(x, mode)?;
        self.planar_stiffness(x, &q)
    }

    /// The virtual-joint model of the chain (2.32) of every leg at `(x, q)`:
    /// `T_Base V_a(rho_i) V_s1 V_r1(q_1) T_L V_s2 V_r2(q_2) T_r V_s3`, its end at `P`.
    ///
    /// # Errors
    /// As [`Prr3Stiffness::stiffness`].
    pub fn vjm_model(&self, x: &Vector<3>, q: &Vector<3>) -> Result<VjmModel> {
        let c = &self.constants;
        let z = Vector3::z_axis();
        let x_axis = Vector3::x_axis();
        let angle = |u: &Vector2<f64>, v: &Vector2<f64>| u.perp(v).atan2(u.dot(v));
        let mut legs = Vec::with_capacity(3);
        for (i, leg) in self.assembled_legs(x, q)?.iter().enumerate() {
            let base = Isometry3::new(
                Vector3::new(leg.a_point.x, leg.a_point.y, 0.0),
                Vector3::z() * leg.a.y.atan2(leg.a.x),
            );
            let mut chain = vec![
                LegElement::Fixed(base),
                LegElement::Actuated {
                    joint: JointAxis::prismatic(x_axis),
                    value: q[i],
                },
            ];
            if let ActuatorStiffness::Spring { stiffness } = self.spec.actuator {
                chain.push(LegElement::Spring1 {
                    joint: JointAxis::prismatic(x_axis),
                    stiffness,
                });
            }
            chain.extend([
                LegElement::Passive {
                    joint: JointAxis::revolute(z),
                    value: angle(&leg.a, &leg.b),
                },
                LegElement::Fixed(Isometry3::translation(c.leg.length(), 0.0, 0.0)),
                LegElement::Spring6 {
                    compliance: c.leg.compliance(),
                },
                LegElement::Passive {
                    joint: JointAxis::revolute(z),
                    value: angle(&leg.b, &(-leg.e)),
                },
                LegElement::Fixed(Isometry3::translation(c.link.length(), 0.0, 0.0)),
                LegElement::Spring6 {
                    compliance: c.link.compliance(),
                },
            ]);
            legs.push(Leg::new(chain)?);
        }
        VjmModel::new(legs)
    }

    /// The matrix-structural-analysis model of the same beams at `(x, q)`, and the node of
    /// the platform centre `P` to condense it on ([`FrameStructure::condensed_stiffness`]).
    ///
    /// Per leg: a ground node at `B_i`, a prismatic joint along `a_i` held by `K_act` (absent
    /// for rigid actuators), a revolute joint about `z`, the beam `B_i C_i`, a revolute joint
    /// about `z` at `C_i` and the beam `C_i P`, the three legs meeting at the node `P`.
    ///
    /// # Errors
    /// As [`Prr3Stiffness::stiffness`].
    pub fn msa_structure(&self, x: &Vector<3>, q: &Vector<3>) -> Result<(FrameStructure, NodeId)> {
        self.msa_structure_meshed(x, q, 1)
    }

    /// [`Prr3Stiffness::msa_structure`] with every beam meshed into `elements` elements
    /// ([`FrameStructure::meshed_beam`]): `36 (elements - 1)` more unknowns, the same
    /// condensed stiffness (the elements are exact for end loads). It scales the MSA to
    /// thousands of unknowns (the sparse path of [`FrameStructure::condensed_stiffness`]).
    ///
    /// # Errors
    /// As [`Prr3Stiffness::stiffness`]; [`StiffnessError::Parameter`] for `elements = 0`.
    pub fn msa_structure_meshed(
        &self,
        x: &Vector<3>,
        q: &Vector<3>,
        elements: usize,
    ) -> Result<(FrameStructure, NodeId)> {
        let legs = self.assembled_legs(x, q)?;
        let spec = &self.spec;
        let at = |p: Vector2<f64>| Vector3::new(p.x, p.y, 0.0);
        let z = Vector3::z_axis();
        let mut frame = FrameStructure::new();
        let platform = frame.free_node(Vector3::new(x[0], x[1], 0.0))?;
        for leg in &legs {
            let mut slider = frame.ground(at(leg.b_point))?;
            if let ActuatorStiffness::Spring { stiffness } = spec.actuator {
                let axis = nalgebra::Unit::new_normalize(at(leg.a));
                slider = frame.joint(slider, JointAxis::prismatic(axis), Some(stiffness))?;
            }
            let foot = frame.joint(slider, JointAxis::revolute(z), None)?;
            let knee = frame.free_node(at(leg.c_point))?;
            frame.meshed_beam(
                foot,
                knee,
                elements,
                spec.leg_section,
                spec.material,
                Vector3::z(),
            )?;
            let elbow = frame.joint(knee, JointAxis::revolute(z), None)?;
            frame.meshed_beam(
                elbow,
                platform,
                elements,
                spec.platform_section,
                spec.material,
                Vector3::z(),
            )?;
        }
        Ok((frame, platform))
    }
}

impl StiffnessModel<3> for Prr3Stiffness {
    fn cartesian_stiffness(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Matrix6<f64>> {
        self.stiffness(x, q)
    }
}

/// The inverse of a symmetric 3x3 matrix (its symmetric part) by the adjugate, or `None`
/// unless it is positive definite (leading principal minors > 0, Sylvester's criterion).
pub(crate) fn spd_inverse_3(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let s = |i: usize, j: usize| 0.5 * (m[(i, j)] + m[(j, i)]);
    let (a, b, c, d, e, f) = (s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2));
    let (c00, c01, c02) = (d * f - e * e, c * e - b * f, b * e - c * d);
    let det = a * c00 + b * c01 + c * c02;
    if !(a > 0.0 && a * d - b * b > 0.0 && det > 0.0) {
        return None;
    }
    let (c11, c12, c22) = (a * f - c * c, b * c - a * e, a * d - b * b);
    Some(Matrix3::new(c00, c01, c02, c01, c11, c12, c02, c12, c22) / det)
}

/// Out-of-plane compliance `(z, rot_x, rot_y)` at `P` of a spring whose local `x` axis is
/// `u` (in the plane) and whose origin is at `P - d`: `J C J^T`, where a local rotation
/// `w` moves `P` by `(w x d)_z` out of the plane.
pub(crate) fn carried_out_of_plane(
    local: &Matrix3<f64>,
    u: &Vector2<f64>,
    d: &Vector2<f64>,
) -> Matrix3<f64> {
    let rot = Matrix2::new(u.x, -u.y, u.y, u.x);
    let lever = nalgebra::RowVector2::new(d.y, -d.x) * rot;
    let mut j = Matrix3::zeros();
    j[(0, 0)] = 1.0;
    j[(0, 1)] = lever[0];
    j[(0, 2)] = lever[1];
    j.fixed_view_mut::<2, 2>(1, 1).copy_from(&rot);
    j * local * j.transpose()
}
