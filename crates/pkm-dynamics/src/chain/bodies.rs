//! The rigid bodies of a description: each [`Link`] of a
//! [`ChainModel`](pkm_kinematics::chain::ChainModel) made a [`RigidBody`], and the index that
//! names them.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use pkm_kinematics::chain::{Link, LinkBeam, Section};

use crate::body::RigidBody;
use crate::error::{DynamicsError, Result};

/// Which described body a body of a [`ChainDynamics`](super::ChainDynamics) is: the index of
/// [`ChainDynamics::bodies`](crate::BodyKinematics::bodies) (and of
/// [`ExternalWrench`](crate::ExternalWrench)) is the position in
/// [`ChainDynamics::body_list`](super::ChainDynamics::body_list).
///
/// Non-exhaustive: a new kind of described body (a new joint's parts) adds a variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ChainBody {
    /// The link of joint `joint` of leg `leg` (frame: the joint's frame after its motion).
    Link {
        /// Leg index.
        leg: usize,
        /// Described joint index in the leg.
        joint: usize,
    },
    /// Long side `side` (0 at `-width/2`, 1 at `+width/2`) of the parallelogram joint `joint`
    /// of leg `leg`.
    Bar {
        /// Leg index.
        leg: usize,
        /// Described joint index in the leg.
        joint: usize,
        /// 0 or 1.
        side: usize,
    },
    /// The platform: the description's `platform` body and every leg's `platform_link`
    /// (frame: the platform frame).
    Platform,
    /// The `platform_link` of leg `leg`: a part of [`ChainBody::Platform`], never a body of
    /// its own in [`ChainDynamics::body_list`](super::ChainDynamics::body_list); it names
    /// that part in [`DynamicsError::InvalidBody`] when the part is not physical.
    PlatformLink {
        /// Leg index.
        leg: usize,
    },
}

impl std::fmt::Display for ChainBody {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Link { leg, joint } => write!(f, "link of joint {joint} of leg {leg}"),
            Self::Bar { leg, joint, side } => {
                write!(
                    f,
                    "bar {side} of the parallelogram joint {joint} of leg {leg}"
                )
            }
            Self::Platform => write!(f, "platform"),
            Self::PlatformLink { leg } => write!(f, "platform_link of leg {leg}"),
        }
    }
}

/// The rigid body of `link` in its own frame: the lumped part plus each beam as a uniform
/// solid of its section and density (see [`beam_body`]); `None` when it has neither a mass
/// nor an inertia.
///
/// # Errors
/// [`DynamicsError::InvalidBody`] naming `which` when a part is not a physical body (a
/// lumped inertia violating the triangle inequality...).
pub(crate) fn link_body(link: &Link, which: ChainBody) -> Result<Option<RigidBody>> {
    let invalid = |source: DynamicsError| DynamicsError::InvalidBody {
        body: which,
        source: Box::new(source),
    };
    let mut parts = Vec::with_capacity(link.beams.len() + 1);
    if link.mass > 0.0 || link.inertia.abs().max() > 0.0 {
        let lumped =
            RigidBody::new(link.mass, link.centre_of_mass, link.inertia).map_err(invalid)?;
        parts.push((lumped, Isometry3::identity()));
    }
    for beam in &link.beams {
        parts.push(beam_body(beam).map_err(invalid)?);
    }
    match parts.as_slice() {
        [] => Ok(None),
        [(body, place)] if *place == Isometry3::identity() => Ok(Some(*body)),
        _ => RigidBody::assembled(&parts).map(Some).map_err(invalid),
    }
}

/// A uniform straight beam of length `L`, section area `S` and density `rho` (mass
/// `m = rho S L`, [`LinkBeam::mass`]) in its frame (`x` along the beam, `y` along the
/// section's `y`, centre at the origin), placed in the body frame. Moments about the centre
/// (kg m^2):
/// * circle of radius `r`: `I_x = m r^2 / 2`, `I_y = I_z = m (3 r^2 + L^2) / 12`;
/// * tube of radii `r_o > r_i`: `I_x = m (r_o^2 + r_i^2) / 2`,
///   `I_y = I_z = m (3 (r_o^2 + r_i^2) + L^2) / 12`;
/// * rectangle `w` (along `y`) by `h` (along `z`): `I_x = m (w^2 + h^2) / 12`,
///   `I_y = m (h^2 + L^2) / 12`, `I_z = m (w^2 + L^2) / 12`.
fn beam_body(beam: &LinkBeam) -> Result<(RigidBody, Isometry3<f64>)> {
    let length = beam.length();
    let moments = match beam.section {
        Section::SolidCircle { radius } => {
            let r2 = radius * radius;
            let t = (3.0 * r2 + length * length) / 12.0;
            [0.5 * r2, t, t]
        }
        Section::Tube {
            outer_radius,
            inner_radius,
        } => {
            let sum = outer_radius * outer_radius + inner_radius * inner_radius;
            let t = (3.0 * sum + length * length) / 12.0;
            [0.5 * sum, t, t]
        }
        Section::Rectangle { width, height } => {
            let (w2, h2, l2) = (width * width, height * height, length * length);
            [(w2 + h2) / 12.0, (h2 + l2) / 12.0, (w2 + l2) / 12.0]
        }
    };
    let mass = beam.mass();
    let body = RigidBody::new(
        mass,
        Vector3::zeros(),
        Matrix3::from_diagonal(&(Vector3::from(moments) * mass)),
    )?;
    let x = (beam.to - beam.from) / length;
    let y = beam.section_y;
    let rotation = Rotation3::from_basis_unchecked(&[x, y, x.cross(&y)]);
    let place = Isometry3::from_parts(
        Translation3::from((beam.from + beam.to) * 0.5),
        UnitQuaternion::from_rotation_matrix(&rotation),
    );
    Ok((body, place))
}

#[cfg(test)]
mod tests {
    use super::*;
    use pkm_kinematics::chain::MaterialProperties;
    use std::f64::consts::PI;

    /// A link made of the beams `beams` alone.
    fn beam_link(beams: Vec<LinkBeam>) -> Link {
        Link {
            mass: 0.0,
            centre_of_mass: Vector3::zeros(),
            inertia: Matrix3::zeros(),
            beams,
            rigid: false,
        }
    }

    fn beam(section: Section, to: Vector3<f64>, section_y: Vector3<f64>) -> LinkBeam {
        LinkBeam {
            from: Vector3::new(0.1, -0.2, 0.05),
            to,
            section_y,
            section,
            material: MaterialProperties::ALUMINIUM,
        }
    }

    #[test]
    fn a_tube_along_any_direction_has_the_closed_form_moments() {
        let (ro, ri) = (0.03, 0.02);
        let b = beam(
            Section::Tube {
                outer_radius: ro,
                inner_radius: ri,
            },
            Vector3::new(0.5, 0.3, -0.4),
            Vector3::new(0.0, 0.8, 0.6),
        );
        let b = LinkBeam {
            section_y: {
                let d = (b.to - b.from).normalize();
                (b.section_y - d * d.dot(&b.section_y)).normalize()
            },
            ..b
        };
        let body = link_body(&beam_link(vec![b]), ChainBody::Platform)
            .unwrap()
            .unwrap();
        let l = b.length();
        let m = 2700.0 * PI * (ro * ro - ri * ri) * l;
        assert!((body.mass() - m).abs() < 1e-12 * m);
        assert!((body.centre_of_mass() - (b.from + b.to) / 2.0).norm() < 1e-15);
        // I = I_t (1 - d d^T) + I_a d d^T about the centre
        let d = (b.to - b.from) / l;
        let (axial, transverse) = (
            m * (ro * ro + ri * ri) / 2.0,
            m * (3.0 * (ro * ro + ri * ri) + l * l) / 12.0,
        );
        let expected =
            (Matrix3::identity() - d * d.transpose()) * transverse + d * d.transpose() * axial;
        assert!((body.inertia() - expected).amax() < 1e-12 * transverse);
    }

    #[test]
    fn a_rectangle_has_its_sides_along_the_section_axes() {
        let (w, h) = (0.01, 0.03);
        let from = Vector3::new(0.1, -0.2, 0.05);
        let b = beam(
            Section::Rectangle {
                width: w,
                height: h,
            },
            from + Vector3::new(0.25, 0.0, 0.0),
            Vector3::y(),
        );
        let body = link_body(&beam_link(vec![b]), ChainBody::Platform)
            .unwrap()
            .unwrap();
        let m = 2700.0 * w * h * 0.25;
        let i = body.inertia();
        let expected = [
            m * (w * w + h * h) / 12.0,
            m * (h * h + 0.0625) / 12.0,
            m * (w * w + 0.0625) / 12.0,
        ];
        for (k, e) in expected.iter().enumerate() {
            assert!((i[(k, k)] - e).abs() < 1e-12 * expected[2], "{k}: {i}");
        }
        assert!(i[(0, 1)].abs() + i[(0, 2)].abs() + i[(1, 2)].abs() < 1e-15);
    }

    #[test]
    fn a_link_without_mass_is_no_body() {
        assert_eq!(
            link_body(&beam_link(Vec::new()), ChainBody::Platform),
            Ok(None)
        );
    }
}
