//! The evaluation pipeline of sec. 4.2.4.2 (steps 5-14): placement, IKM, IVM, IDM, drives,
//! electric energy (4.10)-(4.11), shaking-force indices (4.13)-(4.16), peak torque (4.18)
//! and the constraints (4.20).

use std::sync::Arc;

use nalgebra::Vector3;
use pkm_dynamics::{ExternalWrench, MotionState};
use pkm_kinematics::indices::inverse_condition_number;
use pkm_kinematics::trajectory::PathPlacement;
use pkm_kinematics::{
    JointLimits, KinematicsError, Mechanism, ResourceLimits, Vector, WorkingMode,
};
use pkm_motors::{DriveChain, EnergyBreakdown, MotorMap, Regeneration};

use crate::error::{PathPlaceError, Result};
use crate::model::{
    ActuatorLimits, CuttingLoad, PlacementDynamics, PlacementStiffness, feed_force,
};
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
    /// Electric energy of each motor, eq. (4.10) with (4.23), by term (J): one entry per
    /// actuator (3 for the Orthoglide 3-axis, 5 for the 5-axis: arm then wrist).
    pub energy: Vec<EnergyBreakdown>,
    /// Mechanical work of the actuators `int sum_i F_i qdot_i dt` (J, trapezoidal rule).
    pub actuator_work: f64,
    /// Shaking-force variation index `I_delta_f` (N), eqs. (4.13)-(4.14).
    pub shaking_variation: f64,
    /// Maximum shaking-force index `I_f` (N), eq. (4.16).
    pub shaking_max: f64,
    /// Lowest and highest joint values reached (m or rad), per actuator.
    pub joint_range: Vec<(f64, f64)>,
    /// Peak `|qdot_i|` of each joint.
    pub peak_rate: Vec<f64>,
    /// Peak `|tau_i|` of each motor (N m); their maximum is `tau_max` (4.18).
    pub peak_torque: Vec<f64>,
    /// Smallest inverse condition number `1/kappa` (eq. 2.3, in `[0, 1]`) of the inverse
    /// kinematic Jacobian along the path (beyond the thesis, a manipulability objective);
    /// `None` unless the problem computes it ([`PlacementProblem::with_conditioning`]).
    pub min_inverse_condition: Option<f64>,
    /// Stiffness along the path (beyond the thesis); `None` unless the problem has a stiffness
    /// model ([`PlacementProblem::with_stiffness`]).
    pub stiffness: Option<PathStiffness>,
    /// Constraint values `g <= 0` of (4.20), normalized: per joint, lower range, upper
    /// range (by the range width), rate and torque (by their limits); `4 n` values for `n`
    /// actuators.
    pub constraints: Vec<f64>,
    /// The violated limits (empty when feasible).
    pub violations: Vec<Violation>,
}

/// The stiffness of the machine along a placed path, from the translational stiffness of
/// the tool point at every sample ([`PlacementStiffness`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PathStiffness {
    /// Smallest eigenvalue of the translational stiffness `K_t` over the samples (N/m): the
    /// worst force per unit deflection met along the path.
    pub min_stiffness: f64,
    /// Largest deflection `|C_t f|` (m) of the tool point under the process force `f` of
    /// each sample (the cutting load); 0 without one.
    pub max_deflection: f64,
}

impl PlacementReport {
    /// Appends the actuators of `summary` after those already listed.
    pub(crate) fn append_actuators(&mut self, summary: ActuatorSummary) {
        self.energy.extend(summary.energy);
        self.actuator_work += summary.work;
        self.joint_range.extend(summary.range);
        self.peak_rate.extend(summary.rate);
        self.peak_torque.extend(summary.torque);
        self.constraints.extend(summary.constraints);
        self.violations.extend(summary.violations);
    }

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

/// A path placement problem as the searches ([`place_mono`](crate::place_mono),
/// [`place_multi`](crate::place_multi), [`scan`](crate::scan)) see it: placement variables,
/// the evaluation of a decision vector into a [`PlacementReport`] and the regeneration mode
/// of the energy objective. Implemented by [`PlacementProblem`] (a translational machine) and
/// [`FiveAxisProblem`](crate::FiveAxisProblem) (a positioner carrying a wrist).
pub trait Placement: Sync {
    /// The placement variables.
    fn variables(&self) -> &PlacementVariables;

    /// The regeneration mode of the energy objective.
    fn regeneration(&self) -> Regeneration;

    /// Number of actuators `n`: a report has `4 n` constraints.
    fn actuator_count(&self) -> usize;

    /// Evaluates the placement `values = (x, y, z, phi, theta, psi)` (m, rad).
    ///
    /// # Errors
    /// A [`PathPlaceError`] when the placement cannot be evaluated (e.g. out of reach).
    fn evaluate(&self, values: &[f64; 6]) -> Result<PlacementReport>;

    /// Evaluates the decision vector `free` (the free variables of
    /// [`PlacementVariables`]).
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate), and [`PathPlaceError::DimensionMismatch`].
    fn evaluate_free(&self, free: &[f64]) -> Result<PlacementReport> {
        self.evaluate(&self.variables().full(free)?)
    }

    /// The memory and work one search on the problem may spend ([`scan`](crate::scan),
    /// [`place_mono`](crate::place_mono)); the work counts placements evaluated. The
    /// default is [`ResourceLimits::default`].
    fn resource_limits(&self) -> ResourceLimits {
        ResourceLimits::default()
    }
}

impl<D: PlacementDynamics> Placement for PlacementProblem<D> {
    fn variables(&self) -> &PlacementVariables {
        PlacementProblem::variables(self)
    }

    fn regeneration(&self) -> Regeneration {
        PlacementProblem::regeneration(self)
    }

    fn actuator_count(&self) -> usize {
        self.drives.len()
    }

    fn evaluate(&self, values: &[f64; 6]) -> Result<PlacementReport> {
        PlacementProblem::evaluate(self, values)
    }

    fn resource_limits(&self) -> ResourceLimits {
        self.resources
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
    stiffness: Option<Arc<dyn PlacementStiffness>>,
    resources: ResourceLimits,
}

/// `Ok` if every drive's motor has the electric constants the energy (4.4)-(4.10) needs.
///
/// # Errors
/// [`PathPlaceError::Motors`] naming the first motor without them.
pub(crate) fn require_electric(drives: &[DriveChain]) -> Result<()> {
    for d in drives {
        d.motor().require_electric()?;
    }
    Ok(())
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
        require_electric(&drives)?;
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
            stiffness: None,
            resources: ResourceLimits::default(),
        })
    }

    /// The same problem with other limits on the memory and work of a search
    /// ([`Placement::resource_limits`]; default [`ResourceLimits::default`]), e.g. for a
    /// scan finer than the default allows.
    #[must_use]
    pub fn with_resource_limits(mut self, limits: ResourceLimits) -> Self {
        self.resources = limits;
        self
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

    /// The same problem, computing the stiffness along the path with `model`
    /// ([`PlacementReport::stiffness`], needed by
    /// [`Objective::Compliance`](crate::Objective::Compliance) and
    /// [`Objective::Deflection`](crate::Objective::Deflection)); the model must describe the
    /// same machine (e.g. `OrthoglideStiffness` for `OrthoglideDynamics`). It costs one
    /// stiffness evaluation per sample.
    ///
    /// ```
    /// use pkm_pathplace::orthoglide::{FEED_RATE, orthoglide_3axis_rectangle};
    /// use pkm_stiffness::OrthoglideStiffness;
    ///
    /// let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?
    ///     .with_stiffness(OrthoglideStiffness::assumed_3axis()?);
    /// let s = problem.evaluate(&[0.0; 6])?.stiffness.expect("asked for");
    /// // a few 1e6 N/m (ASSUMED sections): tens of micrometres under the 215 N radial force
    /// assert!(s.min_stiffness > 1e6 && s.max_deflection < 1e-3);
    /// # Ok::<(), pkm_pathplace::PathPlaceError>(())
    /// ```
    #[must_use]
    pub fn with_stiffness(mut self, model: impl PlacementStiffness + 'static) -> Self {
        self.stiffness = Some(Arc::new(model));
        self
    }

    /// The same problem with other placement variables.
    #[must_use]
    pub fn with_variables(mut self, variables: PlacementVariables) -> Self {
        self.variables = variables;
        self
    }

    /// The same problem with other drives (e.g. a motor of other electric constants).
    ///
    /// # Errors
    /// [`PathPlaceError::Motors`] when a drive's motor has no electric constants.
    pub fn with_drives(mut self, drives: [DriveChain; 3]) -> Result<Self> {
        require_electric(&drives)?;
        self.drives = drives;
        Ok(self)
    }

    /// The drives, one per actuator.
    pub fn drives(&self) -> &[DriveChain; 3] {
        &self.drives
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

    /// The regeneration mode of the energy objective.
    pub fn regeneration(&self) -> Regeneration {
        self.regeneration
    }

    /// The path in `F_p`.
    pub fn path(&self) -> &PathSamples {
        &self.path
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
        let axis =
            placement.vector_to_base(&self.cutting.map_or_else(Vector3::z, |c| c.tool_axis()));
        self.evaluate_with(values, &placement, |k, state| {
            self.wrench(&axis, state, k, self.path.states()[k].time)
        })
    }

    /// The pipeline at `placement` with the external wrench of each sample given by `load`
    /// (sample index and motion state; `None` for no load): the arm of a 5-axis machine gets
    /// the cutting force at the tool tip of the carried wrist this way.
    pub(crate) fn evaluate_with(
        &self,
        values: &[f64; 6],
        placement: &PathPlacement,
        load: impl Fn(usize, &MotionState<3>) -> Result<Option<ExternalWrench>>,
    ) -> Result<PlacementReport> {
        let states = self.path.states();
        let mut log = ActuatorLog::new(&self.drives, states.len());
        let mut acc = Accumulator::default();
        for (k, s) in states.iter().enumerate() {
            let state = self.motion_state(placement, k)?;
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
            let wrench = load(k, &state)?;
            if let Some(model) = &self.stiffness {
                let t = model
                    .translational_stiffness(state.x(), state.q())
                    .map_err(|source| PathPlaceError::Stiffness {
                        sample: k,
                        time: s.time,
                        source,
                    })?;
                acc.min_stiffness = acc.min_stiffness.min(t.min_stiffness);
                if let Some(w) = &wrench {
                    acc.max_deflection = acc.max_deflection.max(t.deflection(&w.force()).norm());
                }
            }
            let (sample, limbs) = self
                .dynamics
                .evaluate_placement(&state, wrench.as_slice())?;
            let limbs = limbs.unwrap_or([sample.shaking_force, Vector3::zeros(), Vector3::zeros()]);
            acc.add_shaking(&limbs);
            log.push(s.time, &state, &sample.actuator_forces)?;
        }
        let actuators = log.finish(
            &self.dynamics.mechanism().joint_limits(),
            (&self.limits.rate(), &self.limits.torque()),
            0,
        )?;
        let shaking_variation = acc
            .limb_min
            .iter()
            .zip(&acc.limb_max)
            .map(|(lo, hi)| (hi - lo).norm())
            .sum();
        let mut report = PlacementReport {
            placement: *values,
            energy: Vec::new(),
            actuator_work: 0.0,
            shaking_variation,
            shaking_max: acc.shaking_max,
            joint_range: Vec::new(),
            peak_rate: Vec::new(),
            peak_torque: Vec::new(),
            min_inverse_condition: self.conditioning.then_some(acc.conditioning),
            stiffness: self.stiffness.as_ref().map(|_| PathStiffness {
                min_stiffness: acc.min_stiffness,
                max_deflection: acc.max_deflection,
            }),
            constraints: Vec::new(),
            violations: Vec::new(),
        };
        report.append_actuators(actuators);
        Ok(report)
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

    /// The cutting wrench at a state, if there is a cutting load ([`feed_force`] with the
    /// placed tool axis `axis`, at the load's point).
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
        let force = feed_force(&cut.forces(), axis, state.xdot(), sample, time)?;
        Ok(Some(ExternalWrench::force_at(
            cut.body(),
            cut.point(),
            force,
        )?))
    }
}

/// Running extremes of the shaking forces, the conditioning and the stiffness along the path.
struct Accumulator {
    limb_min: [Vector3<f64>; 3],
    limb_max: [Vector3<f64>; 3],
    shaking_max: f64,
    conditioning: f64,
    min_stiffness: f64,
    max_deflection: f64,
}

impl Default for Accumulator {
    fn default() -> Self {
        Self {
            limb_min: [Vector3::repeat(f64::INFINITY); 3],
            limb_max: [Vector3::repeat(f64::NEG_INFINITY); 3],
            shaking_max: 0.0,
            conditioning: 1.0,
            min_stiffness: f64::INFINITY,
            max_deflection: 0.0,
        }
    }
}

impl Accumulator {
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

/// The motor torque and speed of each actuator at every sample, the joint extremes and the
/// actuators' mechanical work: what the energy (4.10), the peak torque (4.18) and the
/// constraints (4.20) are computed from, for any number of actuators.
pub(crate) struct ActuatorLog<'a, const N: usize> {
    drives: &'a [DriveChain; N],
    maps: Vec<MotorMap>,
    time: Vec<f64>,
    torque: Vec<Vec<f64>>,
    speed: Vec<Vec<f64>>,
    range: Vec<(f64, f64)>,
    rate: Vec<f64>,
    peak: Vec<f64>,
    work: f64,
    previous_power: Option<(f64, f64)>,
}

/// What an [`ActuatorLog`] gives at the end of the path.
pub(crate) struct ActuatorSummary {
    pub(crate) energy: Vec<EnergyBreakdown>,
    pub(crate) work: f64,
    pub(crate) range: Vec<(f64, f64)>,
    pub(crate) rate: Vec<f64>,
    pub(crate) torque: Vec<f64>,
    pub(crate) constraints: Vec<f64>,
    pub(crate) violations: Vec<Violation>,
}

impl<'a, const N: usize> ActuatorLog<'a, N> {
    /// An empty log for `drives` (one per actuator), room for `samples` samples; each
    /// drive's constants are computed once ([`DriveChain::motor_map`]).
    pub(crate) fn new(drives: &'a [DriveChain; N], samples: usize) -> Self {
        Self {
            drives,
            maps: drives.iter().map(DriveChain::motor_map).collect(),
            time: Vec::with_capacity(samples),
            torque: vec![Vec::with_capacity(samples); N],
            speed: vec![Vec::with_capacity(samples); N],
            range: vec![(f64::INFINITY, f64::NEG_INFINITY); N],
            rate: vec![0.0; N],
            peak: vec![0.0; N],
            work: 0.0,
            previous_power: None,
        }
    }

    /// Records one sample at `time` (s): the joint motion of `state` and the actuator forces
    /// (N or N m) of every actuator, mapped to the motors.
    ///
    /// # Errors
    /// [`PathPlaceError::Motors`] from the drive model.
    pub(crate) fn push(
        &mut self,
        time: f64,
        state: &MotionState<N>,
        force: &Vector<N>,
    ) -> Result<()> {
        let (q, qdot, qddot) = (state.q(), state.qdot(), state.qddot());
        self.time.push(time);
        let mut power = 0.0;
        for (i, map) in self.maps.iter().enumerate() {
            let m = map.motor_state(qdot[i], qddot[i], force[i])?;
            self.torque[i].push(m.torque);
            self.speed[i].push(m.speed);
            let r = &mut self.range[i];
            *r = (r.0.min(q[i]), r.1.max(q[i]));
            self.rate[i] = self.rate[i].max(qdot[i].abs());
            self.peak[i] = self.peak[i].max(m.torque.abs());
            power += force[i] * qdot[i];
        }
        if let Some((t0, p0)) = self.previous_power {
            self.work += 0.5 * (p0 + power) * (time - t0);
        }
        self.previous_power = Some((time, power));
        Ok(())
    }

    /// The electric energy of each motor and the constraints (4.20) against the joint
    /// bounds `joint` and the `limits = (rate, torque)` of each actuator; the violations
    /// number the actuators from `first`.
    ///
    /// # Errors
    /// [`PathPlaceError::Motors`] from the electric model.
    pub(crate) fn finish(
        self,
        joint: &JointLimits<N>,
        limits: (&[f64; N], &[f64; N]),
        first: usize,
    ) -> Result<ActuatorSummary> {
        let joint = (joint.min.as_slice(), joint.max.as_slice());
        let mut energy = Vec::with_capacity(N);
        let mut constraints = Vec::with_capacity(4 * N);
        let mut violations = Vec::new();
        for (i, drive) in self.drives.iter().enumerate() {
            let c = drive.motor().require_electric()?;
            energy.push(pkm_motors::electric::energy(
                c,
                &self.time,
                &self.torque[i],
                &self.speed[i],
            )?);
            let (lo, hi) = self.range[i];
            let (min, max) = (joint.0[i], joint.1[i]);
            // an unbounded side never binds; a degenerate range is scaled by 1
            let width = match max - min {
                w if w.is_finite() && w > 0.0 => w,
                _ => 1.0,
            };
            let (rate_max, torque_max) = (limits.0[i], limits.1[i]);
            constraints.extend([
                if min.is_finite() {
                    (min - lo) / width
                } else {
                    -1.0
                },
                if max.is_finite() {
                    (hi - max) / width
                } else {
                    -1.0
                },
                self.rate[i] / rate_max - 1.0,
                self.peak[i] / torque_max - 1.0,
            ]);
            if lo < min || hi > max {
                violations.push(Violation::JointRange {
                    joint: first + i,
                    value: if lo < min { lo } else { hi },
                    min,
                    max,
                });
            }
            if self.rate[i] > rate_max {
                violations.push(Violation::JointRate {
                    joint: first + i,
                    value: self.rate[i],
                    max: rate_max,
                });
            }
            if self.peak[i] > torque_max {
                violations.push(Violation::MotorTorque {
                    motor: first + i,
                    value: self.peak[i],
                    max: torque_max,
                });
            }
        }
        Ok(ActuatorSummary {
            energy,
            work: self.work,
            range: self.range,
            rate: self.rate,
            torque: self.peak,
            constraints,
            violations,
        })
    }
}
