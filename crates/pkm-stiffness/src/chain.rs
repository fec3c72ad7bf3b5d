//! Stiffness of any mechanism described as legs of joints ([`ChainMechanism`]): the virtual
//! joint method (eq. 2.32-2.37) and matrix structural analysis of the same structure, both
//! built from the description's bodies ([`pkm_kinematics::chain::link`]).
//!
//! **This is the way to enter a new mechanism**: describe it once (TOML, see
//! `examples/mechanisms/prr3_stiffness.toml`), with a section and a material for every
//! elastic body and the actuators' stiffness, and [`ChainStiffness`] gives its Cartesian
//! stiffness ([`StiffnessModel`]), hence the accuracy indices ([`crate::planar_stiffness`],
//! [`crate::stiffness_range`]) and the natural frequencies ([`crate::natural_frequencies`]).
//! The [`JointAxis`]/[`Leg`](crate::vjm::Leg) chain of [`crate::vjm`] stays the low-level building block
//! that this module generates: nothing is entered twice.
//!
//! # The structure of a leg
//! At a configuration `(x, q)` the passive coordinates of every leg are solved
//! ([`ChainMechanism::leg_coordinates`]) and the leg becomes a path from its base to the
//! platform origin, in base axes:
//! * a **joint** coordinate (R, P, each axis of U and C) is a passive joint, or a 1-dof spring
//!   when the description gives it a `stiffness` (the actuator's on the actuated joint, a
//!   joint spring on a passive one); a rigid actuator (no stiffness) is locked and drops out;
//! * the **beams of a link** (the body a joint carries up to the next joint) are in series
//!   along it, joined by rigid offsets: each is a cantilever clamped at its `from` end, a 6-D
//!   spring of compliance (2.35) at its `to` end in its own axes (`x` along the beam, `y` its
//!   `section_y`); a link with extent (a non-zero `to_next`) needs beams or `rigid = true`
//!   ([`StiffnessError::MissingSection`]), a link without extent may have no body at all;
//! * a **parallelogram** (Pa) is a closed loop, which a serial chain cannot hold: it is
//!   reduced to one passive translation and one 6-D spring. Its two halves (the half of the
//!   near small side, a hinge about the parallelogram's normal, the bar, a hinge, the half of
//!   the far small side; the small sides' halves are the beams of the adjacent links that end
//!   at the corners, rigid when none is described) are two serial chains from the near side
//!   to the far side, whose VJM stiffness `K_pa` (2.36, 2.37) at the far side's origin is
//!   singular exactly along the loop's motion, the translation `t` along
//!   `axis x Rot(axis, q) bar`. The reduction is a passive prismatic joint along `t` followed
//!   by the spring of compliance `(K_pa + beta t t^T)^-1 = K_pa^+ + t t^T / beta` (`t` a unit
//!   twist, `beta = |K_pa|`): the passive joint absorbs the `t` part, so any `beta > 0` gives
//!   the same leg stiffness, equal to that of the loop. It is the loop that
//!   [`crate::OrthoglideStiffness`] solves in closed form;
//! * a final **spherical joint** is three free rotations about the base axes at its centre;
//! * the leg's **platform link** (the part of the platform its end carries) is in series from
//!   the leg's end to the platform origin like a link; without one, the platform body must say
//!   `rigid = true` (`platform = { rigid = true }`) when the leg's end is away from the
//!   platform origin. The platform is otherwise rigid (its own beams are not modelled).
//!
//! # Compiled once, evaluated at each configuration
//! [`ChainStiffness::new`] compiles the structure of every leg once and checks it there (the
//! errors of a description are all reported by `new`): the sequence of its elements with
//! everything that does not depend on the configuration,
//! * each joint's coordinate, its axis in its joint frame, and its spring, the rigid
//!   actuators left out;
//! * each beam's ends and `section_y` in the frame it is fixed in (the next joint's frame for
//!   a link's beams, which the link's fixed `to_next` places after them, the leg's end frame
//!   for the platform link's), the section and the material checked and converted once;
//! * the beams' compliances (2.35), summed once per frame that carries beams, at the frame's
//!   origin in its axes;
//! * which links have extent (a link's extent is its fixed `to_next`, the platform link's
//!   the leg's fixed attachment), hence which need a section, and which beams are the small
//!   sides of a parallelogram;
//! * a final spherical joint, and each parallelogram's joint and coordinate.
//!
//! At a configuration, [`ChainMechanism::leg_frames`] gives the legs' joint frames and end
//! frames; [`StiffnessModel::cartesian_stiffness`] then evaluates each compiled leg without
//! allocating: a joint's twist at the platform origin from its frame, each frame's beam
//! compliance turned by the frame's rotation and carried from its origin to the platform
//! origin (by 3x3 blocks), summed into the compliance `S` of the leg's springs, the passive
//! twists on the stack, and the block inverse of (2.33) (a 6x6 Cholesky factor inverted by
//! hand). A **parallelogram's loop** depends on its angle: it is rebuilt at each
//! configuration from the compiled leg (the only allocating step, for the legs that have
//! one) and reduced as above; the leg's serial parts use the compiled elements.
//! [`ChainStiffness::vjm_model`] and [`ChainStiffness::msa_structure`] evaluate the same
//! compiled legs into explicit paths (joints, beams and loops in base axes), so the
//! structure's rules are written once.
//!
//! The MSA ([`ChainStiffness::msa_structure`]) assembles the same joints, beams and rigid
//! offsets as a [`FrameStructure`] with the parallelograms as loops, condensed on the platform
//! origin; the two agree to round-off ([`crate::validation`]). It needs a beam in every leg
//! (and in each half of a parallelogram) to join the leg's two ends: a [`FrameStructure`]
//! joins existing nodes only by a beam, so a leg whose only elastic member is a joint spring
//! (a UPS leg with rigid links) has a VJM but no MSA
//! ([`StiffnessError::UnsupportedDescription`]).

use nalgebra::{Isometry3, Matrix3, Matrix6, Translation3, Unit, UnitQuaternion, Vector3, Vector6};
use pkm_kinematics::chain::{
    ChainMechanism, Leg as ChainLeg, LegCoordinates, LegFrames, Link, LinkBeam, Motion,
};
use pkm_kinematics::{Mechanism, Vector, WorkingMode};

mod compiled;
use compiled::{CompiledLeg, Springs};

use crate::StiffnessModel;
use crate::beam::Beam;
use crate::error::{Result, StiffnessError, ensure_finite};
use crate::material::Material;
use crate::msa::{FrameStructure, NodeId};
use crate::section::CrossSection;
use crate::vjm::{JointAxis, Leg as VjmLeg, LegElement, VjmModel, smallest_relative_eigenvalue};

/// Relative tolerance (to the characteristic length) under which two points coincide and a
/// link has no extent.
const COINCIDENT: f64 = 1e-12;
/// Relative tolerance (to the characteristic length) of the loop closure of an assembled
/// configuration.
const ASSEMBLED: f64 = 1e-8;
/// Relative residual under which a passive twist is taken as dependent on the previous ones
/// in [`leg_stiffness`] (the square root of the rank tolerance `1e-10` of [`crate::vjm`] on
/// squared norms).
const DEPENDENT: f64 = 1e-5;
/// Most passive twists [`leg_stiffness`] takes (more: the generic path).
const MAX_PASSIVE: usize = 12;

/// A beam of the structure at a configuration (base frame).
#[derive(Clone, Copy, Debug)]
struct BeamPart {
    /// Clamped end (m).
    from: Vector3<f64>,
    /// Loaded end (m).
    to: Vector3<f64>,
    /// Unit direction of the section's `y` axis, normal to the beam.
    section_y: Vector3<f64>,
    section: CrossSection,
    material: Material,
}

impl BeamPart {
    /// The rotation from the beam's axes (`x` along the beam, `y` the section's) to the
    /// frame its points are given in.
    fn tip_rotation(&self) -> Matrix3<f64> {
        let x = (self.to - self.from).normalize();
        let y = self.section_y;
        Matrix3::from_columns(&[x, y, x.cross(&y)])
    }

    /// The beam's frame at its loaded end: `x` along the beam, `y` the section's.
    fn tip_frame(&self) -> Isometry3<f64> {
        let rotation = nalgebra::Rotation3::from_matrix_unchecked(self.tip_rotation());
        Isometry3::from_parts(
            Translation3::from(self.to),
            UnitQuaternion::from_rotation_matrix(&rotation),
        )
    }

    fn beam(&self) -> Result<Beam> {
        Beam::new((self.to - self.from).norm(), self.section, self.material)
    }
}

/// One element of the path of a leg (or of a parallelogram's half), base frame.
#[derive(Clone, Debug)]
enum Part {
    /// A joint at `at`: passive (`stiffness: None`) or held by a spring.
    Joint {
        at: Vector3<f64>,
        axis: JointAxis,
        stiffness: Option<f64>,
    },
    /// A beam (a cantilever clamped at `from`).
    Beam(BeamPart),
    /// A parallelogram from its near side's origin to its far side's.
    Parallelogram(Box<Loop>),
}

/// A parallelogram at a configuration (base frame).
#[derive(Clone, Debug)]
struct Loop {
    /// Origin of the near side (m).
    near: Vector3<f64>,
    /// Origin of the far side (m).
    far: Vector3<f64>,
    /// Unit direction of the far side's translation.
    motion: Unit<Vector3<f64>>,
    /// The two halves, from `near` to `far`.
    halves: [Vec<Part>; 2],
}

impl Part {
    fn is_elastic(&self) -> bool {
        !matches!(self, Self::Joint { .. })
    }
}

/// The stiffness of a [`ChainMechanism`] from the bodies of its description (see the
/// [module documentation](self)).
///
/// # Example
/// The 3-PRR of `Prr3Stiffness::thesis` (design I, `r_j = 26 mm`, `r_p = 23 mm`, steel), as
/// `examples/mechanisms/prr3_stiffness.toml` describes it:
/// ```
/// # #[cfg(feature = "serde")] {
/// use pkm_kinematics::chain::{ChainMechanism, MechanismDescription};
/// use pkm_kinematics::{Mechanism, WorkingMode, na::Vector3};
/// use pkm_stiffness::{ChainStiffness, StiffnessModel, planar_stiffness};
///
/// let description = MechanismDescription::from_toml_str(r#"
///     name = "3-PRR"
///     parameters = { R = 1.412, r = 0.319, L = 0.620, r_j = 0.026, r_p = 0.023 }
///     operational = { space = "planar", characteristic_length = "sqrt(2)*r" }
///     [[legs]]
///     base = { position = ["R*cos(210deg)", "R*sin(210deg)", 0] }
///     platform = { position = ["r*cos(180deg)", "r*sin(180deg)", 0] }
///     symmetry = { copies = 3, axis = [0, 0, 1], angle = "120deg" }
///     platform_link = { beams = [{ section = { shape = "circle", radius = "r_p" }, material = "steel" }] }
///     joints = [
///         { kind = "P", axis = [1, 0, 0], actuated = true },
///         { kind = "R", axis = [0, 0, 1], to_next = { position = ["L", 0, 0] },
///           link = { beams = [{ section = { shape = "circle", radius = "r_j" }, material = "steel" }] } },
///         { kind = "R", axis = [0, 0, 1] },
///     ]
/// "#).unwrap();
/// let model = ChainStiffness::new(ChainMechanism::<3>::from_description(description).unwrap())?;
/// let x = Vector3::new(0.0, 0.0, 0.7);
/// let q = model.robot().inverse_kinematics(&x, WorkingMode(0))?;
/// let k = model.cartesian_stiffness(&x, &q)?;
/// assert!(planar_stiffness(&k)?.k_xy_min > 0.0);
/// // the MSA of the same structure gives the same matrix
/// let (frame, platform) = model.msa_structure(&x, &q)?;
/// let k_msa = frame.condensed_stiffness(platform)?;
/// assert!((k - k_msa).norm() < 1e-9 * k_msa.norm());
/// # }
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Debug)]
pub struct ChainStiffness<const N: usize> {
    robot: ChainMechanism<N>,
    /// The structure of each leg, compiled once.
    legs: Vec<CompiledLeg>,
}

impl<const N: usize> ChainStiffness<N> {
    /// The stiffness model of a described mechanism.
    ///
    /// # Errors
    /// [`StiffnessError::MissingSection`] naming the leg and the joint of a body with extent
    /// that has neither beams nor `rigid = true`; [`StiffnessError::UnsupportedDescription`]
    /// for a spring on a parallelogram or a parallelogram's half without any beam;
    /// [`StiffnessError::Parameter`] for a section or a material out of this crate's domains.
    pub fn new(robot: ChainMechanism<N>) -> Result<Self> {
        let model = robot.model();
        let tol = COINCIDENT * model.characteristic_length();
        let rigid_platform = model.platform_body().filter(|b| b.rigid);
        let legs = model
            .legs()
            .iter()
            .enumerate()
            .map(|(i, leg)| CompiledLeg::new(i, leg, rigid_platform, tol))
            .collect::<Result<Vec<_>>>()?;
        Ok(Self { robot, legs })
    }

    /// The mechanism.
    #[must_use]
    pub fn robot(&self) -> &ChainMechanism<N> {
        &self.robot
    }

    /// Points closer than this (m) coincide.
    fn tolerance(&self) -> f64 {
        COINCIDENT * self.robot.model().characteristic_length()
    }

    /// The frames of every leg at the assembled configuration `(x, q)` and the platform
    /// origin (m).
    fn configuration(
        &self,
        x: &Vector<N>,
        q: &Vector<N>,
    ) -> Result<([LegFrames; N], Vector3<f64>)> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let model = self.robot.model();
        let frames = self.robot.leg_frames(x, q)?;
        let origin = model.space().pose(x.as_slice()).translation.vector;
        let scale = model.characteristic_length();
        for (i, at) in frames.iter().enumerate() {
            let residual = at.closure_error.norm();
            if residual.is_nan() || residual > ASSEMBLED * scale {
                return Err(StiffnessError::NotAssembled { leg: i, residual });
            }
        }
        Ok((frames, origin))
    }

    /// The path of every leg at the assembled configuration `(x, q)` and the platform origin.
    fn structure(&self, x: &Vector<N>, q: &Vector<N>) -> Result<(Vec<Vec<Part>>, Vector3<f64>)> {
        let (frames, origin) = self.configuration(x, q)?;
        let tol = self.tolerance();
        let legs = self
            .legs
            .iter()
            .zip(self.robot.model().legs())
            .zip(&frames)
            .map(|((compiled, leg), at)| compiled.parts(leg, at, tol))
            .collect::<Result<Vec<_>>>()?;
        Ok((legs, origin))
    }

    /// The virtual-joint model (2.32-2.37) of every leg at the assembled configuration
    /// `(x, q)`, its end at the platform origin, joints and springs in base axes (the joint
    /// values are 0: each element is placed by the fixed transform before it).
    ///
    /// # Errors
    /// [`StiffnessError::NonFinite`], [`StiffnessError::NotAssembled`], and
    /// [`StiffnessError::NotPositiveDefinite`] for a parallelogram at a singular posture.
    pub fn vjm_model(&self, x: &Vector<N>, q: &Vector<N>) -> Result<VjmModel> {
        let (legs, origin) = self.structure(x, q)?;
        let legs = legs
            .iter()
            .map(|parts| vjm_leg(parts, &origin))
            .collect::<Result<Vec<_>>>()?;
        VjmModel::new(legs)
    }

    /// The matrix-structural-analysis model of the same structure at `(x, q)`, and the node of
    /// the platform origin to condense it on ([`FrameStructure::condensed_stiffness`]).
    ///
    /// # Errors
    /// As [`ChainStiffness::vjm_model`], and [`StiffnessError::UnsupportedDescription`] for a
    /// leg without any beam.
    pub fn msa_structure(&self, x: &Vector<N>, q: &Vector<N>) -> Result<(FrameStructure, NodeId)> {
        let (legs, origin) = self.structure(x, q)?;
        let mut frame = FrameStructure::new();
        let platform = frame.free_node(origin)?;
        let tol = self.tolerance();
        for (i, parts) in legs.iter().enumerate() {
            let base = self.robot.model().legs()[i].base().translation.vector;
            let ground = frame.ground(base)?;
            msa_path(&mut frame, parts, (ground, base), (platform, origin), tol).map_err(|e| {
                match e {
                    PathError::NoBeam => StiffnessError::UnsupportedDescription {
                        leg: i,
                        joint: None,
                        what: "a leg without any beam",
                    },
                    PathError::Stiffness(e) => e,
                }
            })?;
        }
        Ok((frame, platform))
    }

    /// [`StiffnessModel::cartesian_stiffness`] at the pose `x` in working mode `mode`.
    ///
    /// # Errors
    /// [`StiffnessError::Kinematics`] if the pose is unreachable or the mode invalid, and those
    /// of [`ChainStiffness::vjm_model`].
    pub fn stiffness_at(&self, x: &Vector<N>, mode: WorkingMode) -> Result<Matrix6<f64>> {
        let q = self.robot.inverse_kinematics(x, mode)?;
        self.cartesian_stiffness(x, &q)
    }
}

impl<const N: usize> StiffnessModel<N> for ChainStiffness<N> {
    /// The VJM stiffness (2.37) of the structure of [`ChainStiffness::vjm_model`], base axes,
    /// at the platform origin, computed from the structure compiled by [`ChainStiffness::new`]
    /// without building the model, nor allocating but for a parallelogram's loop (see
    /// [the module documentation](self#compiled-once-evaluated-at-each-configuration)): per
    /// leg, with `S` the compliance of its springs at the platform origin (2.33) and `J` its
    /// passive twists, `K_i = S^-1 - S^-1 J (J^T S^-1 J)^-1 J^T S^-1`, the upper-left block
    /// of the inverse of (2.33), by a Cholesky factor `S = L L^T` and an orthonormal basis
    /// `Q` of `L^-1 J`: `K_i = L^-T (I - Q Q^T) L^-1`. Equal to the null-space form of
    /// [`crate::vjm`] (tested); a leg whose `S` is singular (springs in fewer than six
    /// directions) takes that generic path.
    fn cartesian_stiffness(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Matrix6<f64>> {
        let (frames, origin) = self.configuration(x, q)?;
        let tol = self.tolerance();
        let mut k = Matrix6::zeros();
        for ((compiled, leg), at) in self.legs.iter().zip(self.robot.model().legs()).zip(&frames) {
            k += match compiled.stiffness(leg, at, &origin, tol)? {
                Some(leg) => leg,
                None => vjm_leg(&compiled.parts(leg, at, tol)?, &origin)?.cartesian_stiffness()?,
            };
        }
        Ok(k)
    }
}

/// A frame at `p` with base axes.
fn at(p: &Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(*p), UnitQuaternion::identity())
}

/// The stiffness (2.36) at `end` of the serial path `parts` by the block inverse of (2.33)
/// ([`Springs::stiffness`]), or `None` when its spring compliance is singular or it has more
/// than [`MAX_PASSIVE`] passive twists.
fn leg_stiffness(parts: &[Part], end: &Vector3<f64>) -> Result<Option<Matrix6<f64>>> {
    let mut springs = Springs::new();
    for part in parts {
        springs.part(part, end)?;
    }
    Ok(springs.stiffness())
}

/// The beams of `link` (frame `frame`) in series from the frame's origin to `next`, except
/// those of `skip` (the small sides of a parallelogram); an error if the link has extent and
/// neither a beam on its path nor `rigid = true`.
fn series_beams(
    (leg, joint): (usize, Option<usize>),
    link: Option<&Link>,
    frame: &Isometry3<f64>,
    next: &Vector3<f64>,
    skip: &[usize],
    what: &'static str,
    tol: f64,
) -> Result<Vec<Part>> {
    let extent = (next - frame.translation.vector).norm() > tol;
    let Some(link) = link else {
        return if extent {
            Err(StiffnessError::MissingSection { leg, joint, what })
        } else {
            Ok(Vec::new())
        };
    };
    if link.rigid {
        return Ok(Vec::new());
    }
    let beams = link
        .beams
        .iter()
        .enumerate()
        .filter(|(b, _)| !skip.contains(b))
        .map(|(_, beam)| beam_part(beam, frame).map(Part::Beam))
        .collect::<Result<Vec<_>>>()?;
    if extent && beams.is_empty() {
        return Err(StiffnessError::MissingSection { leg, joint, what });
    }
    Ok(beams)
}

/// A described beam placed by `frame`.
fn beam_part(beam: &LinkBeam, frame: &Isometry3<f64>) -> Result<BeamPart> {
    Ok(BeamPart {
        from: frame.transform_point(&beam.from.into()).coords,
        to: frame.transform_point(&beam.to.into()).coords,
        section_y: frame.rotation * beam.section_y,
        section: CrossSection::try_from(beam.section)?,
        material: Material::try_from(beam.material)?,
    })
}

/// The small sides' unit direction `s = axis x bar / |bar|` of a parallelogram, in its frame.
fn side_direction(axis: &Vector3<f64>, bar: &Vector3<f64>) -> Vector3<f64> {
    axis.cross(bar).normalize()
}

/// The corner of half `half` (0 or 1) of a parallelogram of width `width` about the origin of
/// `frame`.
fn corner(frame: &Isometry3<f64>, side: &Vector3<f64>, width: f64, half: usize) -> Vector3<f64> {
    let sign = if half == 0 { -0.5 } else { 0.5 };
    frame.translation.vector + frame.rotation * (side * (sign * width))
}

/// The index of the beam of `link` (frame `frame`) joining `origin` and `corner` (either way).
fn side_beam(
    link: Option<&Link>,
    frame: &Isometry3<f64>,
    origin: &Vector3<f64>,
    corner: &Vector3<f64>,
    tol: f64,
) -> Option<usize> {
    let link = link.filter(|l| !l.rigid)?;
    link.beams.iter().position(|beam| {
        let a = frame.transform_point(&beam.from.into()).coords;
        let b = frame.transform_point(&beam.to.into()).coords;
        let close = |p: &Vector3<f64>, q: &Vector3<f64>| (p - q).norm() <= tol;
        (close(&a, origin) && close(&b, corner)) || (close(&b, origin) && close(&a, corner))
    })
}

/// The beams of the link of joint `j` that are small sides of an adjacent parallelogram (the
/// next joint's, or joint `j`'s own), to leave out of its series path.
fn small_sides(
    leg: &ChainLeg,
    j: usize,
    link_frame: &Isometry3<f64>,
    pre: &[Isometry3<f64>],
    last: usize,
    qc: &LegCoordinates,
    tol: f64,
) -> Vec<usize> {
    let mut sides = Vec::new();
    let mut add = |pa_joint: usize, k: usize, near: bool| {
        let (Motion::Parallelogram { axis, bar }, Some(bars)) =
            (leg.motion(k), leg.parallelogram_bars(pa_joint))
        else {
            return;
        };
        let side = side_direction(&axis, &bar);
        let frame = if near {
            pre[k]
        } else {
            pre[k] * leg.motion(k).transform(qc[k])
        };
        for half in 0..2 {
            let c = corner(&frame, &side, bars.width, half);
            sides.extend(side_beam(
                leg.link(j),
                link_frame,
                &frame.translation.vector,
                &c,
                tol,
            ));
        }
    };
    if last + 1 < leg.coordinate_count() && leg.joint_of(last + 1) == j + 1 {
        add(j + 1, last + 1, true);
    }
    if matches!(leg.motion(last), Motion::Parallelogram { .. }) {
        add(j, last, false);
    }
    sides
}

/// The part of a parallelogram (joint `j` of leg `i`, frame before its motion `frame`, hinge
/// `axis`, long side `bar` at `q = 0`, coordinate `q`), with the small sides' halves from the
/// links `near_link` (of the joint before) and `far_link` (its own).
fn parallelogram(
    (i, j): (usize, usize),
    leg: &ChainLeg,
    frame: &Isometry3<f64>,
    (axis, bar, q): (Vector3<f64>, Vector3<f64>, f64),
    (near_link, far_link): (Option<(&Link, Isometry3<f64>)>, Option<&Link>),
    tol: f64,
) -> Result<Part> {
    let missing = StiffnessError::MissingSection {
        leg: i,
        joint: Some(j),
        what: "parallelogram bars",
    };
    let bars = leg.parallelogram_bars(j).ok_or(missing.clone())?;
    let side = side_direction(&axis, &bar);
    let far_frame = frame * Motion::Parallelogram { axis, bar }.transform(q);
    let hinge = Unit::new_normalize(frame.rotation * axis);
    let (near, far) = (frame.translation.vector, far_frame.translation.vector);
    let halves = [0, 1].map(|half| -> Result<Vec<Part>> {
        let (c_near, c_far) = (
            corner(frame, &side, bars.width, half),
            corner(&far_frame, &side, bars.width, half),
        );
        let mut parts = Vec::new();
        parts.extend(side_part(near_link, &near, &c_near, true, tol)?);
        parts.push(Part::Joint {
            at: c_near,
            axis: JointAxis::revolute(hinge),
            stiffness: None,
        });
        let bar_frame = Isometry3::from_parts(
            Translation3::from(c_near),
            frame.rotation * UnitQuaternion::from_scaled_axis(axis * q),
        );
        parts.extend(series_beams(
            (i, Some(j)),
            Some(&bars.bar),
            &bar_frame,
            &c_far,
            &[],
            "parallelogram bars",
            tol,
        )?);
        parts.push(Part::Joint {
            at: c_far,
            axis: JointAxis::revolute(hinge),
            stiffness: None,
        });
        parts.extend(side_part(
            far_link.map(|l| (l, far_frame)),
            &far,
            &c_far,
            false,
            tol,
        )?);
        if !parts.iter().any(Part::is_elastic) {
            return Err(StiffnessError::UnsupportedDescription {
                leg: i,
                joint: Some(j),
                what: "a half of a parallelogram without any beam",
            });
        }
        Ok(parts)
    });
    let [h0, h1] = halves;
    let motion = Unit::new_normalize(
        frame.rotation * axis.cross(&(UnitQuaternion::from_scaled_axis(axis * q) * bar)),
    );
    Ok(Part::Parallelogram(Box::new(Loop {
        near,
        far,
        motion,
        halves: [h0?, h1?],
    })))
}

/// The half of a small side: the beam of `link` (with its frame) between the side's origin
/// `origin` and the corner `corner`, if the link describes one, running towards the corner
/// (near side) or from it (far side), as the half's path does.
fn side_part(
    link: Option<(&Link, Isometry3<f64>)>,
    origin: &Vector3<f64>,
    corner: &Vector3<f64>,
    towards_corner: bool,
    tol: f64,
) -> Result<Option<Part>> {
    let Some((link, frame)) = link else {
        return Ok(None);
    };
    let Some(index) = side_beam(Some(link), &frame, origin, corner, tol) else {
        return Ok(None);
    };
    let mut beam = beam_part(&link.beams[index], &frame)?;
    (beam.from, beam.to) = if towards_corner {
        (*origin, *corner)
    } else {
        (*corner, *origin)
    };
    Ok(Some(Part::Beam(beam)))
}

/// A serial VJM leg of the path `parts` from the base origin to `end`.
fn vjm_leg(parts: &[Part], end: &Vector3<f64>) -> Result<VjmLeg> {
    let mut elements = Vec::new();
    let mut frame = Isometry3::identity();
    let mut go = |elements: &mut Vec<LegElement>, target: Isometry3<f64>| {
        elements.push(LegElement::Fixed(frame.inv_mul(&target)));
        frame = target;
    };
    for part in parts {
        match part {
            Part::Joint {
                at: point,
                axis,
                stiffness,
            } => {
                go(&mut elements, at(point));
                elements.push(match stiffness {
                    Some(stiffness) => LegElement::Spring1 {
                        joint: *axis,
                        stiffness: *stiffness,
                    },
                    None => LegElement::Passive {
                        joint: *axis,
                        value: 0.0,
                    },
                });
            }
            Part::Beam(beam) => {
                go(&mut elements, beam.tip_frame());
                elements.push(LegElement::Spring6 {
                    compliance: beam.beam()?.compliance(),
                });
            }
            Part::Parallelogram(pa) => {
                // each half a VJM leg ending at the far side (2.36), as in VjmModel (2.37)
                let (slide, compliance) =
                    pa.spring(|half| vjm_leg(half, &pa.far)?.cartesian_stiffness())?;
                go(&mut elements, at(&pa.near));
                elements.push(LegElement::Passive {
                    joint: slide,
                    value: 0.0,
                });
                go(&mut elements, at(&pa.far));
                elements.push(LegElement::Spring6 { compliance });
            }
        }
    }
    go(&mut elements, at(end));
    VjmLeg::new(elements)
}

impl Loop {
    /// The reduction of the parallelogram (see the module documentation): the passive
    /// translation along `motion` and the compliance `(K + beta t t^T)^-1` at the far side
    /// (base axes), `K` the sum of the stiffnesses `half_stiffness` gives its two halves at
    /// the far side, `t` the unit twist of the translation, `beta = |K|`.
    fn spring(
        &self,
        half_stiffness: impl Fn(&[Part]) -> Result<Matrix6<f64>>,
    ) -> Result<(JointAxis, Matrix6<f64>)> {
        let k = half_stiffness(&self.halves[0])? + half_stiffness(&self.halves[1])?;
        let slide = JointAxis::prismatic(self.motion);
        let t: Vector6<f64> = slide.screw(&at(&self.far), &self.far);
        let regular = k + k.norm() * t * t.transpose();
        let regular = 0.5 * (regular + regular.transpose());
        let compliance = regular.cholesky().map(|c| c.inverse()).ok_or_else(|| {
            StiffnessError::NotPositiveDefinite {
                what: "parallelogram stiffness",
                smallest: smallest_relative_eigenvalue(&nalgebra::DMatrix::from_column_slice(
                    6,
                    6,
                    regular.as_slice(),
                )),
            }
        })?;
        Ok((slide, compliance))
    }
}

/// Why a path could not be assembled.
enum PathError {
    /// The path has no elastic member to join its two ends.
    NoBeam,
    Stiffness(StiffnessError),
}

impl From<StiffnessError> for PathError {
    fn from(e: StiffnessError) -> Self {
        Self::Stiffness(e)
    }
}

/// A node at `position` on the rigid body of `node` (itself when they coincide).
fn attach(
    frame: &mut FrameStructure,
    (node, at): (NodeId, Vector3<f64>),
    position: Vector3<f64>,
    tol: f64,
) -> Result<(NodeId, Vector3<f64>)> {
    if (position - at).norm() <= tol {
        Ok((node, at))
    } else {
        Ok((frame.rigid_link(node, position)?, position))
    }
}

/// Adds a joint to the body of `node` at `at`.
fn msa_joint(
    frame: &mut FrameStructure,
    node: (NodeId, Vector3<f64>),
    at: Vector3<f64>,
    axis: JointAxis,
    stiffness: Option<f64>,
    tol: f64,
) -> Result<(NodeId, Vector3<f64>)> {
    let (node, at) = attach(frame, node, at, tol)?;
    Ok((frame.joint(node, axis, stiffness)?, at))
}

/// Assembles the path `parts` between the existing nodes `start` and `end`: forward from
/// `start` up to its last elastic part, backward from `end` over the joints after it, and the
/// last elastic part joining the two (a rigid offset joins two nodes only by creating one).
fn msa_path(
    frame: &mut FrameStructure,
    parts: &[Part],
    start: (NodeId, Vector3<f64>),
    end: (NodeId, Vector3<f64>),
    tol: f64,
) -> std::result::Result<(), PathError> {
    let last = parts
        .iter()
        .rposition(Part::is_elastic)
        .ok_or(PathError::NoBeam)?;
    let mut forward = start;
    for part in &parts[..last] {
        forward = match part {
            Part::Joint {
                at,
                axis,
                stiffness,
            } => msa_joint(frame, forward, *at, *axis, *stiffness, tol)?,
            Part::Beam(beam) => {
                let far = (frame.free_node(beam.to)?, beam.to);
                msa_beam(frame, forward, far, beam, tol)?;
                far
            }
            Part::Parallelogram(pa) => {
                let far_node = (frame.free_node(pa.far)?, pa.far);
                msa_loop(frame, forward, far_node, part, tol)?;
                far_node
            }
        };
    }
    let mut backward = end;
    for part in parts[last + 1..].iter().rev() {
        if let Part::Joint {
            at,
            axis,
            stiffness,
        } = part
        {
            backward = msa_joint(frame, backward, *at, *axis, *stiffness, tol)?;
        }
    }
    match &parts[last] {
        Part::Beam(beam) => msa_beam(frame, forward, backward, beam, tol)?,
        part => msa_loop(frame, forward, backward, part, tol)?,
    }
    Ok(())
}

/// A beam between the bodies of `from` and `to`.
fn msa_beam(
    frame: &mut FrameStructure,
    from: (NodeId, Vector3<f64>),
    to: (NodeId, Vector3<f64>),
    beam: &BeamPart,
    tol: f64,
) -> Result<()> {
    let (a, _) = attach(frame, from, beam.from, tol)?;
    let (b, _) = attach(frame, to, beam.to, tol)?;
    let x = (beam.to - beam.from).normalize();
    frame.beam(a, b, beam.section, beam.material, x.cross(&beam.section_y))
}

/// The two halves of a parallelogram between the bodies of its near and far sides.
fn msa_loop(
    frame: &mut FrameStructure,
    near: (NodeId, Vector3<f64>),
    far: (NodeId, Vector3<f64>),
    part: &Part,
    tol: f64,
) -> std::result::Result<(), PathError> {
    if let Part::Parallelogram(pa) = part {
        for half in &pa.halves {
            msa_path(frame, half, near, far, tol)?;
        }
    }
    Ok(())
}
