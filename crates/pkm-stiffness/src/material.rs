//! Isotropic linear-elastic materials.

use crate::error::{Result, StiffnessError};
use pkm_kinematics::ParameterError;
use pkm_kinematics::chain::MaterialProperties;
use pkm_kinematics::{ensure_density, ensure_modulus};

/// An isotropic linear-elastic material: Young modulus `E`, shear modulus `G` and density.
///
/// Sec. 2.3.5 with erratum 9: `G = E / (2 (1 + nu))` (the thesis prints `E / (2 - 2 nu)`).
/// The thesis gives `E = 210 GPa` and `d = 7850 kg/m^3` for steel (sec. 2.5.5) but not the
/// Poisson ratio; [`Material::steel`] takes `nu = 0.3`.
///
/// # Example
/// ```
/// use pkm_stiffness::Material;
/// let steel = Material::steel();
/// assert_eq!(steel.youngs_modulus(), 210e9);
/// assert!((steel.shear_modulus() - 210e9 / 2.6).abs() < 1.0);
/// let custom = Material::new(200e9, 0.29, 7900.0)?;
/// assert!(custom.shear_modulus() < custom.youngs_modulus());
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "MaterialSpec", into = "MaterialSpec")
)]
pub struct Material {
    youngs_modulus: f64,
    shear_modulus: f64,
    density: f64,
}

/// The plain fields of a [`Material`], as they are (de)serialized; validated on conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct MaterialSpec {
    /// Young modulus `E` (Pa).
    pub youngs_modulus: f64,
    /// Shear modulus `G` (Pa).
    pub shear_modulus: f64,
    /// Density (kg/m^3).
    pub density: f64,
}

impl TryFrom<MaterialSpec> for Material {
    type Error = StiffnessError;
    fn try_from(spec: MaterialSpec) -> Result<Self> {
        Self::with_shear_modulus(spec.youngs_modulus, spec.shear_modulus, spec.density)
    }
}

impl From<Material> for MaterialSpec {
    fn from(m: Material) -> Self {
        Self {
            youngs_modulus: m.youngs_modulus,
            shear_modulus: m.shear_modulus,
            density: m.density,
        }
    }
}

impl Material {
    /// A material from its Young modulus `E` (Pa), Poisson ratio `nu` and density (kg/m^3),
    /// with `G = E / (2 (1 + nu))` (erratum 9).
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] if `E` or the density is not finite and positive,
    /// or if `nu` is outside `(-1, 0.5)`, the range of a stable isotropic material.
    pub fn new(youngs_modulus: f64, poisson_ratio: f64, density: f64) -> Result<Self> {
        let e = ensure_modulus("E", youngs_modulus)?;
        if !(poisson_ratio > -1.0 && poisson_ratio < 0.5) {
            return Err(StiffnessError::Parameter(ParameterError {
                name: "nu",
                value: poisson_ratio,
                reason: "must lie in (-1, 0.5)",
            }));
        }
        Self::with_shear_modulus(e, e / (2.0 * (1.0 + poisson_ratio)), density)
    }

    /// A material from its Young modulus `E` (Pa), shear modulus `G` (Pa) and density (kg/m^3).
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] if a value is not finite and positive.
    pub fn with_shear_modulus(
        youngs_modulus: f64,
        shear_modulus: f64,
        density: f64,
    ) -> Result<Self> {
        Ok(Self {
            youngs_modulus: ensure_modulus("E", youngs_modulus)?,
            shear_modulus: ensure_modulus("G", shear_modulus)?,
            density: ensure_density("density", density)?,
        })
    }

    /// Steel as in sec. 2.5.5: `E = 210 GPa`, `d = 7850 kg/m^3`, and `nu = 0.3` (not given
    /// by the thesis), so `G = 80.77 GPa`.
    #[must_use]
    pub fn steel() -> Self {
        Self::from_constant(MaterialProperties::STEEL)
    }

    /// A wrought aluminium alloy (6061-T6 class): `E = 69 GPa`, `nu = 0.33`, `2700 kg/m^3`.
    #[must_use]
    pub fn aluminium() -> Self {
        Self::from_constant(MaterialProperties::ALUMINIUM)
    }

    /// Young modulus `E` (Pa).
    #[must_use]
    pub fn youngs_modulus(&self) -> f64 {
        self.youngs_modulus
    }

    /// Shear modulus `G` (Pa).
    #[must_use]
    pub fn shear_modulus(&self) -> f64 {
        self.shear_modulus
    }

    /// Density (kg/m^3).
    #[must_use]
    pub fn density(&self) -> f64 {
        self.density
    }
}

impl Material {
    /// The same numbers as a description's material, unchecked: for the constants
    /// [`MaterialProperties::STEEL`] and [`MaterialProperties::ALUMINIUM`], so that descriptions
    /// and this crate share one definition of steel and aluminium.
    const fn from_constant(p: MaterialProperties) -> Self {
        Self {
            youngs_modulus: p.youngs_modulus,
            shear_modulus: p.shear_modulus,
            density: p.density,
        }
    }
}

/// A material of a mechanism description (`pkm_kinematics::chain`), checked again here since
/// its fields are public.
impl TryFrom<MaterialProperties> for Material {
    type Error = StiffnessError;

    fn try_from(p: MaterialProperties) -> Result<Self> {
        Self::with_shear_modulus(p.youngs_modulus, p.shear_modulus, p.density)
    }
}
