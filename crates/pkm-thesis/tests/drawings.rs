//! Mechanism drawings put each joint where the kinematics say: the SVG's joint symbols, read
//! back through each view's projection, against the closed-form joint positions of the 3-PRR
//! (fig. 2.3) and of the Orthoglide (fig. 3.28).

use pkm_kinematics::na::{Vector2, Vector3};
use pkm_kinematics::{Mechanism, Orthoglide, Prr3, WorkingMode};
use pkm_report::drawing::{ReadJoint, read_joints};
use pkm_report::svg::overflowing_text;
use pkm_thesis::drawings::{circle, drawing_at};

/// Largest rounding of a drawn coordinate (0.01 px) in m, for the scale of `view`.
fn tolerance(svg: &str, view: &str) -> f64 {
    let at = svg.find(&format!("data-view=\"{view}\"")).unwrap();
    let rest = &svg[at..];
    let start = rest.find("data-scale=\"").unwrap() + 12;
    let scale: f64 = rest[start..start + rest[start..].find('"').unwrap()]
        .parse()
        .unwrap();
    0.006 / scale
}

fn find<'a>(joints: &'a [ReadJoint], view: &str, leg: usize, joint: usize) -> &'a ReadJoint {
    joints
        .iter()
        .find(|j| j.view == view && j.leg == leg && j.joint == joint)
        .unwrap_or_else(|| panic!("no joint {leg}.{joint} in the {view} view"))
}

/// Design I of Table 2.4 at a pose off home: the slider `B_i = A_i + rho_i a_i` (its guide
/// from `A_i`), the revolute joints at `B_i` and `C_i = P + r e_i` (eq. 2.18, fig. 2.3).
#[test]
fn the_3prr_drawing_puts_each_joint_where_the_kinematics_say() {
    let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
    let x = Vector3::new(0.05, -0.02, 1.0);
    let mode = WorkingMode(0);
    let q = robot.inverse_kinematics(&x, mode).unwrap();
    let mut d = drawing_at("3-PRR, design I", &robot, &x, mode).unwrap();
    d.overlays
        .push(circle("regular workspace", [0.05, -0.02], 0.11));
    let svg = d.to_svg(640.0, 560.0);
    assert!(
        overflowing_text(&svg).is_empty(),
        "{:?}",
        overflowing_text(&svg)
    );
    let joints = read_joints(&svg);
    assert_eq!(joints.len(), 9, "three joints per leg, one view");
    let tol = tolerance(&svg, "top");
    let near = |read: [f64; 2], p: Vector2<f64>| {
        (read[0] - p.x).abs() <= tol && (read[1] - p.y).abs() <= tol
    };
    for i in 0..3 {
        let a = robot.base_vertex(i);
        let b = a + robot.actuator_direction(i) * q[i];
        let c = Vector2::new(x[0], x[1]) + robot.platform_direction(i, x[2]) * 0.319;
        let slider = find(&joints, "top", i, 0);
        assert!(slider.kind == "P" && slider.actuated);
        assert!(near(slider.to, b), "B_{i}: {:?} vs {b}", slider.to);
        assert!(near(slider.from.unwrap(), a), "A_{i}");
        let (rb, rc) = (find(&joints, "top", i, 1), find(&joints, "top", i, 2));
        assert!(rb.kind == "R" && !rb.actuated && rc.kind == "R");
        assert!(
            near(rb.to, b) && near(rc.to, c),
            "C_{i}: {:?} vs {c}",
            rc.to
        );
    }
}

/// The Orthoglide 3-axis at a pose off its diagonal: the sliders `B_i = rho_i e_i` and the
/// platform point `P`, recovered in 3-D from the top `(x, y)`, front `(x, z)` and side `(y, z)`
/// views, and seen in the isometric view where its projection puts them.
#[test]
fn the_orthoglide_drawing_puts_each_joint_where_the_kinematics_say() {
    let robot = Orthoglide::orthoglide_3axis().unwrap();
    let p = Vector3::new(0.03, -0.02, 0.05);
    let mode = WorkingMode(0);
    let rho = robot.inverse_kinematics(&p, mode).unwrap();
    let d = drawing_at("Orthoglide 3-axis", &robot, &p, mode).unwrap();
    let svg = d.to_svg(720.0, 640.0);
    assert!(
        overflowing_text(&svg).is_empty(),
        "{:?}",
        overflowing_text(&svg)
    );
    let joints = read_joints(&svg);
    assert_eq!(joints.len(), 4 * 12, "four joints per leg, four views");
    let tol = tolerance(&svg, "top");
    let in_3d = |leg: usize, joint: usize| {
        let (top, front, side) = (
            find(&joints, "top", leg, joint),
            find(&joints, "front", leg, joint),
            find(&joints, "side", leg, joint),
        );
        // x and y twice, z twice: the views agree with each other
        assert!((top.to[0] - front.to[0]).abs() <= 2.0 * tol);
        assert!((top.to[1] - side.to[0]).abs() <= 2.0 * tol);
        assert!((front.to[1] - side.to[1]).abs() <= 2.0 * tol);
        Vector3::new(top.to[0], top.to[1], front.to[1])
    };
    let iso_u = Vector3::new(-1.0, 1.0, 0.0) / 2f64.sqrt();
    let iso_v = Vector3::new(-1.0, -1.0, 2.0) / 6f64.sqrt();
    for i in 0..3 {
        let b = Vector3::ith(i, 1.0) * rho[i];
        let slider = find(&joints, "front", i, 0);
        assert!(slider.kind == "P" && slider.actuated);
        assert!(
            (in_3d(i, 0) - b).norm() <= 2.0 * tol,
            "B_{i}: {} vs {b}",
            in_3d(i, 0)
        );
        assert_eq!(find(&joints, "top", i, 2).kind, "Pa");
        assert!((in_3d(i, 3) - p).norm() <= 2.0 * tol, "P via leg {i}");
        let iso = find(&joints, "isometric", i, 0);
        assert!(
            (iso.to[0] - iso_u.dot(&b)).abs() <= tol && (iso.to[1] - iso_v.dot(&b)).abs() <= tol
        );
    }
}
