//! Closed forms for the spherical legs of a pointing mechanism (the wrist's): every joint axis
//! through the platform origin, the actuated revolute first and the last joint turning about
//! the pointing axis, so that the pointing axis `v` stays at a fixed angle from the axis
//! `w(q) = Rot(a, q) w_0` of the first passive joint, which the actuator alone turns (a
//! spherical arc, the rotational counterpart of a distance leg). With two such legs, `v` lies
//! on two cones at fixed `q`: every assembly mode in closed form.

use std::iter::once;

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use super::description::OperationalSpace;
use super::leg::{Leg, Motion, wrap};
use super::model::ChainModel;
use super::shortcut::{Shortcut, samples};
use super::space::Twist;
use crate::mechanisms::wrist::{cone_intersection, pan_tilt};

/// A spherical-arc leg: `angle(w(q), v) = arc`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ArcLeg {
    /// Unit actuated axis `a` (base frame).
    axis: Vector3<f64>,
    /// Unit axis `w_0` of the first passive joint at `q = 0` (base frame).
    mid: Vector3<f64>,
    /// The pointing axis in the leg's end frame.
    pointing: Vector3<f64>,
    /// The angle between `w` and `v` (rad), in `(0, pi)`.
    arc: f64,
}

impl ArcLeg {
    /// `w(q)`, the first passive axis at the actuated angle `q` (rad).
    fn mid_axis(&self, q: f64) -> Vector3<f64> {
        UnitQuaternion::from_scaled_axis(self.axis * q) * self.mid
    }

    /// The unit couple `m = (w x v) / |w x v|` of the leg (zero if `w = +-v`).
    fn couple(&self, v: &Vector3<f64>, q: f64) -> Vector3<f64> {
        let m = self.mid_axis(q).cross(v);
        let n = m.norm();
        if n > 0.0 { m / n } else { m }
    }

    /// The pointing axis `v` of the platform frame `target` of the leg's end.
    pub(crate) fn pointing_axis(&self, target: &Isometry3<f64>) -> Vector3<f64> {
        target.rotation * self.pointing
    }

    /// The actuated angle (rad, in `(-pi, pi]`) that puts `w` at the arc from the pointing
    /// axis `v` with `B >= 0` (`positive`) or `B < 0`: `P sin q + Q cos q = R` from
    /// Rodrigues' formula for `w(q) . v = cos arc`. `Err(deficit)` (rad) when `v` is out of
    /// reach.
    pub(crate) fn inverse(&self, v: &Vector3<f64>, positive: bool) -> Result<f64, f64> {
        let (a, w0) = (self.axis, self.mid);
        let along = a.dot(&w0) * a.dot(v);
        let p = a.cross(&w0).dot(v);
        let q = (w0 - a * a.dot(&w0)).dot(v);
        let r = self.arc.cos() - along;
        let rho = p.hypot(q);
        if rho == 0.0 || r.abs() > rho {
            // w . v spans [along - rho, along + rho]
            let nearest = if r > 0.0 {
                (along + rho).min(1.0).acos()
            } else {
                (along - rho).max(-1.0).acos()
            };
            let gap = (self.arc - nearest).abs();
            return Err(if gap == 0.0 { f64::MIN_POSITIVE } else { gap });
        }
        let phi = p.atan2(q);
        let half = (r / rho).acos();
        let roots = [wrap(phi + half), wrap(phi - half)];
        Ok(roots
            .into_iter()
            .find(|&q| (self.couple(v, q).dot(&a) >= 0.0) == positive)
            .unwrap_or(roots[0]))
    }

    /// Loop closure of the leg (rad): `angle(w(q), v) - arc`.
    pub(crate) fn closure(&self, v: &Vector3<f64>, q: f64) -> f64 {
        self.mid_axis(q).dot(v).clamp(-1.0, 1.0).acos() - self.arc
    }

    /// The row of `A` (platform twists) and the entry of `B`: the unit couple `m` paired with
    /// the platform's angular velocities and with the actuated axis.
    pub(crate) fn actuation(&self, v: &Vector3<f64>, q: f64, twists: &[Twist]) -> ([f64; 6], f64) {
        let m = self.couple(v, q);
        let mut row = [0.0; 6];
        for (j, t) in twists.iter().enumerate() {
            row[j] = m.dot(&t.fixed_rows::<3>(0));
        }
        (row, m.dot(&self.axis))
    }
}

/// The arc leg of `leg`, if it is one (checked at the six generic configurations of the
/// shortcut recognizer): a pointing space; the actuated revolute first, then a passive
/// revolute; every joint origin and the end at the base origin; the last coordinate a
/// revolute about the pointing axis; a constant angle, neither 0 nor `pi`, between the first
/// passive axis and the pointing axis.
pub(crate) fn recognize(leg: &Leg, space: OperationalSpace, l: f64) -> Option<ArcLeg> {
    let n = leg.coordinate_count();
    if space != OperationalSpace::Pointing || leg.actuated != 0 || leg.spherical_end || n < 2 {
        return None;
    }
    let revolute = |k: usize| match leg.coordinates[k].motion {
        Motion::Revolute(axis) => Some(axis),
        _ => None,
    };
    let (a, w, last) = (revolute(0)?, revolute(1)?, revolute(n - 1)?);
    let pointing = leg.attachment.rotation.inverse() * Vector3::x();
    let mut arc: Option<f64> = None;
    for q in samples(leg, l) {
        let (pre, end) = leg.frames(&q);
        if pre[..n]
            .iter()
            .chain(once(&end))
            .any(|f| f.translation.vector.norm() > 1e-12 * l)
        {
            return None;
        }
        let v = end.rotation * pointing;
        if (pre[n - 1].rotation * last - v).norm() > 1e-12 {
            return None;
        }
        let here = (pre[1].rotation * w).dot(&v).clamp(-1.0, 1.0).acos();
        match arc {
            None => arc = Some(here),
            Some(value) if (value - here).abs() > 1e-12 => return None,
            Some(_) => {}
        }
    }
    let arc = arc.filter(|&value| value > 1e-9 && value < std::f64::consts::PI - 1e-9)?;
    Some(ArcLeg {
        axis: leg.base.rotation * a,
        mid: leg.base.rotation * leg.coordinates[0].after.rotation * w,
        pointing,
        arc,
    })
}

/// Every assembly mode of a pointing mechanism of two arc legs at the actuated joints `q`:
/// `v` on the cones `angle(w_i(q_i), v) = arc_i`, at most two directions, as `(pan, tilt)`
/// (tilt in `[-pi/2, pi/2]`; the legs leave the spin about `v` free). `None` when the model
/// is not such a mechanism or the cones coincide.
pub(crate) fn assembly_modes(model: &ChainModel, q: &[f64]) -> Option<Vec<[f64; 2]>> {
    if model.space() != OperationalSpace::Pointing || model.legs().len() != 2 || q.len() != 2 {
        return None;
    }
    let arc = |i: usize| match model.legs()[i].shortcut {
        Some(Shortcut::Arc(leg)) => Some(leg),
        _ => None,
    };
    let (first, second) = (arc(0)?, arc(1)?);
    let directions = cone_intersection(
        &first.mid_axis(q[0]),
        &second.mid_axis(q[1]),
        first.arc.cos(),
        second.arc.cos(),
    )
    .ok()?;
    directions
        .iter()
        .map(|v| pan_tilt(v).ok().map(|x| [x[0], x[1]]))
        .collect()
}
