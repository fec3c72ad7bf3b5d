//! One evaluated leg: its chain of one-degree-of-freedom coordinates, their frames and twists,
//! the leg's closure solved numerically, and its actuation wrench (Joshi and Tsai 2002).

use nalgebra::{
    Isometry3, Matrix6, Quaternion, SMatrix, SymmetricEigen, Translation3, UnitQuaternion, Vector3,
};

use super::link::{Link, ParallelogramBars};
use super::mechanism::LegFrames;
use super::model::MAX_LEG_COORDINATES as MAX;
use super::space::Twist;
use crate::linalg::solve;
use crate::mechanism::CoordinateKind;

/// The motion of one coordinate, in the frame of its joint (see [`Leg::motion`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// Rotation `q` (rad) about the unit axis through the frame origin.
    Revolute(Vector3<f64>),
    /// Translation `q` (m) along the unit axis.
    Prismatic(Vector3<f64>),
    /// Translation by `Rot(axis, q) bar` (m), `q` in rad: a parallelogram's far side.
    Parallelogram {
        /// Unit hinge axis.
        axis: Vector3<f64>,
        /// Long side at `q = 0` (m).
        bar: Vector3<f64>,
    },
}

impl Motion {
    /// The transform from the joint frame to the frame after the motion by `q` (m or rad).
    #[must_use]
    pub fn transform(&self, q: f64) -> Isometry3<f64> {
        match *self {
            Self::Revolute(axis) => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_scaled_axis(axis * q),
            ),
            Self::Prismatic(axis) => Isometry3::translation(axis.x * q, axis.y * q, axis.z * q),
            Self::Parallelogram { axis, bar } => {
                let t = UnitQuaternion::from_scaled_axis(axis * q) * bar;
                Isometry3::translation(t.x, t.y, t.z)
            }
        }
    }

    /// [`transform`](Self::transform) for the unit axes of a [`Leg`]'s coordinates (and a bar
    /// perpendicular to its hinge, as the description checks): one `sin_cos` of the
    /// coordinate, no normalization.
    pub(crate) fn unit_transform(&self, q: f64) -> Isometry3<f64> {
        match *self {
            Self::Revolute(axis) => {
                let (s, c) = (0.5 * q).sin_cos();
                Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::new_unchecked(Quaternion::from_parts(c, axis * s)),
                )
            }
            Self::Prismatic(axis) => Isometry3::translation(axis.x * q, axis.y * q, axis.z * q),
            Self::Parallelogram { axis, bar } => {
                let t = turned_bar(&axis, &bar, q);
                Isometry3::translation(t.x, t.y, t.z)
            }
        }
    }

    fn is_angular(&self) -> bool {
        !matches!(self, Self::Prismatic(_))
    }
}

/// The rotation vector of `r` ([`UnitQuaternion::scaled_axis`]), without its `atan2` near
/// the identity: for `|imag| <= 1e-8` the vector `2 imag sign(w)` equals it to round-off (the
/// next term of `2 asin(s) / s` is `s^2 / 3`), which is where an assembled leg's closure
/// error is.
fn rotation_vector(r: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = r.quaternion();
    let imag = q.imag();
    if imag.norm_squared() <= 1e-16 {
        imag * (2.0 * q.w.signum())
    } else {
        r.scaled_axis()
    }
}

/// `Rot(axis, q) bar` for a unit `axis` perpendicular to `bar` (Rodrigues' formula):
/// `bar cos q + (axis x bar) sin q`.
pub(crate) fn turned_bar(axis: &Vector3<f64>, bar: &Vector3<f64>, q: f64) -> Vector3<f64> {
    let (s, c) = q.sin_cos();
    bar * c + axis.cross(bar) * s
}

/// One coordinate of a leg: its motion, then the fixed placement of the next frame.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Coordinate {
    pub(crate) motion: Motion,
    pub(crate) after: Isometry3<f64>,
    /// Index of the described joint this coordinate belongs to.
    pub(crate) joint: usize,
}

impl Coordinate {
    /// The next joint frame from the joint frame `frame` at the value `q`:
    /// `frame * motion(q) * after`, with the motion's zero translation or rotation skipped.
    #[inline]
    pub(crate) fn advance(&self, frame: &Isometry3<f64>, q: f64) -> Isometry3<f64> {
        let (rotation, shift) = match self.motion {
            Motion::Revolute(_) => (
                frame.rotation * self.motion.unit_transform(q).rotation,
                Vector3::zeros(),
            ),
            Motion::Prismatic(axis) => (frame.rotation, axis * q),
            Motion::Parallelogram { axis, bar } => (frame.rotation, turned_bar(&axis, &bar, q)),
        };
        let origin = frame.translation.vector
            + frame.rotation * shift
            + rotation * self.after.translation.vector;
        Isometry3::from_parts(origin.into(), rotation * self.after.rotation)
    }
}

/// The values of the coordinates of one leg (m or rad), in chain order from the base: one per
/// R, P, Pa joint, two per U (first axis, second axis) and C (rotation, translation), none for
/// a final S. Fixed capacity ([`MAX_LEG_COORDINATES`](super::MAX_LEG_COORDINATES)): no
/// allocation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegCoordinates {
    values: [f64; MAX],
    count: usize,
}

impl LegCoordinates {
    /// No coordinate.
    pub(crate) const EMPTY: Self = Self {
        values: [0.0; MAX],
        count: 0,
    };

    /// The coordinate values.
    #[must_use]
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.count]
    }

    /// Number of coordinates.
    #[must_use]
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether the leg has no coordinate.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// The coordinate values, to set.
    pub(crate) fn values_mut(&mut self) -> &mut [f64] {
        &mut self.values[..self.count]
    }
}

impl std::ops::Index<usize> for LegCoordinates {
    type Output = f64;

    fn index(&self, k: usize) -> &f64 {
        &self.as_slice()[k]
    }
}

/// The motion of the platform at one instant, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PlatformMotion {
    /// Position of the platform origin (m).
    pub(crate) origin: Vector3<f64>,
    /// Its velocity (m/s).
    pub(crate) velocity: Vector3<f64>,
    /// Its acceleration (m/s^2).
    pub(crate) acceleration: Vector3<f64>,
    /// Angular velocity (rad/s).
    pub(crate) omega: Vector3<f64>,
    /// Angular acceleration (rad/s^2).
    pub(crate) omega_dot: Vector3<f64>,
}

/// The actuation of a leg at a configuration: the row of `A` and the entry of `B`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Actuation {
    /// `w . t_j` for the platform twist `t_j` of each operational coordinate.
    pub(crate) row: [f64; 6],
    /// `w . s_a` for the twist `s_a` of the actuated joint.
    pub(crate) b: f64,
    /// The wrench `(m; f)` about the leg's end point (N m, N per unit force).
    pub(crate) moment: Vector3<f64>,
    /// Its force.
    pub(crate) force: Vector3<f64>,
}

/// A leg at one configuration ([`Leg::at`]): its coordinates, their twists at the end point
/// (columns, unused ones zero), its joint frames and end frame, and the normal equations of
/// its velocity closure, factored once (`L D L^T`) for every least-squares solve at that
/// configuration.
pub(crate) struct LegAt<'a> {
    pub(crate) q: &'a LegCoordinates,
    pub(crate) jac: SMatrix<f64, 6, MAX>,
    pub(crate) pre: &'a [Isometry3<f64>; MAX],
    pub(crate) end: &'a Isometry3<f64>,
    /// The twists in rows `(omega; v / l)` (the `omega` rows zero for a final S).
    scaled: SMatrix<f64, 6, MAX>,
    /// The factor of `scaled^T scaled = L D L^T` over the leg's coordinates (row `k` holds
    /// column `k` of the unit triangular `L`, its diagonal `1 / D_kk`), or `None` where the
    /// normal equations are singular.
    factor: Option<[[f64; MAX]; MAX]>,
    l: f64,
}

/// Relative pivot under which the normal equations of a leg's velocity closure are singular.
const SINGULAR_PIVOT: f64 = 1e-14;

/// The factor `L D L^T` (`L` unit lower triangular, as `L^T` by rows, with `1 / D_jj` on the
/// diagonal) of the leading `n x n` block of the symmetric `h`, or `None` when a pivot is
/// below [`SINGULAR_PIVOT`] times the largest diagonal entry (or not finite): a Cholesky
/// factorization without its square roots.
fn ldl(h: &SMatrix<f64, MAX, MAX>, n: usize) -> Option<[[f64; MAX]; MAX]> {
    let scale = (0..n).map(|k| h[(k, k)]).fold(0.0_f64, f64::max);
    // u[k][i] = L_ik: row k of L^T, so that both solves run along contiguous rows;
    // e[k][i] = L_ik D_kk, kept for the updates
    let mut u = [[0.0; MAX]; MAX];
    let mut e = [[0.0; MAX]; MAX];
    for j in 0..n {
        let d = h[(j, j)] - (0..j).map(|k| e[k][j] * u[k][j]).sum::<f64>();
        if d.is_nan() || d <= SINGULAR_PIVOT * scale {
            return None;
        }
        let inv = 1.0 / d;
        // the diagonal holds 1 / D_jj: the solves multiply instead of dividing
        u[j][j] = inv;
        for i in j + 1..n {
            let s = h[(i, j)] - (0..j).map(|k| e[k][i] * u[k][j]).sum::<f64>();
            e[j][i] = s;
            u[j][i] = s * inv;
        }
    }
    Some(u)
}

impl LegAt<'_> {
    /// Least-squares solution `z` of `jac z = rhs` for `M` right-hand sides (twists at the end
    /// point, only their velocity for a final S), in the metric `(omega; v / l)`; unused rows
    /// zero, all zero where the normal equations are singular.
    pub(crate) fn least_squares_columns<const M: usize>(
        &self,
        mut rhs: SMatrix<f64, 6, M>,
    ) -> SMatrix<f64, MAX, M> {
        let Some(l) = &self.factor else {
            return SMatrix::zeros();
        };
        // the omega rows of `scaled` are zero for a final S: its rhs' omega rows drop out
        let v = rhs.fixed_rows::<3>(3) * (1.0 / self.l);
        rhs.fixed_rows_mut::<3>(3).copy_from(&v);
        let n = self.q.len();
        let mut sol = self.scaled.tr_mul(&rhs);
        for c in 0..M {
            let z = &mut sol.as_mut_slice()[c * MAX..(c + 1) * MAX];
            // L y = g, then D L^T z = y
            for i in 0..n {
                let mut s = z[i];
                for k in 0..i {
                    s -= l[k][i] * z[k];
                }
                z[i] = s;
            }
            for i in (0..n).rev() {
                let mut s = z[i] * l[i][i];
                for k in i + 1..n {
                    s -= l[i][k] * z[k];
                }
                z[i] = s;
            }
        }
        if sol.iter().all(|v| v.is_finite()) {
            sol
        } else {
            SMatrix::zeros()
        }
    }

    /// [`least_squares_columns`](Self::least_squares_columns) for one twist, as the leg's
    /// coordinates (rates or accelerations).
    pub(crate) fn least_squares(&self, rhs: &Twist) -> LegCoordinates {
        LegCoordinates {
            values: self.least_squares_columns(*rhs).into(),
            count: self.q.len(),
        }
    }

    /// Rates of the coordinates per unit rate of each platform twist `twists[j]` (taken at the
    /// end point): column `j` is the least-squares solution for `twists[j]`.
    pub(crate) fn rate_jacobian<const N: usize>(
        &self,
        twists: &[Twist; N],
    ) -> SMatrix<f64, MAX, N> {
        self.least_squares_columns(SMatrix::<f64, 6, N>::from_fn(|r, j| twists[j][r]))
    }
}

/// The bodies and the stiffness of one described joint, evaluated.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct JointData {
    pub(crate) link: Option<Link>,
    pub(crate) stiffness: Option<f64>,
    pub(crate) bars: Option<ParallelogramBars>,
}

/// One leg of a [`ChainModel`](super::ChainModel), with every formula evaluated.
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    pub(crate) name: Option<String>,
    pub(crate) base: Isometry3<f64>,
    pub(crate) coordinates: Vec<Coordinate>,
    /// Per described joint (including a final S), its bodies and stiffness.
    pub(crate) joints: Vec<JointData>,
    pub(crate) platform_link: Option<Link>,
    pub(crate) actuated: usize,
    pub(crate) kind: CoordinateKind,
    pub(crate) limits: (f64, f64),
    pub(crate) spherical_end: bool,
    pub(crate) attachment: Isometry3<f64>,
    /// The closed-form sub-solver of the leg, if it has one.
    pub(crate) shortcut: Option<super::shortcut::Shortcut>,
    /// The closed-form solver of the leg's passive coordinates, if it has one.
    pub(crate) passive_form: Option<super::passive::ClosedPassive>,
}

/// Convergence threshold of the leg solver on the scaled residual (rad, and m / `l_ch`).
const TOLERANCE: f64 = 1e-13;
/// Iterations of the leg solver per start.
const ITERATIONS: usize = 60;
/// Starts tried by the passive solve when the first one does not close the leg.
const PASSIVE_STARTS: usize = 4;

/// Wraps an angle into `(-pi, pi]`.
pub(crate) fn wrap(angle: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let w = angle - tau * ((angle + std::f64::consts::PI) / tau).floor();
    if w <= -std::f64::consts::PI {
        w + tau
    } else {
        w
    }
}

impl Leg {
    /// The leg's name, if the description gives one.
    #[must_use]
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// Number of coordinates of the leg (see [`LegCoordinates`]).
    #[must_use]
    pub fn coordinate_count(&self) -> usize {
        self.coordinates.len()
    }

    /// Index of the actuated coordinate among the leg's coordinates.
    #[must_use]
    pub fn actuated_coordinate(&self) -> usize {
        self.actuated
    }

    /// Index of the described joint that coordinate `k` belongs to.
    #[must_use]
    pub fn joint_of(&self, k: usize) -> usize {
        self.coordinates[k].joint
    }

    /// Number of described joints of the leg (a final S included).
    #[must_use]
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// The coordinates of described joint `joint` (empty for a final S, two for U and C).
    #[must_use]
    pub fn coordinates_of_joint(&self, joint: usize) -> std::ops::Range<usize> {
        let first = self.coordinates.iter().position(|c| c.joint == joint);
        match first {
            Some(first) => {
                let count = self.coordinates[first..]
                    .iter()
                    .take_while(|c| c.joint == joint)
                    .count();
                first..first + count
            }
            None => self.coordinates.len()..self.coordinates.len(),
        }
    }

    /// The body that described joint `joint` carries (frame: the joint's frame after its
    /// motion, see [`link`](super::link)), if the description gives one.
    #[must_use]
    pub fn link(&self, joint: usize) -> Option<&Link> {
        self.joints.get(joint).and_then(|j| j.link.as_ref())
    }

    /// The stiffness of described joint `joint` (N/m or N m/rad per coordinate): the
    /// actuator's for the actuated joint, a spring's for a passive one; none: rigid actuator,
    /// free passive joint.
    #[must_use]
    pub fn joint_stiffness(&self, joint: usize) -> Option<f64> {
        self.joints.get(joint).and_then(|j| j.stiffness)
    }

    /// The long sides of described joint `joint` if it is a parallelogram whose description
    /// gives them.
    #[must_use]
    pub fn parallelogram_bars(&self, joint: usize) -> Option<&ParallelogramBars> {
        self.joints.get(joint).and_then(|j| j.bars.as_ref())
    }

    /// The part of the platform that the leg's end carries (frame: the leg's end frame), if
    /// the description gives one.
    #[must_use]
    pub fn platform_link(&self) -> Option<&Link> {
        self.platform_link.as_ref()
    }

    /// The motion of coordinate `k` in its joint frame (the frame before its motion, see
    /// [`frames`](Self::frames)).
    #[must_use]
    pub fn motion(&self, k: usize) -> Motion {
        self.coordinates[k].motion
    }

    /// The fixed placement of the next frame in the frame after the motion of coordinate `k`
    /// (a joint's `to_next` after its last coordinate, the identity between the two
    /// coordinates of a U or a C joint).
    #[must_use]
    pub fn placement(&self, k: usize) -> &Isometry3<f64> {
        &self.coordinates[k].after
    }

    /// Whether coordinate `k` is an angle (R, Pa, the rotations of U and C).
    #[must_use]
    pub fn is_angular(&self, k: usize) -> bool {
        self.coordinates[k].motion.is_angular()
    }

    /// Frame of the leg's first joint in the base frame.
    #[must_use]
    pub fn base(&self) -> &Isometry3<f64> {
        &self.base
    }

    /// Frame of the leg's end in the platform frame.
    #[must_use]
    pub fn attachment(&self) -> &Isometry3<f64> {
        &self.attachment
    }

    /// Whether the inverse kinematics, loop closure and actuation of the leg are in closed
    /// form (a leg whose end stays at a fixed distance from a point moved by the actuator
    /// alone, or at the actuated length from a fixed point; in a pointing space, a spherical
    /// leg whose pointing axis stays at a fixed angle from an axis turned by the actuator
    /// alone, as the wrist's).
    #[must_use]
    pub fn has_closed_form(&self) -> bool {
        self.shortcut.is_some()
    }

    /// Whether the leg's passive coordinates are solved in closed form for a given actuated
    /// one (Paden-Kahan sub-problems: the passive joints split into at most two that place the
    /// leg's end point about one pivot and at most two revolutes about the end point, as in
    /// every leg [`has_closed_form`](Self::has_closed_form) recognizes and the U-P-U legs;
    /// see [`ChainMechanism::leg_coordinates`](super::ChainMechanism::leg_coordinates)).
    /// Otherwise, or off the assembly, they come from the numeric least-squares solver.
    #[must_use]
    pub fn has_closed_form_passive(&self) -> bool {
        self.passive_form.is_some()
    }

    /// Whether the leg ends in a spherical joint (only the position of its end is closed).
    #[must_use]
    pub fn ends_in_spherical_joint(&self) -> bool {
        self.spherical_end
    }

    /// Leg coordinates with the given values (the first ones; missing ones 0, extra ones
    /// ignored), e.g. to compare
    /// a finite difference with [`ChainMechanism::leg_rates`](super::ChainMechanism::leg_rates).
    #[must_use]
    pub fn coordinates_of(&self, values: &[f64]) -> LegCoordinates {
        self.coordinates_from(values)
    }

    pub(crate) fn coordinates_from(&self, values: &[f64]) -> LegCoordinates {
        let mut c = LegCoordinates {
            values: [0.0; MAX],
            count: self.coordinates.len(),
        };
        let n = values.len().min(self.coordinates.len());
        c.values[..n].copy_from_slice(&values[..n]);
        c
    }

    /// The frame of each joint before its motion (in the base frame) and the leg's end frame,
    /// at the coordinates `q`.
    #[must_use]
    pub fn frames(&self, q: &LegCoordinates) -> ([Isometry3<f64>; MAX], Isometry3<f64>) {
        let mut pre = [Isometry3::identity(); MAX];
        let mut frame = self.base;
        for (k, c) in self.coordinates.iter().enumerate() {
            pre[k] = frame;
            frame = c.advance(&frame, q.values[k]);
        }
        (pre, frame)
    }

    /// The leg's joints at the coordinates `q`, for drawings: each described joint from its
    /// frame before its first coordinate's motion to its frame after its last one (before the
    /// fixed placement of the next joint), its kind from its motions (one revolute: R, one
    /// prismatic: P, two revolutes: U, a revolute and a prismatic: C, a parallelogram: Pa),
    /// and a final S at the end frame when the leg ends in one.
    pub(crate) fn skeleton(&self, q: &LegCoordinates) -> crate::skeleton::SkeletonLeg {
        use crate::skeleton::{JointKind, SkeletonJoint};
        let (pre, end) = self.frames(q);
        let mut joints: Vec<SkeletonJoint> = Vec::new();
        let mut k = 0;
        while k < self.coordinates.len() {
            let joint = self.coordinates[k].joint;
            let last = (k..self.coordinates.len())
                .take_while(|&m| self.coordinates[m].joint == joint)
                .last()
                .unwrap_or(k);
            let motions: Vec<Motion> = (k..=last).map(|m| self.coordinates[m].motion).collect();
            let kind = match motions.as_slice() {
                [Motion::Prismatic(_)] => JointKind::P,
                [Motion::Parallelogram { .. }] => JointKind::Pa,
                [Motion::Revolute(_), Motion::Revolute(_)] => JointKind::U,
                [Motion::Revolute(_), Motion::Prismatic(_)] => JointKind::C,
                _ => JointKind::R,
            };
            let axis = match self.coordinates[k].motion {
                Motion::Revolute(a)
                | Motion::Prismatic(a)
                | Motion::Parallelogram { axis: a, .. } => a,
            };
            let moved = pre[last] * self.coordinates[last].motion.unit_transform(q.values[last]);
            joints.push(SkeletonJoint {
                kind,
                from: pre[k].translation.vector,
                to: moved.translation.vector,
                axis: pre[k].rotation * axis,
                actuated: (k..=last).contains(&self.actuated),
            });
            k = last + 1;
        }
        if self.spherical_end {
            joints.push(SkeletonJoint::at(
                JointKind::S,
                end.translation.vector,
                Vector3::zeros(),
                false,
            ));
        }
        crate::skeleton::SkeletonLeg {
            base: self.base.translation.vector,
            joints,
            end: end.translation.vector,
        }
    }

    /// Twist `(omega; v)` that a unit rate of coordinate `k` gives the leg's end, with `v` the
    /// velocity of `point`, in base-frame components; `pre` is the joint frame of `k`.
    fn twist(&self, k: usize, q: f64, pre: &Isometry3<f64>, point: &Vector3<f64>) -> Twist {
        let (omega, v) = match self.coordinates[k].motion {
            Motion::Revolute(axis) => {
                let omega = pre.rotation * axis;
                (omega, omega.cross(&(point - pre.translation.vector)))
            }
            Motion::Prismatic(axis) => (Vector3::zeros(), pre.rotation * axis),
            Motion::Parallelogram { axis, bar } => {
                let arm = turned_bar(&axis, &bar, q);
                (Vector3::zeros(), pre.rotation * axis.cross(&arm))
            }
        };
        Twist::new(omega.x, omega.y, omega.z, v.x, v.y, v.z)
    }

    /// Twists of every coordinate at the leg's end point (columns, unused ones zero), and the
    /// joint frames and end frame.
    #[must_use]
    pub fn twists(
        &self,
        q: &LegCoordinates,
    ) -> (SMatrix<f64, 6, MAX>, [Isometry3<f64>; MAX], Isometry3<f64>) {
        let (pre, end) = self.frames(q);
        (self.twist_columns(q, &pre, &end), pre, end)
    }

    /// The twist columns of [`twists`](Self::twists) from the frames `(pre, end)` of `q`.
    fn twist_columns(
        &self,
        q: &LegCoordinates,
        pre: &[Isometry3<f64>; MAX],
        end: &Isometry3<f64>,
    ) -> SMatrix<f64, 6, MAX> {
        let point = end.translation.vector;
        let mut columns = SMatrix::<f64, 6, MAX>::zeros();
        for (k, frame) in pre.iter().enumerate().take(self.coordinates.len()) {
            columns.set_column(k, &self.twist(k, q.values[k], frame, &point));
        }
        columns
    }

    /// Closure error `(dtheta; dp / l)` of the leg's end frame against `target`: rotation
    /// vector of `R_target R_end^T` (zero for a final spherical joint) and offset of the
    /// origins divided by the length scale `l`.
    fn residual(&self, end: &Isometry3<f64>, target: &Isometry3<f64>, l: f64) -> Twist {
        let dp = (target.translation.vector - end.translation.vector) / l;
        let dtheta = if self.spherical_end {
            Vector3::zeros()
        } else {
            rotation_vector(&(target.rotation * end.rotation.inverse()))
        };
        Twist::new(dtheta.x, dtheta.y, dtheta.z, dp.x, dp.y, dp.z)
    }

    /// Closure error `(dtheta; dp)` (rad, m) of the leg at `q` against the platform frame
    /// `target` of its attachment: zero when the leg is assembled.
    #[must_use]
    pub fn closure_error(&self, q: &LegCoordinates, target: &Isometry3<f64>) -> Twist {
        let (_, end) = self.frames(q);
        self.frame_error(&end, target)
    }

    /// [`closure_error`](Self::closure_error) of the leg's end frame `end`.
    pub(crate) fn frame_error(&self, end: &Isometry3<f64>, target: &Isometry3<f64>) -> Twist {
        self.residual(end, target, 1.0)
    }

    /// Damped Gauss-Newton (Levenberg-Marquardt) on the closure of the leg against `target`,
    /// over the coordinates marked `free`, from `q`. Returns the final scaled residual norm.
    fn solve(
        &self,
        target: &Isometry3<f64>,
        q: &mut LegCoordinates,
        free: &[bool; MAX],
        l: f64,
    ) -> f64 {
        let n = self.coordinates.len();
        // the frames of the current q, kept from the accepted trial
        let (mut pre, mut end) = self.frames(q);
        let mut r = self.residual(&end, target, l);
        let mut cost = r.norm_squared();
        let mut mu = 1e-9;
        for _ in 0..ITERATIONS {
            if cost.sqrt() <= TOLERANCE {
                break;
            }
            let mut jac = self.twist_columns(q, &pre, &end);
            for (k, &is_free) in free.iter().enumerate() {
                let mut col = jac.column_mut(k);
                if k >= n || !is_free {
                    col.fill(0.0);
                    continue;
                }
                if self.spherical_end {
                    col.fixed_rows_mut::<3>(0).fill(0.0);
                }
                let v = col.fixed_rows::<3>(3) / l;
                col.fixed_rows_mut::<3>(3).copy_from(&v);
            }
            let h = jac.transpose() * jac;
            let g = jac.transpose() * r;
            let mut accepted = false;
            for _ in 0..12 {
                let mut damped = h;
                for k in 0..MAX {
                    if k < n && free[k] {
                        damped[(k, k)] += mu * h[(k, k)] + 1e-14;
                    } else {
                        damped[(k, k)] = 1.0;
                    }
                }
                let Some(step) = solve(&damped, &g) else {
                    mu *= 10.0;
                    continue;
                };
                let mut trial = *q;
                for k in 0..n {
                    trial.values[k] += step[k];
                }
                let (trial_pre, trial_end) = self.frames(&trial);
                let r_trial = self.residual(&trial_end, target, l);
                let c = r_trial.norm_squared();
                if c < cost {
                    *q = trial;
                    (pre, end) = (trial_pre, trial_end);
                    r = r_trial;
                    // a non-zero least-squares minimum: stop once it no longer decreases
                    accepted = cost - c > 1e-12 * cost;
                    cost = c;
                    mu = (mu * 0.1).max(1e-12);
                    break;
                }
                mu *= 10.0;
            }
            if !accepted {
                break;
            }
        }
        for k in 0..n {
            if self.coordinates[k].motion.is_angular() {
                q.values[k] = wrap(q.values[k]);
            }
        }
        cost.sqrt()
    }

    /// The deterministic starts of the leg solver: all coordinates 0, then each angular
    /// coordinate but `fixed` in turn at `pi/2`, `-pi/2` and `pi`.
    fn starts(&self, fixed: Option<usize>) -> impl Iterator<Item = LegCoordinates> + '_ {
        let zero = self.coordinates_from(&[]);
        let offsets = [
            std::f64::consts::FRAC_PI_2,
            -std::f64::consts::FRAC_PI_2,
            std::f64::consts::PI,
        ];
        std::iter::once(zero).chain(
            (0..self.coordinates.len())
                .filter(move |&k| Some(k) != fixed && self.coordinates[k].motion.is_angular())
                .flat_map(move |k| {
                    offsets.into_iter().map(move |o| {
                        let mut s = zero;
                        s.values[k] = o;
                        s
                    })
                }),
        )
    }

    /// The inverse kinematics of the leg: coordinates that close it on `target` with the
    /// sign of its `B` entry (`positive`: `b >= 0`), from the first start of
    /// [`starts`](Self::starts) that converges to such a solution.
    ///
    /// `Err(deficit)` when no start closes the leg with that sign: `deficit` is the smallest
    /// residual reached (m, rad scaled by `l`), 0 if the leg closes with the other sign only.
    pub(crate) fn inverse(
        &self,
        target: &Isometry3<f64>,
        platform_twists: &[Twist],
        l: f64,
        positive: bool,
    ) -> Result<LegCoordinates, f64> {
        let free = [true; MAX];
        let mut best = f64::INFINITY;
        for mut q in self.starts(None) {
            let residual = self.solve(target, &mut q, &free, l);
            if residual <= 1e-10 {
                best = 0.0;
                let act = self.actuation(&q, platform_twists, l);
                if (act.b >= 0.0) == positive {
                    return Ok(q);
                }
            } else {
                best = best.min(residual * l);
            }
        }
        Err(best)
    }

    /// The passive coordinates that close the leg on `target` (or come closest, in the least
    /// squares sense) with the actuated coordinate at `actuated`.
    pub(crate) fn passive(&self, target: &Isometry3<f64>, actuated: f64, l: f64) -> LegCoordinates {
        let mut out = LegFrames::EMPTY;
        self.passive_into(target, actuated, l, &mut out);
        out.coordinates
    }

    /// [`passive`](Self::passive), written to `out` with the joint frames and the end frame at
    /// the result (as [`frames`](Self::frames) gives them) and its closure error against
    /// `target` (as [`closure_error`](Self::closure_error) gives it).
    pub(crate) fn passive_into(
        &self,
        target: &Isometry3<f64>,
        actuated: f64,
        l: f64,
        out: &mut LegFrames,
    ) {
        if let Some((q, end)) = self
            .passive_form
            .and_then(|form| form.solve(self, target, actuated, &mut out.joints))
        {
            let error = self.frame_error(&end, target);
            let scaled = error.fixed_rows::<3>(0).norm_squared()
                + error.fixed_rows::<3>(3).norm_squared() / (l * l);
            if scaled <= 1e-20 {
                (out.coordinates, out.end, out.closure_error) = (q, end, error);
                return;
            }
        }
        let q = self.passive_numeric(target, actuated, l);
        let (pre, end) = self.frames(&q);
        *out = LegFrames {
            coordinates: q,
            joints: pre,
            end,
            closure_error: self.frame_error(&end, target),
        };
    }

    /// [`passive`](Self::passive) by the damped Gauss-Newton solver, from the first of
    /// [`PASSIVE_STARTS`] starts that closes the leg (else the best one).
    fn passive_numeric(&self, target: &Isometry3<f64>, actuated: f64, l: f64) -> LegCoordinates {
        let mut free = [true; MAX];
        free[self.actuated] = false;
        let mut best: Option<(f64, LegCoordinates)> = None;
        for mut q in self.starts(Some(self.actuated)).take(PASSIVE_STARTS) {
            q.values[self.actuated] = actuated;
            let residual = self.solve(target, &mut q, &free, l);
            if residual <= 1e-10 {
                return q;
            }
            if best.is_none_or(|(r, _)| residual < r) {
                best = Some((residual, q));
            }
        }
        best.map_or_else(|| self.coordinates_from(&[]), |(_, q)| q)
    }

    /// The actuation wrench of the leg at `q` paired with the platform twists (taken at the
    /// leg's end point) and with the actuated joint's twist (Joshi and Tsai 2002).
    ///
    /// The wrench is reciprocal to every passive twist of the leg (including the three
    /// rotations of a final spherical joint) and, among those, orthogonal to the ones that do
    /// no work on any platform twist nor on the actuator (the leg's constraint wrenches), in
    /// the metric of `(m / l; f)`. It is normalized to a unit force (to a unit couple if it
    /// has no force) and oriented from the origin of the leg's first passive joint towards
    /// the leg's end. For a leg of two points at a fixed distance, it is the unit force along
    /// that line, so that `A` and `B` are those of a closure `|C - E| - L`.
    ///
    /// A couple (the passive joints are rotations about at most two directions, as in a
    /// spherical leg whose axes all meet at one point) is oriented along `a x c`, with `a` the
    /// axis of the leg's first passive revolute coordinate and `c` that of its last one not
    /// parallel to `a` (axes as described, in the base frame): it turns the leg's end away
    /// from `a`, so that `A` and `B` are those of the closure `angle(a, c) - const` of a
    /// spherical arc from `a` to `c`, the rotational counterpart of `|C - E| - L`. Only when
    /// the passive rotations have a single direction is the couple oriented by `b > 0`.
    pub(crate) fn actuation(
        &self,
        q: &LegCoordinates,
        platform_twists: &[Twist],
        l: f64,
    ) -> Actuation {
        let (jac, pre, end) = self.twists(q);
        let point = end.translation.vector;
        let scale = |t: &Twist| Twist::new(t[0] * l, t[1] * l, t[2] * l, t[3], t[4], t[5]);
        let mut passive = Matrix6::zeros();
        for k in 0..self.coordinates.len() {
            if k != self.actuated {
                let s = scale(&jac.column(k).into_owned());
                passive += s * s.transpose();
            }
        }
        if self.spherical_end {
            for axis in 0..3 {
                let s = Twist::ith(axis, l);
                passive += s * s.transpose();
            }
        }
        let eig = SymmetricEigen::new(passive);
        let largest = eig.eigenvalues.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let mut projector = Matrix6::zeros();
        for i in 0..6 {
            if eig.eigenvalues[i].abs() <= 1e-10 * largest.max(f64::MIN_POSITIVE) {
                let v = eig.eigenvectors.column(i);
                projector += v * v.transpose();
            }
        }
        let actuated = jac.column(self.actuated).into_owned();
        let mut work = scale(&actuated) * scale(&actuated).transpose();
        for t in platform_twists {
            work += scale(t) * scale(t).transpose();
        }
        let eig = SymmetricEigen::new(projector * work * projector);
        let (mut top, mut top_value) = (0, f64::NEG_INFINITY);
        for i in 0..6 {
            if eig.eigenvalues[i] > top_value {
                (top, top_value) = (i, eig.eigenvalues[i]);
            }
        }
        let mut out = Actuation {
            row: [0.0; 6],
            b: 0.0,
            moment: Vector3::zeros(),
            force: Vector3::zeros(),
        };
        // no wrench works on the platform or the actuator: the leg transmits nothing here
        if top_value.is_nan() || top_value <= 1e-24 * work.norm() {
            return out;
        }
        let w = eig.eigenvectors.column(top);
        let mut m = Vector3::new(w[0], w[1], w[2]) * l;
        let mut f = Vector3::new(w[3], w[4], w[5]);
        let pair = |t: &Twist, m: &Vector3<f64>, f: &Vector3<f64>| {
            m.dot(&t.fixed_rows::<3>(0)) + f.dot(&t.fixed_rows::<3>(3))
        };
        let force = f.norm();
        let scale = if force > 1e-9 * m.norm() / l {
            let first_passive = (0..self.coordinates.len())
                .find(|&k| {
                    k != self.actuated && (point - pre[k].translation.vector).norm() > 1e-9 * l
                })
                .map_or(self.base.translation.vector, |k| pre[k].translation.vector);
            let along = f.dot(&(point - first_passive));
            let sign = if along != 0.0 {
                along.signum()
            } else {
                pair(&actuated, &m, &f).signum()
            };
            sign / force
        } else {
            let sign = match self.arc_normal(&pre) {
                Some(normal) if m.dot(&normal) != 0.0 => m.dot(&normal).signum(),
                _ => pair(&actuated, &m, &f).signum(),
            };
            sign / m.norm()
        };
        m *= scale;
        f *= scale;
        for (j, t) in platform_twists.iter().enumerate() {
            out.row[j] = pair(t, &m, &f);
        }
        out.b = pair(&actuated, &m, &f);
        out.moment = m;
        out.force = f;
        out
    }

    /// `a x c` for the axes `a` of the first passive revolute coordinate and `c` of the last
    /// one not parallel to it, in the base frame (`pre`: the joint frames); none when the
    /// passive rotations have fewer than two directions.
    fn arc_normal(&self, pre: &[Isometry3<f64>; MAX]) -> Option<Vector3<f64>> {
        let axis = |k: usize| match self.coordinates[k].motion {
            Motion::Revolute(axis) if k != self.actuated => Some(pre[k].rotation * axis),
            _ => None,
        };
        let n = self.coordinates.len();
        let first = (0..n).find_map(axis)?;
        (0..n)
            .rev()
            .filter_map(axis)
            .map(|c| first.cross(&c))
            .find(|normal| normal.norm() > 1e-9)
    }

    /// Least-squares rates of the coordinates at `q` for which the leg's end moves with the
    /// twist `t` (taken at the end point; only its velocity for a final spherical joint).
    pub(crate) fn rates(&self, q: &LegCoordinates, t: &Twist, l: f64) -> LegCoordinates {
        let (pre, end) = self.frames(q);
        self.at(q, &pre, &end, l).least_squares(t)
    }

    /// The leg at the coordinates `q` (joint frames `pre`, end frame `end`) for its rates and
    /// accelerations, with the normal equations of its velocity closure factored once.
    pub(crate) fn at<'a>(
        &self,
        q: &'a LegCoordinates,
        pre: &'a [Isometry3<f64>; MAX],
        end: &'a Isometry3<f64>,
        l: f64,
    ) -> LegAt<'a> {
        let jac = self.twist_columns(q, pre, end);
        let mut scaled = jac;
        if self.spherical_end {
            scaled.fixed_rows_mut::<3>(0).fill(0.0);
        }
        // rows (omega; v / l) make the normal equations dimensionless
        let v = scaled.fixed_rows::<3>(3) * (1.0 / l);
        scaled.fixed_rows_mut::<3>(3).copy_from(&v);
        let n = self.coordinates.len();
        let mut h = SMatrix::<f64, MAX, MAX>::zeros();
        for i in 0..n {
            for j in 0..=i {
                h[(i, j)] = scaled.column(i).dot(&scaled.column(j));
                h[(j, i)] = h[(i, j)];
            }
        }
        LegAt {
            q,
            jac,
            pre,
            end,
            scaled,
            factor: ldl(&h, n),
            l,
        }
    }

    /// Least-squares accelerations of the coordinates at `(q, qdot)` for which the leg's end
    /// moves with the platform, whose motion is `platform`; exact at an assembled state.
    ///
    /// The leg's spatial twist is `V = sum s_k qdot_k` (twists `s_k` referred to the base
    /// origin), so its spatial acceleration is `sum (s_k qddot_k + sdot_k qdot_k)` with
    /// `sdot_k = [V_(k-1), s_k]` (the Lie bracket with the twist of the body carrying joint
    /// `k`) plus, for a parallelogram, the turn of its translation with its own angle. For a
    /// rigid end the spatial accelerations of the leg's end and of the platform are equal;
    /// for a final spherical joint, the accelerations of the end point.
    pub(crate) fn accelerations(
        &self,
        q: &LegCoordinates,
        qdot: &LegCoordinates,
        platform: &PlatformMotion,
        l: f64,
    ) -> LegCoordinates {
        let (pre, end) = self.frames(q);
        self.accelerations_at(&self.at(q, &pre, &end, l), qdot, platform)
    }

    /// [`accelerations`](Self::accelerations) of the leg `at` one configuration.
    pub(crate) fn accelerations_at(
        &self,
        at: &LegAt,
        qdot: &LegCoordinates,
        platform: &PlatformMotion,
    ) -> LegCoordinates {
        let LegAt {
            q, jac, pre, end, ..
        } = at;
        let c = end.translation.vector;
        let cross = |a: &Vector3<f64>, b: &Vector3<f64>| a.cross(b);
        // spatial twists (omega; v at the base origin) and the bias sum sdot_k qdot_k
        let (mut w_body, mut v_body) = (Vector3::zeros(), Vector3::zeros());
        let (mut bias_w, mut bias_v) = (Vector3::zeros(), Vector3::zeros());
        for (k, coordinate) in self.coordinates.iter().enumerate() {
            let col = jac.column(k);
            let w: Vector3<f64> = col.fixed_rows::<3>(0).into_owned();
            // velocity at the base origin from the one at the end point
            let v: Vector3<f64> = col.fixed_rows::<3>(3) - cross(&w, &c);
            let dw = cross(&w_body, &w);
            let mut dv = cross(&w_body, &v) + cross(&v_body, &w);
            if let Motion::Parallelogram { axis, bar } = coordinate.motion {
                let arm = turned_bar(&axis, &bar, q.values[k]);
                dv += pre[k].rotation * axis.cross(&axis.cross(&arm)) * qdot.values[k];
            }
            bias_w += dw * qdot.values[k];
            bias_v += dv * qdot.values[k];
            w_body += w * qdot.values[k];
            v_body += v * qdot.values[k];
        }
        let (omega, omega_dot) = (platform.omega, platform.omega_dot);
        let arm = c - platform.origin;
        let rhs_v = if self.spherical_end {
            // acceleration of the end point: platform's minus the leg's velocity-product terms
            let a_platform = platform.acceleration
                + cross(&omega_dot, &arm)
                + cross(&omega, &cross(&omega, &arm));
            let v_c = v_body + cross(&w_body, &c);
            a_platform - cross(&w_body, &v_c) - (bias_v + cross(&bias_w, &c))
        } else {
            // spatial acceleration of the platform at the base origin, then at the end point
            let a_v = platform.acceleration
                - cross(&omega_dot, &platform.origin)
                - cross(&omega, &platform.velocity);
            (a_v - bias_v) + cross(&(omega_dot - bias_w), &c)
        };
        let rhs_w = omega_dot - bias_w;
        let rhs = Twist::new(rhs_w.x, rhs_w.y, rhs_w.z, rhs_v.x, rhs_v.y, rhs_v.z);
        at.least_squares(&rhs)
    }

    /// A bound (m) on the distance from the base origin to the platform attachment.
    pub(crate) fn reach_bound(&self) -> f64 {
        let mut reach =
            self.base.translation.vector.norm() + self.attachment.translation.vector.norm();
        for (k, c) in self.coordinates.iter().enumerate() {
            reach += c.after.translation.vector.norm();
            match c.motion {
                Motion::Parallelogram { bar, .. } => reach += bar.norm(),
                Motion::Prismatic(_) if k == self.actuated => {
                    let (lo, hi) = self.limits;
                    let stroke = lo.abs().max(hi.abs());
                    if stroke.is_finite() {
                        reach += stroke;
                    }
                }
                _ => {}
            }
        }
        reach
    }

    /// Coordinates that close the leg on `target`, from the first start that converges.
    pub(crate) fn close(&self, target: &Isometry3<f64>, l: f64) -> Option<LegCoordinates> {
        let free = [true; MAX];
        self.starts(None)
            .map(|mut q| (self.solve(target, &mut q, &free, l), q))
            .find(|(residual, _)| *residual <= 1e-10)
            .map(|(_, q)| q)
    }

    /// Checks that the leg's joints can follow every operational motion of the platform, and
    /// that its passive joints alone cannot: at the leg's configuration closing it on
    /// `target` (the home pose `home`), or at a generic configuration if it does not close
    /// there.
    pub(crate) fn check_mobility(
        &self,
        space: super::description::OperationalSpace,
        home: &[f64],
        target: &Isometry3<f64>,
        l: f64,
    ) -> Result<(), String> {
        let q = self.close(target, l).unwrap_or_else(|| {
            let values: Vec<f64> = (0..self.coordinates.len())
                .map(|k| {
                    let t = 0.31 + 0.17 * k as f64;
                    if self.coordinates[k].motion.is_angular() {
                        t
                    } else {
                        t * l
                    }
                })
                .collect();
            self.coordinates_from(&values)
        });
        let (jac, _, end) = self.twists(&q);
        let point = end.translation.vector;
        let x = home;
        let scale = |t: Twist| Twist::new(t[0] * l, t[1] * l, t[2] * l, t[3], t[4], t[5]);
        let gram = |columns: &[Twist]| -> usize {
            let mut m = Matrix6::zeros();
            for c in columns {
                m += c * c.transpose();
            }
            let eig = SymmetricEigen::new(m);
            let largest = eig.eigenvalues.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            eig.eigenvalues
                .iter()
                .filter(|v| v.abs() > 1e-9 * largest.max(f64::MIN_POSITIVE))
                .count()
        };
        let mut all: Vec<Twist> = (0..self.coordinates.len())
            .map(|k| scale(jac.column(k).into_owned()))
            .collect();
        if self.spherical_end {
            all.extend((0..3).map(|axis| Twist::ith(axis, l)));
        }
        let passive: Vec<Twist> = all
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != self.actuated)
            .map(|(_, t)| *t)
            .collect();
        let platform: Vec<Twist> = (0..space.dof())
            .map(|j| scale(space.twist(x, j, &point)))
            .collect();
        let with = |base: &[Twist]| [base, &platform[..]].concat();
        if gram(&with(&all)) > gram(&all) {
            return Err(format!(
                "the leg's joints cannot follow the {space:?} motion of the platform \
                 (mobility {} of the leg at home, or at a generic configuration if it does not reach home)",
                gram(&all)
            ));
        }
        if gram(&with(&passive)) == gram(&passive) {
            return Err(format!(
                "the passive joints follow the {space:?} motion of the platform without the \
                 actuator: the actuator does not drive the platform"
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_transforms_equal_the_general_ones() {
        let axis = Vector3::new(0.3, -0.4, 0.5).normalize();
        let bar = axis.cross(&Vector3::new(1.0, 0.2, -0.1)) * 0.31;
        for q in [-2.9, -0.4, 0.0, 1e-9, 0.7, 3.1] {
            for motion in [
                Motion::Revolute(axis),
                Motion::Prismatic(axis),
                Motion::Parallelogram { axis, bar },
            ] {
                let (fast, general) = (motion.unit_transform(q), motion.transform(q));
                assert!((fast.translation.vector - general.translation.vector).norm() < 1e-15);
                assert!(fast.rotation.angle_to(&general.rotation) < 1e-15);
            }
        }
    }

    #[test]
    fn advancing_a_frame_is_the_product_of_the_transforms() {
        let axis = Vector3::new(0.3, -0.4, 0.5).normalize();
        let bar = axis.cross(&Vector3::new(1.0, 0.2, -0.1)) * 0.31;
        let frame = Isometry3::new(Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.5, 0.1, -0.7));
        let after = Isometry3::new(Vector3::new(-0.05, 0.2, 0.01), Vector3::new(-0.2, 0.3, 0.1));
        for motion in [
            Motion::Revolute(axis),
            Motion::Prismatic(axis),
            Motion::Parallelogram { axis, bar },
        ] {
            let c = Coordinate {
                motion,
                after,
                joint: 0,
            };
            for q in [-1.3, 0.0, 0.8] {
                let (fast, product) = (c.advance(&frame, q), frame * motion.transform(q) * after);
                assert!((fast.translation.vector - product.translation.vector).norm() < 1e-15);
                assert!(fast.rotation.angle_to(&product.rotation) < 1e-15);
            }
        }
    }

    #[test]
    fn the_rotation_vector_is_the_scaled_axis() {
        let axis = Vector3::new(0.3, -0.4, 0.5).normalize();
        for angle in [1e-12, 3e-9, 2e-8, 1e-3, 1.0, -2.5] {
            let r = UnitQuaternion::from_scaled_axis(axis * angle);
            // both signs of the quaternion give the same rotation
            for r in [r, UnitQuaternion::new_unchecked(-r.into_inner())] {
                let (fast, exact) = (rotation_vector(&r), r.scaled_axis());
                assert!(
                    (fast - exact).norm() <= 1e-15 * exact.norm(),
                    "{angle}: {fast} {exact}"
                );
            }
        }
    }
}
