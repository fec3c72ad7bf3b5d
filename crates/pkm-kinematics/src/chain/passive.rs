//! Passive coordinates in closed form, for the legs whose passive joints split into a group
//! that places the leg's end point and a group that only turns the end frame about that
//! point: the distance legs (PRR, RRR, the parallelogram legs of the Orthoglide and the Delta),
//! the telescopic legs (RPR, UPS, UPU) and the spherical legs of a pointing mechanism.
//!
//! Given the actuated coordinate, the leg's passive coordinates are solved by the classical
//! sub-problems of Paden and Kahan (Murray, Li and Sastry 1994, sec. 3.3.2):
//! * **position**: the passive coordinates whose motion moves the end point `C` (at most two,
//!   adjacent, about axes through one pivot point `O`; a parallelogram only as the last one)
//!   take the vector `u` from `O` to `C` at zero onto the target's `C - O`: one rotation,
//!   `Rot(a, phi) u = v` (sub-problem 1), or two, `Rot(a_1, phi_1) Rot(a_2, phi_2) u = v`
//!   (sub-problem 2, two solutions: the one of least `phi_1^2 + phi_2^2`, the one the numeric
//!   solver reaches from its zero start);
//! * **orientation**: the revolutes about axes through `C` (at most two, adjacent, the leg's
//!   last coordinates) then close the end frame's rotation: the rotation about one axis
//!   nearest to the remaining one (a quaternion projection), or sub-problem 1 on the second
//!   axis, then the first.
//!
//! Everything else of the leg (the actuated joint, fixed placements) is walked through as
//! given. A leg's structure is recognized numerically at construction ([`recognize`]), and
//! the closed form is kept only if it closes the leg at six generic configurations; at run
//! time a result that does not close the leg (a configuration that is not assembled) falls
//! back to the numeric least-squares solver (see [`Leg`]).

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use super::leg::{Leg, LegCoordinates, Motion, wrap};
use super::shortcut::samples;

/// The closed-form passive solver of one leg (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ClosedPassive {
    /// The coordinates that move the end point (`pivots` of them), in chain order.
    pivot: [usize; 2],
    pivots: usize,
    /// The revolutes about axes through the end point (`orients` of them), in chain order.
    orient: [usize; 2],
    orients: usize,
    /// Axis of each pivot coordinate in the joint frame of the first one (pivots at zero).
    pivot_axes: [Vector3<f64>; 2],
    /// `C - O` in the joint frame of the first pivot coordinate, all passive coordinates at
    /// zero, as `u_0 + q_a u_1` (linear in the actuated coordinate `q_a`, which is 0 unless
    /// the actuator is a prismatic joint after the pivot).
    arm: (Vector3<f64>, Vector3<f64>),
}

/// The angle `phi` of the rotation about the unit `axis` that takes `u` nearest to `v`
/// (exactly onto it when both make the same angle with the axis): Paden-Kahan sub-problem 1.
fn rotation_onto(axis: &Vector3<f64>, u: &Vector3<f64>, v: &Vector3<f64>) -> f64 {
    let u_perp = u - axis * axis.dot(u);
    let v_perp = v - axis * axis.dot(v);
    axis.dot(&u_perp.cross(&v_perp)).atan2(u_perp.dot(&v_perp))
}

/// The angle `psi` of the rotation about the unit `axis` nearest to `rotation` (largest
/// `|<q, (cos psi/2, sin psi/2 axis)>|` between the unit quaternions).
fn angle_about(axis: &Vector3<f64>, rotation: &UnitQuaternion<f64>) -> f64 {
    let q = rotation.quaternion();
    2.0 * axis.dot(&q.imag()).atan2(q.w)
}

/// The pairs `(phi_1, phi_2)` with `Rot(a_1, phi_1) Rot(a_2, phi_2) u = v` for unit axes
/// `a_1`, `a_2` not parallel (Paden-Kahan sub-problem 2): two, one (tangent) or none.
fn two_rotations_onto(
    a1: &Vector3<f64>,
    a2: &Vector3<f64>,
    u: &Vector3<f64>,
    v: &Vector3<f64>,
) -> Option<[(f64, f64); 2]> {
    let c = a1.dot(a2);
    let normal = a1.cross(a2);
    let det = 1.0 - c * c;
    if det <= 1e-12 {
        return None;
    }
    // z = Rot(a_2, phi_2) u = Rot(a_1, -phi_1) v = alpha a_1 + beta a_2 + gamma a_1 x a_2
    let alpha = (a1.dot(v) - c * a2.dot(u)) / det;
    let beta = (a2.dot(u) - c * a1.dot(v)) / det;
    let gamma2 = (u.norm_squared() - alpha * alpha - beta * beta - 2.0 * alpha * beta * c) / det;
    let gamma = gamma2.max(0.0).sqrt();
    let solution = |g: f64| {
        let z = a1 * alpha + a2 * beta + normal * g;
        (rotation_onto(a1, &z, v), rotation_onto(a2, u, &z))
    };
    Some([solution(gamma), solution(-gamma)])
}

/// The frames of a leg walked from its base, coordinate after coordinate.
struct Walk<'a> {
    /// The joint frame of coordinate `next` (the end frame once every coordinate is walked).
    frame: Isometry3<f64>,
    next: usize,
    /// The joint frames of the coordinates walked so far.
    pre: &'a mut [Isometry3<f64>; super::MAX_LEG_COORDINATES],
}

impl<'a> Walk<'a> {
    fn new(leg: &Leg, pre: &'a mut [Isometry3<f64>; super::MAX_LEG_COORDINATES]) -> Self {
        Self {
            frame: leg.base,
            next: 0,
            pre,
        }
    }

    /// Walks over the coordinates before `to` at the values `q`.
    fn to(&mut self, leg: &Leg, q: &LegCoordinates, to: usize) {
        while self.next < to {
            let c = &leg.coordinates[self.next];
            self.pre[self.next] = self.frame;
            self.frame = c.advance(&self.frame, q[self.next]);
            self.next += 1;
        }
    }
}

impl ClosedPassive {
    /// The coordinates of `leg` with the actuated one at `actuated` and the passive ones in
    /// closed form for the end frame `target` (not checked: see [`Leg`]), with the end frame
    /// there and the joint frames written to `pre` (as [`Leg::frames`] gives them).
    pub(crate) fn solve(
        &self,
        leg: &Leg,
        target: &Isometry3<f64>,
        actuated: f64,
        pre: &mut [Isometry3<f64>; super::MAX_LEG_COORDINATES],
    ) -> Option<(LegCoordinates, Isometry3<f64>)> {
        let mut q = leg.coordinates_from(&[]);
        q.values_mut()[leg.actuated] = actuated;
        let mut walk = Walk::new(leg, pre);
        if self.pivots > 0 {
            let first = self.pivot[0];
            walk.to(leg, &q, first);
            let frame = walk.frame;
            let v = frame
                .inverse_transform_vector(&(target.translation.vector - frame.translation.vector));
            let u = self.arm.0 + self.arm.1 * actuated;
            if self.pivots == 1 {
                q.values_mut()[first] = wrap(rotation_onto(&self.pivot_axes[0], &u, &v));
            } else {
                let [s, t] = two_rotations_onto(&self.pivot_axes[0], &self.pivot_axes[1], &u, &v)?;
                let size = |(a, b): (f64, f64)| wrap(a).powi(2) + wrap(b).powi(2);
                let (a, b) = if size(t) < size(s) { t } else { s };
                q.values_mut()[first] = wrap(a);
                q.values_mut()[self.pivot[1]] = wrap(b);
            }
        }
        if self.orients > 0 {
            let first = self.orient[0];
            walk.to(leg, &q, first);
            let last = &leg.coordinates[self.orient[self.orients - 1]];
            // the rotation left for the orientation group, before its last fixed placement
            let rest =
                walk.frame.rotation.inverse() * target.rotation * last.after.rotation.inverse();
            let axis = |k: usize| match leg.coordinates[k].motion {
                Motion::Revolute(axis) => Some(axis),
                _ => None,
            };
            let b1 = axis(first)?;
            if self.orients == 1 {
                q.values_mut()[first] = wrap(angle_about(&b1, &rest));
            } else {
                let second = self.orient[1];
                let b2 = axis(second)?;
                let between = leg.coordinates[first].after.rotation;
                let psi1 = rotation_onto(&b1, &(between * b2), &(rest * b2));
                let turn = UnitQuaternion::from_scaled_axis(b1 * psi1);
                let psi2 = angle_about(&b2, &(between.inverse() * turn.inverse() * rest));
                q.values_mut()[first] = wrap(psi1);
                q.values_mut()[second] = wrap(psi2);
            }
        }
        walk.to(leg, &q, leg.coordinate_count());
        Some((q, walk.frame))
    }
}

/// The closed-form passive solver of `leg` (length scale `l`, m), if its structure is one of
/// [`ClosedPassive`]'s and the closed form closes the leg at six generic configurations.
pub(crate) fn recognize(leg: &Leg, l: f64) -> Option<ClosedPassive> {
    let n = leg.coordinate_count();
    let a = leg.actuated;
    // which passive coordinates move the end point, the same at every sample
    let mut moves: Option<[bool; super::MAX_LEG_COORDINATES]> = None;
    for q in samples(leg, l) {
        let (jac, _, _) = leg.twists(&q);
        let here: [bool; super::MAX_LEG_COORDINATES] = std::array::from_fn(|k| {
            k < n && k != a && jac.fixed_view::<3, 1>(3, k).norm() > 1e-9 * l.max(1.0)
        });
        match moves {
            None => moves = Some(here),
            Some(m) if m != here => return None,
            Some(_) => {}
        }
    }
    let moves = moves?;
    let pivot: Vec<usize> = (0..n).filter(|&k| moves[k]).collect();
    let orient: Vec<usize> = (0..n).filter(|&k| k != a && !moves[k]).collect();
    let adjacent = |ks: &[usize]| ks.windows(2).all(|w| w[1] == w[0] + 1);
    let angular_pivot = pivot
        .iter()
        .enumerate()
        .all(|(i, &k)| match leg.coordinates[k].motion {
            Motion::Revolute(_) => true,
            Motion::Parallelogram { .. } => i + 1 == pivot.len(),
            Motion::Prismatic(_) => false,
        });
    let revolute_orient = orient
        .iter()
        .all(|&k| matches!(leg.coordinates[k].motion, Motion::Revolute(_)));
    if pivot.len() > 2
        || orient.len() > 2
        || !adjacent(&pivot)
        || !adjacent(&orient)
        || !angular_pivot
        || !revolute_orient
        || (leg.spherical_end && !orient.is_empty())
        || orient.last().is_some_and(|&k| k + 1 != n)
        || matches!((pivot.last(), orient.first()), (Some(p), Some(o)) if p > o)
    {
        return None;
    }
    // besides the two groups, the chain holds only the actuated coordinate
    let mut form = ClosedPassive {
        pivot: [0; 2],
        pivots: pivot.len(),
        orient: [0; 2],
        orients: orient.len(),
        pivot_axes: [Vector3::zeros(); 2],
        arm: (Vector3::zeros(), Vector3::zeros()),
    };
    form.pivot[..pivot.len()].copy_from_slice(&pivot);
    form.orient[..orient.len()].copy_from_slice(&orient);
    if let Some(&first) = pivot.first() {
        let arm = |q_a: f64| {
            let mut q = leg.coordinates_from(&[]);
            q.values_mut()[a] = q_a;
            let (pre, end) = leg.frames(&q);
            (
                pre[first].inverse_transform_vector(
                    &(end.translation.vector - pre[first].translation.vector),
                ),
                pre,
            )
        };
        let (u0, pre) = arm(0.0);
        let (u1, _) = arm(1.0);
        form.arm = (u0, u1 - u0);
        for (i, &k) in pivot.iter().enumerate() {
            let axis = match leg.coordinates[k].motion {
                Motion::Revolute(axis) | Motion::Parallelogram { axis, .. } => axis,
                Motion::Prismatic(_) => return None,
            };
            form.pivot_axes[i] = (pre[first].rotation.inverse() * pre[k].rotation) * axis;
        }
    }
    // the closed form must close the leg where the leg is assembled
    let closes = samples(leg, l).all(|q| {
        let (_, target) = leg.frames(&q);
        let mut pre = [Isometry3::identity(); super::MAX_LEG_COORDINATES];
        form.solve(leg, &target, q[a], &mut pre)
            .is_some_and(|(solved, end)| {
                // the frames walked are the leg's at the solution
                if (pre, end) != leg.frames(&solved) {
                    return false;
                }
                let e = leg.closure_error(&solved, &target);
                let (rot, pos) = (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm());
                pos <= 1e-9 * l && (leg.spherical_end || rot <= 1e-9)
            })
    });
    closes.then_some(form)
}
