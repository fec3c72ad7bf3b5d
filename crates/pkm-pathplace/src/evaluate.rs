//! The evaluation pipeline of sec. 4.2.4.2 (steps 5-14): placement, IKM, IVM, IDM, drives,
//! electric energy (4.10)-(4.11), shaking-force indices (4.13)-(4.16), peak torque (4.18)
//! and the constraints (4.20).

use nalgebra::Vector3;
use pkm_dynamics::{ExternalWrench, MotionState, cutting_wrench};
use pkm_kinematics::indices::inverse_condition_number;
use pkm_kinematics::trajectory::PathPlacement;
use pkm_kinematics::{KinematicsError, Mechanism, WorkingMode};
use pkm_motors::electric::energy;
use pkm_motors::{DriveChain, EnergyBreakdown, MotorMap, Regeneration};

use crate::error::{PathPlaceError, Result};
use crate::model::{ActuatorLimits, CuttingLoad, PlacementDynamics};
use crate::path::PathSamples;
use crate::variables::{PlacementVariables, placement_of};

/// A limit of (4.20) that a placement violates, with the offending value.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum Violation {
    /// The joint leaves its range `[min, max]` (m or rad); `value` is the extreme reached.
    JointRange {
        /// Joint index.
        joint: usize,
        /// Extreme joint value reached.
        value: f64,
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
    },
    /// `|qdot_i|` exceeds its limit.
    JointRate {
        /// Joint index.
        joint: usize,
        /// Peak `|qdot_i|`.
        value: f64,
        /// Limit.
        max: f64,
    },
    /// `|tau_i|` (motor torque, N m) exceeds its limit.
    MotorTorque {
        /// Motor index.
        motor: usize,
        /// Peak `|tau_i|` (N m).
        value: f64,
        /// Limit (N m).
        max: f64,
    },
}

/// Everything the evaluation of one placement gives (SI units).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PlacementReport {
    /// The six placement values `(x, y, z, phi, theta, psi)` (m, rad).
    pub placement: [f64; 6],
    /// Electric energy of each motor, eq. (4.10) with (4.23), by term (J).
    pub energy: [EnergyBreakdown; 3],
    /// Mechanical work of the actuators `int sum_i F_i qdot_i dt` (J, trapezoidal rule).
    pub actuator_work: f64,
    /// Shaking-force variation index `I_delta_f` (N), eqs. (4.13)-(4.14).
    pub shaking_variation: f64,
    /// Maximum shaking-force index `I_f` (N), eq. (4.16).
    pub shaking_max: f64,
    /// Lowest and highest joint values reached (m or rad).
    pub joint_range: [(f64, f64); 3],
    /// Peak `|qdot_i|` of each joint.
    pub peak_rate: [f64; 3],
    /// Peak `|tau_i|` of each motor (N m); their maximum is `tau_max` (4.18).
    pub peak_torque: [f64; 3],
    /// Smallest inverse condition number `1/kappa` (eq. 2.3, in `[0, 1]`) of the inverse
    /// kinematic Jacobian along the path (beyond the thesis, a manipulability objective);
    /// `None` unless the problem computes it ([`PlacementProblem::with_conditioning`]).
    pub min_inverse_condition: Option<f64>,
    /// Constraint values `g <= 0` of (4.20), normalized: per joint, lower range, upper
    /// range (by the range width), rate and torque (by their limits).
    pub constraints: [f64; 12],
    /// The violated limits (empty when feasible).
    pub violations: Vec<Violation>,
}

impl PlacementReport {
    /// Total electric energy `E_t` (J), eq. (4.11), under the regeneration mode.
    #[must_use]
    pub fn total_energy(&self, mode: Regeneration) -> f64 {
        self.energy.iter().map(|e| e.total(mode)).sum()
    }

    /// `tau_max` (N m), eq. (4.18).
    #[must_use]
    pub fn max_torque(&self) -> f64 {
        self.peak_torque.iter().copied().fold(0.0, f64::max)
    }

    /// Whether every limit of (4.20) holds.
    #[must_use]
    pub fn is_feasible(&self) -> bool {
        self.violations.is_empty()
    }

    /// The four objectives of (4.30): `[E_t, I_delta_f, I_f, tau_max]` (J, N, N, N m).
    #[must_use]
    pub fn objectives(&self, mode: Regeneration) -> [f64; 4] {
        [
            self.total_energy(mode),
            self.shaking_variation,
            self.shaking_max,
            self.max_torque(),
        ]
    }
}

/// The path placement problem of sec. 4.2: a machine with inverse dynamics and one drive per
/// actuator, a path sampled in `F_p`, the placement variables, the actuator limits of (4.20),
/// an optional cutting load and the regeneration mode of the energy objective.
///
/// Built once (parameters validated by their constructors); [`evaluate`](Self::evaluate) is a
/// pure function of the placement, safe to call from several threads.
#[derive(Clone, Debug)]
pub struct PlacementProblem<D> {
    dynamics: D,
    drives: [DriveChain; 3],
    limits: ActuatorLimits,
    mode: WorkingMode,
    path: PathSamples,
    variables: PlacementVariables,
    cutting: Option<CuttingLoad>,
    regeneration: Regeneration,
    conditioning: bool,
}

impl<D: PlacementDynamics> PlacementProblem<D> {
    /// A problem without cutting load, energy with regeneration recovered (eq. 4.10).
    ///
    /// # Errors
    /// [`PathPlaceError::Motors`] when a drive's motor has no electric constants.
    pub fn new(
        dynamics: D,
        drives: [DriveChain; 3],
        limits: ActuatorLimits,
        mode: WorkingMode,
        path: PathSamples,
        variables: PlacementVariables,
    ) -> Result<Self> {
        for d in &drives {
            d.motor().require_electric()?;
        }
        Ok(Self {
            dynamics,
            drives,
            limits,
            mode,
            path,
            variables,
            cutting: None,
            regeneration: Regeneration::Recovered,
            conditioning: false,
        })
    }

    /// The same problem with a cutting load along the path (sec. 4.3.2).
    #[must_use]
    pub fn with_cutting(mut self, cutting: CuttingLoad) -> Self {
        self.cutting = Some(cutting);
        self
    }

    /// The same problem with another regeneration mode for the energy objective.
    #[must_use]
    pub fn with_regeneration(mut self, regeneration: Regeneration) -> Self {
        self.regeneration = regeneration;
        self
    }

    /// The same problem, computing (or not) the conditioning of the Jacobian along the path
    /// ([`PlacementReport::min_inverse_condition`], needed by
    /// [`Objective::Conditioning`](crate::Objective::Conditioning)); off by default, it
    /// costs one Jacobian per sample.
    #[must_use]
    pub fn with_conditioning(mut self, on: bool) -> Self {
        self.conditioning = on;
        self
    }

    /// The same problem with other placement variables.
    #[must_use]
    pub fn with_variables(mut self, variables: PlacementVariables) -> Self {
        self.variables = variables;
        self
    }

    /// The same problem along another path.
    #[must_use]
    pub fn with_path(mut self, path: PathSamples) -> Self {
        self.path = path;
        self
    }

    /// The dynamic model.
    pub fn dynamics(&self) -> &D {
        &self.dynamics
    }

    /// The placement variables.
    pub fn variables(&self) -> &PlacementVariables {
        &self.variables
    }

    /// The path in `F_p`.
    pub fn path(&self) -> &PathSamples {
        &self.path
    }

    /// The regeneration mode of the energy objective.
    pub fn regeneration(&self) -> Regeneration {
        self.regeneration
    }

    /// Evaluates the decision vector `free` (the free variables of
    /// [`PlacementVariables`]).
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate), and [`PathPlaceError::DimensionMismatch`].
    pub fn evaluate_free(&self, free: &[f64]) -> Result<PlacementReport> {
        self.evaluate(&self.variables.full(free)?)
    }

    /// Evaluates the placement `values = (x, y, z, phi, theta, psi)` (m, rad), whatever the
    /// free variables.
    ///
    /// # Errors
    /// [`PathPlaceError::Kinematics`] wrapping [`KinematicsError::AtSample`] when a sample is
    /// out of reach or singular (the placement cannot be evaluated);
    /// [`PathPlaceError::NoFeedDirection`] for a cutting load at a sample of zero speed;
    /// [`PathPlaceError::Dynamics`] and [`PathPlaceError::Motors`] from the lower models.
    pub fn evaluate(&self, values: &[f64; 6]) -> Result<PlacementReport> {
        let placement = placement_of(values)?;
        let states = self.path.states();
        let n = states.len();
        let mut time = Vec::with_capacity(n);
        let mut torque: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
        let mut speed: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
        let mut acc = Accumulator::default();
        let mut previous_power: Option<(f64, f64)> = None;
        let axis =
            placement.vector_to_base(&self.cutting.map_or_else(Vector3::z, |c| c.tool_axis()));
        let motors: [MotorMap; 3] = std::array::from_fn(|i| self.drives[i].motor_map());
        for (k, s) in states.iter().enumerate() {
            let state = self.motion_state(&placement, k)?;
            if self.conditioning {
                let robot = self.dynamics.mechanism();
                let j = robot.jacobian(state.x(), state.q()).map_err(|e| {
                    KinematicsError::AtSample {
                        sample: k,
                        time: s.time,
                        source: Box::new(e),
                    }
                })?;
                acc.conditioning = acc.conditioning.min(inverse_condition_number(&j));
            }
            let wrench = self.wrench(&axis, &state, k, s.time)?;
            let (sample, limbs) = self
                .dynamics
                .evaluate_placement(&state, wrench.as_slice())?;
            let limbs = limbs.unwrap_or([sample.shaking_force, Vector3::zeros(), Vector3::zeros()]);
            acc.add_shaking(&limbs);
            time.push(s.time);
            let mut power = 0.0;
            for i in 0..3 {
                let (qd, f) = (state.qdot()[i], sample.actuator_forces[i]);
                let m = motors[i].motor_state(qd, state.qddot()[i], f)?;
                torque[i].push(m.torque);
                speed[i].push(m.speed);
                acc.add_joint(i, state.q()[i], qd, m.torque);
                power += f * qd;
            }
            if let Some((t0, p0)) = previous_power {
                acc.work += 0.5 * (p0 + power) * (s.time - t0);
            }
            previous_power = Some((s.time, power));
        }
        let mut energies = [EnergyBreakdown::default(); 3];
        for (i, e) in energies.iter_mut().enumerate() {
            let c = self.drives[i].motor().require_electric()?;
            *e = energy(c, &time, &torque[i], &speed[i])?;
        }
        Ok(self.report(*values, energies, &acc))
    }

    /// IKM, IVM and the joint accelerations at sample `k` placed by `placement`.
    fn motion_state(&self, placement: &PathPlacement, k: usize) -> Result<MotionState<3>> {
        let s = placement.state_to_base(&self.path.states()[k]);
        let at = |e: KinematicsError| KinematicsError::AtSample {
            sample: k,
            time: s.time,
            source: Box::new(e),
        };
        let robot = self.dynamics.mechanism();
        let q = robot.inverse_kinematics(&s.x, self.mode).map_err(at)?;
        let qdot = robot.joint_rates(&s.x, &q, &s.xdot).map_err(at)?;
        let qddot = robot
            .joint_accelerations_at_rates(&s.x, &q, &s.xdot, &qdot, &s.xddot)
            .map_err(at)?;
        Ok(MotionState::new(s.x, s.xdot, s.xddot, q, qdot, qddot)?)
    }

    /// The cutting wrench at a state, if there is a cutting load
    /// ([`cutting_wrench`] of `pkm-dynamics` with the placed tool axis `axis`).
    fn wrench(
        &self,
        axis: &Vector3<f64>,
        state: &MotionState<3>,
        sample: usize,
        time: f64,
    ) -> Result<Option<ExternalWrench>> {
        let Some(cut) = &self.cutting else {
            return Ok(None);
        };
        let across = state.xdot() - axis * axis.dot(state.xdot());
        if across.norm() <= 1e-12 * state.xdot().norm() || across.norm() == 0.0 {
            return Err(PathPlaceError::NoFeedDirection { sample, time });
        }
        Ok(Some(cutting_wrench(
            cut.body(),
            cut.point(),
            axis,
            state.xdot(),
            &cut.forces(),
        )?))
    }

    /// Indices, constraints and violations from the accumulated extremes.
    fn report(
        &self,
        placement: [f64; 6],
        energy: [EnergyBreakdown; 3],
        acc: &Accumulator,
    ) -> PlacementReport {
        let joint = self.dynamics.mechanism().joint_limits();
        let mut constraints = [0.0; 12];
        let mut violations = Vec::new();
        for i in 0..3 {
            let (lo, hi) = acc.range[i];
            let (min, max) = (joint.min[i], joint.max[i]);
            // an unbounded side never binds; a degenerate range is scaled by 1
            let width = match max - min {
                w if w.is_finite() && w > 0.0 => w,
                _ => 1.0,
            };
            let (rate_max, torque_max) = (self.limits.rate()[i], self.limits.torque()[i]);
            constraints[4 * i] = if min.is_finite() {
                (min - lo) / width
            } else {
                -1.0
            };
            constraints[4 * i + 1] = if max.is_finite() {
                (hi - max) / width
            } else {
                -1.0
            };
            constraints[4 * i + 2] = acc.rate[i] / rate_max - 1.0;
            constraints[4 * i + 3] = acc.torque[i] / torque_max - 1.0;
            if lo < min || hi > max {
                violations.push(Violation::JointRange {
                    joint: i,
                    value: if lo < min { lo } else { hi },
                    min,
                    max,
                });
            }
            if acc.rate[i] > rate_max {
                violations.push(Violation::JointRate {
                    joint: i,
                    value: acc.rate[i],
                    max: rate_max,
                });
            }
            if acc.torque[i] > torque_max {
                violations.push(Violation::MotorTorque {
                    motor: i,
                    value: acc.torque[i],
                    max: torque_max,
                });
            }
        }
        let shaking_variation = acc
            .limb_min
            .iter()
            .zip(&acc.limb_max)
            .map(|(lo, hi)| (hi - lo).norm())
            .sum();
        PlacementReport {
            placement,
            energy,
            actuator_work: acc.work,
            shaking_variation,
            shaking_max: acc.shaking_max,
            joint_range: acc.range,
            peak_rate: acc.rate,
            peak_torque: acc.torque,
            min_inverse_condition: self.conditioning.then_some(acc.conditioning),
            constraints,
            violations,
        }
    }
}

/// Running extremes along the path.
struct Accumulator {
    range: [(f64, f64); 3],
    rate: [f64; 3],
    torque: [f64; 3],
    limb_min: [Vector3<f64>; 3],
    limb_max: [Vector3<f64>; 3],
    shaking_max: f64,
    work: f64,
    conditioning: f64,
}

impl Default for Accumulator {
    fn default() -> Self {
        Self {
            range: [(f64::INFINITY, f64::NEG_INFINITY); 3],
            rate: [0.0; 3],
            torque: [0.0; 3],
            limb_min: [Vector3::repeat(f64::INFINITY); 3],
            limb_max: [Vector3::repeat(f64::NEG_INFINITY); 3],
            shaking_max: 0.0,
            work: 0.0,
            conditioning: 1.0,
        }
    }
}

impl Accumulator {
    fn add_joint(&mut self, i: usize, q: f64, qdot: f64, tau: f64) {
        let r = &mut self.range[i];
        *r = (r.0.min(q), r.1.max(q));
        self.rate[i] = self.rate[i].max(qdot.abs());
        self.torque[i] = self.torque[i].max(tau.abs());
    }

    /// Eq. (4.14) extremes per limb and `F_sh = sum_i |f_sh^i|` of (4.16) with (4.27).
    fn add_shaking(&mut self, limbs: &[Vector3<f64>; 3]) {
        let mut sum = 0.0;
        for (k, f) in limbs.iter().enumerate() {
            self.limb_min[k] = self.limb_min[k].inf(f);
            self.limb_max[k] = self.limb_max[k].sup(f);
            sum += f.norm();
        }
        self.shaking_max = self.shaking_max.max(sum);
    }
}
