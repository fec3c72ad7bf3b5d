//! Mechanism drawings of the studies: a kinematic [`Skeleton`] turned into the report's
//! [`Drawing`] (pkm-report knows no mechanism), and the drawings the reports show: the
//! Table 2.4 designs at their home posture with their regular workspace, the Orthoglide at a
//! placement with its path.

use pkm_kinematics::na::Vector3;
use pkm_kinematics::skeleton::{JointKind, Skeletal, Skeleton};
use pkm_kinematics::{Mechanism, Vector, WorkingMode};
use pkm_report::drawing::{Drawing, DrawnJoint, DrawnLeg, JointSymbol, Overlay};

use crate::error::Result;

/// Vertices of the polygons that stand for circles in drawings.
const CIRCLE_VERTICES: usize = 72;

fn point(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn symbol(kind: JointKind) -> JointSymbol {
    match kind {
        JointKind::R => JointSymbol::Revolute,
        JointKind::P => JointSymbol::Prismatic,
        JointKind::U => JointSymbol::Universal,
        JointKind::S => JointSymbol::Spherical,
        JointKind::C => JointSymbol::Cylindrical,
        JointKind::Pa => JointSymbol::Parallelogram,
    }
}

/// The drawing of `skeleton` titled `title`, without overlays.
#[must_use]
pub fn drawing(title: &str, skeleton: &Skeleton) -> Drawing {
    Drawing {
        title: title.to_owned(),
        planar: skeleton.planar,
        legs: skeleton
            .legs
            .iter()
            .map(|leg| DrawnLeg {
                base: point(&leg.base),
                joints: leg
                    .joints
                    .iter()
                    .map(|j| DrawnJoint {
                        symbol: symbol(j.kind),
                        from: point(&j.from),
                        to: point(&j.to),
                        axis: point(&j.axis),
                        actuated: j.actuated,
                    })
                    .collect(),
                end: point(&leg.end),
            })
            .collect(),
        platform: skeleton.platform.iter().map(point).collect(),
        tool: skeleton.tool.map(|[a, b]| [point(&a), point(&b)]),
        overlays: Vec::new(),
    }
}

/// The drawing of `mechanism` at the pose `x` in working mode `mode` (its joint positions
/// from the inverse kinematics).
///
/// # Errors
/// Those of [`Mechanism::inverse_kinematics`] and [`Skeletal::skeleton`].
pub fn drawing_at<const N: usize, M: Mechanism<N> + Skeletal<N>>(
    title: &str,
    mechanism: &M,
    x: &Vector<N>,
    mode: WorkingMode,
) -> Result<Drawing> {
    let q = mechanism.inverse_kinematics(x, mode)?;
    Ok(drawing(title, &mechanism.skeleton(x, &q)?))
}

/// A closed polygon standing for the circle of `radius` (m) about `centre` in the base
/// `x y` plane.
#[must_use]
pub fn circle(name: &str, centre: [f64; 2], radius: f64) -> Overlay {
    Overlay {
        name: name.to_owned(),
        points: (0..CIRCLE_VERTICES)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / CIRCLE_VERTICES as f64;
                [
                    centre[0] + radius * t.cos(),
                    centre[1] + radius * t.sin(),
                    0.0,
                ]
            })
            .collect(),
        closed: true,
    }
}

/// The Orthoglide (`robot`, working mode 0) with the tool point at the start of `path` placed
/// by `placement` (`x, y, z, phi, theta, psi` in m and rad, eq. 4.3), the placed path
/// overlaid.
///
/// # Errors
/// [`crate::ThesisError::Kinematics`] for a non-finite placement or a start out of reach.
pub fn placed_path(
    title: &str,
    robot: &pkm_kinematics::Orthoglide,
    path: &pkm_pathplace::PathSamples,
    placement: &[f64; 6],
) -> Result<Drawing> {
    let frame = pkm_pathplace::placement_of(placement)?;
    let points: Vec<Vector3<f64>> = path
        .states()
        .iter()
        .map(|s| frame.point_to_base(&s.x))
        .collect();
    let start = points.first().copied().unwrap_or_else(|| frame.origin());
    let mut d = drawing_at(title, robot, &start, WorkingMode(0))?;
    d.overlays.push(Overlay {
        name: "placed path".to_owned(),
        points: without_collinear(&points).iter().map(point).collect(),
        closed: false,
    });
    Ok(d)
}

/// `points` without the interior points that lie on the segment of their neighbours (the
/// samples along a straight stretch of a path draw nothing the stretch's ends do not).
fn without_collinear(points: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    let mut out: Vec<Vector3<f64>> = Vec::with_capacity(points.len());
    for (k, p) in points.iter().enumerate() {
        let straight = match (out.last(), points.get(k + 1)) {
            (Some(a), Some(b)) => {
                let (u, v) = (p - a, b - p);
                u.cross(&v).norm() <= 1e-9 * u.norm() * v.norm() && u.dot(&v) > 0.0
            }
            _ => false,
        };
        if !straight {
            out.push(*p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collinear_samples_are_dropped_and_corners_kept() {
        let p = |x: f64, y: f64| Vector3::new(x, y, 0.0);
        let path = [
            p(0.0, 0.0),
            p(0.5, 0.0),
            p(1.0, 0.0),
            p(1.0, 0.5),
            p(1.0, 1.0),
            p(0.0, 1.0),
        ];
        assert_eq!(
            without_collinear(&path),
            vec![p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)]
        );
    }
}
