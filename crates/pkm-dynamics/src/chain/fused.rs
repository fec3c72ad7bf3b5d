//! [`ChainDynamics`]' own [`InverseDynamics::evaluate`](crate::InverseDynamics::evaluate):
//! the spatial recursion of the [parent module's documentation](super) ("Evaluation").

use nalgebra::{Isometry3, Matrix3, SMatrix, UnitQuaternion, Vector3};
use pkm_kinematics::Vector;
use pkm_kinematics::chain::{ChainMotion, Leg, MAX_LEG_COORDINATES as MAX, Motion};

use super::ChainDynamics;
use crate::body::RigidBody;
use crate::error::Result;
use crate::inverse::{DynamicsSample, check_wrenches};
use crate::load::ExternalWrench;
use crate::state::MotionState;

/// A spatial vector: `(omega; v_0)` for a twist, `(n_0; f)` for a wrench.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Spatial {
    angular: Vector3<f64>,
    linear: Vector3<f64>,
}

impl Spatial {
    const ZERO: Self = Self {
        angular: Vector3::new(0.0, 0.0, 0.0),
        linear: Vector3::new(0.0, 0.0, 0.0),
    };

    /// The spatial twist of a unit rotation about the unit `axis` through `point`.
    #[inline]
    fn rotation(axis: Vector3<f64>, point: &Vector3<f64>) -> Self {
        Self::of_point(axis, Vector3::zeros(), point)
    }

    /// The spatial twist of a body turning at `angular` whose point `point` moves at
    /// `linear`.
    #[inline]
    fn of_point(angular: Vector3<f64>, linear: Vector3<f64>, point: &Vector3<f64>) -> Self {
        Self {
            angular,
            linear: linear - angular.cross(point),
        }
    }

    /// The twist of a unit translation along `direction`.
    #[inline]
    fn translation(direction: Vector3<f64>) -> Self {
        Self {
            angular: Vector3::zeros(),
            linear: direction,
        }
    }

    #[inline]
    fn scaled(&self, k: f64) -> Self {
        Self {
            angular: self.angular * k,
            linear: self.linear * k,
        }
    }

    #[inline]
    fn add(&mut self, other: &Self) {
        self.angular += other.angular;
        self.linear += other.linear;
    }

    /// The motion cross product `[self, s]`.
    #[inline]
    fn cross(&self, s: &Self) -> Self {
        Self {
            angular: self.angular.cross(&s.angular),
            linear: self.angular.cross(&s.linear) + self.linear.cross(&s.angular),
        }
    }

    /// The power of the wrench `w` on the twist `self`.
    #[inline]
    fn dot(&self, w: &Self) -> f64 {
        self.angular.dot(&w.angular) + self.linear.dot(&w.linear)
    }
}

/// The spatial twist and acceleration of the frame carried along a leg.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Carried {
    velocity: Spatial,
    acceleration: Spatial,
}

impl Carried {
    /// The frame moved further by the unit twist `s` at rate `rate` and acceleration
    /// `acceleration`, with `bias` the acceleration of `s`'s own change per squared rate.
    #[inline]
    fn moved(&self, s: &Spatial, rate: f64, acceleration: f64, bias: &Spatial) -> Self {
        let mut out = *self;
        out.acceleration.add(&s.scaled(acceleration));
        out.acceleration.add(&self.velocity.cross(s).scaled(rate));
        out.acceleration.add(&bias.scaled(rate * rate));
        out.velocity.add(&s.scaled(rate));
        out
    }
}

/// The inertia tensor of a [`FusedBody`] about its centre of mass, in the frame it moves
/// with, in the cheapest form that holds it exactly (to round-off).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Inertia {
    /// A point mass.
    Zero,
    /// `I_t 1 + (I_a - I_t) a a^T`: a beam, a rod, two points (`a` unit).
    Axial {
        transverse: f64,
        axial: f64,
        axis: Vector3<f64>,
    },
    General(Matrix3<f64>),
}

/// Relative difference of two principal moments under which a tensor is taken as
/// [`Inertia::Axial`].
const EQUAL_MOMENTS: f64 = 1e-13;

impl Inertia {
    fn new(tensor: &Matrix3<f64>) -> Self {
        let eigen = tensor.symmetric_eigen();
        let mut order = [0, 1, 2];
        order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
        let [low, mid, high] = order.map(|k| eigen.eigenvalues[k]);
        let scale = high.abs();
        if scale == 0.0 {
            return Self::Zero;
        }
        let equal = |a: f64, b: f64| (a - b).abs() <= EQUAL_MOMENTS * scale;
        let axial = |k: usize, transverse: f64| {
            let axis: Vector3<f64> = eigen.eigenvectors.column(order[k]).normalize();
            Self::Axial {
                transverse,
                axial: eigen.eigenvalues[order[k]],
                axis,
            }
        };
        if equal(low, mid) {
            axial(2, 0.5 * (low + mid))
        } else if equal(mid, high) {
            axial(0, 0.5 * (mid + high))
        } else {
            Self::General(*tensor)
        }
    }

    /// `(I w, I alpha)` in base axes for the frame rotation `r`.
    #[inline]
    fn times(
        &self,
        r: &UnitQuaternion<f64>,
        w: &Vector3<f64>,
        alpha: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        match self {
            Self::Zero => (Vector3::zeros(), Vector3::zeros()),
            Self::Axial {
                transverse,
                axial,
                axis,
            } => {
                let a = r * axis;
                let d = axial - transverse;
                (
                    w * *transverse + a * (d * a.dot(w)),
                    alpha * *transverse + a * (d * a.dot(alpha)),
                )
            }
            Self::General(tensor) => {
                let m = r.to_rotation_matrix();
                let m = m.matrix();
                (m * (tensor * m.tr_mul(w)), m * (tensor * m.tr_mul(alpha)))
            }
        }
    }
}

/// A body as the fused evaluation moves it: with the frame of the joint after its link
/// (a link) or its own frame (a bar, the platform), `place` being its own frame in that one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct FusedBody {
    mass: f64,
    centre_of_mass: Vector3<f64>,
    inertia: Inertia,
    place: Isometry3<f64>,
}

impl FusedBody {
    pub(super) fn new(body: &RigidBody, place: &Isometry3<f64>) -> Self {
        let r = place.rotation.to_rotation_matrix();
        let tensor = r.matrix() * body.inertia() * r.matrix().transpose();
        Self {
            mass: body.mass(),
            centre_of_mass: place.transform_point(&body.centre_of_mass().into()).coords,
            inertia: Inertia::new(&(0.5 * (tensor + tensor.transpose()))),
            place: *place,
        }
    }
}

/// The sums of one evaluation, and the gravity and wrenches they need.
struct Sums<'a, const N: usize> {
    sample: DynamicsSample<N>,
    g: Vector3<f64>,
    wrenches: &'a [ExternalWrench],
}

impl<const N: usize> Sums<'_, N> {
    /// Adds the energies, energy rate, shaking force and momentum of body `index` (`body`,
    /// moving with the frame `frame` and its motion `motion`) and the external power on it;
    /// returns its spatial wrench (module documentation).
    #[inline]
    fn body(
        &mut self,
        index: usize,
        body: &FusedBody,
        frame: &Isometry3<f64>,
        motion: &Carried,
    ) -> Spatial {
        let m = body.mass;
        let (w, v0) = (motion.velocity.angular, motion.velocity.linear);
        let (alpha, a0) = (motion.acceleration.angular, motion.acceleration.linear);
        let c = frame.translation.vector + frame.rotation * body.centre_of_mass;
        let vc = v0 + w.cross(&c);
        let ac = a0 + alpha.cross(&c) + w.cross(&vc);
        let (i_w, i_alpha) = body.inertia.times(&frame.rotation, &w, &alpha);
        let force = (ac - self.g) * m;
        let s = &mut self.sample;
        s.kinetic_energy += 0.5 * (m * vc.norm_squared() + w.dot(&i_w));
        s.potential_energy -= m * self.g.dot(&c);
        s.energy_rate += m * vc.dot(&(ac - self.g)) + w.dot(&i_alpha);
        s.shaking_force += ac * m;
        s.linear_momentum += vc * m;
        let mut wrench = Spatial {
            angular: i_alpha + w.cross(&i_w) + c.cross(&force),
            linear: force,
        };
        for e in self.wrenches.iter().filter(|e| e.body() == index) {
            let p = frame
                .transform_point(&body.place.transform_point(&e.point().into()))
                .coords;
            let (f, n) = (e.force(), e.moment());
            s.external_power += f.dot(&(v0 + w.cross(&p))) + n.dot(&w);
            wrench.angular -= n + p.cross(&f);
            wrench.linear -= f;
        }
        wrench
    }
}

impl<const N: usize> ChainDynamics<N> {
    /// The sample of [`InverseDynamics::evaluate`](crate::InverseDynamics::evaluate) by the
    /// spatial recursion of the module documentation.
    pub(super) fn fused(
        &self,
        state: &MotionState<N>,
        wrenches: &[ExternalWrench],
    ) -> Result<DynamicsSample<N>> {
        check_wrenches(wrenches, self.bodies.len())?;
        let forward = self.forward_map(state)?;
        let motion = self
            .mechanism
            .motion(state.x(), state.q(), state.xdot(), state.xddot())?;
        let mut sums = Sums {
            sample: DynamicsSample::zero(),
            g: self.gravity.vector(),
            wrenches,
        };
        // generalized forces per operational rate: sum_i L_i^T Q_i + P^T W_p
        let mut operational = Vector::<N>::zeros();
        for (i, leg) in self.mechanism.model().legs().iter().enumerate() {
            let forces = self.leg_forces(i, leg, &motion, &mut sums);
            operational += motion.rate_jacobians[i].tr_mul(&forces);
        }
        if let Some(index) = self.platform {
            let pose = &motion.pose;
            let o = pose.translation.vector;
            let ((w, v), (alpha, a)) = (motion.platform_velocity, motion.platform_acceleration);
            let carried = Carried {
                velocity: Spatial::of_point(w, v, &o),
                acceleration: Spatial {
                    angular: alpha,
                    linear: a - alpha.cross(&o) - w.cross(&v),
                },
            };
            let wrench = sums.body(index, &self.fused[index], pose, &carried);
            for (j, (w, v)) in motion.platform_rates.iter().enumerate() {
                operational[j] += Spatial::of_point(*w, *v, &o).dot(&wrench);
            }
        }
        sums.sample.actuator_forces = forward.tr_mul(&operational);
        sums.sample.checked()
    }

    /// The generalized force `Q_k` of every coordinate of leg `i` (module documentation),
    /// adding its bodies' sums to `sums`.
    fn leg_forces(
        &self,
        i: usize,
        leg: &Leg,
        motion: &ChainMotion<N>,
        sums: &mut Sums<'_, N>,
    ) -> SMatrix<f64, MAX, 1> {
        let frames = &motion.legs[i];
        let (joints, end) = (&frames.joints, &frames.end);
        let (q, qdot, qddot) = (
            &frames.coordinates,
            &motion.rates[i],
            &motion.accelerations[i],
        );
        let n = q.len();
        let mut twists = [Spatial::ZERO; MAX];
        // the wrenches of the bodies carried by coordinate k and no further
        let mut carried_by = [Spatial::ZERO; MAX];
        let mut forces = SMatrix::<f64, MAX, 1>::zeros();
        let mut frame = Carried {
            velocity: Spatial::ZERO,
            acceleration: Spatial::ZERO,
        };
        for (k, step) in self.steps[i].iter().enumerate().take(n) {
            let pre = &joints[k];
            let next = if k + 1 < n { &joints[k + 1] } else { end };
            let o = pre.translation.vector;
            let (s, bias) = match leg.motion(k) {
                Motion::Revolute(axis) => {
                    (Spatial::rotation(pre.rotation * axis, &o), Spatial::ZERO)
                }
                Motion::Prismatic(axis) => {
                    (Spatial::translation(pre.rotation * axis), Spatial::ZERO)
                }
                Motion::Parallelogram { axis, .. } => {
                    let a = pre.rotation * axis;
                    let r = next.translation.vector
                        - o
                        - pre.rotation * leg.placement(k).translation.vector;
                    let s = Spatial::translation(a.cross(&r));
                    if let Some((first, offsets)) = step.bars {
                        let turn = pre.rotation * UnitQuaternion::from_scaled_axis(axis * q[k]);
                        for (side, offset) in offsets.iter().enumerate() {
                            let hinge = o + pre.rotation * offset;
                            let bar = Spatial::rotation(a, &hinge);
                            let moved = frame.moved(&bar, qdot[k], qddot[k], &Spatial::ZERO);
                            let place = Isometry3::from_parts(hinge.into(), turn);
                            let index = first + side;
                            let wrench = sums.body(index, &self.fused[index], &place, &moved);
                            forces[k] += bar.dot(&wrench);
                            if let Some(before) = k.checked_sub(1) {
                                carried_by[before].add(&wrench);
                            }
                        }
                    }
                    (s, Spatial::translation(a.cross(&s.linear)))
                }
            };
            frame = frame.moved(&s, qdot[k], qddot[k], &bias);
            twists[k] = s;
            if let Some(index) = step.link {
                let wrench = sums.body(index, &self.fused[index], next, &frame);
                carried_by[k].add(&wrench);
            }
        }
        let mut outboard = Spatial::ZERO;
        for k in (0..n).rev() {
            outboard.add(&carried_by[k]);
            forces[k] += twists[k].dot(&outboard);
        }
        forces
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_inertia_form_is_the_tensor() {
        let r = UnitQuaternion::from_scaled_axis(Vector3::new(0.4, -1.1, 0.7));
        let (w, alpha) = (Vector3::new(0.3, -2.0, 1.2), Vector3::new(-5.0, 0.7, 2.2));
        let rod_axis = Vector3::new(1.0, 2.0, -0.5).normalize();
        let rod = (Matrix3::identity() - rod_axis * rod_axis.transpose()) * 0.02;
        let general = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25);
        let cases = [
            (Matrix3::zeros(), "zero"),
            (rod, "axial"),
            (
                Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.15)),
                "axial",
            ),
            (Matrix3::identity() * 0.5, "axial"),
            (general, "general"),
        ];
        for (tensor, form) in cases {
            let inertia = Inertia::new(&tensor);
            let kind = match inertia {
                Inertia::Zero => "zero",
                Inertia::Axial { .. } => "axial",
                Inertia::General(_) => "general",
            };
            assert_eq!(kind, form, "{tensor}");
            let m = r.to_rotation_matrix();
            let world = m.matrix() * tensor * m.matrix().transpose();
            let (i_w, i_alpha) = inertia.times(&r, &w, &alpha);
            assert!((i_w - world * w).norm() <= 1e-14 * (world * w).norm().max(1e-300));
            assert!((i_alpha - world * alpha).norm() <= 1e-14 * (world * alpha).norm().max(1e-300));
        }
    }

    #[test]
    fn the_motion_cross_product_is_the_derivative_of_a_carried_twist() {
        // a unit rotation about z through (1, 0, 0), carried by a rotation about x at rate 2:
        // d/dt S = [V, S] (finite difference of the turned twist)
        let s = Spatial::rotation(Vector3::z(), &Vector3::x());
        let v = Spatial::rotation(Vector3::x() * 2.0, &Vector3::zeros());
        let h = 1e-7;
        let turn = nalgebra::Rotation3::from_scaled_axis(Vector3::x() * 2.0 * h);
        let moved = Spatial::rotation(turn * Vector3::z(), &(turn * Vector3::x()));
        let bracket = v.cross(&s);
        let fd_w = (moved.angular - s.angular) / h;
        let fd_v = (moved.linear - s.linear) / h;
        assert!((fd_w - bracket.angular).norm() < 1e-6);
        assert!((fd_v - bracket.linear).norm() < 1e-6);
    }
}
