//! [`ChainMechanism`]: the [`Mechanism`] of any valid description.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Isometry3, SMatrix, Vector3};

use super::arc;
use super::description::{MechanismDescription, OperationalSpace};
use super::leg::{LegCoordinates, PlatformMotion, wrap};
use super::model::{ChainModel, MAX_LEG_COORDINATES};
use super::planar;
use super::space::Twist;
use crate::error::{KinematicsError, Result, ensure_finite};
use crate::linalg::{Matrix, Vector};
use crate::mechanism::{
    CoordinateKind, Jacobians, JointLimits, Mechanism, NewtonSettings, WorkingMode,
};

/// Starts of the forward kinematics per operational coordinate.
const FK_STARTS_PER_DOF: usize = 32;

/// The mechanism of a [`ChainModel`] with `N` legs and `N` operational coordinates.
///
/// # Derived quantities
/// * Leg closure: leg `i` is closed when its end frame (the frame after its last joint, or
///   the centre of its final spherical joint) coincides with its attachment on the platform,
///   whose pose follows from `x` by the [`OperationalSpace`](super::OperationalSpace).
/// * `A` and `B` (eq. 1.5) from the actuation wrench `w_i` of each leg (Joshi and Tsai 2002):
///   row `i` of `A` is `w_i . t_j` for the platform twist `t_j` of each coordinate, and
///   `B = diag(w_i . s_i)` with `s_i` the actuated joint's twist. The wrench is reciprocal
///   to the leg's passive twists, normalized to a unit force and oriented from the leg's first
///   passive joint towards its end (see [`Leg`](super::Leg)): for the common legs whose end
///   stays at a fixed distance from a point of the actuated sub-chain (PRR, RPR, RRR, UPS,
///   RUS, PUS, legs with parallelograms) it is the unit force along that line. A leg whose
///   passive joints turn about two directions only (a spherical leg, all axes through one
///   point, as the wrist's) transmits a unit couple instead, oriented along `a x c` for its
///   first and last passive axes `a`, `c`: the wrist's row `k` is `(e_{k+3} x v) / sin
///   alpha_{k+3}` paired with the platform twists.
/// * Loop closure `f_i = w_i . e_i`, with `e_i = (dtheta; dp)` the closure error of the leg
///   when its passive joints are solved (least squares, actuator fixed at `q_i`): `f`
///   vanishes on the assembled configurations and `df/dx = A`, `df/dq = -B` there, since
///   `w_i` does no work on the passive joints' motion.
/// * Working modes (inverse kinematics branches): bit `i` of the [`WorkingMode`] is 1 when
///   `B_ii > 0` and 0 when `B_ii < 0`. Two inverse solutions of a leg separated by a serial
///   singularity (`B_ii = 0`) thus have different bits: for the legs listed above, that is
///   every branch. A leg with more than one solution of a sign returns the first found from
///   a fixed sequence of starts (deterministic, documented in [`Leg`](super::Leg)).
///   The shipped reference descriptions keep the hand models' numbering: the 3-PRR's and
///   the Orthoglide's working modes are the same indices as `Prr3`'s and `Orthoglide`'s; the
///   tutorial's 3-RPR (one mode, positive leg lengths) is the description's mode 7. The
///   wrist's (`examples/mechanisms/wrist.toml`) mode `k` is
///   [`SphericalWrist`](crate::SphericalWrist)'s mode `k ^ 1`: bit `i` of both is the sign
///   of `(e_{i+1} x e_{i+3}) . v`, but the hand model's bit 0 is 0 where that sign is positive
///   (the branch Table 3.5 calls feasible) and its bit 1 where it is negative, so the home
///   configuration of Table 3.3 is the hand model's mode 0 and the description's mode 1.
/// * Inverse kinematics: legs recognized as distance, telescopic or (in a pointing space)
///   spherical-arc legs (see [`Leg::has_closed_form`](super::Leg::has_closed_form)) in
///   closed form; the others by
///   damped Gauss-Newton on the closure from a fixed sequence of starts (all coordinates 0,
///   then each angle at `pi/2`, `-pi/2`, `pi`) until a solution of the requested sign
///   converges (residual below 1e-10).
/// * Passive coordinates (actuator fixed): in closed form for the legs whose passive joints
///   split into at most two that place the leg's end point about one pivot and at most two
///   revolutes about the end point (every shipped leg; see
///   [`Leg::has_closed_form_passive`](super::Leg::has_closed_form_passive)), by the
///   sub-problems of Paden and Kahan (Murray, Li and Sastry 1994, sec. 3.3.2); of the two
///   solutions of a pair of pivot joints (the two crosses of a universal joint, a
///   parallelogram turned over) the one of least `phi_1^2 + phi_2^2`. Otherwise, and where
///   that result does not close the leg (a configuration that is not assembled), by the
///   damped Gauss-Newton above from the same starts with the actuator fixed: of two
///   equivalent solutions the first found is returned. Both pick the same solution on every
///   shipped leg but the Gough-Stewart's universal joints when the strut turns by about `pi`
///   (tested), so passive joints may switch where two solutions are about equally far.
/// * Rates and accelerations of every joint: [`ChainMechanism::leg_rates`],
///   [`ChainMechanism::leg_accelerations`] (spatial twists and their Lie-bracket derivatives).
/// * Forward kinematics: for a planar mechanism whose three legs have closed forms (3-PRR,
///   3-RPR, 3-RRR: with the actuators fixed, a 3-RPR loop), every real root of the loop's
///   sextic ([`Rpr3Loop`](crate::mechanisms::Rpr3Loop), which says what is guaranteed); for
///   a pointing mechanism of two spherical-arc legs (the wrist: with the actuators fixed,
///   the pointing axis lies on two cones), every direction where the cones meet, in closed
///   form (at most two; none is missed, as for
///   [`SphericalWrist`](crate::SphericalWrist)); for the others, Newton's method on `f`
///   ([`Mechanism::forward_kinematics_near`])
///   from the home pose and from a Halton sequence of `32 N` starts in the box of half-width
///   [`ChainModel::search_radius`] around home (angles: a full turn), de-duplicated. Every
///   returned pose is refined by Newton's method and assembled (residual checked); that the
///   multistart finds every assembly mode is *not* proven (it can miss modes, particularly
///   near singularities). In a pointing space, `(pan, tilt)` and `(pan + pi, pi - tilt)` are
///   the same direction; when the legs leave the platform's spin about it free (the
///   mechanism is assembled at both), one pose is returned, with `tilt` in `[-pi/2, pi/2]`
///   as [`pan_tilt`](crate::mechanisms::wrist::pan_tilt) gives it (on the poles
///   `tilt = +-pi/2`, where the pan angle is undefined, the cones' path returns pan 0).
///
/// # Example
/// See [`crate::chain`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ChainModel", into = "ChainModel")
)]
pub struct ChainMechanism<const N: usize> {
    model: ChainModel,
}

impl<const N: usize> TryFrom<ChainModel> for ChainMechanism<N> {
    type Error = KinematicsError;

    fn try_from(model: ChainModel) -> Result<Self> {
        Self::new(model)
    }
}

impl<const N: usize> From<ChainMechanism<N>> for ChainModel {
    fn from(m: ChainMechanism<N>) -> Self {
        m.model
    }
}

impl<const N: usize> ChainMechanism<N> {
    /// The mechanism of `model`, which must have `N` operational coordinates.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidDescription`] (field `operational.space`) otherwise.
    pub fn new(model: ChainModel) -> Result<Self> {
        if model.space().dof() != N {
            return Err(KinematicsError::InvalidDescription {
                file: None,
                leg: None,
                joint: None,
                field: "operational.space".into(),
                reason: format!(
                    "{:?} has {} coordinates, the mechanism type has {N}",
                    model.space(),
                    model.space().dof()
                ),
            });
        }
        Ok(Self { model })
    }

    /// Checks `description` and builds its mechanism.
    ///
    /// # Errors
    /// Those of [`ChainModel::new`] and [`ChainMechanism::new`].
    pub fn from_description(description: MechanismDescription) -> Result<Self> {
        Self::new(ChainModel::new(description)?)
    }

    /// The checked description.
    #[must_use]
    pub fn model(&self) -> &ChainModel {
        &self.model
    }

    /// The platform at the pose `x`: every leg's attachment frame and the coordinates' rates.
    fn platform(&self, x: &Vector<N>) -> Platform<N> {
        let space = self.model.space();
        let pose = space.pose(x.as_slice());
        Platform {
            targets: std::array::from_fn(|i| pose * self.model.legs()[i].attachment()),
            origin: pose.translation.vector,
            rates: std::array::from_fn(|j| space.rates(x.as_slice(), j)),
        }
    }

    /// The coordinates of every leg at the configuration `(x, q)`: the actuated ones from `q`,
    /// the passive ones solved (least squares, so they close the legs when `(x, q)` is
    /// assembled).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`].
    pub fn leg_coordinates(&self, x: &Vector<N>, q: &Vector<N>) -> Result<[LegCoordinates; N]> {
        Ok(self.leg_frames(x, q)?.map(|leg| leg.coordinates))
    }

    /// The coordinates of every leg at the configuration `(x, q)`, as
    /// [`leg_coordinates`](Self::leg_coordinates) gives them, with the frames of each leg
    /// there and its closure error against the platform: what a model built on the legs'
    /// joints (stiffness, drawings) needs, without evaluating the legs' frames again.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`].
    pub fn leg_frames(&self, x: &Vector<N>, q: &Vector<N>) -> Result<[LegFrames; N]> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let mut legs = [LegFrames::EMPTY; N];
        self.frames_into(&self.platform(x), q, &mut legs);
        Ok(legs)
    }

    /// [`leg_frames`](Self::leg_frames) for the platform `platform` (checked inputs), written
    /// to `legs`.
    fn frames_into(&self, platform: &Platform<N>, q: &Vector<N>, legs: &mut [LegFrames; N]) {
        let l = self.model.characteristic_length();
        for (i, (leg, out)) in self.model.legs().iter().zip(legs).enumerate() {
            leg.passive_into(&platform.targets[i], q[i], l, out);
        }
    }

    /// The coordinates of every leg at the pose `x` in working mode `mode` (the inverse
    /// kinematics of every joint, actuated and passive).
    ///
    /// # Errors
    /// As [`Mechanism::inverse_kinematics`].
    pub fn leg_coordinates_in_mode(
        &self,
        x: &Vector<N>,
        mode: WorkingMode,
    ) -> Result<[LegCoordinates; N]> {
        ensure_finite("pose", x.as_slice())?;
        self.check_mode(mode)?;
        let platform = self.platform(x);
        let targets = &platform.targets;
        let l = self.model.characteristic_length();
        let mut out = [LegCoordinates::default(); N];
        for (i, slot) in out.iter_mut().enumerate() {
            let leg = &self.model.legs()[i];
            *slot = if leg.has_closed_form() {
                let q = self.actuated_inverse(&platform, i, mode)?;
                leg.passive(&targets[i], q, l)
            } else {
                let twists = platform.twists(i);
                leg.inverse(&targets[i], &twists, l, mode.0 >> i & 1 == 1)
                    .map_err(|deficit| KinematicsError::Unreachable { leg: i, deficit })?
            };
        }
        Ok(out)
    }

    /// The actuated coordinate of leg `i` at the pose `x` (its attachment frame `target`) in
    /// working mode `mode`: closed form when the leg has one, else the generic leg solver.
    fn actuated_inverse(&self, platform: &Platform<N>, i: usize, mode: WorkingMode) -> Result<f64> {
        let target = &platform.targets[i];
        let leg = &self.model.legs()[i];
        let positive = mode.0 >> i & 1 == 1;
        let unreachable = |deficit| KinematicsError::Unreachable { leg: i, deficit };
        match &leg.shortcut {
            Some(s) => s.inverse(target, positive).map_err(unreachable),
            None => {
                let l = self.model.characteristic_length();
                let twists = platform.twists(i);
                let coords = leg
                    .inverse(target, &twists, l, positive)
                    .map_err(unreachable)?;
                Ok(coords[leg.actuated_coordinate()])
            }
        }
    }

    /// The rates of every coordinate of every leg (m/s, rad/s) at the assembled configuration
    /// `(x, q)` for the operational velocity `xdot`: the least-squares solution of
    /// `J_leg qdot_leg = t(xdot)`, exact when the configuration is assembled and the leg is
    /// not singular.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`].
    pub fn leg_rates(
        &self,
        x: &Vector<N>,
        q: &Vector<N>,
        xdot: &Vector<N>,
    ) -> Result<[LegCoordinates; N]> {
        ensure_finite("operational velocity", xdot.as_slice())?;
        let legs = self.leg_coordinates(x, q)?;
        let platform = self.platform(x);
        let l = self.model.characteristic_length();
        Ok(std::array::from_fn(|i| {
            let twists = platform.twists(i);
            let mut t = Twist::zeros();
            for (j, tj) in twists.iter().enumerate() {
                t += tj * xdot[j];
            }
            self.model.legs()[i].rates(&legs[i], &t, l)
        }))
    }

    /// The accelerations of every coordinate of every leg (m/s^2, rad/s^2) at the assembled
    /// configuration `(x, q)` for the operational velocity `xdot` and acceleration `xddot`
    /// (see [`Leg`](super::Leg) for the derivation); exact when assembled and not singular.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`].
    pub fn leg_accelerations(
        &self,
        x: &Vector<N>,
        q: &Vector<N>,
        xdot: &Vector<N>,
        xddot: &Vector<N>,
    ) -> Result<[LegCoordinates; N]> {
        ensure_finite("operational acceleration", xddot.as_slice())?;
        let legs = self.leg_coordinates(x, q)?;
        let rates = self.leg_rates(x, q, xdot)?;
        let motion = self.platform_motion(&self.platform(x), x, xdot, xddot);
        let l = self.model.characteristic_length();
        Ok(std::array::from_fn(|i| {
            self.model.legs()[i].accelerations(&legs[i], &rates[i], &motion, l)
        }))
    }

    /// The motion of the platform origin at `(x, xdot, xddot)`.
    fn platform_motion(
        &self,
        platform: &Platform<N>,
        x: &Vector<N>,
        xdot: &Vector<N>,
        xddot: &Vector<N>,
    ) -> PlatformMotion {
        let space = self.model.space();
        let mut motion = PlatformMotion {
            origin: platform.origin,
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
            omega: Vector3::zeros(),
            omega_dot: Vector3::zeros(),
        };
        for (j, (w, v)) in platform.rates.iter().enumerate() {
            motion.velocity += v * xdot[j];
            motion.acceleration += v * xddot[j];
            motion.omega += w * xdot[j];
            motion.omega_dot +=
                w * xddot[j] + space.rate_derivative(x.as_slice(), xdot.as_slice(), j) * xdot[j];
        }
        motion
    }

    /// The motion of the platform and of every coordinate of every leg at the assembled
    /// configuration `(x, q)` for the operational velocity `xdot` and acceleration `xddot`, in
    /// one pass (the passive coordinates are solved once): what the body motions of a
    /// dynamic model need. The leg rates are `rate_jacobians[i] * xdot`, as
    /// [`leg_rates`](Self::leg_rates) gives them, and the accelerations those of
    /// [`leg_accelerations`](Self::leg_accelerations).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`].
    pub fn motion(
        &self,
        x: &Vector<N>,
        q: &Vector<N>,
        xdot: &Vector<N>,
        xddot: &Vector<N>,
    ) -> Result<ChainMotion<N>> {
        ensure_finite("operational velocity", xdot.as_slice())?;
        ensure_finite("operational acceleration", xddot.as_slice())?;
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let platform = self.platform(x);
        let motion = self.platform_motion(&platform, x, xdot, xddot);
        let l = self.model.characteristic_length();
        let mut out = ChainMotion {
            pose: self.model.space().pose(x.as_slice()),
            platform_rates: platform.rates,
            platform_velocity: (motion.omega, motion.velocity),
            platform_acceleration: (motion.omega_dot, motion.acceleration),
            legs: [LegFrames::EMPTY; N],
            rate_jacobians: [SMatrix::zeros(); N],
            rates: [LegCoordinates::default(); N],
            accelerations: [LegCoordinates::default(); N],
        };
        self.frames_into(&platform, q, &mut out.legs);
        for (i, (leg, f)) in self.model.legs().iter().zip(&out.legs).enumerate() {
            // the leg's frames and twists once, for its rates and its accelerations
            let at = leg.at(&f.coordinates, &f.joints, &f.end, l);
            out.rate_jacobians[i] = at.rate_jacobian(&platform.twists(i));
            out.rates[i] = leg.coordinates_of((out.rate_jacobians[i] * xdot).as_slice());
            out.accelerations[i] = leg.accelerations_at(&at, &out.rates[i], &motion);
        }
        Ok(out)
    }

    /// The working mode of the assembled configuration `(x, q)`: bit `i` is the sign of
    /// `B_ii` (1 for positive).
    ///
    /// # Errors
    /// Those of [`Mechanism::jacobians`].
    pub fn working_mode_of(&self, x: &Vector<N>, q: &Vector<N>) -> Result<WorkingMode> {
        let b = self.jacobians(x, q)?.b;
        Ok(WorkingMode(
            (0..N).filter(|&i| b[(i, i)] > 0.0).map(|i| 1 << i).sum(),
        ))
    }

    /// Whether the forward kinematics at the actuated joints `q` comes from a closed form
    /// that finds every assembly mode (a planar mechanism of closed-form legs, a pointing
    /// mechanism of two spherical-arc legs) rather than from the multistart, which can miss
    /// modes (see the type's documentation).
    #[must_use]
    pub fn forward_kinematics_is_exact(&self, q: &Vector<N>) -> bool {
        self.exact_assembly_modes(q).is_some()
    }

    /// The assembly modes at `q` in closed form: a planar mechanism of closed-form legs from
    /// the 3-RPR sextic, a pointing one of two arc legs from the two cones; none otherwise.
    fn exact_assembly_modes(&self, q: &Vector<N>) -> Option<Vec<Vector<N>>> {
        planar::rpr3_loop(&self.model, q.as_slice())
            .and_then(|lp| lp.assembly_modes().ok())
            .map(|modes| poses(&modes))
            .or_else(|| arc::assembly_modes(&self.model, q.as_slice()).map(|m| poses(&m)))
    }

    /// Wraps the angular operational coordinates into `(-pi, pi]`.
    fn wrapped(&self, x: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|j, _| {
            if self.model.space().is_angular(j) {
                wrap(x[j])
            } else {
                x[j]
            }
        })
    }

    /// For a pointing space, the assembled pose `x` (wrapped) with `|tilt| > pi/2` as
    /// `(pan + pi, pi - tilt)`, the same direction with the platform turned by `pi` about
    /// it, when the mechanism is assembled there too at `q` (its legs leave that spin free);
    /// otherwise `x`.
    fn canonical(&self, x: &Vector<N>, q: &Vector<N>) -> Vector<N> {
        if self.model.space() != OperationalSpace::Pointing || x[1].abs() <= FRAC_PI_2 {
            return *x;
        }
        let mut twin = *x;
        twin[0] = wrap(x[0] + PI);
        twin[1] = wrap(PI - x[1]);
        let l = self.model.characteristic_length();
        if self.loop_closure(&twin, q).norm() <= 1e-9 * l {
            twin
        } else {
            *x
        }
    }
}

/// One leg at a configuration ([`ChainMechanism::leg_frames`]), base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegFrames {
    /// The leg's coordinates (m, rad).
    pub coordinates: LegCoordinates,
    /// The frame of each coordinate's joint before its motion (unused ones the identity), as
    /// [`Leg::frames`](super::Leg::frames) gives them.
    pub joints: [Isometry3<f64>; MAX_LEG_COORDINATES],
    /// The leg's end frame.
    pub end: Isometry3<f64>,
    /// The closure error `(dtheta; dp)` (rad, m) of the end frame against the platform frame of
    /// the leg's attachment, as [`Leg::closure_error`](super::Leg::closure_error) gives it:
    /// zero when the leg is assembled.
    pub closure_error: nalgebra::Vector6<f64>,
}

/// The identity frame, as a constant.
const IDENTITY: Isometry3<f64> = Isometry3::from_parts(
    nalgebra::Translation3::new(0.0, 0.0, 0.0),
    nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(1.0, 0.0, 0.0, 0.0)),
);

impl LegFrames {
    /// No coordinate, identity frames: a slot to write a leg's frames to.
    pub(crate) const EMPTY: Self = Self {
        coordinates: LegCoordinates::EMPTY,
        joints: [IDENTITY; MAX_LEG_COORDINATES],
        end: IDENTITY,
        closure_error: nalgebra::Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };
}

/// The motion of a [`ChainMechanism`] at one state ([`ChainMechanism::motion`]), base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainMotion<const N: usize> {
    /// Pose of the platform frame.
    pub pose: Isometry3<f64>,
    /// Angular velocity (rad/s) and velocity of the platform origin (m/s) per unit rate of
    /// each operational coordinate.
    pub platform_rates: [(Vector3<f64>, Vector3<f64>); N],
    /// Angular velocity (rad/s) and velocity of the platform origin (m/s).
    pub platform_velocity: (Vector3<f64>, Vector3<f64>),
    /// Angular acceleration (rad/s^2) and acceleration of the platform origin (m/s^2).
    pub platform_acceleration: (Vector3<f64>, Vector3<f64>),
    /// Every leg's coordinates (m, rad), joint frames, end frame and closure error, as
    /// [`leg_frames`](ChainMechanism::leg_frames) gives them.
    pub legs: [LegFrames; N],
    /// Rates of every leg's coordinates per unit operational rate (row `k`: coordinate `k`,
    /// column `j`: operational coordinate `j`; unused rows zero).
    pub rate_jacobians: [SMatrix<f64, MAX_LEG_COORDINATES, N>; N],
    /// Rates of every leg's coordinates (m/s, rad/s).
    pub rates: [LegCoordinates; N],
    /// Accelerations of every leg's coordinates (m/s^2, rad/s^2).
    pub accelerations: [LegCoordinates; N],
}

/// The platform at one pose: each leg's attachment frame, the platform origin, and for each
/// operational coordinate the angular velocity and origin velocity per unit rate.
struct Platform<const N: usize> {
    targets: [Isometry3<f64>; N],
    origin: nalgebra::Vector3<f64>,
    rates: [(nalgebra::Vector3<f64>, nalgebra::Vector3<f64>); N],
}

impl<const N: usize> Platform<N> {
    /// The platform twists of the `N` coordinates at the attachment of leg `leg`.
    fn twists(&self, leg: usize) -> [Twist; N] {
        let arm = self.targets[leg].translation.vector - self.origin;
        std::array::from_fn(|j| {
            let (omega, v) = self.rates[j];
            let v = v + omega.cross(&arm);
            Twist::new(omega.x, omega.y, omega.z, v.x, v.y, v.z)
        })
    }
}

/// The poses of a list of closed-form assembly modes.
fn poses<const N: usize, P: std::ops::Index<usize, Output = f64>>(modes: &[P]) -> Vec<Vector<N>> {
    modes
        .iter()
        .map(|m| Vector::<N>::from_fn(|j, _| m[j]))
        .collect()
}

/// Component `k` of the Halton point `index` (radical inverse in the `k`-th prime base).
fn halton(index: usize, k: usize) -> f64 {
    const PRIMES: [usize; 6] = [2, 3, 5, 7, 11, 13];
    let base = PRIMES[k % PRIMES.len()];
    let (mut f, mut r, mut i) = (1.0, 0.0, index);
    while i > 0 {
        f /= base as f64;
        r += f * (i % base) as f64;
        i /= base;
    }
    r
}

impl<const N: usize> Mechanism<N> for ChainMechanism<N> {
    fn operational_kinds(&self) -> [CoordinateKind; N] {
        std::array::from_fn(|j| {
            if self.model.space().is_angular(j) {
                CoordinateKind::Angular
            } else {
                CoordinateKind::Linear
            }
        })
    }

    fn joint_kinds(&self) -> [CoordinateKind; N] {
        std::array::from_fn(|i| self.model.legs()[i].kind)
    }

    fn working_mode_count(&self) -> u32 {
        1 << N
    }

    fn inverse_kinematics(&self, x: &Vector<N>, mode: WorkingMode) -> Result<Vector<N>> {
        ensure_finite("pose", x.as_slice())?;
        self.check_mode(mode)?;
        let platform = self.platform(x);
        let mut q = Vector::<N>::zeros();
        for i in 0..N {
            q[i] = self.actuated_inverse(&platform, i, mode)?;
        }
        Ok(q)
    }

    fn forward_kinematics(&self, q: &Vector<N>) -> Result<Vec<Vector<N>>> {
        ensure_finite("joint position", q.as_slice())?;
        let l = self.model.characteristic_length();
        let home = Vector::<N>::from_fn(|j, _| self.model.home()[j]);
        let radius = self.model.search_radius();
        let settings = NewtonSettings {
            max_iterations: 30,
            tolerance: 1e-12 * l,
        };
        // the closed-form modes are refined below like any start
        let exact = self.exact_assembly_modes(q);
        let multistart = exact.is_none();
        let starts = (0..=FK_STARTS_PER_DOF * N)
            .take_while(|_| multistart)
            .map(|start| {
                if start == 0 {
                    return home;
                }
                Vector::<N>::from_fn(|j, _| {
                    let u = 2.0 * halton(start, j) - 1.0;
                    if self.model.space().is_angular(j) {
                        home[j] + u * std::f64::consts::PI
                    } else {
                        home[j] + u * radius
                    }
                })
            });
        let mut poses: Vec<Vector<N>> = Vec::new();
        for guess in exact.into_iter().flatten().chain(starts) {
            let Ok(x) = self.forward_kinematics_near(q, &guess, settings) else {
                continue;
            };
            if self.loop_closure(&x, q).norm() > 1e-9 * l {
                continue;
            }
            let x = self.canonical(&self.wrapped(&x), q);
            let duplicate = poses.iter().any(|p| {
                (0..N).all(|j| {
                    let d = if self.model.space().is_angular(j) {
                        wrap(p[j] - x[j]).abs()
                    } else {
                        (p[j] - x[j]).abs() / l
                    };
                    d < 1e-7
                })
            });
            if !duplicate {
                poses.push(x);
            }
        }
        Ok(poses)
    }

    fn loop_closure(&self, x: &Vector<N>, q: &Vector<N>) -> Vector<N> {
        let platform = self.platform(x);
        let targets = &platform.targets;
        let l = self.model.characteristic_length();
        Vector::<N>::from_fn(|i, _| {
            let leg = &self.model.legs()[i];
            if let Some(s) = &leg.shortcut {
                return s.closure(&targets[i], q[i]);
            }
            let coords = leg.passive(&targets[i], q[i], l);
            let twists = platform.twists(i);
            let act = leg.actuation(&coords, &twists, l);
            let e = leg.closure_error(&coords, &targets[i]);
            act.moment.dot(&e.fixed_rows::<3>(0)) + act.force.dot(&e.fixed_rows::<3>(3))
        })
    }

    fn jacobians(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Jacobians<N>> {
        ensure_finite("pose", x.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        let platform = self.platform(x);
        let targets = &platform.targets;
        let l = self.model.characteristic_length();
        let mut a = Matrix::<N>::zeros();
        let mut b = Matrix::<N>::zeros();
        for (i, leg) in self.model.legs().iter().enumerate() {
            let twists = platform.twists(i);
            let (row, b_ii) = match &leg.shortcut {
                Some(s) => s.actuation(&targets[i], q[i], &twists),
                None => {
                    let coords = leg.passive(&targets[i], q[i], l);
                    let act = leg.actuation(&coords, &twists, l);
                    (act.row, act.b)
                }
            };
            for j in 0..N {
                a[(i, j)] = row[j];
            }
            b[(i, i)] = b_ii;
        }
        Ok(Jacobians { a, b })
    }

    /// `J = B^-1 A` with `B` diagonal: row `i` of `A` divided by `B_ii`.
    fn jacobian(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Matrix<N>> {
        let Jacobians { mut a, b } = self.jacobians(x, q)?;
        let scale = b.diagonal().amax();
        for i in 0..N {
            let pivot = b[(i, i)];
            if pivot.is_nan() || pivot.abs() <= f64::EPSILON * scale {
                return Err(KinematicsError::Singular {
                    kind: crate::error::Singularity::Serial,
                    inverse_condition: crate::indices::inverse_condition_number(&b),
                });
            }
            for j in 0..N {
                a[(i, j)] /= pivot;
            }
        }
        Ok(a)
    }

    fn joint_limits(&self) -> JointLimits<N> {
        let legs = self.model.legs();
        JointLimits {
            min: Vector::<N>::from_fn(|i, _| legs[i].limits.0),
            max: Vector::<N>::from_fn(|i, _| legs[i].limits.1),
        }
    }

    fn characteristic_length(&self) -> f64 {
        self.model.characteristic_length()
    }
}
