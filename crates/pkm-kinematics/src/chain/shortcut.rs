//! Closed-form sub-solvers for the legs whose end stays at a fixed distance from a point
//! moved by the actuator alone (PRR, RRR, PUS, RUS, legs with parallelograms), or at the
//! actuated length from a fixed point (RPR, UPS), and for the spherical legs of a pointing
//! mechanism ([`ArcLeg`]): their inverse kinematics, loop closure and actuation wrench without
//! iterations.
//!
//! A leg is recognized numerically at construction ([`recognize`]), at six generic
//! configurations; the tests check the sub-solvers against the generic numeric path.

use nalgebra::{Isometry3, Vector3};

use super::arc::{self, ArcLeg};
use super::description::OperationalSpace;
use super::leg::{Leg, LegCoordinates, Motion, wrap};
use super::space::Twist;

/// The path of the point `E` that the actuator carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Carrier {
    /// `E(q) = origin + q axis` (prismatic actuator).
    Line {
        origin: Vector3<f64>,
        axis: Vector3<f64>,
    },
    /// `E(q) = centre + Rot(axis, q) radius` (revolute actuator).
    Circle {
        centre: Vector3<f64>,
        axis: Vector3<f64>,
        radius: Vector3<f64>,
    },
}

impl Carrier {
    pub(crate) fn point(&self, q: f64) -> Vector3<f64> {
        match *self {
            Self::Line { origin, axis } => origin + axis * q,
            Self::Circle {
                centre,
                axis,
                radius,
            } => centre + nalgebra::UnitQuaternion::from_scaled_axis(axis * q) * radius,
        }
    }

    /// Velocity of the point `c`, rigidly carried, per unit actuator rate.
    fn velocity(&self, c: &Vector3<f64>) -> Vector3<f64> {
        match *self {
            Self::Line { axis, .. } => axis,
            Self::Circle { centre, axis, .. } => axis.cross(&(c - centre)),
        }
    }
}

/// A closed-form leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shortcut {
    /// A leg that holds its end point (see [`PointLeg`]).
    Point(PointLeg),
    /// A spherical leg that holds the pointing axis at an angle (see [`ArcLeg`]).
    Arc(ArcLeg),
}

impl Shortcut {
    /// The actuated coordinate that closes the leg on its platform frame `target` with
    /// `B >= 0` (`positive`) or `B < 0`; `Err(deficit)` (m, or rad for an arc leg) when out
    /// of reach.
    pub(crate) fn inverse(&self, target: &Isometry3<f64>, positive: bool) -> Result<f64, f64> {
        match self {
            Self::Point(leg) => leg.inverse(&target.translation.vector, positive),
            Self::Arc(leg) => leg.inverse(&leg.pointing_axis(target), positive),
        }
    }

    /// Loop closure of the leg (m, or rad for an arc leg).
    pub(crate) fn closure(&self, target: &Isometry3<f64>, q: f64) -> f64 {
        match self {
            Self::Point(leg) => leg.closure(&target.translation.vector, q),
            Self::Arc(leg) => leg.closure(&leg.pointing_axis(target), q),
        }
    }

    /// The row of `A` (platform twists taken at the leg's end) and the entry of `B`.
    pub(crate) fn actuation(
        &self,
        target: &Isometry3<f64>,
        q: f64,
        twists: &[Twist],
    ) -> ([f64; 6], f64) {
        match self {
            Self::Point(leg) => leg.actuation(&target.translation.vector, q, twists),
            Self::Arc(leg) => leg.actuation(&leg.pointing_axis(target), q, twists),
        }
    }
}

/// A leg that holds its end point `C`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum PointLeg {
    /// The end `C` stays at `length` from the point `E(q)` of the carrier.
    Distance { carrier: Carrier, length: f64 },
    /// `C = anchor + (q + offset) s` with `s` a unit vector free to turn about `anchor`.
    Telescopic { anchor: Vector3<f64>, offset: f64 },
}

impl PointLeg {
    /// Unit vector from the leg's reference point (`E` or the anchor) to `c`, and the
    /// distance.
    fn direction(&self, c: &Vector3<f64>, q: f64) -> (Vector3<f64>, f64) {
        let d = match self {
            Self::Distance { carrier, .. } => c - carrier.point(q),
            Self::Telescopic { anchor, .. } => c - anchor,
        };
        let n = d.norm();
        (if n > 0.0 { d / n } else { d }, n)
    }

    /// The actuated coordinate that places the leg's end at `c` with `B >= 0` (`positive`)
    /// or `B < 0`; `Err(deficit)` (m) when out of reach.
    pub(crate) fn inverse(&self, c: &Vector3<f64>, positive: bool) -> Result<f64, f64> {
        match *self {
            Self::Telescopic { anchor, offset } => {
                let r = (c - anchor).norm();
                Ok(if positive { r - offset } else { -r - offset })
            }
            Self::Distance {
                carrier: Carrier::Line { origin, axis },
                length,
            } => {
                let w = c - origin;
                let along = axis.dot(&w);
                let perp2 = (w.norm_squared() - along * along).max(0.0);
                let disc = length * length - perp2;
                if disc < 0.0 {
                    return Err(perp2.sqrt() - length);
                }
                // B = u . axis = (along - q) / L: the + root has B < 0
                Ok(if positive {
                    along - disc.sqrt()
                } else {
                    along + disc.sqrt()
                })
            }
            Self::Distance {
                carrier:
                    carrier @ Carrier::Circle {
                        centre,
                        axis,
                        radius,
                    },
                length,
            } => {
                let r_par = axis.dot(&radius);
                let a = radius - axis * r_par;
                let b = axis.cross(&a);
                let d = c - centre - axis * r_par;
                let (da, db) = (d.dot(&a), d.dot(&b));
                let rho = da.hypot(db);
                let k = 0.5 * (d.norm_squared() + a.norm_squared() - length * length);
                let psi = db.atan2(da);
                if rho == 0.0 || k.abs() > rho {
                    let nearest = if k > 0.0 {
                        psi
                    } else {
                        psi + std::f64::consts::PI
                    };
                    let gap = (c - carrier.point(nearest)).norm() - length;
                    return Err(if gap == 0.0 { f64::MIN_POSITIVE } else { gap });
                }
                let half = (k / rho).acos();
                let roots = [wrap(psi + half), wrap(psi - half)];
                let b_of = |q: f64| {
                    let (u, _) = self.direction(c, q);
                    u.dot(&carrier.velocity(c))
                };
                let pick = roots
                    .into_iter()
                    .find(|&q| (b_of(q) >= 0.0) == positive)
                    .unwrap_or(roots[0]);
                Ok(pick)
            }
        }
    }

    /// Loop closure of the leg (m): `|C - E(q)| - L`, or `|C - anchor| - |q + offset|`.
    pub(crate) fn closure(&self, c: &Vector3<f64>, q: f64) -> f64 {
        let (_, distance) = self.direction(c, q);
        match *self {
            Self::Distance { length, .. } => distance - length,
            Self::Telescopic { offset, .. } => distance - (q + offset).abs(),
        }
    }

    /// The row of `A` (platform twists taken at `c`) and the entry of `B`: the unit force
    /// along the line from the reference point to `c`.
    pub(crate) fn actuation(&self, c: &Vector3<f64>, q: f64, twists: &[Twist]) -> ([f64; 6], f64) {
        let (u, _) = self.direction(c, q);
        let mut row = [0.0; 6];
        for (j, t) in twists.iter().enumerate() {
            row[j] = u.dot(&t.fixed_rows::<3>(3));
        }
        let b = match self {
            Self::Distance { carrier, .. } => u.dot(&carrier.velocity(c)),
            Self::Telescopic { offset, .. } => {
                if q + offset >= 0.0 {
                    1.0
                } else {
                    -1.0
                }
            }
        };
        (row, b)
    }
}

/// Six deterministic generic configurations of `leg` (angles in about `[-2, 2]` rad,
/// lengths in about `[0.1, 0.9] l`).
pub(crate) fn samples(leg: &Leg, l: f64) -> impl Iterator<Item = LegCoordinates> + '_ {
    (0..6).map(move |j| {
        let values: [f64; super::MAX_LEG_COORDINATES] = std::array::from_fn(|m| {
            let t = (0.9 + 1.7 * m as f64 + 2.3 * j as f64).sin();
            if m < leg.coordinate_count() && !leg.is_angular(m) {
                l * (0.5 + 0.4 * t)
            } else {
                2.0 * t
            }
        });
        leg.coordinates_from(&values[..leg.coordinate_count()])
    })
}

/// The closed-form sub-solver of `leg`, if its structure is one of [`Shortcut`]'s.
pub(crate) fn recognize(leg: &Leg, space: OperationalSpace, l: f64) -> Option<Shortcut> {
    distance_leg(leg, space, l)
        .or_else(|| telescopic_leg(leg, l))
        .map(Shortcut::Point)
        .or_else(|| arc::recognize(leg, space, l).map(Shortcut::Arc))
}

fn distance_leg(leg: &Leg, space: OperationalSpace, l: f64) -> Option<PointLeg> {
    if leg.actuated != 0 || leg.coordinate_count() < 2 {
        return None;
    }
    let first = &leg.coordinates[0];
    let carrier = match first.motion {
        Motion::Prismatic(axis) => Carrier::Line {
            origin: (leg.base * nalgebra::Point3::from(first.after.translation.vector)).coords,
            axis: leg.base.rotation * axis,
        },
        Motion::Revolute(axis) => Carrier::Circle {
            centre: leg.base.translation.vector,
            axis: leg.base.rotation * axis,
            radius: leg.base.rotation * first.after.translation.vector,
        },
        Motion::Parallelogram { .. } => return None,
    };
    let mut length = None;
    for q in samples(leg, l) {
        let (jac, pre, end) = leg.twists(&q);
        let c = end.translation.vector;
        let e = pre[1].translation.vector;
        let here = (c - e).norm();
        let expected = carrier.point(q[0]);
        if (expected - e).norm() > 1e-12 * l || here < 1e-9 * l {
            return None;
        }
        match length {
            None => length = Some(here),
            Some(len) if (len - here).abs() > 1e-12 * len.max(l) => return None,
            Some(_) => {}
        }
        // the passive joints must move C over the sphere (or the circle of a planar leg)
        let mut gram = nalgebra::Matrix3::zeros();
        for k in 1..leg.coordinate_count() {
            let v: Vector3<f64> = jac.fixed_view::<3, 1>(3, k).into_owned();
            gram += v * v.transpose();
        }
        let eig = gram.symmetric_eigenvalues();
        let top = eig.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let rank = eig
            .iter()
            .filter(|v| v.abs() > 1e-9 * top.max(f64::MIN_POSITIVE))
            .count();
        let planar_ok =
            space == OperationalSpace::Planar && rank == 1 && (c - e).z.abs() < 1e-12 * l;
        if !(rank >= 2 || planar_ok) {
            return None;
        }
    }
    length.map(|length| PointLeg::Distance { carrier, length })
}

fn telescopic_leg(leg: &Leg, l: f64) -> Option<PointLeg> {
    let k = leg.actuated;
    if k == 0 || !matches!(leg.coordinates[k].motion, Motion::Prismatic(_)) {
        return None;
    }
    let anchor = leg.base.translation.vector;
    let mut offset = None;
    for q in samples(leg, l) {
        let (pre, end) = leg.frames(&q);
        let Motion::Prismatic(axis) = leg.coordinates[k].motion else {
            return None;
        };
        let s = pre[k].rotation * axis;
        let d = end.translation.vector - anchor;
        if d.cross(&s).norm() > 1e-12 * l.max(d.norm()) {
            return None;
        }
        let here = s.dot(&d) - q[k];
        match offset {
            None => offset = Some(here),
            Some(o) if (o - here).abs() > 1e-12 * l => return None,
            Some(_) => {}
        }
    }
    offset.map(|offset| PointLeg::Telescopic { anchor, offset })
}
