//! The structure of a leg compiled once ([`ChainStiffness::new`](super::ChainStiffness::new)),
//! and its evaluation at a configuration: as the [`Part`]s of the VJM and MSA models, or
//! straight into the leg's stiffness without allocating (see the [parent module](super)).
//!
//! The rules of [`CompiledLeg::new`] are the only description of a leg's structure: the
//! [`Part`]s of [`CompiledLeg::parts`] are its evaluation, not a second copy.

use nalgebra::{Isometry3, Matrix3, Matrix6, Unit, Vector3, Vector6};
use pkm_kinematics::chain::{Leg as ChainLeg, LegCoordinates, LegFrames, Link, Motion};

use super::{
    BeamPart, DEPENDENT, MAX_PASSIVE, Part, at, leg_stiffness, parallelogram, series_beams,
    small_sides, vjm_leg,
};
use crate::error::{Result, StiffnessError};
use crate::six_vector::{ANGULAR, LINEAR, from_parts};
use crate::vjm::JointAxis;

/// The frame of a leg at a configuration that an element of its structure is fixed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Carrier {
    /// The frame of coordinate `k`'s joint before its motion ([`LegFrames::joints`]).
    Joint(usize),
    /// The leg's end frame ([`LegFrames::end`]).
    End,
}

impl Carrier {
    fn frame(self, frames: &LegFrames) -> &Isometry3<f64> {
        match self {
            Self::Joint(k) => &frames.joints[k],
            Self::End => &frames.end,
        }
    }
}

/// A joint coordinate held by a spring or passive (a rigid actuator is left out).
#[derive(Clone, Copy, Debug)]
struct CompiledJoint {
    /// The coordinate.
    k: usize,
    /// Its unit axis in its joint frame.
    axis: Vector3<f64>,
    /// Revolute (else prismatic).
    revolute: bool,
    /// Its spring (N m/rad, N/m), `None` when passive.
    stiffness: Option<f64>,
}

impl CompiledJoint {
    /// The joint at the frames `frames` (base frame).
    fn part(&self, frames: &LegFrames) -> Part {
        let frame = &frames.joints[self.k];
        let axis = Unit::new_normalize(frame.rotation * self.axis);
        Part::Joint {
            at: frame.translation.vector,
            axis: if self.revolute {
                JointAxis::revolute(axis)
            } else {
                JointAxis::prismatic(axis)
            },
            stiffness: self.stiffness,
        }
    }

    /// Its unit twist at the point `end` (base axes) at the frames `frames`.
    fn screw(&self, frames: &LegFrames, end: &Vector3<f64>) -> Vector6<f64> {
        let frame = &frames.joints[self.k];
        let u = frame.rotation * self.axis;
        if self.revolute {
            from_parts(&u, &u.cross(&(end - frame.translation.vector)))
        } else {
            from_parts(&Vector3::zeros(), &u)
        }
    }
}

/// A beam fixed in the frame of its carrier (for the explicit paths; the stiffness takes its
/// compliance from the carrier's [`CarriedCompliance`]).
#[derive(Clone, Copy, Debug)]
struct CompiledBeam {
    carrier: Carrier,
    /// The beam in the carrier's frame (m).
    local: BeamPart,
}

impl CompiledBeam {
    /// The beam at the frames `frames` (base frame).
    fn part(&self, frames: &LegFrames) -> BeamPart {
        let frame = self.carrier.frame(frames);
        BeamPart {
            from: frame.transform_point(&self.local.from.into()).coords,
            to: frame.transform_point(&self.local.to.into()).coords,
            section_y: frame.rotation * self.local.section_y,
            ..self.local
        }
    }
}

/// The compliance of the beams fixed in one frame of a leg, summed once: at the frame's
/// origin, in its axes (rad/(N m), rad/N, m/N).
#[derive(Clone, Copy, Debug)]
struct CarriedCompliance {
    carrier: Carrier,
    compliance: Matrix6<f64>,
}

/// A parallelogram: its loop depends on its angle and is built at each configuration.
#[derive(Clone, Copy, Debug)]
struct CompiledLoop {
    /// The described joint.
    joint: usize,
    /// Its coordinate.
    k: usize,
    /// Unit hinge axis in its joint frame.
    axis: Vector3<f64>,
    /// Long side at `q = 0` in its joint frame (m).
    bar: Vector3<f64>,
}

impl CompiledLoop {
    /// The parallelogram of leg `index` (`leg`) at its coordinates `qc` and joint frames `pre`.
    ///
    /// # Errors
    /// Those of [`parallelogram`].
    fn part(
        &self,
        index: usize,
        leg: &ChainLeg,
        qc: &LegCoordinates,
        pre: &[Isometry3<f64>],
        tol: f64,
    ) -> Result<Part> {
        let near_link = self.joint.checked_sub(1).and_then(|p| {
            let last = leg.coordinates_of_joint(p).last()?;
            let frame = pre[last] * leg.motion(last).transform(qc[last]);
            leg.link(p).map(|l| (l, frame))
        });
        parallelogram(
            (index, self.joint),
            leg,
            &pre[self.k],
            (self.axis, self.bar, qc[self.k]),
            (near_link, leg.link(self.joint)),
            tol,
        )
    }
}

/// One element of a leg's path from its base to the platform origin.
#[derive(Clone, Copy, Debug)]
#[allow(
    clippy::large_enum_variant,
    reason = "a leg has a handful of elements; boxing a beam would cost an indirection per pose"
)]
enum Element {
    /// A joint coordinate.
    Joint(CompiledJoint),
    /// A beam of a link or of the platform link.
    Beam(CompiledBeam),
    /// A final spherical joint: three free rotations about the base axes at the leg's end.
    Spherical,
    /// A parallelogram.
    Parallelogram(CompiledLoop),
}

/// The structure of one leg, compiled once (see the [parent module](super)).
#[derive(Clone, Debug)]
pub(super) struct CompiledLeg {
    /// Index of the leg in the mechanism (for errors).
    index: usize,
    elements: Vec<Element>,
    /// The beams' compliance, one per frame that carries beams.
    carried: Vec<CarriedCompliance>,
}

impl CompiledLeg {
    /// The structure of leg `index` (`leg`), the platform body `platform` (`rigid = true`
    /// stands for a missing platform link), points within `tol` (m) coinciding.
    ///
    /// Whether a link has extent depends only on its fixed placement `to_next`, and the
    /// small sides of a parallelogram sit at fixed places in the adjacent links' frames, so
    /// both are decided here, at the zero coordinates; the parallelograms are checked there
    /// too (their loops are rebuilt at each configuration).
    ///
    /// # Errors
    /// [`StiffnessError::MissingSection`], [`StiffnessError::UnsupportedDescription`] (a spring
    /// on a parallelogram, a half of one without beam), [`StiffnessError::Parameter`] (a
    /// section or a material out of this crate's domains).
    pub(super) fn new(
        index: usize,
        leg: &ChainLeg,
        platform: Option<&Link>,
        tol: f64,
    ) -> Result<Self> {
        let zeros = leg.coordinates_of(&[]);
        let (pre, _) = leg.frames(&zeros);
        let count = leg.coordinate_count();
        let mut elements = Vec::new();
        let mut carried = Vec::new();
        for j in 0..leg.joint_count() {
            let range = leg.coordinates_of_joint(j);
            let Some(last) = range.clone().last() else {
                continue; // a final spherical joint: no coordinate, no link
            };
            let stiffness = leg.joint_stiffness(j);
            for k in range {
                let locked = k == leg.actuated_coordinate() && stiffness.is_none();
                let joint = |axis: Vector3<f64>, revolute: bool| {
                    (!locked).then_some(Element::Joint(CompiledJoint {
                        k,
                        axis,
                        revolute,
                        stiffness,
                    }))
                };
                match leg.motion(k) {
                    Motion::Revolute(axis) => elements.extend(joint(axis, true)),
                    Motion::Prismatic(axis) => elements.extend(joint(axis, false)),
                    Motion::Parallelogram { axis, bar } => {
                        if stiffness.is_some() {
                            return Err(StiffnessError::UnsupportedDescription {
                                leg: index,
                                joint: Some(j),
                                what: "a spring on a parallelogram",
                            });
                        }
                        let pa = CompiledLoop {
                            joint: j,
                            k,
                            axis,
                            bar,
                        };
                        // its bars and its halves checked once, here
                        pa.part(index, leg, &zeros, &pre, tol)?;
                        elements.push(Element::Parallelogram(pa));
                    }
                }
            }
            // the link of joint j, up to the next joint: fixed in the next joint's frame
            // (or the leg's end frame), which its placement `to_next` puts after it
            let carrier = if last + 1 < count {
                Carrier::Joint(last + 1)
            } else {
                Carrier::End
            };
            let link_frame = pre[last] * leg.motion(last).transform(zeros[last]);
            let skip = small_sides(leg, j, &link_frame, &pre, last, &zeros, tol);
            let beams = series_beams(
                (index, Some(j)),
                leg.link(j),
                &leg.placement(last).inverse(),
                &Vector3::zeros(),
                &skip,
                "link",
                tol,
            )?;
            push_beams((&mut elements, &mut carried), carrier, beams)?;
        }
        if leg.ends_in_spherical_joint() {
            elements.push(Element::Spherical);
        }
        // the platform link, from the leg's end to the platform origin (fixed in the end frame)
        let beams = series_beams(
            (index, None),
            leg.platform_link().or(platform),
            &Isometry3::identity(),
            &leg.attachment().inverse().translation.vector,
            &[],
            "platform link",
            tol,
        )?;
        push_beams((&mut elements, &mut carried), Carrier::End, beams)?;
        Ok(Self {
            index,
            elements,
            carried,
        })
    }

    /// The path of the leg at its frames `frames` (base frame).
    ///
    /// # Errors
    /// Those of a parallelogram's loop ([`parallelogram`]).
    pub(super) fn parts(&self, leg: &ChainLeg, frames: &LegFrames, tol: f64) -> Result<Vec<Part>> {
        let mut parts = Vec::with_capacity(self.elements.len() + 2);
        for element in &self.elements {
            match element {
                Element::Joint(joint) => parts.push(joint.part(frames)),
                Element::Beam(beam) => parts.push(Part::Beam(beam.part(frames))),
                Element::Spherical => {
                    let centre = frames.end.translation.vector;
                    for axis in [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()] {
                        parts.push(Part::Joint {
                            at: centre,
                            axis: JointAxis::revolute(axis),
                            stiffness: None,
                        });
                    }
                }
                Element::Parallelogram(pa) => parts.push(pa.part(
                    self.index,
                    leg,
                    &frames.coordinates,
                    &frames.joints,
                    tol,
                )?),
            }
        }
        Ok(parts)
    }

    /// The stiffness (2.36) of the leg at its frames `frames`, at the platform origin `end`
    /// (base axes), by the block inverse of (2.33) ([`Springs::stiffness`]) without building
    /// its parts (a parallelogram's loop excepted), or `None` when it takes the generic path.
    ///
    /// # Errors
    /// Those of a parallelogram's loop ([`parallelogram`], [`Loop::spring`](super::Loop::spring)).
    pub(super) fn stiffness(
        &self,
        leg: &ChainLeg,
        frames: &LegFrames,
        end: &Vector3<f64>,
        tol: f64,
    ) -> Result<Option<Matrix6<f64>>> {
        let mut springs = Springs::new();
        for element in &self.elements {
            match element {
                Element::Joint(joint) => springs.joint(&joint.screw(frames, end), joint.stiffness),
                // in `carried`
                Element::Beam(_) => {}
                Element::Spherical => {
                    let arm = end - frames.end.translation.vector;
                    for axis in [Vector3::x(), Vector3::y(), Vector3::z()] {
                        springs.joint(&from_parts(&axis, &axis.cross(&arm)), None);
                    }
                }
                Element::Parallelogram(pa) => {
                    let part =
                        pa.part(self.index, leg, &frames.coordinates, &frames.joints, tol)?;
                    springs.part(&part, end)?;
                }
            }
        }
        for carried in &self.carried {
            let frame = carried.carrier.frame(frames);
            springs.compliance(
                &frame.rotation.to_rotation_matrix().into_inner(),
                &(end - frame.translation.vector),
                &carried.compliance,
            );
        }
        Ok(springs.stiffness())
    }
}

/// Appends the beams `parts` (of [`series_beams`], in the frame of `carrier`) to the elements
/// and their compliances at the carrier's origin to its sum in `carried`.
///
/// # Errors
/// [`StiffnessError::Parameter`] for a beam out of this crate's domains.
fn push_beams(
    (elements, carried): (&mut Vec<Element>, &mut Vec<CarriedCompliance>),
    carrier: Carrier,
    parts: Vec<Part>,
) -> Result<()> {
    for part in parts {
        let Part::Beam(local) = part else {
            continue; // series_beams gives beams only
        };
        // the cantilever's compliance (2.35) at its tip in its axes, carried to the origin
        let compliance = transported(
            &local.tip_rotation(),
            &(-local.to),
            &local.beam()?.compliance(),
        );
        match carried.iter_mut().find(|c| c.carrier == carrier) {
            Some(sum) => sum.compliance += compliance,
            None => carried.push(CarriedCompliance {
                carrier,
                compliance,
            }),
        }
        elements.push(Element::Beam(CompiledBeam { carrier, local }));
    }
    Ok(())
}

/// The compliance `c` (symmetric) of a 6-D spring in axes rotated by `r`, at the point `arm`
/// (m) before the point it is taken to: `J c J^T` with `J = [[R, 0], [-[arm]x R, R]]`
/// ([`crate::vjm`]'s spring Jacobian), by 3x3 blocks.
fn transported(r: &Matrix3<f64>, arm: &Vector3<f64>, c: &Matrix6<f64>) -> Matrix6<f64> {
    let block = |i: usize, j: usize| -> Matrix3<f64> {
        r * c.fixed_view::<3, 3>(i, j).into_owned() * r.transpose()
    };
    let (aa, al, ll) = (
        block(ANGULAR, ANGULAR),
        block(ANGULAR, LINEAR),
        block(LINEAR, LINEAR),
    );
    // with T = [[I, 0], [-A, I]], A = [arm]x (A^T = -A): J c J^T = T (R c R^T) T^T, of
    // blocks aa, al - (A aa)^T and ll - A al - (A al)^T - A aa A (aa and ll symmetric)
    let a = arm.cross_matrix();
    let (a_aa, a_al) = (a * aa, a * al);
    let upper = al - a_aa.transpose();
    let lower = ll - a_al - a_al.transpose() - a_aa * a;
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&aa);
    out.fixed_view_mut::<3, 3>(ANGULAR, LINEAR)
        .copy_from(&upper);
    out.fixed_view_mut::<3, 3>(LINEAR, ANGULAR)
        .copy_from(&upper.transpose());
    out.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&lower);
    out
}

/// The springs and passive twists of a serial path at its end point, summed as they come:
/// the compliance `S` of (2.33) and the columns of `J`, on the stack.
pub(super) struct Springs {
    s: Matrix6<f64>,
    passive: [Vector6<f64>; MAX_PASSIVE],
    count: usize,
    /// More than [`MAX_PASSIVE`] passive twists.
    overflow: bool,
}

impl Springs {
    pub(super) fn new() -> Self {
        Self {
            s: Matrix6::zeros(),
            passive: [Vector6::zeros(); MAX_PASSIVE],
            count: 0,
            overflow: false,
        }
    }

    /// A joint of unit twist `screw` at the end point: passive, or a spring (N m/rad, N/m).
    pub(super) fn joint(&mut self, screw: &Vector6<f64>, stiffness: Option<f64>) {
        match stiffness {
            Some(k) => self.s += screw * screw.transpose() / k,
            None => match self.passive.get_mut(self.count) {
                Some(slot) => {
                    *slot = *screw;
                    self.count += 1;
                }
                None => self.overflow = true,
            },
        }
    }

    /// A 6-D spring of compliance `c` (symmetric) in axes rotated by `r` from the base axes,
    /// at the point `arm` (m) before the end point ([`transported`]).
    pub(super) fn compliance(&mut self, r: &Matrix3<f64>, arm: &Vector3<f64>, c: &Matrix6<f64>) {
        self.s += transported(r, arm, c);
    }

    /// A part of a path (base frame) at the end point `end`.
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] for a beam out of this crate's domains, and those of a
    /// parallelogram's loop ([`Loop::spring`](super::Loop::spring)).
    pub(super) fn part(&mut self, part: &Part, end: &Vector3<f64>) -> Result<()> {
        match part {
            Part::Joint {
                at: point,
                axis,
                stiffness,
            } => self.joint(&axis.screw(&at(point), end), *stiffness),
            Part::Beam(beam) => self.compliance(
                &beam.tip_rotation(),
                &(end - beam.to),
                &beam.beam()?.compliance(),
            ),
            Part::Parallelogram(pa) => {
                // each half's stiffness at the far side (2.36), as in VjmModel (2.37)
                let (slide, c) = pa.spring(|half| match leg_stiffness(half, &pa.far)? {
                    Some(k) => Ok(k),
                    None => vjm_leg(half, &pa.far)?.cartesian_stiffness(),
                })?;
                self.compliance(&Matrix3::identity(), &(end - pa.far), &c);
                self.joint(&slide.screw(&at(&pa.near), end), None);
            }
        }
        Ok(())
    }

    /// The stiffness `K = S^-1 - S^-1 J (J^T S^-1 J)^-1 J^T S^-1`, the upper-left block of the
    /// inverse of (2.33), by a Cholesky factor `S = L L^T` and an orthonormal basis `Q` of
    /// `L^-1 J`: `K = L^-T (I - Q Q^T) L^-1 = M^T M - sum (M^T q)(M^T q)^T` with `M = L^-1`;
    /// `None` when `S` is not positive definite or there were more than [`MAX_PASSIVE`]
    /// passive twists. Written out for the 6x6 triangular factors (nalgebra's generic
    /// decomposition and solves cost several times more at this size).
    pub(super) fn stiffness(&self) -> Option<Matrix6<f64>> {
        if self.overflow {
            return None;
        }
        let m = inverse_cholesky_factor(&self.s)?;
        // the lower triangle of M^T M
        let mut k = [[0.0; 6]; 6];
        for a in 0..6 {
            for b in 0..=a {
                k[a][b] = (a..6).map(|p| m[p][a] * m[p][b]).sum();
            }
        }
        let mut basis = [Vector6::zeros(); 6];
        let mut rank = 0;
        for screw in &self.passive[..self.count] {
            let w0 = Vector6::<f64>::from_fn(|i, _| (0..=i).map(|p| m[i][p] * screw[p]).sum());
            let mut w = w0;
            for q in &basis[..rank] {
                w -= q * q.dot(&w);
            }
            let norm = w.norm();
            if rank < 6 && norm > DEPENDENT * w0.norm() {
                let q = w / norm;
                basis[rank] = q;
                rank += 1;
                // v = M^T q
                let v: [f64; 6] = std::array::from_fn(|a| (a..6).map(|p| m[p][a] * q[p]).sum());
                for a in 0..6 {
                    for b in 0..=a {
                        k[a][b] -= v[a] * v[b];
                    }
                }
            }
        }
        Some(Matrix6::from_fn(
            |a, b| if b <= a { k[a][b] } else { k[b][a] },
        ))
    }
}

/// `M = L^-1` (rows, lower triangular) for the Cholesky factor `L` of the symmetric part of
/// `s`, or `None` when it is not positive definite (a pivot not positive). One division per
/// row: the factor's diagonal is kept inverted.
fn inverse_cholesky_factor(s: &Matrix6<f64>) -> Option<[[f64; 6]; 6]> {
    // the lower triangle of the symmetric part, row by row
    let s: [[f64; 6]; 6] =
        std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (s[(i, j)] + s[(j, i)])));
    let mut l = [[0.0; 6]; 6];
    let mut inverse_diagonal = [0.0; 6];
    for j in 0..6 {
        let pivot = s[j][j] - (0..j).map(|p| l[j][p] * l[j][p]).sum::<f64>();
        // a NaN pivot is refused as well
        if pivot.is_nan() || pivot <= 0.0 {
            return None;
        }
        let d = pivot.sqrt();
        let inverse = 1.0 / d;
        l[j][j] = d;
        inverse_diagonal[j] = inverse;
        for i in j + 1..6 {
            l[i][j] = (s[i][j] - (0..j).map(|p| l[i][p] * l[j][p]).sum::<f64>()) * inverse;
        }
    }
    let mut m = [[0.0; 6]; 6];
    for j in 0..6 {
        m[j][j] = inverse_diagonal[j];
        for i in j + 1..6 {
            m[i][j] = -(j..i).map(|p| l[i][p] * m[p][j]).sum::<f64>() * inverse_diagonal[i];
        }
    }
    Some(m)
}

#[cfg(test)]
mod tests {
    use pkm_kinematics::chain::{ChainMechanism, ChainModel};

    use super::super::{ChainStiffness, leg_stiffness};
    use crate::validation::sample_configurations;

    /// The compiled leg evaluated straight into its stiffness equals the same leg evaluated
    /// into parts (as the VJM and MSA models take it) and summed part by part, on every
    /// shipped description with sections: the two evaluations of one compiled structure.
    #[test]
    fn the_compiled_stiffness_is_that_of_the_evaluated_parts() {
        for name in ["prr3_stiffness", "rrr3_stiffness", "orthoglide_stiffness"] {
            let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join(format!("../../examples/mechanisms/{name}.toml"));
            let model = ChainModel::from_toml_file(&path).unwrap();
            let stiffness = ChainStiffness::new(ChainMechanism::<3>::new(model).unwrap()).unwrap();
            let tol = stiffness.tolerance();
            let configurations = sample_configurations(stiffness.robot(), 5, 0.15, 3);
            assert!(configurations.len() >= 3, "{name}");
            for (x, q) in &configurations {
                let (frames, origin) = stiffness.configuration(x, q).unwrap();
                let legs = stiffness.robot().model().legs();
                for (i, compiled) in stiffness.legs.iter().enumerate() {
                    let fast = compiled
                        .stiffness(&legs[i], &frames[i], &origin, tol)
                        .unwrap()
                        .unwrap();
                    let parts = compiled.parts(&legs[i], &frames[i], tol).unwrap();
                    let summed = leg_stiffness(&parts, &origin).unwrap().unwrap();
                    let error = (fast - summed).norm() / summed.norm();
                    assert!(error < 1e-12, "{name}, leg {i} at {x}: {error}");
                }
            }
        }
    }
}
