//! Skeletons of the hand-written models against those of their descriptions (joint frames of
//! the chain legs: an independent computation of the same points), and every shipped
//! description's skeleton closing on its platform at home.
#![cfg(feature = "serde")]

use std::path::PathBuf;

use pkm_kinematics::chain::OperationalSpace;
use pkm_kinematics::na::{Vector3, Vector6};
use pkm_kinematics::skeleton::{JointKind, Skeletal, Skeleton};
use pkm_kinematics::{
    ChainMechanism, ChainModel, Mechanism, Orthoglide, Prr3, Vector, WorkingMode,
};

fn model(name: &str) -> ChainModel {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../examples/mechanisms/{name}.toml"));
    ChainModel::from_toml_file(&path).unwrap()
}

fn kinds(s: &Skeleton) -> Vec<Vec<JointKind>> {
    s.legs
        .iter()
        .map(|l| l.joints.iter().map(|j| j.kind).collect())
        .collect()
}

fn assert_near(a: &Vector3<f64>, b: &Vector3<f64>, what: &str) {
    assert!((a - b).norm() < 1e-9, "{what}: {a} vs {b}");
}

/// Design I of Table 2.4 (`prr3.toml` has its parameters) at a pose of its workspace.
#[test]
fn prr3_skeleton_matches_its_description() {
    let hand = Prr3::new(1.412, 0.319, 0.620).unwrap();
    let chain = ChainMechanism::<3>::new(model("prr3")).unwrap();
    let x = Vector::<3>::new(0.05, -0.02, 1.0);
    let q = hand.inverse_kinematics(&x, WorkingMode(0)).unwrap();
    let (h, c) = (
        hand.skeleton(&x, &q).unwrap(),
        chain.skeleton(&x, &q).unwrap(),
    );
    assert!(h.planar && c.planar);
    assert_eq!(
        kinds(&h),
        vec![vec![JointKind::P, JointKind::R, JointKind::R]; 3]
    );
    assert_eq!(kinds(&h), kinds(&c));
    for (i, (lh, lc)) in h.legs.iter().zip(&c.legs).enumerate() {
        assert_near(&lh.base, &lc.base, "base");
        assert_near(&lh.end, &lc.end, "end");
        for (jh, jc) in lh.joints.iter().zip(&lc.joints) {
            assert_near(&jh.from, &jc.from, "from");
            assert_near(&jh.to, &jc.to, "to");
            assert_near(&jh.axis, &jc.axis, "axis");
            assert_eq!(jh.actuated, jc.actuated);
        }
        // the bar B_i C_i has length L_b and C_i is r from the platform centre (fig. 2.3)
        let (b, cc) = (lh.joints[1].to, lh.joints[2].to);
        assert!(((cc - b).norm() - 0.620).abs() < 1e-9, "leg {i}");
        assert!(((cc - Vector3::new(x[0], x[1], 0.0)).norm() - 0.319).abs() < 1e-9);
    }
    assert_eq!(h.platform.len(), 3);
}

/// The Orthoglide 3-axis of Tables 4.1-4.3 at a pose off its diagonal: the sliders, joints
/// and platform point of both models coincide (the fixed end of the guide differs: the
/// description puts it at the base origin, the hand model at the end of the stroke).
#[test]
fn orthoglide_skeleton_matches_its_description() {
    let hand = Orthoglide::orthoglide_3axis().unwrap();
    let chain = ChainMechanism::<3>::new(model("orthoglide")).unwrap();
    let x = Vector::<3>::new(0.03, -0.02, 0.05);
    let q = hand.inverse_kinematics(&x, WorkingMode(0)).unwrap();
    let (h, c) = (
        hand.skeleton(&x, &q).unwrap(),
        chain.skeleton(&x, &q).unwrap(),
    );
    assert!(!h.planar && !c.planar);
    let leg = vec![JointKind::P, JointKind::R, JointKind::Pa, JointKind::R];
    assert_eq!(kinds(&h), vec![leg; 3]);
    assert_eq!(kinds(&h), kinds(&c));
    let p = Vector3::new(x[0], x[1], x[2]);
    for (i, (lh, lc)) in h.legs.iter().zip(&c.legs).enumerate() {
        assert_near(
            &lh.joints[0].to,
            &(Vector3::ith(i, 1.0) * q[i]),
            "slider B_i",
        );
        assert_near(&lh.end, &p, "end");
        assert_near(&lc.end, &p, "end (description)");
        for (jh, jc) in lh.joints.iter().zip(&lc.joints).skip(1) {
            assert_near(&jh.from, &jc.from, "from");
            assert_near(&jh.to, &jc.to, "to");
        }
        assert_near(&lh.joints[0].to, &lc.joints[0].to, "slider");
        assert!(lh.joints[0].actuated && lc.joints[0].actuated);
        // the R axes and the parallelogram's hinges are the same lines (up to sign)
        for k in [1, 2, 3] {
            let cross = lh.joints[k].axis.cross(&lc.joints[k].axis).norm();
            assert!(cross < 1e-9, "leg {i} joint {k}");
        }
    }
}

/// Every shipped description at home: each leg's chain of joints ends at its attachment on
/// the platform, placed by the operational space from the pose.
#[test]
fn every_description_closes_on_its_platform_at_home() {
    fn check<const N: usize>(name: &str) {
        let m = ChainMechanism::<N>::new(model(name)).unwrap();
        let x = Vector::<N>::from_fn(|j, _| m.model().home()[j]);
        let q = (0..m.working_mode_count())
            .find_map(|k| m.inverse_kinematics(&x, WorkingMode(k)).ok())
            .unwrap();
        let s = m.skeleton(&x, &q).unwrap();
        assert_eq!(s.planar, m.model().space() == OperationalSpace::Planar);
        assert_eq!(s.legs.len(), N);
        for (i, leg) in s.legs.iter().enumerate() {
            assert_eq!(
                leg.joints.iter().filter(|j| j.actuated).count(),
                1,
                "{name} leg {i}"
            );
            let attachment = m.model().legs()[i].attachment().translation.vector;
            let pose = pose_of(m.model().space(), x.as_slice());
            let target = pose.0 + pose.1 * attachment;
            assert!(
                (leg.end - target).norm() < 1e-8,
                "{name} leg {i}: {} vs {target}",
                leg.end
            );
        }
    }
    check::<3>("prr3");
    check::<3>("rpr3");
    check::<3>("rrr3");
    check::<3>("orthoglide");
    check::<3>("delta");
    check::<3>("linear_delta");
    check::<6>("gough_stewart");
    check::<3>("upu3");
}

/// Platform position and rotation of the operational spaces used by the shipped
/// descriptions (planar, translational, 6-D pose with Z-Y-X angles), written out again.
fn pose_of(
    space: OperationalSpace,
    x: &[f64],
) -> (Vector3<f64>, pkm_kinematics::na::Rotation3<f64>) {
    use pkm_kinematics::na::Rotation3;
    match space {
        OperationalSpace::Planar => (
            Vector3::new(x[0], x[1], 0.0),
            Rotation3::from_axis_angle(&Vector3::z_axis(), x[2]),
        ),
        OperationalSpace::Pose => {
            let v = Vector6::from_column_slice(x);
            (
                Vector3::new(v[0], v[1], v[2]),
                Rotation3::from_axis_angle(&Vector3::z_axis(), v[5])
                    * Rotation3::from_axis_angle(&Vector3::y_axis(), v[4])
                    * Rotation3::from_axis_angle(&Vector3::x_axis(), v[3]),
            )
        }
        _ => (Vector3::new(x[0], x[1], x[2]), Rotation3::identity()),
    }
}
