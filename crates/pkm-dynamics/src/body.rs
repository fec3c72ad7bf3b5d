//! Rigid bodies: mass, centre of mass and inertia tensor in the body frame.

use nalgebra::{Isometry3, Matrix3, SymmetricEigen, Vector3};
use pkm_kinematics::ParameterError;

use crate::error::{
    DynamicsError, Result, ensure_finite, ensure_finite_result, ensure_non_negative,
    ensure_positive,
};

/// Relative tolerance of the symmetry, positivity and triangle-inequality checks, as a fraction
/// of the largest principal moment (CAD exports round their last digits).
const INERTIA_TOLERANCE: f64 = 1e-9;

/// Mass properties of one rigid body, expressed in the body frame.
///
/// * `mass` (kg), `>= 0`;
/// * `centre_of_mass`: position of the centre of mass in the body frame (m);
/// * `inertia`: inertia tensor about the centre of mass, axes of the body frame (kg m^2):
///   symmetric, positive semi-definite, principal moments satisfying the triangle inequality.
///
/// A value of this type is known valid: [`RigidBody::new`] checks it once, also when it is
/// deserialized (a negative mass or a non-physical inertia in a file is an error).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RigidBodyFields")
)]
pub struct RigidBody {
    mass: f64,
    centre_of_mass: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// The serialized fields of a [`RigidBody`], checked by [`RigidBody::new`].
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RigidBodyFields {
    mass: f64,
    centre_of_mass: Vector3<f64>,
    inertia: Matrix3<f64>,
}

#[cfg(feature = "serde")]
impl TryFrom<RigidBodyFields> for RigidBody {
    type Error = crate::DynamicsError;
    fn try_from(f: RigidBodyFields) -> Result<Self> {
        Self::new(f.mass, f.centre_of_mass, f.inertia)
    }
}

impl RigidBody {
    /// A rigid body of mass `mass` (kg), centre of mass `centre_of_mass` (m, body frame) and
    /// inertia tensor `inertia` about the centre of mass (kg m^2, body axes).
    ///
    /// # Errors
    /// [`DynamicsError::Parameter`] for a mass outside
    /// [`MASS_DOMAIN_KG`](pkm_kinematics::parameter::MASS_DOMAIN_KG) or a principal moment
    /// above [`INERTIA_DOMAIN_KG_M2`](pkm_kinematics::parameter::INERTIA_DOMAIN_KG_M2),
    /// [`DynamicsError::NonFinite`] for a non-finite centre of mass or inertia entry,
    /// [`DynamicsError::InertiaNotSymmetric`], [`DynamicsError::InertiaNotPositive`] and
    /// [`DynamicsError::TriangleInequality`] for a non-physical inertia tensor,
    /// [`DynamicsError::Overflow`] when its principal moments overflow (entries near
    /// `f64::MAX`).
    pub fn new(mass: f64, centre_of_mass: Vector3<f64>, inertia: Matrix3<f64>) -> Result<Self> {
        pkm_kinematics::ensure_mass("mass", mass)?;
        ensure_finite("centre of mass", centre_of_mass.as_slice())?;
        ensure_finite("inertia", inertia.as_slice())?;
        let scale = inertia.abs().max();
        for row in 0..3 {
            for col in row + 1..3 {
                let (upper, lower) = (inertia[(row, col)], inertia[(col, row)]);
                if (upper - lower).abs() > INERTIA_TOLERANCE * scale {
                    return Err(DynamicsError::InertiaNotSymmetric {
                        row,
                        col,
                        upper,
                        lower,
                    });
                }
            }
        }
        // halved before the sum, which overflows for entries near f64::MAX
        let symmetric = inertia * 0.5 + inertia.transpose() * 0.5;
        let moments = principal_moments(&symmetric);
        ensure_finite_result("principal moments of inertia", &moments)?;
        let tol = INERTIA_TOLERANCE * moments[2].abs().max(scale);
        if moments[0] < -tol {
            return Err(DynamicsError::InertiaNotPositive { moment: moments[0] });
        }
        if moments[0] + moments[1] < moments[2] - tol {
            return Err(DynamicsError::TriangleInequality { moments });
        }
        pkm_kinematics::ensure_inertia("inertia", moments[2].max(0.0))?;
        Ok(Self {
            mass,
            centre_of_mass,
            inertia: symmetric,
        })
    }

    /// A point mass `mass` (kg) at `position` (m, body frame): zero inertia about it.
    ///
    /// # Errors
    /// As [`RigidBody::new`].
    pub fn point_mass(mass: f64, position: Vector3<f64>) -> Result<Self> {
        Self::new(mass, position, Matrix3::zeros())
    }

    /// A homogeneous solid cylinder of mass `mass` (kg), radius `radius` and length `length`
    /// (m), centred at `centre` (body frame) with its axis along the body axis `axis`
    /// (0 = x, 1 = y, 2 = z): `I_axis = m r^2 / 2`, `I_transverse = m (3 r^2 + L^2) / 12`.
    /// With `radius = 0` it is a slender rod.
    ///
    /// # Errors
    /// [`DynamicsError::Parameter`] for a negative or non-finite mass or size, or an
    /// axis index above 2.
    pub fn cylinder(
        mass: f64,
        radius: f64,
        length: f64,
        centre: Vector3<f64>,
        axis: usize,
    ) -> Result<Self> {
        ensure_non_negative("mass", mass)?;
        ensure_non_negative("radius", radius)?;
        ensure_non_negative("length", length)?;
        if axis > 2 {
            return Err(DynamicsError::Parameter(ParameterError {
                name: "axis",
                value: axis as f64,
                reason: "must be 0 (x), 1 (y) or 2 (z)",
            }));
        }
        let transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
        let mut diagonal = Vector3::repeat(transverse);
        diagonal[axis] = 0.5 * mass * radius * radius;
        Self::new(mass, centre, Matrix3::from_diagonal(&diagonal))
    }

    /// A homogeneous solid cylinder from its density `density` (kg/m^3) instead of its
    /// mass: `m = pi r^2 L d` (eq. 2.46). Same axis conventions as [`RigidBody::cylinder`].
    ///
    /// # Errors
    /// [`DynamicsError::Parameter`] for a non-positive density, and those of
    /// [`RigidBody::cylinder`].
    pub fn cylinder_from_density(
        density: f64,
        radius: f64,
        length: f64,
        centre: Vector3<f64>,
        axis: usize,
    ) -> Result<Self> {
        ensure_positive("density", density)?;
        ensure_non_negative("radius", radius)?;
        ensure_non_negative("length", length)?;
        let mass = std::f64::consts::PI * radius * radius * length * density;
        Self::cylinder(mass, radius, length, centre, axis)
    }

    /// The rigid assembly of `parts`, each placed in the new body frame by an isometry (part
    /// frame to new frame): total mass, centre of mass, and inertia about it by the
    /// parallel-axis theorem `sum R_k I_k R_k^T + m_k (|d_k|^2 1 - d_k d_k^T)`.
    ///
    /// An assembly of zero mass has its centre of mass at the origin.
    ///
    /// # Errors
    /// Those of [`RigidBody::new`] on the assembled tensor (only a non-finite placement can
    /// produce one from valid parts).
    pub fn assembled(parts: &[(RigidBody, Isometry3<f64>)]) -> Result<Self> {
        let mass: f64 = parts.iter().map(|(b, _)| b.mass).sum();
        let centre_of_mass = if mass > 0.0 {
            parts
                .iter()
                .map(|(b, place)| {
                    (place * nalgebra::Point3::from(b.centre_of_mass)).coords * b.mass
                })
                .sum::<Vector3<f64>>()
                / mass
        } else {
            Vector3::zeros()
        };
        let inertia = parts
            .iter()
            .map(|(b, place)| {
                let r = place.rotation.to_rotation_matrix();
                let d = (place * nalgebra::Point3::from(b.centre_of_mass)).coords - centre_of_mass;
                r.matrix() * b.inertia * r.matrix().transpose()
                    + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * b.mass
            })
            .sum::<Matrix3<f64>>();
        Self::new(mass, centre_of_mass, inertia)
    }

    /// Mass (kg).
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Centre of mass in the body frame (m).
    #[must_use]
    pub fn centre_of_mass(&self) -> Vector3<f64> {
        self.centre_of_mass
    }

    /// Inertia tensor about the centre of mass, body axes (kg m^2).
    #[must_use]
    pub fn inertia(&self) -> Matrix3<f64> {
        self.inertia
    }

    /// Principal moments of inertia about the centre of mass, ascending (kg m^2).
    #[must_use]
    pub fn principal_moments(&self) -> [f64; 3] {
        principal_moments(&self.inertia)
    }
}

/// Eigenvalues of a symmetric 3x3 matrix, ascending.
fn principal_moments(inertia: &Matrix3<f64>) -> [f64; 3] {
    let eigen = SymmetricEigen::new(*inertia);
    let mut moments = [
        eigen.eigenvalues[0],
        eigen.eigenvalues[1],
        eigen.eigenvalues[2],
    ];
    moments.sort_by(f64::total_cmp);
    moments
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_non_physical_parameters() {
        let c = Vector3::zeros();
        assert!(matches!(
            RigidBody::new(-1.0, c, Matrix3::identity()),
            Err(DynamicsError::Parameter(ParameterError {
                name: "mass",
                ..
            }))
        ));
        let mut asym = Matrix3::identity();
        asym[(0, 1)] = 0.1;
        assert!(matches!(
            RigidBody::new(1.0, c, asym),
            Err(DynamicsError::InertiaNotSymmetric { row: 0, col: 1, .. })
        ));
        let negative = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -0.5));
        assert!(matches!(
            RigidBody::new(1.0, c, negative),
            Err(DynamicsError::InertiaNotPositive { .. })
        ));
        // PSD but impossible: 1 + 1 < 3
        let triangle = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0));
        assert!(matches!(
            RigidBody::new(1.0, c, triangle),
            Err(DynamicsError::TriangleInequality { .. })
        ));
        assert!(matches!(
            RigidBody::new(1.0, Vector3::new(f64::NAN, 0.0, 0.0), Matrix3::identity()),
            Err(DynamicsError::NonFinite { index: 0, .. })
        ));
    }

    #[test]
    fn thin_plate_is_the_triangle_equality_limit() {
        // a thin square plate of side a in the xy-plane: I_z = I_x + I_y exactly
        let (m, a) = (2.0, 0.3);
        let ix = m * a * a / 12.0;
        let plate = Matrix3::from_diagonal(&Vector3::new(ix, ix, 2.0 * ix));
        assert!(RigidBody::new(m, Vector3::zeros(), plate).is_ok());
    }

    #[test]
    fn cylinder_moments() {
        let body =
            RigidBody::cylinder_from_density(7850.0, 0.026, 0.620, Vector3::zeros(), 0).unwrap();
        let m = std::f64::consts::PI * 0.026f64.powi(2) * 0.620 * 7850.0;
        assert!((body.mass() - m).abs() < 1e-12 * m);
        let i = body.inertia();
        assert!((i[(0, 0)] - 0.5 * m * 0.026f64.powi(2)).abs() < 1e-15);
        assert!((i[(1, 1)] - m * (3.0 * 0.026f64.powi(2) + 0.62f64.powi(2)) / 12.0).abs() < 1e-12);
        assert!(RigidBody::cylinder(1.0, 0.1, 1.0, Vector3::zeros(), 3).is_err());
    }
}
