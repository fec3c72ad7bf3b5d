//! The bodies of a description: the link each joint carries, a leg's part of the platform and
//! the platform, with their mass properties and their elastic members (beams), and the
//! stiffness of actuators and joint springs. The kinematics ignores them; the dynamics and the
//! stiffness models of the chain read them from the [`Leg`](super::Leg) and the
//! [`ChainModel`](super::ChainModel), in SI units, with every formula evaluated.
//!
//! # Frames
//! * The **link of a joint** is the body its motion carries, up to the next joint: its frame
//!   is the joint's frame after its motion (after both motions of a U or a C joint), that is
//!   the frame in which the joint's `to_next` placement is written. A beam of the link runs by
//!   default from the frame's origin to the next joint's origin (`to_next.position`).
//! * The **bars of a parallelogram** (`Pa`) are its two long sides, at `-width/2` and
//!   `+width/2` from the joint's origin along its small sides, whose direction is
//!   `s = axis x bar / |bar|` (in the parallelogram's plane, normal to the hinges, and normal
//!   to the bars at `q = 0`); bar `k`'s frame is the joint's frame before its motion, shifted
//!   by `(k - 1/2) width s` and turned by the coordinate `q` about the hinge axis, so that the
//!   bar runs from its origin along `bar`. The link of a `Pa` joint is its far side, which
//!   translates; the near side belongs to the link of the joint before. (The small sides'
//!   halves, if elastic, are beams of those two links from the joint's origin, resp. the far
//!   side's origin, to the corners `-+ (width/2) s`.)
//! * A **leg's platform link** is the part of the platform that the leg's end carries (the
//!   3-PRR's platform bars `C_i P`); its frame is the leg's end frame and a beam runs by
//!   default from it to the platform origin.
//! * The **platform** body is written in the platform frame; its beams need an explicit `to`.
//!
//! # Example
//! ```toml
//! [[legs.joints]]
//! kind = "R"
//! axis = [0, 0, 1]
//! to_next = { position = ["L", 0, 0] }
//! # a steel bar of radius r_j from this joint to the next one, and a 0.1 kg clamp at its end
//! link = { mass = 0.1, centre_of_mass = ["L", 0, 0],
//!          beams = [{ section = { shape = "circle", radius = "r_j" }, material = "steel" }] }
//! ```

use nalgebra::{Matrix3, Vector3};

use super::description::{Value, Vec3};

/// Mass properties and elastic members of one body of a description (see the
/// [module documentation](self) for its frame).
///
/// The body's mass is its lumped part (`mass` at `centre_of_mass`, with `inertia` about it)
/// plus that of its beams (uniform solids of their section and material).
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct LinkDescription {
    /// Lumped mass (kg; none: 0).
    #[cfg_attr(feature = "serde", serde(default))]
    pub mass: Option<Value>,
    /// Centre of the lumped mass in the body frame (m; none: the origin).
    #[cfg_attr(feature = "serde", serde(default))]
    pub centre_of_mass: Option<Vec3>,
    /// Inertia tensor of the lumped mass about its centre, in body axes,
    /// `[I_xx, I_yy, I_zz, I_xy, I_xz, I_yz]` (kg m^2; none: zero, a point mass).
    #[cfg_attr(feature = "serde", serde(default))]
    pub inertia: Option<[Value; 6]>,
    /// Straight uniform beams of the body (elastic members, and masses from their density).
    #[cfg_attr(feature = "serde", serde(default))]
    pub beams: Vec<BeamDescription>,
    /// Whether stiffness models take the body as rigid (it then needs no beam).
    #[cfg_attr(feature = "serde", serde(default))]
    pub rigid: bool,
}

/// A straight uniform beam of a body, from `from` to `to` in the body frame.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct BeamDescription {
    /// Start of the beam axis (m; default: the body frame's origin).
    #[cfg_attr(feature = "serde", serde(default = "super::description::zero3"))]
    pub from: Vec3,
    /// End of the beam axis (m; default: the next joint's origin, see the module
    /// documentation).
    #[cfg_attr(feature = "serde", serde(default))]
    pub to: Option<Vec3>,
    /// Cross-section, uniform along the beam.
    pub section: SectionDescription,
    /// Material.
    pub material: MaterialDescription,
    /// Direction of the section's local `y` axis, in the body frame (projected normal to the
    /// beam; default: any normal, which only a rectangle notices).
    #[cfg_attr(feature = "serde", serde(default))]
    pub section_y: Option<Vec3>,
}

/// A beam cross-section (m), in the beam's frame: `x` along the beam, `y` and `z` the
/// principal axes of the section.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)
)]
pub enum SectionDescription {
    /// Solid circle.
    Circle {
        /// Radius (m).
        radius: Value,
    },
    /// Circular tube, `0 < inner_radius < outer_radius`.
    Tube {
        /// Outer radius (m).
        outer_radius: Value,
        /// Inner radius (m).
        inner_radius: Value,
    },
    /// Solid rectangle, side `width` along `y` and `height` along `z`.
    Rectangle {
        /// Side along `y` (m).
        width: Value,
        /// Side along `z` (m).
        height: Value,
    },
}

/// A material: a name (`"steel"`, `"aluminium"`: [`MaterialProperties::STEEL`],
/// [`MaterialProperties::ALUMINIUM`]) or its properties.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(untagged)
)]
pub enum MaterialDescription {
    /// A named material.
    Named(String),
    /// Young's modulus, Poisson's ratio and density.
    Properties(MaterialValues),
}

/// The properties of a material as written: Young's modulus `E` (Pa), Poisson's ratio `nu`
/// (so `G = E / (2 (1 + nu))`) and density (kg/m^3).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct MaterialValues {
    /// Young's modulus `E` (Pa).
    pub youngs_modulus: Value,
    /// Poisson's ratio `nu`, in `(-1, 0.5)`.
    pub poisson_ratio: Value,
    /// Density (kg/m^3).
    pub density: Value,
}

/// A body of a [`ChainModel`](super::ChainModel) with every formula evaluated (SI units, body
/// frame; see the [module documentation](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Lumped mass (kg).
    pub mass: f64,
    /// Centre of the lumped mass (m).
    pub centre_of_mass: Vector3<f64>,
    /// Inertia tensor of the lumped mass about its centre, body axes (kg m^2).
    pub inertia: Matrix3<f64>,
    /// The beams.
    pub beams: Vec<LinkBeam>,
    /// Whether stiffness models take the body as rigid.
    pub rigid: bool,
}

impl Link {
    /// Whether the body has a mass (lumped or from a beam).
    #[must_use]
    pub fn has_mass(&self) -> bool {
        self.mass > 0.0 || !self.beams.is_empty()
    }

    /// Total mass of the body (kg): the lumped [`mass`](Self::mass) plus that of every beam
    /// ([`LinkBeam::mass`]).
    #[must_use]
    pub fn total_mass(&self) -> f64 {
        self.beams.iter().map(LinkBeam::mass).sum::<f64>() + self.mass
    }
}

/// A beam of a [`Link`], evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkBeam {
    /// Start of the beam axis in the body frame (m).
    pub from: Vector3<f64>,
    /// End of the beam axis in the body frame (m); never equal to `from`.
    pub to: Vector3<f64>,
    /// Unit direction of the section's `y` axis, normal to the beam (body frame).
    pub section_y: Vector3<f64>,
    /// Cross-section.
    pub section: Section,
    /// Material.
    pub material: MaterialProperties,
}

impl LinkBeam {
    /// Length of the beam (m).
    #[must_use]
    pub fn length(&self) -> f64 {
        (self.to - self.from).norm()
    }

    /// Mass of the beam as a uniform solid (kg): `m = rho A L`, density
    /// ([`MaterialProperties::density`], kg/m^3) times the section's area ([`Section::area`],
    /// m^2) times the [`length`](Self::length) (m). The one formula of a described beam's
    /// mass: the dynamics of the chain and the mass objective of a described design family
    /// both use it.
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.material.density * self.section.area() * self.length()
    }
}

/// The shape and dimensions of a beam cross-section (m), in the beam's frame: `x` along the
/// beam axis, `y` and `z` the principal axes of the section.
///
/// The one section type of the workspace: a [`ChainModel`](super::ChainModel) evaluates a
/// [`SectionDescription`] into it (checked, see [`Section::check`]); pkm-stiffness
/// re-exports it as `SectionShape` and adds the properties its beams need (second moments
/// of area, torsion constant: `CrossSection`), pkm-dynamics gives a beam's inertia from it.
///
/// With the `serde` feature it is written as the variant name with its fields
/// (`{ SolidCircle = { radius = 0.01 } }` in TOML); a description's sections are written as a
/// [`SectionDescription`] (`shape = "circle"`) instead, whose dimensions may be formulas.
///
/// # Example
/// ```
/// use pkm_kinematics::chain::Section;
/// let s = Section::Tube { outer_radius: 0.03, inner_radius: 0.02 }.check()?;
/// assert!((s.area() - std::f64::consts::PI * (0.03f64.powi(2) - 0.02f64.powi(2))).abs() < 1e-15);
/// assert!(Section::Tube { outer_radius: 0.02, inner_radius: 0.03 }.check().is_err());
/// # Ok::<(), pkm_kinematics::ParameterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub enum Section {
    /// Solid circle of radius `radius` (m): the thesis' `r_j` and `r_p` (sec. 2.3.5).
    SolidCircle {
        /// Radius (m).
        radius: f64,
    },
    /// Circular tube (m): `0 < inner_radius < outer_radius`.
    Tube {
        /// Outer radius (m).
        outer_radius: f64,
        /// Inner radius (m).
        inner_radius: f64,
    },
    /// Solid rectangle: side `width` along local `y`, side `height` along local `z` (m).
    Rectangle {
        /// Side along `y` (m), which resists bending in the `x-y` plane.
        width: f64,
        /// Side along `z` (m), which resists bending in the `x-z` plane.
        height: f64,
    },
}

impl Section {
    /// The section if it is physical: every dimension within
    /// [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M), a tube's inner radius below
    /// its outer one.
    ///
    /// # Errors
    /// A [`ParameterError`](crate::ParameterError) naming the dimension (`"radius"`,
    /// `"outer_radius"`, `"inner_radius"`, `"width"` or `"height"`) and its value.
    pub fn check(self) -> Result<Self, crate::ParameterError> {
        use crate::parameter::ensure_length;
        match self {
            Self::SolidCircle { radius } => {
                ensure_length("radius", radius)?;
            }
            Self::Tube {
                outer_radius,
                inner_radius,
            } => {
                ensure_length("outer_radius", outer_radius)?;
                ensure_length("inner_radius", inner_radius)?;
                if inner_radius >= outer_radius {
                    return Err(crate::ParameterError {
                        name: "inner_radius",
                        value: inner_radius,
                        reason: "must be smaller than the outer radius",
                    });
                }
            }
            Self::Rectangle { width, height } => {
                ensure_length("width", width)?;
                ensure_length("height", height)?;
            }
        }
        Ok(self)
    }

    /// Area `A` of the section (m^2): `pi r^2`, `pi (r_o^2 - r_i^2)`, `width height`.
    #[must_use]
    pub fn area(&self) -> f64 {
        match *self {
            Self::SolidCircle { radius } => std::f64::consts::PI * radius * radius,
            Self::Tube {
                outer_radius,
                inner_radius,
            } => std::f64::consts::PI * (outer_radius * outer_radius - inner_radius * inner_radius),
            Self::Rectangle { width, height } => width * height,
        }
    }
}

/// An isotropic material, evaluated and checked: moduli within
/// [`MODULUS_DOMAIN_PA`](crate::parameter::MODULUS_DOMAIN_PA), density within
/// [`DENSITY_DOMAIN_KG_PER_M3`](crate::parameter::DENSITY_DOMAIN_KG_PER_M3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialProperties {
    /// Young's modulus `E` (Pa).
    pub youngs_modulus: f64,
    /// Shear modulus `G` (Pa).
    pub shear_modulus: f64,
    /// Density (kg/m^3).
    pub density: f64,
}

impl MaterialProperties {
    /// Steel as in the thesis' sec. 2.5.5: `E = 210 GPa`, `7850 kg/m^3`, and `nu = 0.3` (not
    /// given by the thesis), so `G = E / 2.6 = 80.77 GPa`.
    pub const STEEL: Self = Self {
        youngs_modulus: 210e9,
        shear_modulus: 210e9 / 2.6,
        density: 7850.0,
    };

    /// A wrought aluminium alloy (6061-T6 class): `E = 69 GPa`, `nu = 0.33`, `2700 kg/m^3`.
    pub const ALUMINIUM: Self = Self {
        youngs_modulus: 69e9,
        shear_modulus: 69e9 / 2.66,
        density: 2700.0,
    };

    /// The named material `name` (`"steel"` or `"aluminium"`), if it exists.
    #[must_use]
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "steel" => Some(Self::STEEL),
            "aluminium" | "aluminum" => Some(Self::ALUMINIUM),
            _ => None,
        }
    }
}

/// The two long sides of a parallelogram joint: their spacing and the body of each (see the
/// [module documentation](self) for their frames).
#[derive(Clone, Debug, PartialEq)]
pub struct ParallelogramBars {
    /// Distance between the two long sides along the hinge axis (m).
    pub width: f64,
    /// The body of each long side, in its own frame.
    pub bar: Link,
}
