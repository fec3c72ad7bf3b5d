//! Fuzz of pkm-stiffness: materials, cross-sections and beams; the 3-PRR and Orthoglide
//! stiffness models at adversarial poses and section radii; the accuracy indices, the
//! deflection and the natural frequencies of adversarial matrices. Each call: no panic, no
//! hang, finite-or-error.

use pkm_fuzz::strategies::{around, float, near, positive, vec3};
use pkm_fuzz::{check, config};
use pkm_kinematics::na::{Matrix3, Matrix6, Vector3, Vector6};
use pkm_kinematics::{Prr3, WorkingMode};
use pkm_stiffness::six_vector::LINEAR;
use pkm_stiffness::{
    AccuracyRequirements, Beam, CrossSection, Material, OrthoglideStiffness, Prr3Stiffness,
    SectionShape, deflection, natural_frequencies, planar_stiffness, stiffness_range,
};
use proptest::prelude::*;

/// A 6 x 6 matrix: `A A^T` scaled by `scale` (symmetric positive semi-definite, of any
/// conditioning and magnitude), or arbitrary entries.
fn matrix6() -> impl Strategy<Value = Matrix6<f64>> {
    prop_oneof![
        (prop::collection::vec(-2.0..2.0_f64, 36), float()).prop_map(|(a, scale)| {
            let a = Matrix6::from_row_slice(&a);
            a * a.transpose() * scale
        }),
        prop::collection::vec(float(), 36).prop_map(|a| Matrix6::from_row_slice(&a)),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn materials_sections_beams(
        material in [near(2.1e11), near(0.3), near(7850.0)],
        shape in (0_usize..3, positive(), positive()),
        length in positive(),
    ) {
        check("Material::new", &material, move || {
            Material::new(material[0], material[1], material[2])
                .map(|m| (m.youngs_modulus(), m.shear_modulus(), m.density()))
        })?;
        let shape = match shape.0 {
            0 => SectionShape::SolidCircle { radius: shape.1 },
            1 => SectionShape::Tube { outer_radius: shape.1, inner_radius: shape.2 },
            _ => SectionShape::Rectangle { width: shape.1, height: shape.2 },
        };
        check("CrossSection::new", &shape, move || {
            CrossSection::new(shape).map(|s| (s.area(), s.i_y(), s.i_z(), s.torsion_constant()))
        })?;
        check("Beam::new", &(material, shape, length), move || {
            let beam = Beam::new(length, CrossSection::new(shape)?, Material::steel())?;
            Ok::<_, pkm_stiffness::StiffnessError>((beam.mass(), beam.compliance(), beam.stiffness()))
        })?;
    }

    #[test]
    fn prr3_stiffness(
        radii in [near(0.026), near(0.023)],
        x in vec3(around(-0.3, 0.3)),
        mode in 0_u32..8,
    ) {
        let input = (radii, x, mode);
        let x = Vector3::from(x);
        let mode = WorkingMode(mode);
        check("Prr3Stiffness::stiffness_at", &input, move || {
            Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620)?, radii[0], radii[1])?.stiffness_at(&x, mode)
        })?;
        check("Prr3Stiffness::planar_stiffness_at", &input, move || {
            Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620)?, radii[0], radii[1])?
                .planar_stiffness_at(&x, mode)
        })?;
    }

    #[test]
    fn orthoglide_stiffness(p in vec3(around(-0.1, 0.1)), force in vec3(-1e3..1e3_f64)) {
        let input = (p, force);
        let (p, f) = (Vector3::from(p), Vector3::from(force));
        check("OrthoglideStiffness::stiffness_at", &input, move || {
            OrthoglideStiffness::assumed_3axis()?.stiffness_at(&p, WorkingMode(0))
        })?;
        // the deflection is a plain product: a finite force gives a finite deflection
        check("OrthoglideStiffness::translational_at", &input, move || {
            let t = OrthoglideStiffness::assumed_3axis()?.translational_at(&p, WorkingMode(0))?;
            Ok::<_, pkm_stiffness::StiffnessError>((t.deflection(&f), t))
        })?;
    }

    #[test]
    fn accuracy_indices_and_frequencies(
        k in matrix6(),
        wrench in prop::array::uniform6(float()),
        masses in prop::array::uniform3(positive()),
        thresholds in vec3(positive()),
    ) {
        check("stiffness_range", &k, move || stiffness_range(&k))?;
        check("planar_stiffness", &k, move || planar_stiffness(&k))?;
        let w = Vector6::from(wrench);
        check("deflection", &(k, wrench), move || deflection(&k, &w))?;
        check("AccuracyRequirements::constraints", &(k, thresholds), move || {
            let r = AccuracyRequirements::new(thresholds[0], thresholds[1], thresholds[2])?;
            Ok::<_, pkm_stiffness::StiffnessError>(r.constraints(&planar_stiffness(&k)?))
        })?;
        let m = Matrix3::from_diagonal(&Vector3::from(masses));
        // the translational block, against three masses
        let k3 = k.fixed_view::<3, 3>(LINEAR, LINEAR).into_owned();
        check("natural_frequencies", &(k3, masses), move || natural_frequencies(&k3, &m))?;
    }
}
