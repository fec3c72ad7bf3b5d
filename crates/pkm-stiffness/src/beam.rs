//! Euler-Bernoulli beams: the cantilever compliance (2.35) and the 12x12 frame element.

use nalgebra::{Matrix6, SMatrix};

use crate::error::Result;
use crate::material::Material;
use crate::section::CrossSection;
use crate::six_vector::{ANGULAR, LINEAR};

/// Local degrees of freedom of a node, in the order of [`crate::six_vector`]: rotations
/// `theta_x, theta_y, theta_z` (rad), then displacements `u, v, w` (m).
const TX: usize = ANGULAR;
const TY: usize = ANGULAR + 1;
const TZ: usize = ANGULAR + 2;
const U: usize = LINEAR;
const V: usize = LINEAR + 1;
const W: usize = LINEAR + 2;

/// A straight, prismatic Euler-Bernoulli beam (no shear deformation).
///
/// Local frame: `x` along the beam from its root to its tip, `y` and `z` the principal axes of
/// its [`CrossSection`]. 6-vectors are ordered angular first ([`crate::six_vector`]):
/// `(rotation; translation)` for displacements and `(moment; force)` for wrenches, both
/// expressed in the local frame at the tip.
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
    /// displacement `(rad; m)` caused by a unit tip wrench `(N m; N)`, in the local frame,
    /// rows and columns `(theta_x, theta_y, theta_z, u, v, w)`.
    ///
    /// With erratum 9, `I_x` is the torsion constant `J` of the section.
    #[must_use]
    pub fn compliance(&self) -> Matrix6<f64> {
        let l = self.length;
        let [ea, gj, eiy, eiz] = self.rigidities();
        let mut c = Matrix6::zeros();
        c[(U, U)] = l / ea;
        c[(V, V)] = l.powi(3) / (3.0 * eiz);
        c[(V, TZ)] = l * l / (2.0 * eiz);
        c[(TZ, V)] = c[(V, TZ)];
        c[(TZ, TZ)] = l / eiz;
        c[(W, W)] = l.powi(3) / (3.0 * eiy);
        c[(W, TY)] = -l * l / (2.0 * eiy);
        c[(TY, W)] = c[(W, TY)];
        c[(TY, TY)] = l / eiy;
        c[(TX, TX)] = l / gj;
        c
    }

    /// Inverse of [`Beam::compliance`], in closed form: the tip stiffness of the cantilever
    /// (N m/rad, N, N/m), in the local frame, ordered as [`Beam::compliance`].
    #[must_use]
    pub fn stiffness(&self) -> Matrix6<f64> {
        let l = self.length;
        let [ea, gj, eiy, eiz] = self.rigidities();
        let mut k = Matrix6::zeros();
        k[(U, U)] = ea / l;
        k[(V, V)] = 12.0 * eiz / l.powi(3);
        k[(V, TZ)] = -6.0 * eiz / (l * l);
        k[(TZ, V)] = k[(V, TZ)];
        k[(TZ, TZ)] = 4.0 * eiz / l;
        k[(W, W)] = 12.0 * eiy / l.powi(3);
        k[(W, TY)] = 6.0 * eiy / (l * l);
        k[(TY, W)] = k[(W, TY)];
        k[(TY, TY)] = 4.0 * eiy / l;
        k[(TX, TX)] = gj / l;
        k
    }

    /// The 12x12 stiffness matrix of the 3-D Euler-Bernoulli frame element (Przemieniecki,
    /// *Theory of matrix structural analysis*, 1968, eq. 5.116), in the local frame.
    ///
    /// Degrees of freedom: `(theta_x, theta_y, theta_z, u, v, w)` of the root node (rows and
    /// columns 0-5, angular first as in [`crate::six_vector`]), then of the tip node (6-11). This is written from the textbook, not derived from (2.35), so that the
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
        // the tip node's dofs follow the root's
        const TIP: usize = 6;
        // axial and torsion
        for (dof, s) in [(U, ea / l), (TX, gj / l)] {
            set(dof, dof, s);
            set(dof + TIP, dof + TIP, s);
            set(dof, dof + TIP, -s);
        }
        // bending in x-y (v, theta_z), rigidity E I_z
        let (a, b, c, d) = (
            12.0 * eiz / l.powi(3),
            6.0 * eiz / (l * l),
            4.0 * eiz / l,
            2.0 * eiz / l,
        );
        set(V, V, a);
        set(V + TIP, V + TIP, a);
        set(V, V + TIP, -a);
        set(V, TZ, b);
        set(V, TZ + TIP, b);
        set(TZ, V + TIP, -b);
        set(V + TIP, TZ + TIP, -b);
        set(TZ, TZ, c);
        set(TZ + TIP, TZ + TIP, c);
        set(TZ, TZ + TIP, d);
        // bending in x-z (w, theta_y), rigidity E I_y
        let (a, b, c, d) = (
            12.0 * eiy / l.powi(3),
            6.0 * eiy / (l * l),
            4.0 * eiy / l,
            2.0 * eiy / l,
        );
        set(W, W, a);
        set(W + TIP, W + TIP, a);
        set(W, W + TIP, -a);
        set(W, TY, -b);
        set(W, TY + TIP, -b);
        set(TY, W + TIP, b);
        set(W + TIP, TY + TIP, b);
        set(TY, TY, c);
        set(TY + TIP, TY + TIP, c);
        set(TY, TY + TIP, d);
        k
    }
}
