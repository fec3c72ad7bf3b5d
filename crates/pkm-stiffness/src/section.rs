//! Cross-sections of beams: area, second moments of area, torsion constant.

use crate::error::{Result, StiffnessError};

/// The shape and dimensions of a beam cross-section, in the beam's local frame: `x` along the
/// beam axis, `y` and `z` the principal axes of the section. It is the section of the
/// mechanism descriptions, [`pkm_kinematics::chain::Section`], under the name this crate has
/// always used: one type, so a described beam's section needs no conversion.
pub use pkm_kinematics::chain::Section as SectionShape;

/// A validated cross-section with its properties.
///
/// * `A` area (m^2); `I_y = int z^2 dA`, `I_z = int y^2 dA` second moments of area (m^4);
/// * `J` the torsion constant (m^4) used as `G J` in the torsional stiffness, the thesis'
///   `I_x` (erratum 9: the polar moment `I_y + I_z` for a circle, exact for solid circles
///   and tubes). For a rectangle of sides `a >= b`, Saint-Venant's constant is approximated by
///   `J = a b^3 (1/3 - 0.21 (b/a) (1 - b^4 / (12 a^4)))` (Roark, Table 10.7, error < 0.5 %),
///   since the polar moment overestimates it badly for flat sections.
///
/// # Example
/// ```
/// use pkm_stiffness::CrossSection;
/// let s = CrossSection::solid_circle(0.026)?; // r_j of design I, Table 2.4
/// let pi = std::f64::consts::PI;
/// assert!((s.area() - pi * 0.026f64.powi(2)).abs() < 1e-15);
/// assert!((s.i_y() - pi * 0.026f64.powi(4) / 4.0).abs() < 1e-18);
/// assert!((s.torsion_constant() - 2.0 * s.i_y()).abs() < 1e-18);
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "SectionShape", into = "SectionShape")
)]
pub struct CrossSection {
    shape: SectionShape,
    area: f64,
    i_y: f64,
    i_z: f64,
    torsion_constant: f64,
}

impl TryFrom<SectionShape> for CrossSection {
    type Error = StiffnessError;
    fn try_from(shape: SectionShape) -> Result<Self> {
        Self::new(shape)
    }
}

impl From<CrossSection> for SectionShape {
    fn from(s: CrossSection) -> Self {
        s.shape
    }
}

impl CrossSection {
    /// A cross-section of the given shape.
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] if a dimension is not finite and positive, or if
    /// a tube's inner radius is not smaller than its outer radius.
    pub fn new(shape: SectionShape) -> Result<Self> {
        let shape = shape.check()?;
        let area = shape.area();
        let (i_y, i_z, torsion_constant) = match shape {
            SectionShape::SolidCircle { radius: r } => {
                let i = std::f64::consts::PI * r.powi(4) / 4.0;
                (i, i, 2.0 * i)
            }
            SectionShape::Tube {
                outer_radius: ro,
                inner_radius: ri,
            } => {
                let i = std::f64::consts::PI * (ro.powi(4) - ri.powi(4)) / 4.0;
                (i, i, 2.0 * i)
            }
            SectionShape::Rectangle {
                width: w,
                height: h,
            } => {
                let (a, b) = if w >= h { (w, h) } else { (h, w) };
                let ratio = b / a;
                let j = a * b.powi(3) * (1.0 / 3.0 - 0.21 * ratio * (1.0 - ratio.powi(4) / 12.0));
                (w * h.powi(3) / 12.0, h * w.powi(3) / 12.0, j)
            }
        };
        Ok(Self {
            shape,
            area,
            i_y,
            i_z,
            torsion_constant,
        })
    }

    /// A solid circular section of radius `radius` (m), the section of the thesis.
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] if the radius is not finite and positive.
    pub fn solid_circle(radius: f64) -> Result<Self> {
        Self::new(SectionShape::SolidCircle { radius })
    }

    /// The shape this section was built from.
    #[must_use]
    pub fn shape(&self) -> SectionShape {
        self.shape
    }

    /// Area `A` (m^2).
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Second moment of area about the local `y` axis, `I_y = int z^2 dA` (m^4): bending in the
    /// `x-z` plane.
    #[must_use]
    pub fn i_y(&self) -> f64 {
        self.i_y
    }

    /// Second moment of area about the local `z` axis, `I_z = int y^2 dA` (m^4): bending in the
    /// `x-y` plane.
    #[must_use]
    pub fn i_z(&self) -> f64 {
        self.i_z
    }

    /// Torsion constant `J` (m^4), the thesis' `I_x` (erratum 9).
    #[must_use]
    pub fn torsion_constant(&self) -> f64 {
        self.torsion_constant
    }
}
