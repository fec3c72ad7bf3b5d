//! The Orthoglide stiffness model: closed form = matrix structural analysis; symmetry of the
//! machine; the kinematic limit of rigid links; the drop towards Q- and singular postures;
//! errors.

use nalgebra::{Matrix3, Matrix6, Vector3};
use pkm_kinematics::ParameterError;
use pkm_kinematics::mechanisms::LegGeometry;
use pkm_kinematics::{KinematicsError, Mechanism, Orthoglide, WorkingMode};
use pkm_stiffness::six_vector::{ANGULAR, LINEAR, from_parts};
use pkm_stiffness::{
    ActuatorStiffness, CrossSection, Material, OrthoglideStiffness, OrthoglideStiffnessSpec,
    SectionShape, StiffnessError, StiffnessModel, TranslationalStiffness, deflection,
    stiffness_range,
};
use proptest::prelude::*;

fn assumed() -> OrthoglideStiffnessSpec {
    OrthoglideStiffnessSpec::assumed_3axis().unwrap()
}

/// The assumed 3-axis with flat rectangular bars and sides, so that a mistaken section
/// orientation in either model would show.
fn rectangular() -> OrthoglideStiffnessSpec {
    let rect =
        |width, height| CrossSection::new(SectionShape::Rectangle { width, height }).unwrap();
    OrthoglideStiffnessSpec {
        foot_section: rect(0.030, 0.012),
        side_section: rect(0.025, 0.010),
        bar_section: rect(0.016, 0.006),
        ..assumed()
    }
}

/// The 5-axis arm of Table 3.11 (no foot, no platform offset) with the assumed sections.
fn five_axis() -> OrthoglideStiffnessSpec {
    OrthoglideStiffnessSpec {
        robot: Orthoglide::orthoglide_5axis().unwrap(),
        ..assumed()
    }
}

fn rel(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

fn msa(model: &OrthoglideStiffness, p: &Vector3<f64>, rho: &Vector3<f64>) -> Matrix6<f64> {
    let (frame, platform) = model.msa_structure(p, rho).unwrap();
    frame.condensed_stiffness(platform).unwrap()
}

fn specs() -> impl Strategy<Value = OrthoglideStiffnessSpec> {
    prop_oneof![
        Just(assumed()),
        Just(rectangular()),
        Just(five_axis()),
        Just(OrthoglideStiffnessSpec {
            actuator: ActuatorStiffness::Rigid,
            ..assumed()
        }),
        (1e6f64..1e9).prop_map(|stiffness| OrthoglideStiffnessSpec {
            actuator: ActuatorStiffness::Spring { stiffness },
            ..rectangular()
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(48)))]

    /// The closed-form virtual-joint model equals matrix structural analysis of the same beams
    /// (3-axis and 5-axis geometry, round and flat sections, rigid and elastic actuators,
    /// points of the cube scaled to 1.2 times its size, all 8 working modes), and `K` is
    /// symmetric positive definite.
    #[test]
    fn fast_path_equals_msa(
        spec in specs(),
        unit in prop::array::uniform3(-1.0f64..1.0),
        mode in 0u32..8,
    ) {
        let model = OrthoglideStiffness::new(spec).unwrap();
        let cube = model.robot().workspace();
        let p = cube.centre()
            + Vector3::from(unit) * (0.6 * cube.edge());
        let Ok(rho) = model.robot().inverse_kinematics(&p, WorkingMode(mode)) else {
            return Ok(());
        };
        let k = model.stiffness(&p, &rho).unwrap();
        let k_msa = msa(&model, &p, &rho);
        prop_assert!(rel(&k, &k_msa) < 1e-6, "relative error {:e}", rel(&k, &k_msa));
        prop_assert!((k - k.transpose()).norm() <= 1e-12 * k.norm());
        prop_assert!(k.cholesky().is_some());
        let (t, t_msa) = (
            TranslationalStiffness::from_cartesian(&k).unwrap(),
            TranslationalStiffness::from_cartesian(&k_msa).unwrap(),
        );
        // eigenvalues move by at most the norm of the perturbation (Weyl): bound them by |K_t|
        prop_assert!((t.min_stiffness - t_msa.min_stiffness).abs() < 1e-6 * t.max_stiffness);
        prop_assert!(t.min_stiffness > 0.0 && t.min_stiffness <= t.max_stiffness);
        // against the eigenvalues of the compliance block of the full inverse
        let range = stiffness_range(&k).unwrap();
        prop_assert!((t.min_stiffness - range.translational_min).abs() < 1e-9 * t.max_stiffness);
        prop_assert!((t.max_stiffness / range.translational_max - 1.0).abs() < 1e-9);
    }

    /// Permuting the axes x -> y -> z (a rotation of the machine onto itself, legs relabelled)
    /// permutes `K`: `K(Q p) = Q K(p) Q^T` for both 3x3 halves.
    #[test]
    fn cyclic_permutation_permutes_k(spec in specs(), unit in prop::array::uniform3(-1.0f64..1.0)) {
        let model = OrthoglideStiffness::new(spec).unwrap();
        let cube = model.robot().workspace();
        let p = cube.centre() + Vector3::from(unit) * (0.5 * cube.edge());
        // Q e_x = e_y, Q e_y = e_z, Q e_z = e_x
        let q = Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        let mut q6 = Matrix6::zeros();
        q6.fixed_view_mut::<3, 3>(ANGULAR, ANGULAR).copy_from(&q);
        q6.fixed_view_mut::<3, 3>(LINEAR, LINEAR).copy_from(&q);
        let k = model.stiffness_at(&p, WorkingMode(0)).unwrap();
        let k_permuted = model.stiffness_at(&(q * p), WorkingMode(0)).unwrap();
        prop_assert!(rel(&k_permuted, &(q6 * k * q6.transpose())) < 1e-9);
    }

    /// `C_t f` equals the translation of the full 6-D deflection `K^-1 (0; f)` (eq. 2.4).
    #[test]
    fn translational_compliance_is_the_force_block_of_k_inverse(
        unit in prop::array::uniform3(-1.0f64..1.0),
        force in prop::array::uniform3(-100.0f64..100.0),
    ) {
        let model = OrthoglideStiffness::assumed_3axis().unwrap();
        let cube = model.robot().workspace();
        let p = cube.centre() + Vector3::from(unit) * (0.5 * cube.edge());
        let k = model.stiffness_at(&p, WorkingMode(0)).unwrap();
        let t = TranslationalStiffness::from_cartesian(&k).unwrap();
        let f = Vector3::from(force);
        let full = deflection(&k, &from_parts(&Vector3::zeros(), &f)).unwrap();
        let delta = t.deflection(&f);
        prop_assert!((delta - full.fixed_rows::<3>(LINEAR)).norm() <= 1e-9 * delta.norm());
        prop_assert!((t.stiffness * t.compliance - Matrix3::identity()).norm() < 1e-9);
    }
}

/// At the isotropic point (`p = 0`, all `rho_i = L`) the translational stiffness has three
/// equal eigenvalues, and so do the 3x3 translational and rotational blocks of `K`, for round
/// and flat sections.
#[test]
fn isotropic_point_is_isotropic() {
    for spec in [assumed(), rectangular(), five_axis()] {
        let model = OrthoglideStiffness::new(spec).unwrap();
        let k = model
            .stiffness_at(&Vector3::zeros(), WorkingMode(0))
            .unwrap();
        let t = TranslationalStiffness::from_cartesian(&k).unwrap();
        assert!(t.max_stiffness / t.min_stiffness - 1.0 < 1e-9, "{t:?}");
        for block in [
            k.fixed_view::<3, 3>(LINEAR, LINEAR).into_owned(),
            k.fixed_view::<3, 3>(ANGULAR, ANGULAR).into_owned(),
        ] {
            let e = block.symmetric_eigenvalues();
            assert!(e.max() / e.min() - 1.0 < 1e-9, "{block}");
        }
    }
}

/// With the foot and the parallelogram made ever stiffer (E and G scaled by `s`), the
/// compliance of `P` under a force tends to the kinematic one, `J k_act^-1 J^T` with the
/// forward kinematic Jacobian `J = A^-1 B` of `Mechanism::jacobians` (`pdot = J rhodot`,
/// actuator forces `tau = J^T f`), and the stiffness with rotations blocked to
/// `J_inv^T k_act J_inv`, `J_inv = B^-1 A`; the error falls as `1/s` (the links' compliance
/// in series with the actuators').
#[test]
fn rigid_links_give_the_kinematic_stiffness() {
    let k_act = 1.2885e8;
    let base = assumed();
    let points = [
        Vector3::zeros(),
        Vector3::new(0.03, -0.05, 0.02),
        base.robot.workspace().q_minus(),
        base.robot.workspace().q_plus(),
    ];
    for p in points {
        let rho = base.robot.inverse_kinematics(&p, WorkingMode(0)).unwrap();
        let jacobians = base.robot.jacobians(&p, &rho).unwrap();
        let forward = jacobians.forward_kinematic().unwrap();
        let inverse = jacobians.inverse_kinematic().unwrap();
        let c_kin = forward * forward.transpose() / k_act;
        let k_kin = inverse.transpose() * inverse * k_act;
        let errors: Vec<(f64, f64)> = [1e4, 1e5, 1e6]
            .iter()
            .map(|s| {
                let m = base.material;
                let material = Material::with_shear_modulus(
                    m.youngs_modulus() * s,
                    m.shear_modulus() * s,
                    m.density(),
                )
                .unwrap();
                let model = OrthoglideStiffness::new(OrthoglideStiffnessSpec {
                    actuator: ActuatorStiffness::Spring { stiffness: k_act },
                    material,
                    ..base
                })
                .unwrap();
                let k = model.stiffness(&p, &rho).unwrap();
                let t = TranslationalStiffness::from_cartesian(&k).unwrap();
                let k_tt = k.fixed_view::<3, 3>(LINEAR, LINEAR).into_owned();
                (
                    (t.compliance - c_kin).norm() / c_kin.norm(),
                    (k_tt - k_kin).norm() / k_kin.norm(),
                )
            })
            .collect();
        for pair in errors.windows(2) {
            for (coarse, fine) in [(pair[0].0, pair[1].0), (pair[0].1, pair[1].1)] {
                let order = coarse / fine;
                assert!((8.0..12.5).contains(&order), "{p:?}: {errors:?}");
            }
        }
        assert!(
            errors[2].0 < 1e-3 && errors[2].1 < 1e-3,
            "{p:?}: {errors:?}"
        );
    }
}

/// The worst-case stiffness is less than half as high at `Q+` and at `Q-` as at the isotropic
/// point, falls monotonically along the diagonal towards the parallel singularity
/// `p = (L/sqrt 6)(1, 1, 1)` (where the three links are coplanar) and vanishes there. (Towards
/// `Q-` it is not monotonic: it first rises by 4 % to a maximum near `0.25 Q-`; see
/// docs/validation/stiffness.md.)
#[test]
fn stiffness_drops_towards_q_minus_and_the_singularity() {
    let model = OrthoglideStiffness::assumed_3axis().unwrap();
    let cube = model.robot().workspace();
    let k_min = |p: Vector3<f64>| {
        model
            .translational_at(&p, WorkingMode(0))
            .unwrap()
            .min_stiffness
    };
    let iso = k_min(Vector3::zeros());
    assert!(k_min(cube.q_plus()) < 0.5 * iso);
    assert!(k_min(cube.q_minus()) < 0.5 * iso);
    let singular = model.robot().link_length() / 6f64.sqrt();
    let along: Vec<f64> = (0..=20)
        .map(|i| k_min(Vector3::repeat(0.999 * singular * f64::from(i) / 20.0)))
        .collect();
    assert!(along.windows(2).all(|w| w[1] < w[0]), "{along:?}");
    assert!(along[20] < 1e-3 * iso, "{along:?}");
    assert!(matches!(
        model.translational_at(&Vector3::repeat(singular), WorkingMode(0)),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
}

/// The assumed model at an interior point of the cube, with its joints.
fn assumed_at_interior_point() -> (OrthoglideStiffness, Vector3<f64>, Vector3<f64>) {
    let model = OrthoglideStiffness::assumed_3axis().unwrap();
    let p = Vector3::new(0.01, 0.02, -0.03);
    let rho = model
        .robot()
        .inverse_kinematics(&p, WorkingMode(0))
        .unwrap();
    (model, p, rho)
}

/// The trait object agrees with the inherent method.
#[test]
fn stiffness_model_trait_is_the_fast_path() {
    let (model, p, rho) = assumed_at_interior_point();
    let via_trait: &dyn StiffnessModel<3> = &model;
    assert_eq!(
        via_trait.cartesian_stiffness(&p, &rho).unwrap(),
        model.stiffness(&p, &rho).unwrap()
    );
}

#[test]
fn invalid_parameters_and_configurations_are_rejected() {
    let flat = Orthoglide::new(
        0.31,
        LegGeometry {
            parallelogram_width: 0.0,
            ..LegGeometry::ORTHOGLIDE_3AXIS
        },
    )
    .unwrap();
    assert!(matches!(
        OrthoglideStiffness::new(OrthoglideStiffnessSpec {
            robot: flat,
            ..assumed()
        }),
        Err(StiffnessError::Parameter(ParameterError { name: "d", .. }))
    ));
    for stiffness in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            OrthoglideStiffness::new(OrthoglideStiffnessSpec {
                actuator: ActuatorStiffness::Spring { stiffness },
                ..assumed()
            }),
            Err(StiffnessError::Parameter(ParameterError {
                name: "k_act",
                ..
            }))
        ));
    }
    let (model, p, rho) = assumed_at_interior_point();
    let shifted = rho + Vector3::new(0.0, 1e-3, 0.0);
    assert!(matches!(
        model.stiffness(&p, &shifted),
        Err(StiffnessError::NotAssembled { leg: 1, .. })
    ));
    assert!(matches!(
        model.msa_structure(&p, &shifted),
        Err(StiffnessError::NotAssembled { leg: 1, .. })
    ));
    assert!(matches!(
        model.stiffness(&Vector3::new(f64::NAN, 0.0, 0.0), &rho),
        Err(StiffnessError::NonFinite { .. })
    ));
    assert!(matches!(
        model.translational_at(&Vector3::repeat(1.0), WorkingMode(0)),
        Err(StiffnessError::Kinematics(
            KinematicsError::Unreachable { .. }
        ))
    ));
    assert!(matches!(
        TranslationalStiffness::from_cartesian(&Matrix6::zeros()),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
}

#[test]
fn public_types_are_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<OrthoglideStiffness>();
    check::<OrthoglideStiffnessSpec>();
    check::<TranslationalStiffness>();
}

/// Parameters round-trip through serde, and deserialization validates them.
#[cfg(feature = "serde")]
#[test]
fn serde_round_trip_validates() {
    let model = OrthoglideStiffness::assumed_3axis().unwrap();
    let json = serde_json::to_string(&model).unwrap();
    let back: OrthoglideStiffness = serde_json::from_str(&json).unwrap();
    // serde_json may round the last bit of a float: compare what the model computes
    let p = Vector3::new(0.01, 0.02, -0.03);
    let k = model.stiffness_at(&p, WorkingMode(0)).unwrap();
    assert!(rel(&back.stiffness_at(&p, WorkingMode(0)).unwrap(), &k) < 1e-12);
    let bad = serde_json::to_string(&OrthoglideStiffnessSpec {
        actuator: ActuatorStiffness::Spring { stiffness: -1.0 },
        ..assumed()
    })
    .unwrap();
    assert!(serde_json::from_str::<OrthoglideStiffness>(&bad).is_err());
    assert!(serde_json::from_str::<OrthoglideStiffnessSpec>(&bad).is_ok());
}

/// The MSA model has the documented 117 unknowns (per leg: actuator 1, foot end 6, four
/// corners 6 each, two revolutes about `y` and four about `n`, 37; plus the platform's 6), 114
/// without actuator springs and 96 without feet and actuator springs.
#[test]
fn msa_structure_has_the_documented_size() {
    let p = Vector3::new(0.01, 0.02, -0.03);
    for (spec, unknowns) in [
        (assumed(), 117),
        (
            OrthoglideStiffnessSpec {
                actuator: ActuatorStiffness::Rigid,
                ..assumed()
            },
            114,
        ),
        (
            OrthoglideStiffnessSpec {
                actuator: ActuatorStiffness::Rigid,
                ..five_axis()
            },
            96,
        ),
    ] {
        let model = OrthoglideStiffness::new(spec).unwrap();
        let rho = model
            .robot()
            .inverse_kinematics(&p, WorkingMode(0))
            .unwrap();
        let (frame, _) = model.msa_structure(&p, &rho).unwrap();
        assert_eq!(frame.dof_count(), unknowns);
    }
}
