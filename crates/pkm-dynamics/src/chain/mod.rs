//! Dynamics of any described mechanism: [`ChainDynamics`], the bodies of a
//! [`ChainMechanism`]'s description moved by a forward recursion along each leg.
//!
//! # Bodies and frames
//! One [`RigidBody`] per described body that has a mass or an inertia ([`ChainBody`] says
//! which): the link of each joint (frame: the joint's frame after its motion), the two long
//! sides of each parallelogram that gives its `bars` (frame: the joint's frame before its
//! motion, shifted by `(k - 1/2) width` along `a x b / |a x b|`, `a` the hinge axis and `b`
//! the long side at `q = 0`, that is across the parallelogram in its plane, and turned by
//! `q` about `a`), and the platform (frame: the platform frame), assembled with
//! [`RigidBody::assembled`] from the description's `platform` and every leg's
//! `platform_link` (placed by the leg's attachment). Beams are uniform solids of their
//! section and density (see [`ChainBody`] and the module `bodies`). The body index is
//! leg by leg, coordinates in chain order (a parallelogram's two bars, then its link), then
//! the platform last.
//!
//! # Recursion (base frame, SI units)
//! [`ChainMechanism::motion`] gives every leg coordinate's value `q_k`, rate `qdot_k`,
//! acceleration `qddot_k` and its rate per unit operational rate `L_k`; with
//! `xdot = A^-1 B qdot` (eq. 1.5), the rate per unit actuated rate is `g_k = L_k A^-1 B`.
//! From the leg's base frame (at rest), each coordinate moves the current frame
//! (rotation `R`, origin `o`, angular velocity `w`, origin velocity `v`, accelerations
//! `alpha`, `a`, Jacobian rows `J_w`, `J_v`), with `s = R axis`:
//! * revolute: `R <- R Rot(axis, q)`, `w <- w + s qdot`, `alpha <- alpha + w x s qdot + s qddot`,
//!   `J_w <- J_w + s g`;
//! * prismatic: the shift by `r = s q` (below), then `v <- v + s qdot`,
//!   `a <- a + 2 w x s qdot + s qddot`, `J_v <- J_v + s g`;
//! * parallelogram (far side translating by `r = R Rot(axis, q) b`): with `w_r = w + s qdot`
//!   and `alpha_r = alpha + w x s qdot + s qddot`, `o <- o + r`, `v <- v + w_r x r`,
//!   `a <- a + alpha_r x r + w_r x (w_r x r)`, `J_v <- J_v - [r]x J_w + (s x r) g`;
//! * a fixed shift by `r = R p` (the placement `to_next`, a bar's offset): `o <- o + r`,
//!   `v <- v + w x r`, `a <- a + alpha x r + w x (w x r)`, `J_v <- J_v - [r]x J_w`.
//!
//! The platform moves with the operational coordinates: its twist per unit rate of each
//! coordinate, times `A^-1 B`, is its Jacobian.
//!
//! # Evaluation
//! [`InverseDynamics::evaluate`] does not go through the body Jacobians: it sums the virtual
//! work per leg coordinate, on the frames [`ChainMotion::legs`] already holds.
//!
//! **Spatial form** (base frame, SI units). Every motion is a spatial twist `V = (omega; v_0)`, `v_0` the velocity of the body point
//! at the base origin, and every load a spatial wrench `W = (n_0; f)`, `n_0` the moment
//! about the base origin; the power `V . W = omega . n_0 + v_0 . f` needs no common point.
//! Along a leg, from its base at rest, coordinate `k` with the spatial twist `S_k` per unit
//! rate (from its joint frame `(R_k, o_k)` of [`ChainMotion::legs`], `s = R_k axis`):
//! * revolute `S_k = (s; o_k x s)`, prismatic `S_k = (0; s)`, parallelogram
//!   `S_k = (0; s x r)` with `r = R_k Rot(axis, q) bar` the far side's shift (from the joint
//!   frames: `o_(k+1) - o_k - R_k p_k`, `p_k` the placement after the coordinate);
//! * `V_k = V_(k-1) + S_k qdot_k`, `A_k = A_(k-1) + S_k qddot_k + [V_(k-1), S_k] qdot_k`
//!   (the motion cross product `[(w; v), (s_w; s_v)] = (w x s_w; w x s_v + v x s_w)`), plus
//!   `(0; s x (s x r)) qdot_k^2` for a parallelogram, whose `S_k` turns with its own angle
//!   (as [`Leg`]'s accelerations);
//! * a parallelogram's bar turns about `s` through its own hinge `p_b = o_k + R_k offset`:
//!   `S_b = (s; p_b x s)` instead of `S_k`.
//!
//! A body of mass `m`, centre of mass `c` and inertia `I` (base axes) moving with `(V, A)`:
//! `v_c = v_0 + omega x c`, `a_c = a_0 + alpha x c + omega x v_c`, and its wrench (inertia
//! minus gravity minus the external wrenches on it) is `f = m (a_c - g) - sum f_e`,
//! `n_0 = I alpha + omega x I omega + c x m (a_c - g) - sum (n_e + p_e x f_e)`.
//!
//! **Virtual work.** A body carried by coordinates `0..=k` of leg `i` moves with
//! `sum_(j<=k) S_j qdot_j` and `qdot_j = g_j qdot_a` (`g_j = L_j A^-1 B`,
//! [`ChainMotion::rate_jacobians`]), so
//! `tau = sum_bodies J^T W = (A^-1 B)^T (sum_i L_i^T Q_i + P^T W_p)` with the generalized
//! force of every coordinate `Q_k = S_k . sum_(bodies carried by k) W` (a backward sum along
//! the leg; a bar adds `S_b . W_b` to its parallelogram's coordinate and `W_b` to the ones
//! before), `W_p` the platform's wrench and `P` its spatial twists per unit operational
//! rate. The energies, energy rate, shaking force and momentum are the sums of
//! [`virtual_work`](crate::inverse::virtual_work); both give the same sample
//! (tests/validation.rs, with a wrench on every body). The inertia of each body is kept in
//! the frame it moves with (a link's in the next joint frame) as a point, an axisymmetric
//! tensor `I_t 1 + (I_a - I_t) a a^T` (beams, rods, two points) or a general one, whichever
//! holds it.

mod bodies;
mod fused;

use nalgebra::{Isometry3, Rotation3, SMatrix, UnitQuaternion, Vector3};
use pkm_kinematics::chain::{ChainMechanism, ChainMotion, Leg, MAX_LEG_COORDINATES, Motion};
use pkm_kinematics::{KinematicsError, Mechanism, Singularity, inverse_condition_number};

pub use bodies::ChainBody;

use crate::body::RigidBody;
use crate::error::{DynamicsError, Result};
use crate::inverse::{DynamicsSample, InverseDynamics};
use crate::kinematics::{BodyKinematics, BodyMotion};
use crate::load::{ExternalWrench, Gravity};
use crate::state::MotionState;

/// What the recursion visits at one coordinate of a leg.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Step {
    /// The parallelogram's two bars: first body index and their offsets (joint frame, m).
    bars: Option<(usize, [Vector3<f64>; 2])>,
    /// Body index of the link carried by the joint whose last coordinate this is.
    link: Option<usize>,
}

/// Rigid-body model of any [`ChainMechanism`] whose description gives inertias (see the
/// [module documentation](self) for the bodies, their frames and the recursion).
///
/// [`InverseDynamics::evaluate`] is the virtual work summed per leg coordinate by the
/// spatial recursion of the [module documentation](self) ("Evaluation", no body Jacobian),
/// equal to the generic [`virtual_work`](crate::inverse::virtual_work) over
/// [`for_each_body_motion`](BodyKinematics::for_each_body_motion) (tests/validation.rs);
/// energies, power, shaking forces and mass matrices follow. The reference descriptions
/// `examples/mechanisms/prr3_dynamics.toml` and
/// `orthoglide_dynamics.toml` equal [`Prr3Dynamics`](crate::Prr3Dynamics) and
/// [`OrthoglideDynamics`](crate::OrthoglideDynamics) (tests/chain.rs).
#[derive(Clone, Debug, PartialEq)]
pub struct ChainDynamics<const N: usize> {
    mechanism: ChainMechanism<N>,
    gravity: Gravity,
    bodies: Vec<RigidBody>,
    /// The bodies as the fused evaluation moves them.
    fused: Vec<fused::FusedBody>,
    list: Vec<ChainBody>,
    steps: Vec<Vec<Step>>,
    /// Index of the platform body, if it has a mass.
    platform: Option<usize>,
}

impl<const N: usize> ChainDynamics<N> {
    /// The model of `mechanism` under `gravity`, with the bodies its description gives.
    ///
    /// # Errors
    /// [`DynamicsError::NoInertia`] when no body of the description has a mass or an
    /// inertia, [`DynamicsError::InvalidBody`] naming a body that is not physical (the leg
    /// and joint of a link or a bar, the leg of a platform link, or the platform).
    pub fn new(mechanism: ChainMechanism<N>, gravity: Gravity) -> Result<Self> {
        let model = mechanism.model();
        let mut bodies = Vec::new();
        let mut list = Vec::new();
        let mut steps = Vec::with_capacity(N);
        // each body's frame in the frame the fused recursion moves it with
        let mut places = Vec::new();
        for (i, leg) in model.legs().iter().enumerate() {
            let mut plan = Vec::with_capacity(leg.coordinate_count());
            for k in 0..leg.coordinate_count() {
                let joint = leg.joint_of(k);
                let mut step = Step {
                    bars: None,
                    link: None,
                };
                if let (Some(pa), Motion::Parallelogram { axis, bar }) =
                    (leg.parallelogram_bars(joint), leg.motion(k))
                {
                    let body = |side| ChainBody::Bar {
                        leg: i,
                        joint,
                        side,
                    };
                    if let Some(rigid) = bodies::link_body(&pa.bar, body(0))? {
                        let across = axis.cross(&bar).normalize() * (0.5 * pa.width);
                        step.bars = Some((bodies.len(), [-across, across]));
                        bodies.extend([rigid, rigid]);
                        list.extend([body(0), body(1)]);
                        places.extend([Isometry3::identity(); 2]);
                    }
                }
                let last = leg.coordinates_of_joint(joint).end == k + 1;
                if let (true, Some(link)) = (last, leg.link(joint)) {
                    let which = ChainBody::Link { leg: i, joint };
                    if let Some(rigid) = bodies::link_body(link, which)? {
                        step.link = Some(bodies.len());
                        bodies.push(rigid);
                        list.push(which);
                        // the link's frame in the next joint frame
                        places.push(leg.placement(k).inverse());
                    }
                }
                plan.push(step);
            }
            steps.push(plan);
        }
        let platform = platform_body(&mechanism)?.map(|rigid| {
            bodies.push(rigid);
            list.push(ChainBody::Platform);
            places.push(Isometry3::identity());
            bodies.len() - 1
        });
        if bodies.is_empty() {
            return Err(DynamicsError::NoInertia {
                mechanism: model.description().name.clone(),
            });
        }
        let fused = bodies
            .iter()
            .zip(&places)
            .map(|(body, place)| fused::FusedBody::new(body, place))
            .collect();
        Ok(Self {
            mechanism,
            gravity,
            bodies,
            fused,
            list,
            steps,
            platform,
        })
    }

    /// The described body of each body index.
    #[must_use]
    pub fn body_list(&self) -> &[ChainBody] {
        &self.list
    }

    /// The body index of `body`, if it is a body of the model (it has a mass).
    #[must_use]
    pub fn body_index(&self, body: ChainBody) -> Option<usize> {
        self.list.iter().position(|b| *b == body)
    }

    /// The same model under the gravity field `gravity`.
    #[must_use]
    pub fn with_gravity(mut self, gravity: Gravity) -> Self {
        self.gravity = gravity;
        self
    }

    /// Total mass of the moving bodies (kg).
    #[must_use]
    pub fn moving_mass(&self) -> f64 {
        self.bodies.iter().map(RigidBody::mass).sum()
    }
}

/// The platform assembled from the description's `platform` body and every leg's
/// `platform_link`, placed by its attachment (for a leg ending in a spherical joint, the
/// part of the platform around the joint's centre).
fn platform_body<const N: usize>(mechanism: &ChainMechanism<N>) -> Result<Option<RigidBody>> {
    let model = mechanism.model();
    let mut parts = Vec::new();
    if let Some(body) = model.platform_body() {
        if let Some(rigid) = bodies::link_body(body, ChainBody::Platform)? {
            parts.push((rigid, Isometry3::identity()));
        }
    }
    for (i, leg) in model.legs().iter().enumerate() {
        if let Some(link) = leg.platform_link() {
            if let Some(rigid) = bodies::link_body(link, ChainBody::PlatformLink { leg: i })? {
                parts.push((rigid, *leg.attachment()));
            }
        }
    }
    match parts.as_slice() {
        [] => Ok(None),
        _ => RigidBody::assembled(&parts)
            .map(Some)
            .map_err(|source| DynamicsError::InvalidBody {
                body: ChainBody::Platform,
                source: Box::new(source),
            }),
    }
}

/// The base frame of a leg, at rest.
fn at_rest<const N: usize>(frame: &Isometry3<f64>) -> BodyMotion<N> {
    let zero = Vector3::zeros();
    let mut motion =
        BodyMotion::translating(frame.translation.vector, zero, zero, SMatrix::zeros());
    motion.rotation = frame.rotation.to_rotation_matrix();
    motion
}

/// The frame fixed to the same body at `p` (current frame axes): the shift of the module
/// documentation.
fn shift<const N: usize>(f: &mut BodyMotion<N>, p: &Vector3<f64>) {
    let r = f.rotation * p;
    let (w, alpha) = (f.angular_velocity, f.angular_acceleration);
    f.origin += r;
    f.linear_velocity += w.cross(&r);
    f.linear_acceleration += alpha.cross(&r) + w.cross(&w.cross(&r));
    let jv = f.jacobian.fixed_rows::<3>(3) - r.cross_matrix() * f.jacobian.fixed_rows::<3>(0);
    f.jacobian.fixed_rows_mut::<3>(3).copy_from(&jv);
}

/// Rate, acceleration and rate per unit actuated rate of one coordinate.
struct CoordinateRate<'a, const N: usize> {
    q: f64,
    rate: f64,
    acceleration: f64,
    per_actuated: &'a nalgebra::RowSVector<f64, N>,
}

/// A turn about the unit axis `axis` (current frame) by the coordinate `c`.
fn turn<const N: usize>(f: &mut BodyMotion<N>, axis: &Vector3<f64>, c: &CoordinateRate<'_, N>) {
    let s = f.rotation * axis;
    f.angular_acceleration += f.angular_velocity.cross(&s) * c.rate + s * c.acceleration;
    f.angular_velocity += s * c.rate;
    f.rotation *= Rotation3::from_scaled_axis(axis * c.q);
    let jw = f.jacobian.fixed_rows::<3>(0) + s * c.per_actuated;
    f.jacobian.fixed_rows_mut::<3>(0).copy_from(&jw);
}

/// The motion of coordinate `c` applied to the frame `f` (module documentation).
fn advance<const N: usize>(f: &mut BodyMotion<N>, motion: Motion, c: &CoordinateRate<'_, N>) {
    match motion {
        Motion::Revolute(axis) => turn(f, &axis, c),
        Motion::Prismatic(axis) => {
            shift(f, &(axis * c.q));
            let s = f.rotation * axis;
            f.linear_acceleration +=
                f.angular_velocity.cross(&s) * (2.0 * c.rate) + s * c.acceleration;
            f.linear_velocity += s * c.rate;
            let jv = f.jacobian.fixed_rows::<3>(3) + s * c.per_actuated;
            f.jacobian.fixed_rows_mut::<3>(3).copy_from(&jv);
        }
        Motion::Parallelogram { axis, bar } => {
            let s = f.rotation * axis;
            let r = f.rotation * (UnitQuaternion::from_scaled_axis(axis * c.q) * bar);
            let w = f.angular_velocity;
            let w_r = w + s * c.rate;
            let alpha_r = f.angular_acceleration + w.cross(&s) * c.rate + s * c.acceleration;
            f.origin += r;
            f.linear_velocity += w_r.cross(&r);
            f.linear_acceleration += alpha_r.cross(&r) + w_r.cross(&w_r.cross(&r));
            let jv = f.jacobian.fixed_rows::<3>(3)
                - r.cross_matrix() * f.jacobian.fixed_rows::<3>(0)
                + s.cross(&r) * c.per_actuated;
            f.jacobian.fixed_rows_mut::<3>(3).copy_from(&jv);
        }
    }
}

/// The fixed placement `place` (current frame) applied to `f`.
fn place<const N: usize>(f: &mut BodyMotion<N>, place: &Isometry3<f64>) {
    shift(f, &place.translation.vector);
    f.rotation *= place.rotation.to_rotation_matrix();
}

impl<const N: usize> ChainDynamics<N> {
    /// The map `A^-1 B` from the actuated rates to the operational ones at the configuration
    /// of `state`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`]: serial where `B` has a zero entry (a leg's passive
    /// rates are then undetermined), parallel where `J = B^-1 A` cannot be inverted.
    fn forward_map(&self, state: &MotionState<N>) -> Result<SMatrix<f64, N, N>> {
        // J = B^-1 A refuses a serial singularity, its inverse a parallel one
        let jacobian = self.mechanism.jacobian(state.x(), state.q())?;
        Ok(jacobian
            .try_inverse()
            .ok_or_else(|| KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: inverse_condition_number(&jacobian),
            })?)
    }

    /// Visits the bodies of leg `i` (recursion of the module documentation).
    fn visit_leg(
        &self,
        i: usize,
        leg: &Leg,
        motion: &ChainMotion<N>,
        per_actuated: &SMatrix<f64, MAX_LEG_COORDINATES, N>,
        visit: &mut dyn FnMut(usize, &BodyMotion<N>),
    ) {
        let mut frame = at_rest::<N>(leg.base());
        for (k, step) in self.steps[i].iter().enumerate() {
            let row = per_actuated.row(k).into_owned();
            let c = CoordinateRate {
                q: motion.legs[i].coordinates[k],
                rate: motion.rates[i][k],
                acceleration: motion.accelerations[i][k],
                per_actuated: &row,
            };
            let kind = leg.motion(k);
            if let (Some((first, offsets)), Motion::Parallelogram { axis, .. }) = (step.bars, kind)
            {
                for (side, offset) in offsets.iter().enumerate() {
                    let mut bar = frame;
                    shift(&mut bar, offset);
                    turn(&mut bar, &axis, &c);
                    visit(first + side, &bar);
                }
            }
            advance(&mut frame, kind, &c);
            if let Some(index) = step.link {
                visit(index, &frame);
            }
            place(&mut frame, leg.placement(k));
        }
    }
}

impl<const N: usize> BodyKinematics<N> for ChainDynamics<N> {
    type Mechanism = ChainMechanism<N>;

    fn mechanism(&self) -> &ChainMechanism<N> {
        &self.mechanism
    }

    fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }

    /// The recursion of the [module documentation](self), from
    /// [`ChainMechanism::motion`]; allocates nothing.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`]: serial where `B` has a zero entry (a leg's passive
    /// rates are then undetermined), parallel where `J = B^-1 A` cannot be inverted;
    /// [`KinematicsError::NonFinite`].
    fn for_each_body_motion(
        &self,
        state: &MotionState<N>,
        visit: &mut dyn FnMut(usize, &BodyMotion<N>),
    ) -> Result<()> {
        let forward = self.forward_map(state)?;
        let motion = self
            .mechanism
            .motion(state.x(), state.q(), state.xdot(), state.xddot())?;
        for (i, leg) in self.mechanism.model().legs().iter().enumerate() {
            let per_actuated = motion.rate_jacobians[i] * forward;
            self.visit_leg(i, leg, &motion, &per_actuated, visit);
        }
        if let Some(index) = self.platform {
            let mut jacobian = SMatrix::<f64, 6, N>::zeros();
            for (j, (w, v)) in motion.platform_rates.iter().enumerate() {
                for r in 0..3 {
                    jacobian[(r, j)] = w[r];
                    jacobian[(r + 3, j)] = v[r];
                }
            }
            let ((w, v), (alpha, a)) = (motion.platform_velocity, motion.platform_acceleration);
            let platform = BodyMotion {
                rotation: motion.pose.rotation.to_rotation_matrix(),
                origin: motion.pose.translation.vector,
                angular_velocity: w,
                linear_velocity: v,
                angular_acceleration: alpha,
                linear_acceleration: a,
                jacobian: jacobian * forward,
            };
            visit(index, &platform);
        }
        Ok(())
    }
}

impl<const N: usize> InverseDynamics<N> for ChainDynamics<N> {
    fn gravity(&self) -> Gravity {
        self.gravity
    }

    /// The virtual work summed per leg coordinate (the spatial recursion of the
    /// [module documentation](crate::chain), no body Jacobian): the same sample as
    /// [`virtual_work`](crate::inverse::virtual_work) over
    /// [`for_each_body_motion`](BodyKinematics::for_each_body_motion) (tests/validation.rs),
    /// faster (`docs/performance/dynamics.md`).
    ///
    /// # Errors
    /// Those of [`InverseDynamics::evaluate`].
    fn evaluate(
        &self,
        state: &MotionState<N>,
        wrenches: &[ExternalWrench],
    ) -> Result<DynamicsSample<N>> {
        self.fused(state, wrenches)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Translation3;

    #[test]
    fn shift_keeps_the_jacobian_consistent() {
        let mut f = at_rest::<1>(&Isometry3::from_parts(
            Translation3::new(0.1, 0.2, 0.3),
            UnitQuaternion::from_scaled_axis(Vector3::new(0.2, -0.1, 0.4)),
        ));
        let row = nalgebra::RowSVector::<f64, 1>::new(1.0);
        let c = CoordinateRate {
            q: 0.3,
            rate: 1.0,
            acceleration: 0.0,
            per_actuated: &row,
        };
        turn(&mut f, &Vector3::z(), &c);
        shift(&mut f, &Vector3::new(0.5, 0.0, 0.0));
        let twist = f.jacobian.column(0);
        assert!((twist.fixed_rows::<3>(0) - f.angular_velocity).norm() < 1e-15);
        assert!((twist.fixed_rows::<3>(3) - f.linear_velocity).norm() < 1e-15);
    }
}
