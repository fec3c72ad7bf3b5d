//! Beams, sections and chains of beams: (2.35) and its analytic consequences.

use nalgebra::{Isometry3, Matrix6, SMatrix, Vector3};
use pkm_kinematics::ParameterError;
use pkm_stiffness::six_vector::{ANGULAR, LINEAR};
use pkm_stiffness::{
    Beam, CrossSection, FrameStructure, JointAxis, Leg, LegElement, Material, SectionShape,
    StiffnessError, VjmModel,
};

/// A beam's local degrees of freedom `[theta_x, theta_y, theta_z, u, v, w]`: their indices in
/// the workspace order (angular first).
const DOFS: [usize; 6] = [
    ANGULAR,
    ANGULAR + 1,
    ANGULAR + 2,
    LINEAR,
    LINEAR + 1,
    LINEAR + 2,
];

fn steel_beam(length: f64, radius: f64) -> Beam {
    Beam::new(
        length,
        CrossSection::solid_circle(radius).unwrap(),
        Material::steel(),
    )
    .unwrap()
}

fn rel(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// Eq. (2.35) term by term for a solid circle, with erratum 9 (G = E/(2(1+nu)),
/// I_y = I_z = pi r^4/4, I_x = I_y + I_z).
#[test]
fn cantilever_compliance_is_eq_2_35() {
    let [tx, ty, tz, u, v, w] = DOFS;
    let (l, r) = (0.62, 0.026);
    let pi = std::f64::consts::PI;
    let (e, g) = (210e9, 210e9 / (2.0 * 1.3));
    let (a, i) = (pi * r * r, pi * r.powi(4) / 4.0);
    let c = steel_beam(l, r).compliance();
    let expect = [
        ((u, u), l / (e * a)),
        ((v, v), l.powi(3) / (3.0 * e * i)),
        ((v, tz), l * l / (2.0 * e * i)),
        ((w, w), l.powi(3) / (3.0 * e * i)),
        ((w, ty), -l * l / (2.0 * e * i)),
        ((tx, tx), l / (g * 2.0 * i)),
        ((ty, ty), l / (e * i)),
        ((tz, tz), l / (e * i)),
    ];
    let mut rebuilt = Matrix6::zeros();
    for ((r, s), v) in expect {
        assert!((c[(r, s)] / v - 1.0).abs() < 1e-14, "C[{r},{s}]");
        rebuilt[(r, s)] = v;
        rebuilt[(s, r)] = v;
    }
    assert!(rel(&c, &rebuilt) < 1e-14);
    assert!(rel(&(c * steel_beam(l, r).stiffness()), &Matrix6::identity()) < 1e-12);
}

/// Issue check: a single cantilever as a VJM chain reproduces (2.35) exactly.
#[test]
fn single_cantilever_as_vjm_chain() {
    let beam = steel_beam(0.4, 0.015);
    let leg = Leg::new(vec![
        LegElement::Fixed(Isometry3::translation(0.4, 0.0, 0.0)),
        LegElement::Spring6 {
            compliance: beam.compliance(),
        },
    ])
    .unwrap();
    assert!(rel(&leg.spring_compliance(), &beam.compliance()) < 1e-15);
    assert!(rel(&leg.cartesian_stiffness().unwrap(), &beam.stiffness()) < 1e-12);
}

/// Issue check: two collinear beams of the same section in series are one beam of the summed
/// length (analytic series compliance).
#[test]
fn two_collinear_beams_are_one_long_beam() {
    let (l1, l2, r) = (0.3, 0.5, 0.01);
    let leg = Leg::new(vec![
        LegElement::Fixed(Isometry3::translation(l1, 0.0, 0.0)),
        LegElement::Spring6 {
            compliance: steel_beam(l1, r).compliance(),
        },
        LegElement::Fixed(Isometry3::translation(l2, 0.0, 0.0)),
        LegElement::Spring6 {
            compliance: steel_beam(l2, r).compliance(),
        },
    ])
    .unwrap();
    let whole = steel_beam(l1 + l2, r).compliance();
    assert!(rel(&leg.spring_compliance(), &whole) < 1e-12);
}

/// An L-shaped frame (beam 1 along x, beam 2 along y) under a tip force F_z: by hand,
/// delta_z / F_z = (L1^3 + L2^3) / (3 E I) + L1 L2^2 / (G J) (bending of both, torsion of
/// beam 1 by the moment F_z L2). VJM and MSA reproduce it, and agree on the whole matrix.
#[test]
fn l_frame_matches_hand_formula_and_msa() {
    let w = DOFS[5];
    let (l1, l2, r) = (0.4, 0.25, 0.012);
    let section = CrossSection::solid_circle(r).unwrap();
    let steel = Material::steel();
    let turn = Isometry3::rotation(Vector3::z() * std::f64::consts::FRAC_PI_2);
    let leg = Leg::new(vec![
        LegElement::Fixed(Isometry3::translation(l1, 0.0, 0.0)),
        LegElement::Spring6 {
            compliance: steel_beam(l1, r).compliance(),
        },
        LegElement::Fixed(turn),
        LegElement::Fixed(Isometry3::translation(l2, 0.0, 0.0)),
        LegElement::Spring6 {
            compliance: steel_beam(l2, r).compliance(),
        },
    ])
    .unwrap();
    let c = leg.spring_compliance();
    let ei = steel.youngs_modulus() * section.i_y();
    let gj = steel.shear_modulus() * section.torsion_constant();
    let hand = (l1.powi(3) + l2.powi(3)) / (3.0 * ei) + l1 * l2 * l2 / gj;
    assert!((c[(w, w)] / hand - 1.0).abs() < 1e-12);

    let mut frame = FrameStructure::new();
    let root = frame.ground(Vector3::zeros()).unwrap();
    let corner = frame.free_node(Vector3::new(l1, 0.0, 0.0)).unwrap();
    let tip = frame.free_node(Vector3::new(l1, l2, 0.0)).unwrap();
    frame
        .beam(root, corner, section, steel, Vector3::z())
        .unwrap();
    frame
        .beam(corner, tip, section, steel, Vector3::z())
        .unwrap();
    let k_msa = frame.condensed_stiffness(tip).unwrap();
    assert!(rel(&leg.cartesian_stiffness().unwrap(), &k_msa) < 1e-9);
}

/// The 12x12 element is symmetric, has exactly 6 zero eigenvalues, and those are the rigid
/// motions of the element.
#[test]
fn frame_element_has_six_rigid_modes() {
    let beam = steel_beam(0.7, 0.02);
    let k = beam.element_stiffness();
    assert!((k - k.transpose()).norm() == 0.0);
    let l = beam.length();
    for mode in 0..6 {
        // rigid twist (rotation; translation) of the root, applied to both nodes
        let mut twist = nalgebra::Vector6::zeros();
        twist[mode] = 1.0;
        let w = twist.fixed_rows::<3>(ANGULAR).into_owned();
        let t = twist.fixed_rows::<3>(LINEAR).into_owned();
        let tip = t + w.cross(&Vector3::new(l, 0.0, 0.0));
        let mut u = SMatrix::<f64, 12, 1>::zeros();
        for (node, translation) in [(0, t), (6, tip)] {
            u.fixed_rows_mut::<3>(node + ANGULAR).copy_from(&w);
            u.fixed_rows_mut::<3>(node + LINEAR).copy_from(&translation);
        }
        assert!((k * u).norm() < 1e-6 * k.norm(), "rigid mode {mode}");
    }
    let eig = nalgebra::SymmetricEigen::new(k).eigenvalues;
    let zeros = eig.iter().filter(|v| v.abs() < 1e-9 * eig.amax()).count();
    assert_eq!(zeros, 6);
}

/// Issue check: bending stiffness scales as r^4 and axial stiffness as r^2, and all as E.
#[test]
fn beam_stiffness_scaling() {
    let [tx, ty, tz, u, v, w] = DOFS;
    let (k1, k2) = (
        steel_beam(0.5, 0.01).stiffness(),
        steel_beam(0.5, 0.02).stiffness(),
    );
    for (i, j, power) in [
        (u, u, 2),
        (v, v, 4),
        (w, w, 4),
        (tx, tx, 4),
        (ty, ty, 4),
        (tz, tz, 4),
        (v, tz, 4),
    ] {
        let ratio = k2[(i, j)] / k1[(i, j)];
        assert!((ratio / 2f64.powi(power) - 1.0).abs() < 1e-12, "K[{i},{j}]");
    }
    let stiff = Material::new(420e9, 0.3, 7850.0).unwrap();
    let k3 = Beam::new(0.5, CrossSection::solid_circle(0.01).unwrap(), stiff)
        .unwrap()
        .stiffness();
    assert!(rel(&k3, &(2.0 * k1)) < 1e-12);
}

/// Section formulas: a thin tube against its limit, a square's Saint-Venant constant
/// (0.1406 a^4, Timoshenko & Goodier), rectangles' second moments.
#[test]
fn section_properties() {
    let pi = std::f64::consts::PI;
    let (ro, t) = (0.05, 1e-4);
    let tube = CrossSection::new(SectionShape::Tube {
        outer_radius: ro,
        inner_radius: ro - t,
    })
    .unwrap();
    let r_mean = ro - t / 2.0;
    assert!((tube.area() / (2.0 * pi * r_mean * t) - 1.0).abs() < 1e-6);
    assert!((tube.torsion_constant() / (2.0 * pi * r_mean.powi(3) * t) - 1.0).abs() < 1e-5);
    let a = 0.03;
    let square = CrossSection::new(SectionShape::Rectangle {
        width: a,
        height: a,
    })
    .unwrap();
    assert!((square.torsion_constant() / (0.1406 * a.powi(4)) - 1.0).abs() < 5e-3);
    let rect = CrossSection::new(SectionShape::Rectangle {
        width: 0.04,
        height: 0.01,
    })
    .unwrap();
    assert!((rect.i_z() - 0.01 * 0.04f64.powi(3) / 12.0).abs() < 1e-20);
    assert!((rect.i_y() - 0.04 * 0.01f64.powi(3) / 12.0).abs() < 1e-20);
    // a thin strip: J -> a b^3 / 3
    let strip = CrossSection::new(SectionShape::Rectangle {
        width: 1.0,
        height: 0.001,
    })
    .unwrap();
    assert!((strip.torsion_constant() / (1e-9 / 3.0) - 1.0).abs() < 1e-3);
}

#[test]
fn invalid_parameters_are_rejected() {
    assert!(matches!(
        CrossSection::new(SectionShape::Tube {
            outer_radius: 0.01,
            inner_radius: 0.02
        }),
        Err(StiffnessError::Parameter(ParameterError {
            name: "inner_radius",
            ..
        }))
    ));
    assert!(matches!(
        Material::new(210e9, 0.5, 7850.0),
        Err(StiffnessError::Parameter(ParameterError { name: "nu", .. }))
    ));
    assert!(matches!(
        Material::new(-1.0, 0.3, 7850.0),
        Err(StiffnessError::Parameter(ParameterError { name: "E", .. }))
    ));
    assert!(matches!(
        Beam::new(
            0.0,
            CrossSection::solid_circle(0.01).unwrap(),
            Material::steel()
        ),
        Err(StiffnessError::Parameter(ParameterError { name: "L", .. }))
    ));
    let not_pd = Matrix6::from_diagonal_element(-1.0);
    assert!(matches!(
        Leg::new(vec![LegElement::Spring6 { compliance: not_pd }]),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
    assert!(matches!(
        Leg::new(vec![LegElement::Spring1 {
            joint: JointAxis::prismatic(Vector3::x_axis()),
            stiffness: -3.0
        }]),
        Err(StiffnessError::Parameter(ParameterError { .. }))
    ));
    // legs that do not meet
    let beam = steel_beam(0.5, 0.01);
    let leg = |x: f64| {
        Leg::new(vec![
            LegElement::Fixed(Isometry3::translation(x, 0.0, 0.0)),
            LegElement::Spring6 {
                compliance: beam.compliance(),
            },
        ])
        .unwrap()
    };
    assert!(matches!(
        VjmModel::new(vec![leg(0.5), leg(0.6)]),
        Err(StiffnessError::LegsDisconnected { leg: 1, .. })
    ));
    // a leg rigid in a direction it constrains: only a 1-dof spring, no passive joint
    let rigid = Leg::new(vec![LegElement::Spring1 {
        joint: JointAxis::prismatic(Vector3::x_axis()),
        stiffness: 1e6,
    }])
    .unwrap();
    assert!(matches!(
        rigid.cartesian_stiffness(),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
    // a frame whose condensation leaves a mechanism: a hinged bar with a free end node
    let mut frame = FrameStructure::new();
    let ground = frame.ground(Vector3::zeros()).unwrap();
    let hinge = frame
        .joint(ground, JointAxis::revolute(Vector3::z_axis()), None)
        .unwrap();
    let mid = frame.free_node(Vector3::new(0.5, 0.0, 0.0)).unwrap();
    let tip = frame.free_node(Vector3::new(1.0, 0.0, 0.0)).unwrap();
    let section = CrossSection::solid_circle(0.01).unwrap();
    frame
        .beam(hinge, mid, section, Material::steel(), Vector3::z())
        .unwrap();
    frame
        .beam(mid, tip, section, Material::steel(), Vector3::z())
        .unwrap();
    assert!(frame.condensed_stiffness(tip).is_ok());
    assert!(frame.condensed_stiffness(mid).is_ok());
    assert!(matches!(
        frame.condensed_stiffness(hinge),
        Err(StiffnessError::Parameter(ParameterError { .. }))
    ));
    let lonely = frame.free_node(Vector3::new(2.0, 0.0, 0.0)).unwrap();
    assert!(lonely != tip);
    assert!(matches!(
        frame.condensed_stiffness(tip),
        Err(StiffnessError::NotPositiveDefinite { .. })
    ));
}

/// A leg whose only compliance is a 1-dof actuator spring, the other directions released by
/// passive joints (an RPR-like bar): K_i = k u u^T exactly, although S_theta has rank 1.
#[test]
fn leg_with_rank_one_compliance() {
    let k_act = 3e6;
    let z = Vector3::z_axis();
    let leg = Leg::new(vec![
        LegElement::Passive {
            joint: JointAxis::revolute(z),
            value: 0.3,
        },
        LegElement::Passive {
            joint: JointAxis::revolute(Vector3::y_axis()),
            value: 0.0,
        },
        LegElement::Passive {
            joint: JointAxis::revolute(Vector3::x_axis()),
            value: 0.0,
        },
        LegElement::Actuated {
            joint: JointAxis::prismatic(Vector3::x_axis()),
            value: 0.8,
        },
        LegElement::Spring1 {
            joint: JointAxis::prismatic(Vector3::x_axis()),
            stiffness: k_act,
        },
        LegElement::Passive {
            joint: JointAxis::revolute(z),
            value: 0.0,
        },
        LegElement::Passive {
            joint: JointAxis::revolute(Vector3::y_axis()),
            value: 0.0,
        },
    ])
    .unwrap();
    let k = leg.cartesian_stiffness().unwrap();
    let u = Vector3::new(0.3f64.cos(), 0.3f64.sin(), 0.0);
    let mut expected = Matrix6::zeros();
    expected
        .fixed_view_mut::<3, 3>(LINEAR, LINEAR)
        .copy_from(&(k_act * u * u.transpose()));
    assert!(rel(&k, &expected) < 1e-9, "{k}");
}
