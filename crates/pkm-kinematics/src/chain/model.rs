//! The checked, evaluated form of a description: [`ChainModel`].

use std::collections::BTreeMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::description::{
    JointDescription, JointKind, LegDescription, MechanismDescription, OperationalSpace, Placement,
    Value, Vec3,
};
use super::expr::Expr;
use super::leg::{Coordinate, JointData, Leg, Motion};
use super::link::{
    Link, LinkBeam, LinkDescription, MaterialDescription, MaterialProperties, ParallelogramBars,
    Section, SectionDescription,
};
use crate::error::{KinematicsError, Result};
use crate::mechanism::CoordinateKind;

/// Most one-degree-of-freedom coordinates in one leg (a `U` or a `C` counts two, a final `S`
/// none): enough for any non-redundant leg of a spatial mechanism.
pub const MAX_LEG_COORDINATES: usize = 6;

#[cfg_attr(
    feature = "serde",
    doc = "Largest description file read by [`ChainModel::from_toml_file`] (bytes); \
           descriptions are a few kB."
)]
#[cfg_attr(
    not(feature = "serde"),
    doc = "Largest description file read by `ChainModel::from_toml_file` (feature `serde`, \
           bytes); descriptions are a few kB."
)]
pub const MAX_DESCRIPTION_BYTES: u64 = 1 << 20;

/// A checked mechanism description with every formula evaluated: what
/// [`ChainMechanism`](super::ChainMechanism) computes with.
///
/// Built by [`ChainModel::new`], which rejects (with
/// [`KinematicsError::InvalidDescription`] naming the leg, the joint and the field):
/// non-finite parameters; unknown parameters or malformed formulas; a zero or non-finite axis,
/// a universal joint with parallel axes, a parallelogram without a bar or with a bar not
/// perpendicular to its hinges; a field that the joint kind does not use; a spherical joint
/// anywhere but at the end of a leg; a leg without exactly one actuated joint, or with an
/// actuated joint that is not R or P; more coordinates in a leg than
/// [`MAX_LEG_COORDINATES`]; a number of legs different from the number of operational
/// coordinates; a leg whose joints cannot follow the platform's operational motion, or whose
/// passive joints follow it without the actuator (both checked where the leg closes at the
/// home pose, or at a generic configuration if it does not reach home); a non-positive
/// characteristic length.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "MechanismDescription", into = "MechanismDescription")
)]
pub struct ChainModel {
    description: MechanismDescription,
    space: OperationalSpace,
    characteristic_length: f64,
    home: Vec<f64>,
    search_radius: f64,
    legs: Vec<Leg>,
    platform: Option<Link>,
}

impl TryFrom<MechanismDescription> for ChainModel {
    type Error = KinematicsError;

    fn try_from(description: MechanismDescription) -> Result<Self> {
        Self::new(description)
    }
}

impl From<ChainModel> for MechanismDescription {
    fn from(model: ChainModel) -> Self {
        model.description
    }
}

/// Where in the description an error is.
#[derive(Clone, Copy, Default)]
struct At {
    leg: Option<usize>,
    joint: Option<usize>,
}

impl At {
    fn error(self, field: &str, reason: impl Into<String>) -> KinematicsError {
        KinematicsError::InvalidDescription {
            file: None,
            leg: self.leg,
            joint: self.joint,
            field: field.to_string(),
            reason: reason.into(),
        }
    }
}

/// Evaluates the formulas of a description.
struct Evaluator<'a> {
    parameters: &'a BTreeMap<String, f64>,
}

impl Evaluator<'_> {
    fn value(&self, v: &Value, at: At, field: &str) -> Result<f64> {
        let result = match v {
            Value::Number(n) => *n,
            Value::Formula(text) => Expr::parse(text)
                .and_then(|e| e.evaluate(self.parameters))
                .map_err(|reason| at.error(field, format!("`{text}`: {reason}")))?,
        };
        if result.is_finite() {
            Ok(result)
        } else {
            Err(at.error(field, format!("evaluates to {result}")))
        }
    }

    fn vector(&self, v: &Vec3, at: At, field: &str) -> Result<Vector3<f64>> {
        Ok(Vector3::new(
            self.value(&v[0], at, field)?,
            self.value(&v[1], at, field)?,
            self.value(&v[2], at, field)?,
        ))
    }

    fn axis(&self, v: &Vec3, at: At, field: &str) -> Result<Vector3<f64>> {
        let a = self.vector(v, at, field)?;
        let norm = a.norm();
        if norm > 0.0 {
            Ok(a / norm)
        } else {
            Err(at.error(field, "the axis is the zero vector"))
        }
    }

    /// A value checked by one of the [`parameter`](crate::parameter) domains.
    fn checked(
        &self,
        v: &Value,
        at: At,
        field: &str,
        domain: fn(&'static str, f64) -> std::result::Result<f64, crate::ParameterError>,
    ) -> Result<f64> {
        let x = self.value(v, at, field)?;
        domain("value", x).map_err(|e| at.error(field, format!("{x}: {}", e.reason)))
    }

    /// The body `link` (field name `field`), whose beams end by default at `default_to`.
    fn link(
        &self,
        link: &LinkDescription,
        at: At,
        field: &str,
        default_to: Option<Vector3<f64>>,
    ) -> Result<Link> {
        use crate::parameter::{ensure_inertia, ensure_mass};
        let mass = match &link.mass {
            Some(m) => self.checked(m, at, &format!("{field}.mass"), ensure_mass)?,
            None => 0.0,
        };
        let centre_of_mass = match &link.centre_of_mass {
            Some(c) => self.vector(c, at, &format!("{field}.centre_of_mass"))?,
            None => Vector3::zeros(),
        };
        let inertia = match &link.inertia {
            None => nalgebra::Matrix3::zeros(),
            Some(values) => {
                let f = format!("{field}.inertia");
                let mut i = [0.0; 6];
                for (k, v) in values.iter().enumerate() {
                    i[k] = if k < 3 {
                        self.checked(v, at, &f, ensure_inertia)?
                    } else {
                        let x = self.value(v, at, &f)?;
                        ensure_inertia("value", x.abs())
                            .map_err(|e| at.error(&f, format!("{x}: {}", e.reason)))?;
                        x
                    };
                }
                let [xx, yy, zz, xy, xz, yz] = i;
                nalgebra::Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
            }
        };
        let beams = link
            .beams
            .iter()
            .enumerate()
            .map(|(k, beam)| {
                let f = format!("{field}.beams[{k}]");
                let from = self.vector(&beam.from, at, &format!("{f}.from"))?;
                let to = match (&beam.to, default_to) {
                    (Some(to), _) => self.vector(to, at, &format!("{f}.to"))?,
                    (None, Some(to)) => to,
                    (None, None) => return Err(at.error(&format!("{f}.to"), "needs an end point")),
                };
                let axis = to - from;
                let length = axis.norm();
                crate::parameter::ensure_length("value", length).map_err(|e| {
                    at.error(
                        &format!("{f}.to"),
                        format!("beam length {length}: {}", e.reason),
                    )
                })?;
                let axis = axis / length;
                let hint = match &beam.section_y {
                    Some(y) => self.vector(y, at, &format!("{f}.section_y"))?,
                    None => {
                        // any normal: the base axis least aligned with the beam
                        let k = axis.iamin();
                        Vector3::ith(k, 1.0)
                    }
                };
                let y = hint - axis * axis.dot(&hint);
                let norm = y.norm();
                if norm <= 1e-9 * hint.norm() {
                    return Err(at.error(&format!("{f}.section_y"), "parallel to the beam"));
                }
                Ok(LinkBeam {
                    from,
                    to,
                    section_y: y / norm,
                    section: self.section(&beam.section, at, &format!("{f}.section"))?,
                    material: self.material(&beam.material, at, &format!("{f}.material"))?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Link {
            mass,
            centre_of_mass,
            inertia,
            beams,
            rigid: link.rigid,
        })
    }

    /// The section `section`, evaluated and checked ([`Section::check`]).
    fn section(&self, section: &SectionDescription, at: At, field: &str) -> Result<Section> {
        let length = |v: &Value, name: &str| self.value(v, at, &format!("{field}.{name}"));
        let section = match section {
            SectionDescription::Circle { radius } => Section::SolidCircle {
                radius: length(radius, "radius")?,
            },
            SectionDescription::Tube {
                outer_radius,
                inner_radius,
            } => Section::Tube {
                outer_radius: length(outer_radius, "outer_radius")?,
                inner_radius: length(inner_radius, "inner_radius")?,
            },
            SectionDescription::Rectangle { width, height } => Section::Rectangle {
                width: length(width, "width")?,
                height: length(height, "height")?,
            },
        };
        section.check().map_err(|e| {
            at.error(
                &format!("{field}.{}", e.name),
                format!("{}: {}", e.value, e.reason),
            )
        })
    }

    fn material(
        &self,
        material: &MaterialDescription,
        at: At,
        field: &str,
    ) -> Result<MaterialProperties> {
        use crate::parameter::{ensure_density, ensure_modulus};
        match material {
            MaterialDescription::Named(name) => MaterialProperties::named(name).ok_or_else(|| {
                at.error(
                    field,
                    format!("unknown material `{name}` (known: steel, aluminium)"),
                )
            }),
            MaterialDescription::Properties(m) => {
                let e = self.checked(
                    &m.youngs_modulus,
                    at,
                    &format!("{field}.youngs_modulus"),
                    ensure_modulus,
                )?;
                let nu = self.value(&m.poisson_ratio, at, &format!("{field}.poisson_ratio"))?;
                if !(nu > -1.0 && nu < 0.5) {
                    return Err(at.error(
                        &format!("{field}.poisson_ratio"),
                        format!("{nu} is outside (-1, 0.5)"),
                    ));
                }
                Ok(MaterialProperties {
                    youngs_modulus: e,
                    shear_modulus: e / (2.0 * (1.0 + nu)),
                    density: self.checked(
                        &m.density,
                        at,
                        &format!("{field}.density"),
                        ensure_density,
                    )?,
                })
            }
        }
    }

    fn placement(&self, p: &Placement, at: At, field: &str) -> Result<Isometry3<f64>> {
        let position = self.vector(&p.position, at, &format!("{field}.position"))?;
        let rotation = match &p.rotation {
            None => UnitQuaternion::identity(),
            Some(r) => {
                let axis = self.axis(&r.axis, at, &format!("{field}.rotation.axis"))?;
                let angle = self.value(&r.angle, at, &format!("{field}.rotation.angle"))?;
                UnitQuaternion::from_scaled_axis(axis * angle)
            }
        };
        Ok(Isometry3::from_parts(
            Translation3::from(position),
            rotation,
        ))
    }
}

impl ChainModel {
    /// Checks and evaluates `description` (see the type's documentation for what is checked).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidDescription`] naming the leg, joint and field at fault.
    pub fn new(description: MechanismDescription) -> Result<Self> {
        let top = At::default();
        for (name, value) in &description.parameters {
            if !value.is_finite() {
                return Err(top.error(&format!("parameters.{name}"), "must be finite"));
            }
        }
        let eval = Evaluator {
            parameters: &description.parameters,
        };
        let op = &description.operational;
        let space = op.space;
        let characteristic_length = eval.value(
            &op.characteristic_length,
            top,
            "operational.characteristic_length",
        )?;
        if characteristic_length <= 0.0 {
            return Err(top.error("operational.characteristic_length", "must be > 0"));
        }
        let home = match &op.home {
            None => vec![0.0; space.dof()],
            Some(values) => {
                if values.len() != space.dof() {
                    return Err(top.error(
                        "operational.home",
                        format!("has {} values, the space has {}", values.len(), space.dof()),
                    ));
                }
                values
                    .iter()
                    .map(|v| eval.value(v, top, "operational.home"))
                    .collect::<Result<Vec<_>>>()?
            }
        };
        let mut legs = Vec::new();
        for leg in &description.legs {
            let copies = match &leg.symmetry {
                None => vec![Isometry3::identity()],
                Some(sym) => {
                    let at = At {
                        leg: Some(legs.len()),
                        joint: None,
                    };
                    if sym.copies == 0 {
                        return Err(at.error("symmetry.copies", "must be >= 1"));
                    }
                    let axis = eval.axis(&sym.axis, at, "symmetry.axis")?;
                    let angle = eval.value(&sym.angle, at, "symmetry.angle")?;
                    (0..sym.copies)
                        .map(|k| Isometry3::rotation(axis * (angle * k as f64)))
                        .collect()
                }
            };
            for turn in copies {
                let index = legs.len();
                legs.push(compile_leg(&eval, leg, index, &turn)?);
            }
        }
        if legs.len() != space.dof() {
            return Err(top.error(
                "legs",
                format!(
                    "{} legs for a {}-dof operational space ({:?}): one actuated leg per \
                     operational coordinate is required",
                    legs.len(),
                    space.dof(),
                    space
                ),
            ));
        }
        let search_radius = match &op.search_radius {
            Some(v) => {
                let r = eval.value(v, top, "operational.search_radius")?;
                if r <= 0.0 {
                    return Err(top.error("operational.search_radius", "must be > 0"));
                }
                r
            }
            None => legs
                .iter()
                .map(Leg::reach_bound)
                .fold(characteristic_length, f64::max),
        };
        let platform = match &description.platform {
            Some(link) => Some(eval.link(link, top, "platform", None)?),
            None => None,
        };
        let model = Self {
            description,
            space,
            characteristic_length,
            home,
            search_radius,
            legs,
            platform,
        };
        let home_pose = space.pose(&model.home);
        for (index, leg) in model.legs.iter().enumerate() {
            let target = home_pose * leg.attachment;
            leg.check_mobility(space, &model.home, &target, characteristic_length)
                .map_err(|reason| {
                    At {
                        leg: Some(index),
                        joint: None,
                    }
                    .error("joints", reason)
                })?;
        }
        let mut model = model;
        for leg in &mut model.legs {
            leg.shortcut = super::shortcut::recognize(leg, space, characteristic_length);
            leg.passive_form = super::passive::recognize(leg, characteristic_length);
        }
        Ok(model)
    }

    /// The same model with the closed-form sub-solvers of the legs switched off, so that every
    /// leg goes through the generic numeric path (for cross-checks and benchmarks).
    #[must_use]
    pub fn without_closed_forms(mut self) -> Self {
        for leg in &mut self.legs {
            leg.shortcut = None;
            leg.passive_form = None;
        }
        self
    }

    /// The description this model was built from.
    #[must_use]
    pub fn description(&self) -> &MechanismDescription {
        &self.description
    }

    /// The model of the same description with parameter `name` set to `value`.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidDescription`] for an unknown parameter or a value that makes
    /// the description invalid.
    pub fn with_parameter(&self, name: &str, value: f64) -> Result<Self> {
        Self::new(self.description.clone().with_parameter(name, value)?)
    }

    /// The operational space.
    #[must_use]
    pub fn space(&self) -> OperationalSpace {
        self.space
    }

    /// Characteristic length `l_ch` (m).
    #[must_use]
    pub fn characteristic_length(&self) -> f64 {
        self.characteristic_length
    }

    /// The home pose.
    #[must_use]
    pub fn home(&self) -> &[f64] {
        &self.home
    }

    /// Half-width (m) of the box of linear coordinates searched by the forward kinematics.
    #[must_use]
    pub fn search_radius(&self) -> f64 {
        self.search_radius
    }

    /// The legs, after the expansion of symmetric copies.
    #[must_use]
    pub fn legs(&self) -> &[Leg] {
        &self.legs
    }

    /// The platform's own body (platform frame), if the description gives one; the legs'
    /// [`platform_link`](Leg::platform_link)s belong to the platform too.
    #[must_use]
    pub fn platform_body(&self) -> Option<&Link> {
        self.platform.as_ref()
    }
}

#[cfg(feature = "serde")]
impl ChainModel {
    /// Reads and checks a TOML description file: every error names the file.
    ///
    /// # Errors
    /// [`KinematicsError::DescriptionSyntax`] for an unreadable or malformed file or one
    /// larger than [`MAX_DESCRIPTION_BYTES`] (a wrong path such as a device: not read past
    /// the limit),
    /// [`KinematicsError::InvalidDescription`] (with `file` set) for an invalid description.
    pub fn from_toml_file(path: &std::path::Path) -> Result<Self> {
        use std::io::Read;
        let file = Some(path.display().to_string());
        let syntax = |message: String| KinematicsError::DescriptionSyntax {
            file: file.clone(),
            message,
        };
        let mut text = String::new();
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_DESCRIPTION_BYTES + 1).read_to_string(&mut text))
            .map_err(|e| syntax(e.to_string()))?;
        if text.len() as u64 > MAX_DESCRIPTION_BYTES {
            return Err(syntax(format!(
                "larger than {MAX_DESCRIPTION_BYTES} bytes, not a description"
            )));
        }
        let name_file = |error: KinematicsError| match error {
            KinematicsError::DescriptionSyntax { message, .. } => {
                KinematicsError::DescriptionSyntax {
                    file: file.clone(),
                    message,
                }
            }
            KinematicsError::InvalidDescription {
                leg,
                joint,
                field,
                reason,
                ..
            } => KinematicsError::InvalidDescription {
                file: file.clone(),
                leg,
                joint,
                field,
                reason,
            },
            other => other,
        };
        let description = MechanismDescription::from_toml_str(&text).map_err(name_file)?;
        Self::new(description).map_err(name_file)
    }
}

/// Compiles the description of one leg (turned by `turn` for a symmetric copy).
fn compile_leg(
    eval: &Evaluator<'_>,
    leg: &LegDescription,
    index: usize,
    turn: &Isometry3<f64>,
) -> Result<Leg> {
    let at_leg = At {
        leg: Some(index),
        joint: None,
    };
    let base = turn * eval.placement(&leg.base, at_leg, "base")?;
    let attachment = turn * eval.placement(&leg.platform, at_leg, "platform")?;
    let mut coordinates: Vec<Coordinate> = Vec::new();
    let mut actuated = None;
    let mut limits = (f64::NEG_INFINITY, f64::INFINITY);
    let mut spherical_end = false;
    let mut joints: Vec<JointData> = Vec::with_capacity(leg.joints.len());
    let last = leg.joints.len().checked_sub(1);
    if last.is_none() {
        return Err(at_leg.error("joints", "a leg needs at least one joint"));
    }
    for (j, joint) in leg.joints.iter().enumerate() {
        let at = At {
            leg: Some(index),
            joint: Some(j),
        };
        check_fields(joint, at)?;
        let to_next = eval.placement(&joint.to_next, at, "to_next")?;
        let first = coordinates.len();
        let axis = || -> Result<Vector3<f64>> {
            match &joint.axis {
                Some(a) => eval.axis(a, at, "axis"),
                None => Err(at.error("axis", format!("a {:?} joint needs an axis", joint.kind))),
            }
        };
        let motions: Vec<Motion> = match joint.kind {
            JointKind::R => vec![Motion::Revolute(axis()?)],
            JointKind::P => vec![Motion::Prismatic(axis()?)],
            JointKind::C => {
                let a = axis()?;
                vec![Motion::Revolute(a), Motion::Prismatic(a)]
            }
            JointKind::U => {
                let a = axis()?;
                let b = match &joint.second_axis {
                    Some(v) => eval.axis(v, at, "second_axis")?,
                    None => return Err(at.error("second_axis", "a U joint needs a second axis")),
                };
                if a.cross(&b).norm() < 1e-9 {
                    return Err(at.error("second_axis", "parallel to the first axis"));
                }
                vec![Motion::Revolute(a), Motion::Revolute(b)]
            }
            JointKind::Pa => {
                let a = axis()?;
                let bar = match &joint.bar {
                    Some(v) => eval.vector(v, at, "bar")?,
                    None => return Err(at.error("bar", "a Pa joint needs its bar")),
                };
                let length = bar.norm();
                if length == 0.0 {
                    return Err(at.error("bar", "the bar has zero length"));
                }
                if a.dot(&bar).abs() > 1e-9 * length {
                    return Err(at.error("bar", "not perpendicular to the hinge axis"));
                }
                vec![Motion::Parallelogram { axis: a, bar }]
            }
            JointKind::S => {
                if Some(j) != last {
                    return Err(at.error(
                        "kind",
                        "a spherical joint is only supported as the last joint of a leg",
                    ));
                }
                if joint.to_next != Placement::default() {
                    return Err(at.error("to_next", "a final spherical joint has no next joint"));
                }
                spherical_end = true;
                Vec::new()
            }
        };
        let count = motions.len();
        for (k, motion) in motions.into_iter().enumerate() {
            coordinates.push(Coordinate {
                motion,
                after: if k + 1 == count {
                    to_next
                } else {
                    Isometry3::identity()
                },
                joint: j,
            });
        }
        joints.push(compile_bodies(eval, joint, at, &to_next)?);
        if joint.actuated {
            if actuated.is_some() {
                return Err(at.error("actuated", "a leg has exactly one actuated joint"));
            }
            if !matches!(joint.kind, JointKind::R | JointKind::P) {
                return Err(at.error("actuated", "only an R or a P joint can be actuated"));
            }
            actuated = Some(first);
            if let Some([lo, hi]) = &joint.limits {
                let (lo, hi) = (eval.value(lo, at, "limits")?, eval.value(hi, at, "limits")?);
                if lo > hi {
                    return Err(at.error("limits", format!("min {lo} > max {hi}")));
                }
                limits = (lo, hi);
            }
        } else if joint.limits.is_some() {
            return Err(at.error("limits", "only the actuated joint takes limits"));
        }
    }
    if coordinates.len() > MAX_LEG_COORDINATES {
        return Err(at_leg.error(
            "joints",
            format!(
                "{} coordinates, at most {MAX_LEG_COORDINATES} are supported",
                coordinates.len()
            ),
        ));
    }
    let Some(actuated) = actuated else {
        return Err(at_leg.error("actuated", "no joint of the leg is actuated"));
    };
    let kind = match coordinates[actuated].motion {
        Motion::Prismatic(_) => CoordinateKind::Linear,
        _ => CoordinateKind::Angular,
    };
    let platform_link = match &leg.platform_link {
        Some(link) => Some(eval.link(
            link,
            at_leg,
            "platform_link",
            Some(attachment.inverse_transform_vector(&-attachment.translation.vector)),
        )?),
        None => None,
    };
    Ok(Leg {
        name: leg.name.clone(),
        base,
        coordinates,
        joints,
        platform_link,
        actuated,
        kind,
        limits,
        spherical_end,
        attachment,
        shortcut: None,
        passive_form: None,
    })
}

/// The bodies and the stiffness of one joint.
fn compile_bodies(
    eval: &Evaluator<'_>,
    joint: &JointDescription,
    at: At,
    to_next: &Isometry3<f64>,
) -> Result<JointData> {
    let link = match &joint.link {
        Some(link) => Some(eval.link(link, at, "link", Some(to_next.translation.vector))?),
        None => None,
    };
    let stiffness = match &joint.stiffness {
        Some(k) => Some(eval.checked(k, at, "stiffness", crate::parameter::ensure_stiffness)?),
        None => None,
    };
    let bars = match (&joint.width, &joint.bars) {
        (Some(width), Some(bars)) => {
            let width = eval.checked(width, at, "width", crate::parameter::ensure_length)?;
            let bar = joint
                .bar
                .as_ref()
                .map(|b| eval.vector(b, at, "bar"))
                .transpose()?;
            Some(ParallelogramBars {
                width,
                bar: eval.link(bars, at, "bars", bar)?,
            })
        }
        (None, Some(_)) => return Err(at.error("width", "the bars of a Pa joint need its width")),
        (Some(_), None) => return Err(at.error("bars", "a width without the bars' body")),
        (None, None) => None,
    };
    Ok(JointData {
        link,
        stiffness,
        bars,
    })
}

/// Rejects the fields that a joint kind does not use.
fn check_fields(joint: &JointDescription, at: At) -> Result<()> {
    let uses = |field: &str| match field {
        "second_axis" => joint.kind == JointKind::U,
        "bar" | "width" | "bars" => joint.kind == JointKind::Pa,
        _ => joint.kind != JointKind::S,
    };
    for (field, given) in [
        ("axis", joint.axis.is_some()),
        ("second_axis", joint.second_axis.is_some()),
        ("bar", joint.bar.is_some()),
        ("width", joint.width.is_some()),
        ("bars", joint.bars.is_some()),
        ("link", joint.link.is_some()),
        ("stiffness", joint.stiffness.is_some()),
    ] {
        if given && !uses(field) {
            return Err(at.error(field, format!("not used by a {:?} joint", joint.kind)));
        }
    }
    Ok(())
}
