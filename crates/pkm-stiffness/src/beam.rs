//! Euler-Bernoulli beams: the cantilever compliance (2.35) and the 12x12 frame element.

use nalgebra::{Matrix6, SMatrix};

use crate::error::Result;
use crate::material::Material;
use crate::section::CrossSection;

/// A straight, prismatic Euler-Bernoulli beam (no shear deformation).
///
/// Local frame: `x` along the beam from its root to its tip, `y` and `z` the principal axes of
/// its [`CrossSection`]. 6-vectors are ordered `(translation; rotation)` for displacements and
/// `(force; moment)` for wrenches, both expressed in the local frame at the tip.
///
/// # Example
/// ```
/// use pkm_stiffness::{Beam, CrossSection, Material};
/// let beam = Beam::new(0.620, CrossSection::solid_circle(0.026)?, Material::steel())?;
/// let c = beam.compliance(); // eq. (2.35)
/// let k = beam.stiffness();
/// assert!(((c * k) - nalgebra::Matrix6::identity()).norm() < 1e-9);
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
///
/// With `serde`, a beam deserializes through [`Beam::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "BeamFields")
)]
pub struct Beam {
    length: f64,
    section: CrossSection,
    material: Material,
}

pkm_kinematics::deserialize_through!(
    Beam,
    BeamFields {
        length: f64,
        section: CrossSection,
        material: Material,
    },
    crate::StiffnessError,
    |f| Beam::new(f.length, f.section, f.material)
);

impl Beam {
    /// A beam of length `length` (m).
    ///
    /// # Errors
    /// [`crate::StiffnessError::Parameter`] if the length is outside
    /// [`LENGTH_DOMAIN_M`](pkm_kinematics::parameter::LENGTH_DOMAIN_M) (section and
    /// material are valid by construction).
    pub fn new(length: f64, section: CrossSection, material: Material) -> Result<Self> {
        Ok(Self {
            length: pkm_kinematics::ensure_length("L", length)?,
            section,
            material,
        })
    }

    /// Length `L` (m).
    #[must_use]
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Cross-section.
    #[must_use]
    pub fn section(&self) -> &CrossSection {
        &self.section
    }

    /// Material.
    #[must_use]
    pub fn material(&self) -> &Material {
        &self.material
    }

    /// Mass `rho A L` (kg).
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.material.density() * self.section.area() * self.length
    }

    /// Rigidities `(E A, G J, E I_y, E I_z)` (N, N m^2, N m^2, N m^2).
    fn rigidities(&self) -> [f64; 4] {
        let e = self.material.youngs_modulus();
        [
            e * self.section.area(),
            self.material.shear_modulus() * self.section.torsion_constant(),
            e * self.section.i_y(),
            e * self.section.i_z(),
        ]
    }

    /// Eq. (2.35): compliance of the cantilever, clamped at its root, at its tip: the tip
    /// displacement `(m, rad)` caused by a unit tip wrench `(N, N m)`, in the local frame.
    ///
    /// With erratum 9, `I_x` is the torsion constant `J` of the section.
    #[must_use]
    pub fn compliance(&self) -> Matrix6<f64> {
        let l = self.length;
        let [ea, gj, eiy, eiz] = self.rigidities();
        let mut c = Matrix6::zeros();
        c[(0, 0)] = l / ea;
        c[(1, 1)] = l.powi(3) / (3.0 * eiz);
        c[(1, 5)] = l * l / (2.0 * eiz);
        c[(5, 1)] = c[(1, 5)];
        c[(5, 5)] = l / eiz;
        c[(2, 2)] = l.powi(3) / (3.0 * eiy);
        c[(2, 4)] = -l * l / (2.0 * eiy);
        c[(4, 2)] = c[(2, 4)];
        c[(4, 4)] = l / eiy;
        c[(3, 3)] = l / gj;
        c
    }

    /// Inverse of [`Beam::compliance`], in closed form: the tip stiffness of the cantilever
    /// (N/m, N, N m/rad), in the local frame.
    #[must_use]
    pub fn stiffness(&self) -> Matrix6<f64> {
        let l = self.length;
        let [ea, gj, eiy, eiz] = self.rigidities();
        let mut k = Matrix6::zeros();
        k[(0, 0)] = ea / l;
        k[(1, 1)] = 12.0 * eiz / l.powi(3);
        k[(1, 5)] = -6.0 * eiz / (l * l);
        k[(5, 1)] = k[(1, 5)];
        k[(5, 5)] = 4.0 * eiz / l;
        k[(2, 2)] = 12.0 * eiy / l.powi(3);
        k[(2, 4)] = 6.0 * eiy / (l * l);
        k[(4, 2)] = k[(2, 4)];
        k[(4, 4)] = 4.0 * eiy / l;
        k[(3, 3)] = gj / l;
        k
    }

    /// The 12x12 stiffness matrix of the 3-D Euler-Bernoulli frame element (Przemieniecki,
    /// *Theory of matrix structural analysis*, 1968, eq. 5.116), in the local frame.
    ///
    /// Degrees of freedom: `(u, v, w, theta_x, theta_y, theta_z)` of the root node, then of
    /// the tip node. This is written from the textbook, not derived from (2.35), so that the
    /// matrix structural analysis is an independent check of the virtual joint method.
    #[must_use]
    pub fn element_stiffness(&self) -> SMatrix<f64, 12, 12> {
        let l = self.length;
        let [ea, gj, eiy, eiz] = self.rigidities();
        let mut k = SMatrix::<f64, 12, 12>::zeros();
        let mut set = |i: usize, j: usize, v: f64| {
            k[(i, j)] = v;
            k[(j, i)] = v;
        };
        // axial and torsion
        for (dof, s) in [(0, ea / l), (3, gj / l)] {
            set(dof, dof, s);
            set(dof + 6, dof + 6, s);
            set(dof, dof + 6, -s);
        }
        // bending in x-y (v, theta_z), rigidity E I_z
        let (a, b, c, d) = (
            12.0 * eiz / l.powi(3),
            6.0 * eiz / (l * l),
            4.0 * eiz / l,
            2.0 * eiz / l,
        );
        set(1, 1, a);
        set(7, 7, a);
        set(1, 7, -a);
        set(1, 5, b);
        set(1, 11, b);
        set(5, 7, -b);
        set(7, 11, -b);
        set(5, 5, c);
        set(11, 11, c);
        set(5, 11, d);
        // bending in x-z (w, theta_y), rigidity E I_y
        let (a, b, c, d) = (
            12.0 * eiy / l.powi(3),
            6.0 * eiy / (l * l),
            4.0 * eiy / l,
            2.0 * eiy / l,
        );
        set(2, 2, a);
        set(8, 8, a);
        set(2, 8, -a);
        set(2, 4, -b);
        set(2, 10, -b);
        set(4, 8, b);
        set(8, 10, b);
        set(4, 4, c);
        set(10, 10, c);
        set(4, 10, d);
        k
    }
}
