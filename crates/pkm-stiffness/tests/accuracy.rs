//! Accuracy indices (2.52)-(2.54) against brute-force definitions.

use nalgebra::{Matrix6, Vector3, Vector6};
use pkm_kinematics::ParameterError;
use pkm_kinematics::{Prr3, WorkingMode};
use pkm_stiffness::six_vector::{ANGULAR, LINEAR, from_parts};
use pkm_stiffness::{
    AccuracyRequirements, Prr3Stiffness, StiffnessError, deflection, planar_stiffness,
    stiffness_range,
};
use proptest::prelude::*;

/// A random symmetric positive definite 6x6 matrix with physical-looking scales (rows
/// `(rot_x, rot_y, rot_z, x, y, z)`).
fn spd(seed: [f64; 21]) -> Matrix6<f64> {
    let mut l = Matrix6::zeros();
    let mut it = seed.iter();
    for i in 0..6 {
        for j in 0..=i {
            l[(i, j)] = *it.next().unwrap() + if i == j { 2.0 } else { 0.0 };
        }
    }
    let scale = Matrix6::from_diagonal(&Vector6::new(10.0, 10.0, 10.0, 1e3, 1e3, 1e3));
    scale * l * l.transpose() * scale
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(32)))]

    /// k_xy^min is |F| / |delta_xy| minimized over the direction of an in-plane force (2.54a);
    /// k_z and k_phi_z are the loads over the deflections they cause (2.54b-c).
    #[test]
    fn planar_indices_match_their_definitions(seed in proptest::array::uniform21(-1.0f64..1.0)) {
        let k = spd(seed);
        let idx = planar_stiffness(&k).unwrap();
        let brute = (0..3600)
            .map(|s| {
                let t = s as f64 * std::f64::consts::PI / 1800.0;
                let d = deflection(&k, &from_parts(&Vector3::zeros(), &Vector3::new(t.cos(), t.sin(), 0.0))).unwrap();
                1.0 / d.fixed_rows::<2>(LINEAR).norm()
            })
            .fold(f64::INFINITY, f64::min);
        prop_assert!((idx.k_xy_min / brute - 1.0).abs() < 1e-5);
        let dz = deflection(&k, &from_parts(&Vector3::zeros(), &Vector3::new(0.0, 0.0, 100.0))).unwrap();
        prop_assert!((idx.k_z / (100.0 / dz[LINEAR + 2]) - 1.0).abs() < 1e-12);
        let dphi = deflection(&k, &from_parts(&Vector3::new(0.0, 0.0, 100.0), &Vector3::zeros())).unwrap();
        prop_assert!((idx.k_phi_z / (100.0 / dphi[ANGULAR + 2]) - 1.0).abs() < 1e-12);
        // K delta = F
        let f = Vector6::new(0.1, 0.2, -0.3, 1.0, -2.0, 3.0);
        prop_assert!((k * deflection(&k, &f).unwrap() - f).norm() < 1e-9 * f.norm());
    }

    /// The 6-D worst and best stiffness bound |F|/|delta_t| over random force directions.
    #[test]
    fn stiffness_range_bounds_random_directions(
        seed in proptest::array::uniform21(-1.0f64..1.0),
        dirs in proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), 20),
    ) {
        let k = spd(seed);
        let range = stiffness_range(&k).unwrap();
        for d in dirs {
            let u = Vector3::from(d);
            if u.norm() < 1e-3 { continue; }
            let u = u.normalize();
            let t = deflection(&k, &from_parts(&Vector3::zeros(), &u)).unwrap();
            let kt = 1.0 / t.fixed_rows::<3>(LINEAR).norm();
            prop_assert!(kt >= range.translational_min * (1.0 - 1e-9));
            prop_assert!(kt <= range.translational_max * (1.0 + 1e-9));
            let r = deflection(&k, &from_parts(&u, &Vector3::zeros())).unwrap();
            let kr = 1.0 / r.fixed_rows::<3>(ANGULAR).norm();
            prop_assert!(kr >= range.rotational_min * (1.0 - 1e-9));
            prop_assert!(kr <= range.rotational_max * (1.0 + 1e-9));
        }
    }
}

#[test]
fn requirements_as_constraints() {
    let req = AccuracyRequirements::thesis();
    let [kxy, kz, kphi] = req.thresholds();
    assert_eq!((kxy, kz), (1e6, 1e5));
    // erratum 11: tau_z = 100 N m over delta_phi_z = 1 deg
    assert!((kphi - 100.0 * 180.0 / std::f64::consts::PI).abs() < 1e-9);
    let model =
        Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620).unwrap(), 0.026, 0.023).unwrap();
    let idx = model
        .planar_stiffness_at(&Vector3::new(0.0, 0.0, 0.7), WorkingMode(0))
        .unwrap();
    let g = req.constraints(&idx);
    assert_eq!(req.satisfied(&idx), g.iter().all(|&v| v <= 0.0));
    assert!((g[0] - (1.0 - idx.k_xy_min / 1e6)).abs() < 1e-15);
    // 0, and 1e-300 beyond the stiffness domain (`constraints` divided by it to -inf)
    for k in [0.0, 1e-300, 1e300] {
        assert!(matches!(
            AccuracyRequirements::new(1e6, k, 1.0),
            Err(StiffnessError::Parameter(ParameterError {
                name: "k_z_min",
                ..
            }))
        ));
    }
}

#[test]
fn singular_stiffness_is_an_error() {
    let mut k = Matrix6::identity();
    k[(ANGULAR + 2, ANGULAR + 2)] = 0.0;
    assert!(matches!(
        planar_stiffness(&k),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
    assert!(matches!(
        deflection(&Matrix6::identity(), &Vector6::repeat(f64::NAN)),
        Err(StiffnessError::NonFinite { what: "wrench", .. })
    ));
}

/// Ill-conditioned but Cholesky-factorable stiffness matrices (condition numbers up to
/// 1e19, scales from 1e-300 to 1e300): `stiffness_range` gives positive finite stiffnesses or refuses the matrix, never a
/// negative or infinite one (issue 19: it returned negative stiffnesses).
#[test]
fn stiffness_range_of_an_ill_conditioned_matrix_is_positive_or_an_error() {
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut uniform = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let (mut refused, mut accepted) = (0, 0);
    for _ in 0..2000 {
        let q = nalgebra::Matrix6::from_fn(|_, _| uniform()).qr().q();
        let exponents = nalgebra::Vector6::from_fn(|i, _| -(i as f64) * (3.0 + 0.8 * uniform()));
        let s = nalgebra::Matrix6::from_diagonal(&exponents.map(|e| 10f64.powf(e)));
        let k = q * s * q.transpose() * 10f64.powf(300.0 * uniform());
        let k = 0.5 * (k + k.transpose());
        match stiffness_range(&k) {
            Ok(range) => {
                accepted += 1;
                for v in [
                    range.translational_min,
                    range.translational_max,
                    range.rotational_min,
                    range.rotational_max,
                ] {
                    assert!(v.is_finite() && v > 0.0, "{range:?} for {k}");
                }
            }
            Err(_) => refused += 1,
        }
    }
    assert!(
        accepted > 0 && refused > 0,
        "{accepted} accepted, {refused} refused"
    );
}
