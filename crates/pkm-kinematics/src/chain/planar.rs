//! Forward kinematics of the planar mechanisms whose three legs have closed forms (3-PRR,
//! 3-RPR, 3-RRR and any planar mix of distance and telescopic legs): with the actuators
//! fixed, each leg holds its platform point at a fixed distance from a fixed point, so the
//! mechanism is a 3-RPR loop and [`Rpr3Loop`] gives every assembly mode from its sextic.

use nalgebra::Vector2;

use super::description::OperationalSpace;
use super::model::ChainModel;
use super::shortcut::{Carrier, PointLeg, Shortcut};
use crate::mechanisms::Rpr3Loop;

/// The 3-RPR loop of `model` at the actuated joints `q`, when `model` is planar with three
/// legs, each a distance leg whose carrier moves in a plane parallel to the platform's (a
/// prismatic actuator along the plane, a revolute one normal to it) or a telescopic leg.
/// `None` otherwise, or when a leg cannot reach the plane of its platform point.
///
/// A leg whose reference point `E` (the carrier's point, or the telescopic leg's anchor) is
/// at the height `dz` from its platform point `C` holds `C` at the planar distance
/// `sqrt(L^2 - dz^2)` from `E`'s projection.
pub(crate) fn rpr3_loop(model: &ChainModel, q: &[f64]) -> Option<Rpr3Loop> {
    if model.space() != OperationalSpace::Planar || model.legs().len() != 3 || q.len() != 3 {
        return None;
    }
    let normal_tolerance = 1e-12;
    let mut base = [Vector2::zeros(); 3];
    let mut platform = [Vector2::zeros(); 3];
    let mut lengths = [0.0; 3];
    for (i, leg) in model.legs().iter().enumerate() {
        let c = leg.attachment().translation.vector;
        let (e, length) = match leg.shortcut? {
            Shortcut::Point(PointLeg::Distance { carrier, length }) => {
                let planar = match carrier {
                    Carrier::Line { axis, .. } => axis.z.abs() <= normal_tolerance * axis.norm(),
                    Carrier::Circle { axis, .. } => {
                        axis.xy().norm() <= normal_tolerance * axis.norm()
                    }
                };
                if !planar {
                    return None;
                }
                (carrier.point(q[i]), length)
            }
            Shortcut::Point(PointLeg::Telescopic { anchor, offset }) => {
                (anchor, (q[i] + offset).abs())
            }
            Shortcut::Arc(_) => return None,
        };
        let squared = length * length - (c.z - e.z).powi(2);
        if squared < 0.0 {
            return None;
        }
        base[i] = e.xy();
        platform[i] = c.xy();
        lengths[i] = squared.sqrt();
    }
    Rpr3Loop::new(base, platform, lengths).ok()
}
