//! Matrix structural analysis at scale: meshed beams converge to (equal) the one-element
//! result, and the sparse (faer) and dense (nalgebra) condensations give the same matrix.

use nalgebra::{Matrix3, Matrix6, Vector3};
use pkm_kinematics::{Mechanism, ParameterError, Prr3, WorkingMode};
use pkm_stiffness::six_vector::{ANGULAR, LINEAR};
use pkm_stiffness::{
    ActuatorStiffness, Beam, CrossSection, FrameStructure, Material, OrthoglideStiffness,
    Prr3Stiffness, Prr3StiffnessSpec, SPARSE_FROM_DOF, Solver, StiffnessError,
};
use proptest::prelude::*;

/// Relative tolerance of the issue: meshed = one element, sparse = dense.
const TOLERANCE: f64 = 1e-9;

fn rel(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// Design I of Table 2.4 (R, r, L_b, r_j, r_p = 1.412, 0.319, 0.620, 0.026, 0.023 m), steel,
/// with compliant actuators so that the joint springs are in the structure.
fn prr3() -> Prr3Stiffness {
    Prr3Stiffness::new(Prr3StiffnessSpec {
        robot: Prr3::new(1.412, 0.319, 0.620).unwrap(),
        leg_section: CrossSection::solid_circle(0.026).unwrap(),
        platform_section: CrossSection::solid_circle(0.023).unwrap(),
        material: Material::steel(),
        actuator: ActuatorStiffness::Spring { stiffness: 1e8 },
    })
    .unwrap()
}

/// Both solvers on one structure: equal to 1e-9 relative; returns the dense result.
fn both_solvers(frame: &FrameStructure, node: pkm_stiffness::NodeId) -> Matrix6<f64> {
    let dense = frame.condensed_stiffness_with(node, Solver::Dense).unwrap();
    let sparse = frame
        .condensed_stiffness_with(node, Solver::Sparse)
        .unwrap();
    assert!(
        rel(&sparse, &dense) < TOLERANCE,
        "sparse vs dense: {:e}",
        rel(&sparse, &dense)
    );
    dense
}

/// A cantilever in 1, 4 and 64 elements condensed at its tip is the tip stiffness of
/// [`Beam::stiffness`] (the closed-form inverse of (2.35)), rotated to base axes: a beam
/// along `(1, 2, -1)`, so that every block of the rotation is exercised.
#[test]
fn meshed_cantilever_is_the_one_element_cantilever() {
    let (section, steel) = (
        CrossSection::new(pkm_stiffness::SectionShape::Rectangle {
            width: 0.03,
            height: 0.012,
        })
        .unwrap(),
        Material::aluminium(),
    );
    let tip_position = Vector3::new(0.2, 0.4, -0.2);
    let z_reference = Vector3::new(0.3, 0.0, 1.0);
    // local axes of FrameStructure::beam: x along the beam, y = z_ref x x, z = x x y
    let x = tip_position.normalize();
    let y = z_reference.cross(&x).normalize();
    let r = Matrix3::from_columns(&[x, y, x.cross(&y)]);
    let mut t = Matrix6::zeros();
    t.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&r);
    t.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&r);
    let expected = t
        * Beam::new(tip_position.norm(), section, steel)
            .unwrap()
            .stiffness()
        * t.transpose();
    for elements in [1, 4, 64] {
        let mut frame = FrameStructure::new();
        let root = frame.ground(Vector3::zeros()).unwrap();
        let tip = frame.free_node(tip_position).unwrap();
        let inner = frame
            .meshed_beam(root, tip, elements, section, steel, z_reference)
            .unwrap();
        assert_eq!(inner.len(), elements - 1);
        assert_eq!(frame.dof_count(), 6 * elements);
        let k = both_solvers(&frame, tip);
        assert!(
            rel(&k, &expected) < TOLERANCE,
            "{elements} elements: {:e}",
            rel(&k, &expected)
        );
    }
}

/// A leg `B_i C_i` of the 3-PRR's `msa_structure` clamped at `B_i` (its revolute joint
/// locked), meshed into 1, 4 and 64 elements, gives the one-element stiffness at `C_i`.
#[test]
fn meshed_clamped_leg_of_the_3prr_is_the_one_element_leg() {
    let model = prr3();
    let x = Vector3::new(0.03, -0.02, 0.7);
    let q = model
        .robot()
        .inverse_kinematics(&x, WorkingMode(0))
        .unwrap();
    let spec = model.spec();
    let legs = spec.robot.legs(&x, &q);
    let at = |p: nalgebra::Vector2<f64>| Vector3::new(p.x, p.y, 0.0);
    for leg in &legs {
        let leg_matrix = |elements| {
            let mut frame = FrameStructure::new();
            let root = frame.ground(at(leg.b_point)).unwrap();
            let knee = frame.free_node(at(leg.c_point)).unwrap();
            frame
                .meshed_beam(
                    root,
                    knee,
                    elements,
                    spec.leg_section,
                    spec.material,
                    Vector3::z(),
                )
                .unwrap();
            both_solvers(&frame, knee)
        };
        let one = leg_matrix(1);
        for elements in [4, 64] {
            let k = leg_matrix(elements);
            assert!(rel(&k, &one) < TOLERANCE, "{elements}: {:e}", rel(&k, &one));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(8)))]

    /// The whole 3-PRR MSA (joints, actuator springs, six beams) with every beam meshed into
    /// `n` elements equals the one-element MSA, and the sparse path equals the dense one.
    #[test]
    fn meshed_3prr_msa_is_the_one_element_msa(
        px in -0.1f64..0.1, py in -0.1f64..0.1, phi in 0.4f64..1.0, mode in 0u32..8,
        elements in prop::sample::select(vec![2usize, 4, 16]),
    ) {
        let model = prr3();
        let x = Vector3::new(px, py, phi);
        let q = model.robot().inverse_kinematics(&x, WorkingMode(mode));
        prop_assume!(q.is_ok());
        let q = q.unwrap();
        let (frame, platform) = model.msa_structure(&x, &q).unwrap();
        let one = both_solvers(&frame, platform);
        let (meshed, platform) = model.msa_structure_meshed(&x, &q, elements).unwrap();
        prop_assert_eq!(meshed.dof_count(), frame.dof_count() + 36 * (elements - 1));
        let k = both_solvers(&meshed, platform);
        // the condensation's round-off grows with the conditioning near singular poses
        let eig = one.symmetric_eigenvalues();
        let tol = TOLERANCE.max(1e3 * f64::EPSILON * eig.max() / eig.min());
        prop_assert!(rel(&k, &one) < tol, "{:e} (tolerance {tol:e})", rel(&k, &one));
        // and the automatic choice is one of the two
        prop_assert!(rel(&meshed.condensed_stiffness(platform).unwrap(), &k) < tol);
    }
}

/// 16 elements per beam (570 unknowns, the sparse path by size) on the 3-PRR, and the
/// Orthoglide's MSA (117 unknowns): sparse = dense.
///
/// Not 64 elements here: the condensation's round-off grows with the mesh (a short element's
/// bending stiffness `12 E I / l^3` grows as `n^3` while the condensed result does not), and
/// at 64 elements per beam both paths differ from the one-element matrix by 3.4e-9 and from
/// each other by 1.3e-9 (observed at this pose; 1e-11 at 16 elements, 3e-13 at 4).
#[test]
fn sparse_equals_dense_on_the_shipped_structures() {
    let model = prr3();
    let x = Vector3::new(0.02, 0.05, 0.6);
    let q = model
        .robot()
        .inverse_kinematics(&x, WorkingMode(0))
        .unwrap();
    let (frame, platform) = model.msa_structure_meshed(&x, &q, 16).unwrap();
    assert!(frame.dof_count() >= SPARSE_FROM_DOF);
    let one = model.msa_structure(&x, &q).unwrap();
    let k = both_solvers(&frame, platform);
    assert!(rel(&k, &both_solvers(&one.0, one.1)) < TOLERANCE);

    let orthoglide = OrthoglideStiffness::assumed_3axis().unwrap();
    let p = Vector3::new(0.03, -0.05, 0.02);
    let rho = orthoglide
        .robot()
        .inverse_kinematics(&p, WorkingMode(0))
        .unwrap();
    let (frame, platform) = orthoglide.msa_structure(&p, &rho).unwrap();
    assert_eq!(frame.dof_count(), 117);
    both_solvers(&frame, platform);
}

/// A structure that is still a mechanism with the condensation node clamped (a node attached
/// to nothing) is a typed error on both paths, never a panic or a wrong number.
#[test]
fn a_singular_structure_is_an_error_on_both_paths() {
    let (section, steel) = (CrossSection::solid_circle(0.01).unwrap(), Material::steel());
    let mut frame = FrameStructure::new();
    let root = frame.ground(Vector3::zeros()).unwrap();
    let tip = frame.free_node(Vector3::new(0.5, 0.0, 0.0)).unwrap();
    frame
        .meshed_beam(root, tip, 3, section, steel, Vector3::z())
        .unwrap();
    frame.free_node(Vector3::new(1.0, 0.0, 0.0)).unwrap();
    for solver in [Solver::Dense, Solver::Sparse] {
        assert!(
            matches!(
                frame.condensed_stiffness_with(tip, solver),
                Err(StiffnessError::NotPositiveDefinite { .. })
            ),
            "{solver:?}"
        );
    }
    // a beam of no element is refused
    assert!(matches!(
        frame.meshed_beam(root, tip, 0, section, steel, Vector3::z()),
        Err(StiffnessError::Parameter(ParameterError {
            name: "elements",
            ..
        }))
    ));
}
