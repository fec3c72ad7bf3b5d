//! Matrix structural analysis (MSA): Euler-Bernoulli 3-D frames assembled and condensed.
//!
//! The second, independent method for the stiffness of a mechanism made of beams
//! (sec. 2.2.6): each beam is one 12x12 frame element ([`Beam::element_stiffness`]), joints
//! are released degrees of freedom between coincident nodes, actuators are springs on the
//! released coordinate, and the global stiffness is condensed (static condensation, the Schur
//! complement) onto the node of the platform. Sizes are dynamic: this is the reference, not a
//! hot path.
//!
//! # Meshing
//! [`FrameStructure::meshed_beam`] splits a straight beam into `n` elements (`6 (n - 1)` more
//! unknowns); [`crate::Prr3Stiffness::msa_structure_meshed`] meshes every beam of the 3-PRR.
//! Euler-Bernoulli elements are exact for nodal loads, so the condensed stiffness does not
//! change (`tests/msa.rs`: 1, 4, 64 elements to 1e-9); a mesh gives the unknowns that a
//! compliant frame, intermediate supports or distributed masses need. The round-off of the
//! condensation grows with the mesh (a short element's bending stiffness `12 E I / l^3`
//! grows as `n^3`, the condensed result does not): on the whole 3-PRR, 3e-13 at 4 elements
//! per beam, 1e-11 at 16, 3.4e-9 at 64 (observed).
//!
//! # Two solvers for the condensation
//! `K_C = K_cc - K_fc^T X` with `K_ff X = K_fc`, `c` the 6 unknowns of the condensation node
//! and `f` the `n - 6` others:
//!
//! * [`Solver::Dense`]: the global `K` assembled as a dense nalgebra matrix, `K_ff` copied and
//!   factored by a dense Cholesky: `O(n^2)` memory (800 MB at 10 000 unknowns) and `O(n^3)`
//!   time;
//! * [`Solver::Sparse`]: the entries assembled as triplets into faer's `SparseColMat` (only
//!   the lower triangle of `K_ff` is kept), a sparse Cholesky `L L^T` with faer's
//!   fill-reducing ordering, six sparse solves for `X`: for chains of beams, the factor has
//!   `O(n)` entries and time and memory grow about linearly (measured: x 3.0 from 1 005 to
//!   3 021 unknowns, x 3.4 from 3 021 to 10 005).
//!
//! [`FrameStructure::condensed_stiffness`] takes the dense path below [`SPARSE_FROM_DOF`]
//! (150) unknowns and the sparse one from there: the measured crossover is at about 140
//! unknowns (dense 1.6 times faster at 33 unknowns, even at 141, sparse 2 times faster at 177,
//! 12 at 321, 56 at 1 005, over 1 000 at 3 021; `docs/performance/stiffness.md`). The
//! thesis' structures (the 3-PRR's 33 unknowns, the Orthoglide's 117) stay on the dense path.
//! [`FrameStructure::condensed_stiffness_with`] chooses explicitly; both give the same matrix
//! to round-off (`tests/msa.rs`, 1e-9 relative).
//!
//! # Degrees of freedom
//! Each node's 6 displacements `(rotation; translation)` (rad; m, angular first as in
//! [`crate::six_vector`]) in base axes are linear combinations
//! of the structure's unknowns: a free node has 6 unknowns of its own, a ground node none, and
//! a joint node shares its parent's displacements plus one unknown along (prismatic) or about
//! (revolute) the joint axis.

use nalgebra::{DMatrix, Matrix3, Matrix6, SMatrix, Unit, Vector3};
use pkm_kinematics::ParameterError;

use crate::beam::Beam;
use crate::error::{Result, StiffnessError, ensure_finite};
use crate::material::Material;
use crate::section::CrossSection;
use crate::six_vector::{ANGULAR, LINEAR};
use crate::vjm::{JointAxis, JointKind, smallest_relative_eigenvalue};

mod sparse;

/// The `what` of the error for a structure that is still a mechanism with the condensation
/// node clamped.
const CLAMPED: &str = "MSA stiffness with the condensation node clamped";

/// Number of unknowns from which [`FrameStructure::condensed_stiffness`] takes the sparse path
/// (measured crossover, see the [module documentation](self)).
pub const SPARSE_FROM_DOF: usize = 150;

/// How [`FrameStructure::condensed_stiffness_with`] solves the condensation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Solver {
    /// Dense nalgebra matrices: `O(n^2)` memory, `O(n^3)` time; fastest for small structures.
    Dense,
    /// Sparse triplet assembly and sparse Cholesky (faer): memory and time close to linear
    /// in the number of unknowns for chains of beams.
    Sparse,
}

/// Index of a node of a [`FrameStructure`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct NodeId(usize);

/// A displacement component as a sparse combination `sum c_k u_k` of structure unknowns.
type Combination = Vec<(usize, f64)>;

#[derive(Clone, Debug, PartialEq)]
struct Node {
    position: Vector3<f64>,
    dofs: [Combination; 6],
    /// Whether the node owns 6 independent unknowns (it can be a condensation node).
    free: bool,
}

#[derive(Clone, Debug, PartialEq)]
struct Element {
    nodes: [usize; 2],
    /// Local-to-base rotation, columns = local axes `x, y, z`.
    rotation: Matrix3<f64>,
    beam: Beam,
}

/// A 3-D frame of Euler-Bernoulli beams with joints and springs.
///
/// # Example
/// A cantilever condensed at its tip gives back (2.35):
/// ```
/// use pkm_stiffness::{Beam, CrossSection, FrameStructure, Material};
/// use nalgebra::Vector3;
/// let (section, steel) = (CrossSection::solid_circle(0.01)?, Material::steel());
/// let mut frame = FrameStructure::new();
/// let root = frame.ground(Vector3::zeros())?;
/// let tip = frame.free_node(Vector3::new(0.5, 0.0, 0.0))?;
/// frame.beam(root, tip, section, steel, Vector3::z())?;
/// let k = frame.condensed_stiffness(tip)?;
/// let expected = Beam::new(0.5, section, steel)?.stiffness();
/// assert!((k - expected).norm() < 1e-9 * expected.norm());
/// # Ok::<(), pkm_stiffness::StiffnessError>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameStructure {
    nodes: Vec<Node>,
    elements: Vec<Element>,
    springs: Vec<(usize, f64)>,
    unknowns: usize,
}

impl FrameStructure {
    /// An empty structure.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of unknowns (degrees of freedom) of the structure.
    #[must_use]
    pub fn dof_count(&self) -> usize {
        self.unknowns
    }

    fn push(
        &mut self,
        position: Vector3<f64>,
        dofs: [Combination; 6],
        free: bool,
    ) -> Result<NodeId> {
        ensure_finite("node position", position.as_slice())?;
        self.nodes.push(Node {
            position,
            dofs,
            free,
        });
        Ok(NodeId(self.nodes.len() - 1))
    }

    fn node(&self, id: NodeId) -> Result<&Node> {
        self.nodes.get(id.0).ok_or(StiffnessError::UnknownNode {
            node: id.0,
            count: self.nodes.len(),
        })
    }

    /// A node clamped to the ground at `position` (m).
    ///
    /// # Errors
    /// [`StiffnessError::NonFinite`] for a non-finite position.
    pub fn ground(&mut self, position: Vector3<f64>) -> Result<NodeId> {
        self.push(position, Default::default(), false)
    }

    /// A node with 6 unknowns of its own at `position` (m).
    ///
    /// # Errors
    /// [`StiffnessError::NonFinite`] for a non-finite position.
    pub fn free_node(&mut self, position: Vector3<f64>) -> Result<NodeId> {
        let start = self.unknowns;
        self.unknowns += 6;
        self.push(
            position,
            std::array::from_fn(|k| vec![(start + k, 1.0)]),
            true,
        )
    }

    /// A node coincident with `parent`, joined to it by a 1-dof joint whose axis (in base
    /// axes) passes through their common position: the joint coordinate becomes an unknown.
    /// With `stiffness` (N/m or N m/rad) a spring holds that coordinate (an actuator); with
    /// `None` the joint is passive.
    ///
    /// # Errors
    /// [`StiffnessError::UnknownNode`], or [`StiffnessError::Parameter`] for a
    /// non-positive stiffness.
    pub fn joint(
        &mut self,
        parent: NodeId,
        joint: JointAxis,
        stiffness: Option<f64>,
    ) -> Result<NodeId> {
        ensure_finite("joint axis", joint.axis.as_slice())?;
        if let Some(k) = stiffness {
            pkm_kinematics::ensure_stiffness("joint stiffness", k)?;
        }
        let parent = self.node(parent)?.clone();
        let unknown = self.unknowns;
        self.unknowns += 1;
        let offset = match joint.kind {
            JointKind::Prismatic => LINEAR,
            JointKind::Revolute => ANGULAR,
        };
        let mut dofs = parent.dofs;
        for (k, dof) in dofs.iter_mut().skip(offset).take(3).enumerate() {
            dof.push((unknown, joint.axis[k]));
        }
        if let Some(k) = stiffness {
            self.springs.push((unknown, k));
        }
        self.push(parent.position, dofs, false)
    }

    /// A node at `position` (m) rigidly attached to `parent` (a rigid body, e.g. a platform
    /// link): its translation is the parent's plus `theta_parent x (position - parent)`, its
    /// rotation the parent's. It adds no unknown.
    ///
    /// # Example
    /// A cantilever of length `L` extended by a rigid arm of length `a` along its axis: the
    /// lateral compliance at the arm's end is `(L^3/3 + L^2 a + L a^2) / (E I)`.
    /// ```
    /// use pkm_stiffness::{CrossSection, FrameStructure, Material};
    /// use nalgebra::Vector3;
    /// let (section, steel) = (CrossSection::solid_circle(0.01)?, Material::steel());
    /// let (l, a) = (0.5, 0.2);
    /// let mut frame = FrameStructure::new();
    /// let root = frame.ground(Vector3::zeros())?;
    /// let end = frame.free_node(Vector3::new(l + a, 0.0, 0.0))?;
    /// let tip = frame.rigid_link(end, Vector3::new(l, 0.0, 0.0))?;
    /// frame.beam(root, tip, section, steel, Vector3::z())?;
    /// let c = frame.condensed_stiffness(end)?.try_inverse().unwrap();
    /// let ei = steel.youngs_modulus() * section.i_z();
    /// let expected = (l.powi(3) / 3.0 + l * l * a + l * a * a) / ei;
    /// let y = pkm_stiffness::six_vector::LINEAR + 1;
    /// assert!((c[(y, y)] / expected - 1.0).abs() < 1e-9);
    /// # Ok::<(), pkm_stiffness::StiffnessError>(())
    /// ```
    ///
    /// # Errors
    /// [`StiffnessError::UnknownNode`], or [`StiffnessError::NonFinite`] for a non-finite
    /// position.
    pub fn rigid_link(&mut self, parent: NodeId, position: Vector3<f64>) -> Result<NodeId> {
        ensure_finite("node position", position.as_slice())?;
        let parent = self.node(parent)?.clone();
        let r = position - parent.position;
        let mut dofs = parent.dofs.clone();
        // (theta x r)_k = sum_j theta_j (e_j x r)_k
        for j in 0..3 {
            let lever = Vector3::ith(j, 1.0).cross(&r);
            for (k, dof) in dofs.iter_mut().skip(LINEAR).take(3).enumerate() {
                if lever[k] != 0.0 {
                    dof.extend(
                        parent.dofs[ANGULAR + j]
                            .iter()
                            .map(|&(u, c)| (u, c * lever[k])),
                    );
                }
            }
        }
        self.push(position, dofs, false)
    }

    /// A beam from node `from` to node `to`, its local `z` axis as close as possible to
    /// `z_reference` (base axes, e.g. the normal of a planar mechanism).
    ///
    /// # Errors
    /// [`StiffnessError::UnknownNode`]; [`StiffnessError::Parameter`] if the nodes
    /// coincide (`L`) or `z_reference` is parallel to the beam (its value is then the sine of
    /// the angle between them).
    pub fn beam(
        &mut self,
        from: NodeId,
        to: NodeId,
        section: CrossSection,
        material: Material,
        z_reference: Vector3<f64>,
    ) -> Result<()> {
        let axis = self.node(to)?.position - self.node(from)?.position;
        let beam = Beam::new(axis.norm(), section, material)?;
        let x = axis / beam.length();
        let y = z_reference.cross(&x);
        let sine = y.norm() / z_reference.norm();
        if sine.is_nan() || sine <= 1e-9 {
            return Err(StiffnessError::Parameter(ParameterError {
                name: "z_reference",
                value: sine,
                reason: "must not be parallel to the beam",
            }));
        }
        let y = Unit::new_normalize(y).into_inner();
        self.elements.push(Element {
            nodes: [from.0, to.0],
            rotation: Matrix3::from_columns(&[x, y, x.cross(&y)]),
            beam,
        });
        Ok(())
    }

    /// A straight beam from `from` to `to` meshed into `elements` equal Euler-Bernoulli
    /// elements: `elements - 1` free nodes are created, evenly spaced on the segment, and
    /// returned in order from `from` to `to`. One element is [`FrameStructure::beam`].
    ///
    /// Euler-Bernoulli frame elements are exact for loads at their nodes, so a meshed beam
    /// loaded at its ends gives the one-element stiffness (to round-off); the mesh adds the
    /// degrees of freedom a finer model (a compliant frame, distributed masses, intermediate
    /// supports) needs.
    ///
    /// # Example
    /// A cantilever in 8 elements condensed at its tip is the one-element cantilever:
    /// ```
    /// use pkm_stiffness::{Beam, CrossSection, FrameStructure, Material};
    /// use nalgebra::Vector3;
    /// let (section, steel) = (CrossSection::solid_circle(0.01)?, Material::steel());
    /// let mut frame = FrameStructure::new();
    /// let root = frame.ground(Vector3::zeros())?;
    /// let tip = frame.free_node(Vector3::new(0.5, 0.0, 0.0))?;
    /// let inner = frame.meshed_beam(root, tip, 8, section, steel, Vector3::z())?;
    /// assert_eq!((inner.len(), frame.dof_count()), (7, 48));
    /// let k = frame.condensed_stiffness(tip)?;
    /// let expected = Beam::new(0.5, section, steel)?.stiffness();
    /// assert!((k - expected).norm() < 1e-9 * expected.norm());
    /// # Ok::<(), pkm_stiffness::StiffnessError>(())
    /// ```
    ///
    /// # Errors
    /// As [`FrameStructure::beam`]; [`StiffnessError::Parameter`] for `elements = 0`.
    pub fn meshed_beam(
        &mut self,
        from: NodeId,
        to: NodeId,
        elements: usize,
        section: CrossSection,
        material: Material,
        z_reference: Vector3<f64>,
    ) -> Result<Vec<NodeId>> {
        if elements == 0 {
            return Err(StiffnessError::Parameter(ParameterError {
                name: "elements",
                value: 0.0,
                reason: "a beam needs at least one element",
            }));
        }
        let (a, b) = (self.node(from)?.position, self.node(to)?.position);
        let mut inner = Vec::with_capacity(elements - 1);
        let mut previous = from;
        for k in 1..=elements {
            let next = if k == elements {
                to
            } else {
                let node = self.free_node(a + (b - a) * (k as f64 / elements as f64))?;
                inner.push(node);
                node
            };
            self.beam(previous, next, section, material, z_reference)?;
            previous = next;
        }
        Ok(inner)
    }

    /// Calls `add(i, j, value)` for every contribution `K[i][j] += value` of the global
    /// stiffness over the structure's unknowns (element matrices in base axes, then springs);
    /// a pair `(i, j)` can receive several contributions.
    fn for_each_entry(&self, mut add: impl FnMut(usize, usize, f64)) {
        for element in &self.elements {
            let mut t = SMatrix::<f64, 12, 12>::zeros();
            for block in 0..4 {
                t.fixed_view_mut::<3, 3>(3 * block, 3 * block)
                    .copy_from(&element.rotation);
            }
            let ke = t * element.beam.element_stiffness() * t.transpose();
            let dof = |a: usize| &self.nodes[element.nodes[a / 6]].dofs[a % 6];
            for a in 0..12 {
                for b in 0..12 {
                    for &(i, ci) in dof(a) {
                        for &(j, cj) in dof(b) {
                            add(i, j, ci * cj * ke[(a, b)]);
                        }
                    }
                }
            }
        }
        for &(i, s) in &self.springs {
            add(i, i, s);
        }
    }

    /// The 6x6 Cartesian stiffness at `node` (base axes, rows and columns
    /// `(rot_x, rot_y, rot_z, x, y, z)`), every other unknown condensed out:
    /// `K_C = K_cc - K_cf K_ff^-1 K_fc` (static condensation, the Schur complement of the
    /// other unknowns `f`), with the solver chosen by size: [`Solver::Dense`] below
    /// [`SPARSE_FROM_DOF`] unknowns, [`Solver::Sparse`] from there on (see the
    /// [module documentation](self) for the crossover).
    ///
    /// # Errors
    /// [`StiffnessError::UnknownNode`]; [`StiffnessError::Parameter`] if `node` is not a
    /// free node; [`StiffnessError::NotPositiveDefinite`] if the structure with `node` clamped
    /// is still a mechanism (e.g. a leg at a singular posture, or an unloaded joint).
    pub fn condensed_stiffness(&self, node: NodeId) -> Result<Matrix6<f64>> {
        let solver = if self.unknowns < SPARSE_FROM_DOF {
            Solver::Dense
        } else {
            Solver::Sparse
        };
        self.condensed_stiffness_with(node, solver)
    }

    /// [`FrameStructure::condensed_stiffness`] with an explicit `solver`; both give the same
    /// matrix to round-off.
    ///
    /// # Errors
    /// As [`FrameStructure::condensed_stiffness`]. For a singular structure the dense path
    /// reports the smallest relative eigenvalue of `K_ff`; the sparse path reports `NaN` there
    /// (an eigenvalue of a large sparse matrix is not computed for an error message), and
    /// [`StiffnessError::SparseSolver`] if faer cannot allocate its factorization.
    pub fn condensed_stiffness_with(&self, node: NodeId, solver: Solver) -> Result<Matrix6<f64>> {
        let master = self.node(node)?;
        if !master.free {
            return Err(StiffnessError::Parameter(ParameterError {
                name: "condensation node",
                value: node.0 as f64,
                reason: "must be a free node (created by `free_node`)",
            }));
        }
        let masters: [usize; 6] = std::array::from_fn(|k| master.dofs[k][0].0);
        let condensed = match solver {
            Solver::Dense => self.condense_dense(&masters)?,
            Solver::Sparse => {
                sparse::condense(self.unknowns, &masters, |add| self.for_each_entry(add))?
            }
        };
        Ok(Matrix6::from_fn(|r, c| {
            0.5 * (condensed[(r, c)] + condensed[(c, r)])
        }))
    }

    /// Dense assembly and condensation (nalgebra, Cholesky of the dense `K_ff`).
    fn condense_dense(&self, masters: &[usize; 6]) -> Result<Matrix6<f64>> {
        let mut k = DMatrix::zeros(self.unknowns, self.unknowns);
        self.for_each_entry(|i, j, v| k[(i, j)] += v);
        let slaves: Vec<usize> = (0..self.unknowns)
            .filter(|i| !masters.contains(i))
            .collect();
        let pick = |rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |r, c| k[(rows[r], cols[c])])
        };
        let k_mm = Matrix6::from_fn(|r, c| k[(masters[r], masters[c])]);
        if slaves.is_empty() {
            return Ok(k_mm);
        }
        let k_ss = pick(&slaves, &slaves);
        let k_sm = pick(&slaves, masters);
        let chol = k_ss
            .clone()
            .cholesky()
            .ok_or_else(|| StiffnessError::NotPositiveDefinite {
                what: CLAMPED,
                smallest: smallest_relative_eigenvalue(&k_ss),
            })?;
        let reduced = k_sm.transpose() * chol.solve(&k_sm);
        Ok(k_mm - Matrix6::from_fn(|r, c| reduced[(r, c)]))
    }
}
