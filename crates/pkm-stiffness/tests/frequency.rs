//! Natural frequencies (2.9)-(2.11) on spring-mass systems with known answers.

use nalgebra::{DMatrix, Matrix2, Matrix6};
use pkm_kinematics::ParameterError;
use pkm_stiffness::six_vector::{ANGULAR, LINEAR};
use pkm_stiffness::{StiffnessError, natural_frequencies};

/// Two equal masses m in a chain ground-k-m-k-m: omega^2 = (3 -+ sqrt 5)/2 k/m
/// (e.g. Thomson, Theory of vibration, sec. 5.1).
#[test]
fn two_mass_chain() {
    let (k, m) = (2.0e5, 3.0);
    let stiffness = Matrix2::new(2.0 * k, -k, -k, k);
    let mass = Matrix2::new(m, 0.0, 0.0, m);
    let modes = natural_frequencies(&stiffness, &mass).unwrap();
    let expected =
        [(3.0 - 5f64.sqrt()) / 2.0, (3.0 + 5f64.sqrt()) / 2.0].map(|c| (c * k / m).sqrt());
    for (w, e) in modes.angular_frequencies.iter().zip(expected) {
        assert!((w / e - 1.0).abs() < 1e-12, "{w} vs {e}");
    }
    assert!((modes.first_frequency() - expected[0] / (2.0 * std::f64::consts::PI)).abs() < 1e-9);
    // K phi = omega^2 M phi, phi^T M phi = I
    let kd = DMatrix::from_column_slice(2, 2, stiffness.as_slice());
    let md = DMatrix::from_column_slice(2, 2, mass.as_slice());
    let phi = &modes.shapes;
    let w2 = DMatrix::from_diagonal(&modes.angular_frequencies.map(|w| w * w));
    assert!((&kd * phi - &md * phi * w2).norm() < 1e-9 * kd.norm());
    assert!((phi.transpose() * &md * phi - DMatrix::identity(2, 2)).norm() < 1e-12);
}

/// A rigid platform of mass m and principal inertia J on a diagonal 6x6 Cartesian stiffness:
/// omega_i = sqrt(k_i / m_i); a coupled, non-diagonal mass matrix is checked by the residual.
/// Rows `(rot_x, rot_y, rot_z, x, y, z)` (pkm_stiffness::six_vector).
#[test]
fn platform_on_diagonal_stiffness_and_coupled_mass() {
    let k = [2e4, 3e4, 5e4, 4e6, 9e6, 1e6];
    let m = [0.01, 0.02, 0.03, 2.0, 2.0, 2.0];
    let kk = Matrix6::from_diagonal(&k.into());
    let mm = Matrix6::from_diagonal(&m.into());
    let modes = natural_frequencies(&kk, &mm).unwrap();
    let mut expected: Vec<f64> = k.iter().zip(m).map(|(k, m)| (k / m).sqrt()).collect();
    expected.sort_by(f64::total_cmp);
    for (w, e) in modes.angular_frequencies.iter().zip(&expected) {
        assert!((w / e - 1.0).abs() < 1e-12);
    }
    // a point mass off the reference point couples translation and rotation
    let (y, rot_z) = (LINEAR + 1, ANGULAR + 2);
    let mut coupled = mm;
    let arm = 0.05 * 2.0;
    coupled[(y, rot_z)] = arm;
    coupled[(rot_z, y)] = arm;
    coupled[(rot_z, rot_z)] += 0.05 * 0.05 * 2.0;
    let modes = natural_frequencies(&kk, &coupled).unwrap();
    for (i, w) in modes.angular_frequencies.iter().enumerate() {
        let phi = modes.shapes.column(i);
        let phi6 = nalgebra::Vector6::from_iterator(phi.iter().copied());
        assert!((kk * phi6 - w * w * coupled * phi6).norm() < 1e-6 * kk.norm() * phi6.norm());
    }
}

#[test]
fn rigid_body_mode_has_zero_frequency() {
    let k = 1e4;
    let stiffness = Matrix2::new(k, -k, -k, k); // two masses joined by a spring, free in space
    let mass = Matrix2::new(1.0, 0.0, 0.0, 1.0);
    let modes = natural_frequencies(&stiffness, &mass).unwrap();
    assert!(modes.angular_frequencies[0].abs() < 1e-6);
    assert!((modes.angular_frequencies[1] - (2.0 * k).sqrt()).abs() < 1e-9);
}

#[test]
fn invalid_inputs() {
    let k = Matrix2::new(1.0, 0.0, 0.0, 1.0);
    assert!(matches!(
        natural_frequencies(&k, &Matrix2::new(1.0, 0.0, 0.0, -1.0)),
        Err(StiffnessError::NotPositiveDefinite {
            what: "mass matrix",
            ..
        })
    ));
    assert!(matches!(
        natural_frequencies(&k, &DMatrix::<f64>::identity(3, 3)),
        Err(StiffnessError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        natural_frequencies(&Matrix2::new(1.0, 2.0, 0.0, 1.0), &k),
        Err(StiffnessError::Parameter(ParameterError { .. }))
    ));
    assert!(matches!(
        natural_frequencies(&Matrix2::new(-5.0, 0.0, 0.0, 1.0), &k),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
    assert!(matches!(
        natural_frequencies(&Matrix2::new(f64::NAN, 0.0, 0.0, 1.0), &k),
        Err(StiffnessError::NonFinite { .. })
    ));
}
