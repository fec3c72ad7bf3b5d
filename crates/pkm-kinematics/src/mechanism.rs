//! The [`Mechanism`] trait: what every non-redundant mechanism provides.

use crate::error::{KinematicsError, Result, Singularity, ensure_finite, ensure_finite_result};
use crate::indices::inverse_condition_number;
use crate::linalg::{Matrix, Vector, solve};

/// Index of a working mode (a branch of the inverse kinematics), in
/// `0..Mechanism::working_mode_count()`.
///
/// What an index means is documented by each mechanism (for the 3-PRR, bit `i` selects the
/// sign of leg `i`'s quadratic).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WorkingMode(pub u32);

/// Physical nature of a coordinate: it decides how a Jacobian is made dimensionless (eq. 2.31).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CoordinateKind {
    /// A length (m): prismatic joints, Cartesian positions.
    Linear,
    /// An angle (rad): revolute joints, orientation angles.
    Angular,
}

/// The two Jacobians of the velocity model `A xdot = B qdot` (eq. 1.5, 2.27).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Jacobians<const N: usize> {
    /// Parallel Jacobian `A` (multiplies the operational velocity `xdot`).
    pub a: Matrix<N>,
    /// Serial Jacobian `B` (multiplies the joint velocity `qdot`).
    pub b: Matrix<N>,
}

impl<const N: usize> Jacobians<N> {
    /// Kinematic Jacobian `J = B^-1 A` (eq. 2.29): `qdot = J xdot`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] (serial) when `B` cannot be inverted.
    pub fn inverse_kinematic(&self) -> Result<Matrix<N>> {
        solve(&self.b, &self.a).ok_or_else(|| KinematicsError::Singular {
            kind: Singularity::Serial,
            inverse_condition: inverse_condition_number(&self.b),
        })
    }

    /// Forward kinematic Jacobian `A^-1 B`: `xdot = A^-1 B qdot`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] (parallel) when `A` cannot be inverted.
    pub fn forward_kinematic(&self) -> Result<Matrix<N>> {
        solve(&self.a, &self.b).ok_or_else(|| KinematicsError::Singular {
            kind: Singularity::Parallel,
            inverse_condition: inverse_condition_number(&self.a),
        })
    }
}

/// Bounds on the actuated joint positions (m or rad).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct JointLimits<const N: usize> {
    /// Lower bounds.
    pub min: Vector<N>,
    /// Upper bounds.
    pub max: Vector<N>,
}

impl<const N: usize> JointLimits<N> {
    /// No limits at all.
    #[must_use]
    pub fn unbounded() -> Self {
        Self {
            min: Vector::<N>::repeat(f64::NEG_INFINITY),
            max: Vector::<N>::repeat(f64::INFINITY),
        }
    }

    /// Checks `min <= q <= max` component-wise.
    ///
    /// # Errors
    /// [`KinematicsError::JointLimit`] for the first joint outside its range.
    pub fn check(&self, q: &Vector<N>) -> Result<()> {
        for joint in 0..N {
            let (value, min, max) = (q[joint], self.min[joint], self.max[joint]);
            if !(value >= min && value <= max) {
                return Err(KinematicsError::JointLimit {
                    joint,
                    value,
                    min,
                    max,
                });
            }
        }
        Ok(())
    }
}

/// Settings of the Newton iteration used by [`Mechanism::forward_kinematics_near`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonSettings {
    /// Maximum number of iterations.
    pub max_iterations: usize,
    /// Convergence threshold on the norm of the loop-closure residual.
    pub tolerance: f64,
}

impl Default for NewtonSettings {
    fn default() -> Self {
        Self {
            max_iterations: 50,
            tolerance: 1e-13,
        }
    }
}

/// A non-redundant mechanism with `N` actuated joints `q` and `N` operational coordinates `x`.
///
/// Implementors provide the geometric models; everything else (kinematic Jacobian, joint
/// rates and accelerations, Newton forward kinematics, normalized Jacobian) has a default.
///
/// # Contract
/// * [`loop_closure`](Self::loop_closure) `f(x, q)` vanishes exactly on the assembled
///   configurations, and its partial derivatives are the Jacobians of
///   [`jacobians`](Self::jacobians): `df/dx = A`, `df/dq = -B`, so that differentiating
///   `f(x(t), q(t)) = 0` gives `A xdot = B qdot` (eq. 1.5). The generic tests of this crate
///   check this against finite differences for every mechanism.
/// * [`inverse_kinematics`](Self::inverse_kinematics) and
///   [`forward_kinematics`](Self::forward_kinematics) return configurations on which the loop
///   closure vanishes.
///
/// Units are SI (m, rad); see [`CoordinateKind`].
pub trait Mechanism<const N: usize>: Send + Sync {
    /// Kind of each operational coordinate `x_j`.
    fn operational_kinds(&self) -> [CoordinateKind; N];

    /// Kind of each actuated joint `q_i`.
    fn joint_kinds(&self) -> [CoordinateKind; N];

    /// Number of working modes (inverse kinematics branches).
    fn working_mode_count(&self) -> u32;

    /// `Ok` if `mode` is one of this mechanism's working modes.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidMode`] otherwise.
    fn check_mode(&self, mode: WorkingMode) -> Result<()> {
        let count = self.working_mode_count();
        if mode.0 < count {
            Ok(())
        } else {
            Err(KinematicsError::InvalidMode {
                mode: mode.0,
                count,
            })
        }
    }

    /// Inverse kinematics: the joint positions that place the platform at `x` in working mode
    /// `mode`. Joint limits are not checked here (see
    /// [`inverse_kinematics_within_limits`](Self::inverse_kinematics_within_limits)).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], [`KinematicsError::Unreachable`],
    /// [`KinematicsError::InvalidMode`].
    fn inverse_kinematics(&self, x: &Vector<N>, mode: WorkingMode) -> Result<Vector<N>>;

    /// Forward kinematics: every assembly mode (platform pose) compatible with the joint
    /// positions `q`. An empty vector means the joints cannot be assembled.
    ///
    /// # What an implementation must guarantee
    /// * Every returned pose closes the loop: `loop_closure(x, q)` vanishes to rounding.
    /// * No pose is returned twice (angular coordinates compared modulo `2 pi`).
    /// * The documentation states which modes are *certainly* returned. The mechanisms of this
    ///   crate return all of them by construction: the 3-PRR and the 3-RPR through the real
    ///   roots of a degree-6 polynomial ([`Rpr3Loop`](crate::mechanisms::Rpr3Loop)), the
    ///   Orthoglide by trilateration (two modes, mirror images in the plane of the `B_i`), the
    ///   wrist by the intersection of two cones (two directions). Modes closer together than
    ///   the solver's accuracy, at a parallel singularity, may come back as one.
    /// * A continuum of poses (the platform moves with the joints fixed) is not sampled:
    ///   it is [`KinematicsError::Singular`], or documented as left out.
    ///
    /// A generic method without such a construction (a multistart Newton search, say) must
    /// say that it may miss modes, and the mechanism's tests must compare it with an
    /// independent method (the tests of this crate compare the 3-PRR with a dense scan).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`]; a mechanism may also report
    /// [`KinematicsError::NoConvergence`] from an iterative solver.
    fn forward_kinematics(&self, q: &Vector<N>) -> Result<Vec<Vector<N>>>;

    /// Loop-closure residual `f(x, q)`, zero on assembled configurations (see the contract).
    fn loop_closure(&self, x: &Vector<N>, q: &Vector<N>) -> Vector<N>;

    /// The Jacobians `A`, `B` of `A xdot = B qdot` at an assembled configuration.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] on non-finite input.
    fn jacobians(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Jacobians<N>>;

    /// Bounds on the actuated joints.
    fn joint_limits(&self) -> JointLimits<N>;

    /// Characteristic length `l_ch` (m) that makes the Jacobian dimensionless (eq. 2.31).
    fn characteristic_length(&self) -> f64;

    /// Inverse kinematics followed by a joint-limit check.
    ///
    /// # Errors
    /// Those of [`inverse_kinematics`](Self::inverse_kinematics), and
    /// [`KinematicsError::JointLimit`].
    fn inverse_kinematics_within_limits(
        &self,
        x: &Vector<N>,
        mode: WorkingMode,
    ) -> Result<Vector<N>> {
        let q = self.inverse_kinematics(x, mode)?;
        self.joint_limits().check(&q)?;
        Ok(q)
    }

    /// Kinematic Jacobian `J = B^-1 A` (eq. 2.29), `qdot = J xdot`.
    ///
    /// # Errors
    /// Those of [`jacobians`](Self::jacobians); [`KinematicsError::Singular`] (serial).
    fn jacobian(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Matrix<N>> {
        self.jacobians(x, q)?.inverse_kinematic()
    }

    /// Dimensionless Jacobian (eq. 2.31): entry `J_ij` is multiplied by `s(x_j) / s(q_i)`
    /// where `s` is `l_ch` for a [`CoordinateKind::Linear`] coordinate and 1 for an angular
    /// one. For the 3-PRR this divides the orientation column by `l_ch`, as (2.31) does.
    ///
    /// # Errors
    /// Those of [`jacobian`](Self::jacobian).
    fn normalized_jacobian(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Matrix<N>> {
        let j = self.jacobian(x, q)?;
        Ok(normalize_jacobian(
            &j,
            &self.operational_kinds(),
            &self.joint_kinds(),
            self.characteristic_length(),
        ))
    }

    /// Joint rates `qdot = J xdot` (eq. 2.29).
    ///
    /// # Errors
    /// Those of [`jacobian`](Self::jacobian); [`KinematicsError::Overflow`] when finite but
    /// huge velocities give non-finite rates.
    fn joint_rates(&self, x: &Vector<N>, q: &Vector<N>, xdot: &Vector<N>) -> Result<Vector<N>> {
        ensure_finite("operational velocity", xdot.as_slice())?;
        let jac = self.jacobians(x, q)?;
        let qdot = solve(&jac.b, &(jac.a * xdot)).ok_or_else(|| KinematicsError::Singular {
            kind: Singularity::Serial,
            inverse_condition: inverse_condition_number(&jac.b),
        })?;
        ensure_finite_result("joint rates", qdot.as_slice())?;
        Ok(qdot)
    }

    /// Joint accelerations for the operational acceleration `xddot`: the joint rates by
    /// [`joint_rates`](Self::joint_rates), then
    /// [`joint_accelerations_at_rates`](Self::joint_accelerations_at_rates). Callers that
    /// already hold the rates call the latter directly.
    ///
    /// # Errors
    /// Those of [`joint_rates`](Self::joint_rates) and
    /// [`joint_accelerations_at_rates`](Self::joint_accelerations_at_rates).
    fn joint_accelerations(
        &self,
        x: &Vector<N>,
        q: &Vector<N>,
        xdot: &Vector<N>,
        xddot: &Vector<N>,
    ) -> Result<Vector<N>> {
        let qdot = self.joint_rates(x, q, xdot)?;
        self.joint_accelerations_at_rates(x, q, xdot, &qdot, xddot)
    }

    /// Joint accelerations for the operational acceleration `xddot` at the joint rates
    /// `qdot = J xdot`, from the time derivative of the velocity model:
    /// `B qddot = A xddot + Adot xdot - Bdot qdot`.
    ///
    /// The default obtains `Adot` and `Bdot` by a central finite difference of
    /// [`jacobians`](Self::jacobians) along the direction of motion `(xdot, qdot)`: it needs
    /// no working mode and is accurate to `O(h^2)` with a step `h` chosen from the
    /// characteristic length (relative error about 1e-9). A mechanism with an analytic
    /// acceleration model overrides this method (not
    /// [`joint_accelerations`](Self::joint_accelerations)).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], [`KinematicsError::Singular`] (serial) and
    /// [`KinematicsError::Overflow`] (non-finite accelerations from finite inputs).
    fn joint_accelerations_at_rates(
        &self,
        x: &Vector<N>,
        q: &Vector<N>,
        xdot: &Vector<N>,
        qdot: &Vector<N>,
        xddot: &Vector<N>,
    ) -> Result<Vector<N>> {
        ensure_finite("operational acceleration", xddot.as_slice())?;
        ensure_finite("joint rate", qdot.as_slice())?;
        let jac = self.jacobians(x, q)?;
        let speed = motion_scale(
            xdot,
            &self.operational_kinds(),
            self.characteristic_length(),
        );
        let mut rhs = jac.a * xddot;
        if speed > 0.0 {
            let h = 1e-5 / speed;
            let plus = self.jacobians(&(x + xdot * h), &(q + qdot * h))?;
            let minus = self.jacobians(&(x - xdot * h), &(q - qdot * h))?;
            let a_dot = (plus.a - minus.a) / (2.0 * h);
            let b_dot = (plus.b - minus.b) / (2.0 * h);
            rhs += a_dot * xdot - b_dot * qdot;
        }
        let qddot = solve(&jac.b, &rhs).ok_or_else(|| KinematicsError::Singular {
            kind: Singularity::Serial,
            inverse_condition: inverse_condition_number(&jac.b),
        })?;
        ensure_finite_result("joint accelerations", qddot.as_slice())?;
        Ok(qddot)
    }

    /// Forward kinematics by Newton's method on the loop closure, from the initial guess
    /// `guess`: converges to the assembly mode whose basin contains the guess (typically the
    /// closest one). Useful to track a configuration continuously along a trajectory.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], [`KinematicsError::Singular`] (parallel) when `A` is
    /// singular along the way, [`KinematicsError::NoConvergence`].
    fn forward_kinematics_near(
        &self,
        q: &Vector<N>,
        guess: &Vector<N>,
        settings: NewtonSettings,
    ) -> Result<Vector<N>> {
        ensure_finite("joint position", q.as_slice())?;
        ensure_finite("initial guess", guess.as_slice())?;
        let mut x = *guess;
        let mut residual = self.loop_closure(&x, q);
        for _ in 0..settings.max_iterations {
            if residual.norm() <= settings.tolerance {
                return Ok(x);
            }
            let a = self.jacobians(&x, q)?.a;
            let step = solve(&a, &residual).ok_or_else(|| KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: inverse_condition_number(&a),
            })?;
            x -= step;
            residual = self.loop_closure(&x, q);
            if !residual.iter().all(|r| r.is_finite()) {
                break;
            }
        }
        let residual = residual.norm();
        if residual <= settings.tolerance {
            Ok(x)
        } else {
            Err(KinematicsError::NoConvergence {
                iterations: settings.max_iterations,
                residual,
            })
        }
    }
}

/// Scales `J_ij` by `s(x_j) / s(q_i)` with `s = l_ch` for linear and 1 for angular
/// coordinates (eq. 2.31 in general form).
#[must_use]
pub fn normalize_jacobian<const N: usize>(
    j: &Matrix<N>,
    operational: &[CoordinateKind; N],
    joints: &[CoordinateKind; N],
    l_ch: f64,
) -> Matrix<N> {
    let s = |k: CoordinateKind| match k {
        CoordinateKind::Linear => l_ch,
        CoordinateKind::Angular => 1.0,
    };
    Matrix::<N>::from_fn(|i, col| j[(i, col)] * s(operational[col]) / s(joints[i]))
}

/// A speed (1/s) for choosing finite-difference steps: the norm of `xdot` with linear
/// components divided by `l_ch`.
fn motion_scale<const N: usize>(xdot: &Vector<N>, kinds: &[CoordinateKind; N], l_ch: f64) -> f64 {
    xdot.iter()
        .zip(kinds)
        .map(|(v, k)| match k {
            CoordinateKind::Linear => (v / l_ch).powi(2),
            CoordinateKind::Angular => v * v,
        })
        .sum::<f64>()
        .sqrt()
}
