//! The 3-PRR stiffness model: fast path, generic VJM and MSA agree; invariants; errors.

use nalgebra::{DMatrix, Isometry3, Matrix3, Matrix6, Rotation2, Vector3};
use pkm_kinematics::ParameterError;
use pkm_kinematics::{KinematicsError, Mechanism, Prr3, WorkingMode};
use pkm_stiffness::six_vector::{ANGULAR, LINEAR, from_parts};
use pkm_stiffness::{
    ActuatorStiffness, CrossSection, Leg, LegElement, Material, Prr3Stiffness, Prr3StiffnessSpec,
    SectionShape, StiffnessError, StiffnessModel, VjmModel,
};
use proptest::prelude::*;

/// Design I of Table 2.4: R, r, L_b, r_j, r_p (m).
const DESIGN_I: [f64; 5] = [1.412, 0.319, 0.620, 0.026, 0.023];

fn model(actuator: ActuatorStiffness) -> Prr3Stiffness {
    let [big_r, r, l_b, r_j, r_p] = DESIGN_I;
    Prr3Stiffness::new(Prr3StiffnessSpec {
        robot: Prr3::new(big_r, r, l_b).unwrap(),
        leg_section: CrossSection::solid_circle(r_j).unwrap(),
        platform_section: CrossSection::solid_circle(r_p).unwrap(),
        material: Material::steel(),
        actuator,
    })
    .unwrap()
}

fn rel(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

fn actuators() -> impl Strategy<Value = ActuatorStiffness> {
    prop_oneof![
        Just(ActuatorStiffness::Rigid),
        (1e6f64..1e9).prop_map(|stiffness| ActuatorStiffness::Spring { stiffness }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(48)))]

    /// The closed-form indices on the two 3x3 blocks equal the generic indices of the 6x6
    /// matrix (Cholesky of the full matrix), and the MSA matrix really is block-decoupled.
    #[test]
    fn block_indices_equal_the_generic_indices(
        px in -0.1f64..0.1, py in -0.1f64..0.1, phi in 0.4f64..1.0,
        mode in 0u32..8, actuator in actuators(),
    ) {
        let m = model(actuator);
        let x = Vector3::new(px, py, phi);
        let q = m.robot().inverse_kinematics(&x, WorkingMode(mode));
        prop_assume!(q.is_ok());
        let q = q.unwrap();
        let fast = m.planar_stiffness(&x, &q).unwrap();
        let k = m.stiffness(&x, &q).unwrap();
        let generic = pkm_stiffness::planar_stiffness(&k).unwrap();
        // two algorithms on the same matrix agree to rounding amplified by its conditioning
        // (near a singularity k_xy_min falls to a few N/m against 1e7 N/m)
        let eig = k.symmetric_eigenvalues();
        let condition = eig.max() / eig.min();
        let tol = 1e-10f64.max(1e3 * f64::EPSILON * condition);
        for (a, b) in [(fast.k_xy_min, generic.k_xy_min), (fast.k_z, generic.k_z), (fast.k_phi_z, generic.k_phi_z)] {
            prop_assert!((a / b - 1.0).abs() < tol, "{a} vs {b} (condition {condition:e})");
        }
        let (frame, platform) = m.msa_structure(&x, &q).unwrap();
        let msa = frame.condensed_stiffness(platform).unwrap();
        for (i, j) in Prr3Stiffness::IN_PLANE.iter().flat_map(|&i| Prr3Stiffness::OUT_OF_PLANE.map(|j| (i, j))) {
            prop_assert!(msa[(i, j)].abs() <= 1e-9 * msa.amax(), "K[{i}][{j}] = {}", msa[(i, j)]);
        }
    }

    /// Issue check: VJM and MSA give the same matrix (relative 1e-6, Frobenius), and so does the
    /// closed-form fast path; the matrix is symmetric positive semi-definite.
    #[test]
    fn fast_vjm_and_msa_agree(
        px in -0.1f64..0.1, py in -0.1f64..0.1, phi in 0.4f64..1.0,
        mode in 0u32..8, actuator in actuators(),
    ) {
        let m = model(actuator);
        let x = Vector3::new(px, py, phi);
        let q = m.robot().inverse_kinematics(&x, WorkingMode(mode));
        prop_assume!(q.is_ok());
        let q = q.unwrap();
        let fast = m.stiffness(&x, &q).unwrap();
        let vjm = m.vjm_model(&x, &q).unwrap().cartesian_stiffness().unwrap();
        let (frame, platform) = m.msa_structure(&x, &q).unwrap();
        let msa = frame.condensed_stiffness(platform).unwrap();
        prop_assert!(rel(&vjm, &msa) < 1e-6, "VJM vs MSA {:e}", rel(&vjm, &msa));
        prop_assert!(rel(&fast, &msa) < 1e-6, "fast vs MSA {:e}", rel(&fast, &msa));
        prop_assert!((fast - fast.transpose()).norm() <= 1e-12 * fast.norm());
        let eig = fast.symmetric_eigenvalues();
        prop_assert!(eig.min() >= -1e-9 * eig.max());
    }

    /// Invariance as a tensor: the whole mechanism (every leg's chain) turned by an arbitrary
    /// spatial rotation Q gives K' = diag(Q, Q) K diag(Q, Q)^T.
    #[test]
    fn vjm_is_frame_invariant(
        px in -0.1f64..0.1, py in -0.1f64..0.1, phi in 0.4f64..1.0,
        rx in -3.0f64..3.0, ry in -3.0f64..3.0, rz in -3.0f64..3.0,
    ) {
        let m = model(ActuatorStiffness::Spring { stiffness: 5e7 });
        let x = Vector3::new(px, py, phi);
        let q = m.robot().inverse_kinematics(&x, WorkingMode(0));
        prop_assume!(q.is_ok());
        let vjm = m.vjm_model(&x, &q.unwrap()).unwrap();
        let turn = Isometry3::rotation(Vector3::new(rx, ry, rz));
        let turned = VjmModel::new(
            vjm.legs()
                .iter()
                .map(|leg| {
                    let mut chain = vec![LegElement::Fixed(turn)];
                    chain.extend_from_slice(leg.elements());
                    Leg::new(chain).unwrap()
                })
                .collect(),
        )
        .unwrap();
        let qm = turn.rotation.to_rotation_matrix().into_inner();
        let mut t = Matrix6::zeros();
        t.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&qm);
        t.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&qm);
        let k = vjm.cartesian_stiffness().unwrap();
        let expected = t * k * t.transpose();
        let k_turned = turned.cartesian_stiffness().unwrap();
        prop_assert!(rel(&k_turned, &expected) < 1e-9);
        prop_assert!((turned.end_point() - turn * vjm.end_point()).norm() < 1e-12);
    }

    /// The base, actuators and platform are 3-fold symmetric: turning the pose by 120 deg about
    /// the origin relabels the legs (leg i plays leg i+1, platform vertices alike), so K turns as
/// a tensor.
    #[test]
    fn three_fold_symmetry(px in -0.1f64..0.1, py in -0.1f64..0.1, phi in 0.4f64..1.0, mode in 0u32..8) {
        let m = model(ActuatorStiffness::Spring { stiffness: 2e8 });
        let x = Vector3::new(px, py, phi);
        let q = m.robot().inverse_kinematics(&x, WorkingMode(mode));
        prop_assume!(q.is_ok());
        let q = q.unwrap();
        let turn = Rotation2::new(2.0 * std::f64::consts::PI / 3.0);
        let p = turn * x.xy();
        // the platform vertex C_(i+1) takes the place of C_i, so phi is unchanged
        let x2 = Vector3::new(p.x, p.y, phi);
        // leg i+1 at the turned pose takes the root of leg i
        let mode2 = ((mode << 1) | (mode >> 2)) & 7;
        let q2 = m.robot().inverse_kinematics(&x2, WorkingMode(mode2)).unwrap();
        prop_assert!((q2 - Vector3::new(q[2], q[0], q[1])).norm() < 1e-9);
        let r3 = Matrix3::new(turn[(0, 0)], turn[(0, 1)], 0.0, turn[(1, 0)], turn[(1, 1)], 0.0, 0.0, 0.0, 1.0);
        let mut t = Matrix6::zeros();
        t.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&r3);
        t.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&r3);
        let k = m.stiffness(&x, &q).unwrap();
        let k2 = m.stiffness(&x2, &q2).unwrap();
        prop_assert!(rel(&k2, &(t * k * t.transpose())) < 1e-9);
    }
}

/// The in-plane block is `A^T diag(k_i) A` with `A` of (2.28) from pkm-kinematics, and with
/// rigid actuators `1/k_i` is the sum of the axial compliance of the leg and the compliance
/// of the platform link under a force along `b_i` through `C_i` (hand-derived).
#[test]
fn in_plane_block_matches_kinematic_jacobian() {
    let m = model(ActuatorStiffness::Rigid);
    let robot = *m.robot();
    let x = Vector3::new(0.03, -0.05, 0.7);
    let q = robot.inverse_kinematics(&x, WorkingMode(5)).unwrap();
    let a = robot.jacobians(&x, &q).unwrap().a;
    let (e_mod, pi) = (210e9, std::f64::consts::PI);
    let [_, r, l_b, r_j, r_p] = DESIGN_I;
    let mut k_in = Matrix3::zeros();
    for (i, leg) in robot.legs(&x, &q).iter().enumerate() {
        let (b, e) = (leg.b, leg.e);
        let c = l_b / (e_mod * pi * r_j * r_j)
            + r / (e_mod * pi * r_p * r_p) * b.dot(&e).powi(2)
            + r.powi(3) / (3.0 * e_mod * pi * r_p.powi(4) / 4.0) * e.perp(&b).powi(2);
        let row = a.row(i).transpose();
        k_in += row * row.transpose() / c;
    }
    let k = m.stiffness(&x, &q).unwrap();
    let idx = Prr3Stiffness::IN_PLANE;
    let block = Matrix3::from_fn(|i, j| k[(idx[i], idx[j])]);
    assert!((block - k_in).norm() < 1e-9 * k_in.norm());
    // and the planar and out-of-plane blocks are decoupled
    for i in idx {
        for j in Prr3Stiffness::OUT_OF_PLANE {
            assert!(k[(i, j)].abs() < 1e-9 * k.norm());
        }
    }
}

/// A leg alone is singular (two passive revolute joints free two directions), and (2.33) solved
/// literally, by inverting the bordered matrix [[S, J_q], [J_q^T, 0]], gives the same K_i.
#[test]
fn leg_alone_is_singular_and_bordered_system_agrees() {
    let m = model(ActuatorStiffness::Spring { stiffness: 1e8 });
    let x = Vector3::new(0.01, 0.02, 0.6);
    let q = m.robot().inverse_kinematics(&x, WorkingMode(0)).unwrap();
    let vjm = m.vjm_model(&x, &q).unwrap();
    for leg in vjm.legs() {
        let j = leg.jacobians();
        // 1 actuator spring + two 6-dof springs (the thesis' 6 x 13 J_theta), 6 x 2 J_q
        assert_eq!(j.j_theta.ncols(), 13);
        assert_eq!(j.j_q.ncols(), 2);
        let k_i = leg.cartesian_stiffness().unwrap();
        let sv = k_i.singular_values();
        let zeros = sv.iter().filter(|&&s| s < 1e-9 * sv.max()).count();
        assert_eq!(zeros, 2, "singular values {sv}");
        let s = leg.spring_compliance();
        let mut bordered = DMatrix::zeros(8, 8);
        bordered.view_mut((0, 0), (6, 6)).copy_from(&s);
        bordered.view_mut((0, 6), (6, 2)).copy_from(&j.j_q);
        bordered
            .view_mut((6, 0), (2, 6))
            .copy_from(&j.j_q.transpose());
        let inv = bordered.try_inverse().unwrap();
        let k_bordered = Matrix6::from_fn(|r, c| inv[(r, c)]);
        assert!(
            rel(&k_i, &k_bordered) < 1e-6,
            "{:e}",
            rel(&k_i, &k_bordered)
        );
        // the passive joints' twists do no work against the leg's wrenches: K_i J_q = 0
        assert!((k_i * &j.j_q).norm() < 1e-6 * k_i.norm());
    }
}

/// J_q from screw axes against central finite differences of the chain's end frame.
#[test]
fn passive_jacobian_matches_finite_differences() {
    let m = model(ActuatorStiffness::Rigid);
    let x = Vector3::new(-0.04, 0.03, 0.75);
    let q = m.robot().inverse_kinematics(&x, WorkingMode(3)).unwrap();
    let vjm = m.vjm_model(&x, &q).unwrap();
    let leg = &vjm.legs()[1];
    let j_q = leg.jacobians().j_q;
    let h = 1e-6;
    let passive: Vec<usize> = leg
        .elements()
        .iter()
        .enumerate()
        .filter(|(_, e)| matches!(e, LegElement::Passive { .. }))
        .map(|(i, _)| i)
        .collect();
    for (col, &at) in passive.iter().enumerate() {
        let moved = |delta: f64| {
            let mut chain = leg.elements().to_vec();
            if let LegElement::Passive { value, .. } = &mut chain[at] {
                *value += delta;
            }
            Leg::new(chain).unwrap().end_frame()
        };
        let (plus, minus) = (moved(h), moved(-h));
        let dp = (plus.translation.vector - minus.translation.vector) / (2.0 * h);
        let dr = (plus.rotation * minus.rotation.inverse()).scaled_axis() / (2.0 * h);
        let fd = from_parts(&dr, &dp);
        assert!(
            (fd - j_q.column(col)).norm() < 1e-6,
            "column {col}: {fd} vs {}",
            j_q.column(col)
        );
    }
}

/// Issue check: stiffness scales as E (G follows E at fixed nu).
#[test]
fn stiffness_scales_with_youngs_modulus() {
    let x = Vector3::new(0.02, 0.01, 0.65);
    let base = model(ActuatorStiffness::Spring { stiffness: 1e8 });
    let mut spec = *base.spec();
    spec.material = Material::new(420e9, 0.3, 7850.0).unwrap();
    spec.actuator = ActuatorStiffness::Spring { stiffness: 2e8 };
    let doubled = Prr3Stiffness::new(spec).unwrap();
    let k1 = base.stiffness_at(&x, WorkingMode(0)).unwrap();
    let k2 = doubled.stiffness_at(&x, WorkingMode(0)).unwrap();
    assert!(rel(&k2, &(2.0 * k1)) < 1e-12);
}

/// With rigid actuators, the out-of-plane stiffness k_z of legs and links of the same radius
/// r_j = r_p scales as r^4 (bending and torsion only), and the in-plane stiffness as r^2 when
/// the platform links bend negligibly (their compliance ~ r^3/r_p^4 is made tiny).
#[test]
fn stiffness_scales_with_radius() {
    let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
    let x = Vector3::new(0.0, 0.0, 0.7);
    let build = |r_j: f64, r_p: f64| Prr3Stiffness::thesis(robot, r_j, r_p).unwrap();
    let kz = |m: &Prr3Stiffness| m.planar_stiffness_at(&x, WorkingMode(0)).unwrap().k_z;
    let ratio = kz(&build(0.04, 0.04)) / kz(&build(0.02, 0.02));
    assert!((ratio / 16.0 - 1.0).abs() < 1e-12, "k_z ratio {ratio}");
    // in-plane: leg axial compliance dominates when r_p is huge
    let kxy = |m: &Prr3Stiffness| m.planar_stiffness_at(&x, WorkingMode(0)).unwrap().k_xy_min;
    let ratio = kxy(&build(0.04, 5.0)) / kxy(&build(0.02, 5.0));
    assert!((ratio / 4.0 - 1.0).abs() < 1e-3, "k_xy ratio {ratio}");
}

#[test]
fn other_sections_match_between_methods() {
    let base = model(ActuatorStiffness::Rigid);
    let mut spec = *base.spec();
    spec.leg_section = CrossSection::new(SectionShape::Tube {
        outer_radius: 0.03,
        inner_radius: 0.025,
    })
    .unwrap();
    spec.platform_section = CrossSection::new(SectionShape::Rectangle {
        width: 0.05,
        height: 0.02,
    })
    .unwrap();
    spec.material = Material::aluminium();
    let m = Prr3Stiffness::new(spec).unwrap();
    let x = Vector3::new(0.05, 0.0, 0.8);
    let q = m.robot().inverse_kinematics(&x, WorkingMode(2)).unwrap();
    let (frame, node) = m.msa_structure(&x, &q).unwrap();
    let msa = frame.condensed_stiffness(node).unwrap();
    assert!(rel(&m.stiffness(&x, &q).unwrap(), &msa) < 1e-6);
    assert!(rel(&m.cartesian_stiffness(&x, &q).unwrap(), &msa) < 1e-6);
}

#[test]
fn errors_are_typed() {
    let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
    assert!(matches!(
        Prr3Stiffness::thesis(robot, -0.01, 0.02),
        Err(StiffnessError::Parameter(ParameterError {
            name: "radius",
            ..
        }))
    ));
    assert!(matches!(
        Prr3Stiffness::thesis(robot, 0.01, f64::NAN),
        Err(StiffnessError::Parameter(ParameterError { .. }))
    ));
    let mut spec = *model(ActuatorStiffness::Rigid).spec();
    spec.actuator = ActuatorStiffness::Spring { stiffness: 0.0 };
    assert!(matches!(
        Prr3Stiffness::new(spec),
        Err(StiffnessError::Parameter(ParameterError {
            name: "K_act",
            ..
        }))
    ));
    let m = model(ActuatorStiffness::Rigid);
    assert!(matches!(
        m.stiffness_at(&Vector3::new(3.0, 0.0, 0.0), WorkingMode(0)),
        Err(StiffnessError::Kinematics(
            KinematicsError::Unreachable { .. }
        ))
    ));
    assert!(matches!(
        m.stiffness_at(&Vector3::new(0.0, 0.0, 0.0), WorkingMode(9)),
        Err(StiffnessError::Kinematics(
            KinematicsError::InvalidMode { .. }
        ))
    ));
    let x = Vector3::new(0.0, 0.0, 0.7);
    let q = m.robot().inverse_kinematics(&x, WorkingMode(0)).unwrap();
    assert!(matches!(
        m.stiffness(&x, &(q + Vector3::new(0.0, 0.01, 0.0))),
        Err(StiffnessError::NotAssembled { leg: 1, .. })
    ));
    assert!(matches!(
        m.stiffness(&Vector3::new(f64::NAN, 0.0, 0.0), &q),
        Err(StiffnessError::NonFinite {
            what: "pose",
            index: 0,
            ..
        })
    ));
}

#[test]
fn public_types_are_send_sync() {
    fn check<T: Send + Sync>() {}
    check::<Prr3Stiffness>();
    check::<VjmModel>();
    check::<pkm_stiffness::FrameStructure>();
    check::<pkm_stiffness::Solver>();
    check::<StiffnessError>();
    check::<pkm_stiffness::NaturalModes>();
}

/// Parameters round-trip through serde, and deserialization validates them.
#[cfg(feature = "serde")]
#[test]
fn serde_round_trip_validates() {
    let m = model(ActuatorStiffness::Spring { stiffness: 1e8 });
    let json = serde_json::to_string(&m).unwrap();
    let back: Prr3Stiffness = serde_json::from_str(&json).unwrap();
    assert_eq!(back, m);
    assert!(json.contains("0.026"));
    let bad = json.replace("0.026", "-0.026");
    assert!(serde_json::from_str::<Prr3Stiffness>(&bad).is_err());
    let parsed: Result<pkm_stiffness::AccuracyRequirements, _> =
        serde_json::from_str(r#"{"k_xy_min":1e6,"k_z_min":1e5,"k_phi_z_min":-1}"#);
    assert!(parsed.is_err());
}
