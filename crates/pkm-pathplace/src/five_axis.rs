//! Path placement for a 5-axis machine: a translational positioner (the arm) carrying a
//! 2-dof orienter (the wrist), e.g. the Orthoglide 5-axis of chapter 3. Beyond the thesis,
//! whose chapter 4 places 3-axis paths only.
//!
//! # Model
//! A 5-axis path ([`ToolPath`]) gives the tool tip `P` and the unit tool direction `v` (from
//! the wrist centre to the tip) in the path frame `F_p`. The machine is the kinematic
//! composition of pkm-kinematics ([`ToolComposition`]) of the arm's placement problem and
//! the [`Orienter`]: its mounting rotation `M` and tool length `l` are the composition's, and
//! so are the wrist centre `W = P - l v` ([`ToolComposition::platform_state`]) and the
//! direction the wrist sees ([`ToolComposition::orienter_motion`]). Because a placement (4.3)
//! is a rigid motion, `W` placed is `W` of the placed path, so the arm follows the *fixed*
//! path `W_p = P_p - l v_p` in `F_p` and is evaluated by the 3-axis pipeline
//! ([`PlacementProblem`]) on it. The wrist sees the placed direction `v_b = R v_p` in its own
//! frame, `v_w = M v_b`: the placement angles move the wrist, the position does not.
//!
//! The arm's dynamic model lumps the wrist into its platform (Table 3.11: 22.86 kg), and the
//! wrist's model ([`OrienterDynamics`]) has a fixed base: the wrist's inertial reaction on
//! the arm beyond the lumped mass, and the effect of the arm's acceleration on the wrist
//! torques, are neglected, as in the thesis' chapter 3 (sec. 3.3-3.4 size the two drives
//! separately).
//!
//! Cutting forces (sec. 4.3.2) act at the tool tip, with the feed along the tip velocity and
//! the tool axis `-v` (from the workpiece to the spindle): the arm gets the force at its
//! platform point (a moment does no work on a translating platform), the wrist the force at
//! `l` along `v` from its centre.
//!
//! The report is a [`PlacementReport`] with 5 actuators, the arm's 3 then the wrist's 2:
//! `E_t` (4.11) and `tau_max` (4.18) run over the five motors, the shaking indices
//! (4.13)-(4.16) are the arm's (the wrist's moving parts are inside the lumped platform).
//!
//! # Example
//! The 0.03 m x 0.06 m rectangle of Table 4.6 milled with a tool tilted 20 deg from the
//! vertical on the Orthoglide 5-axis (ASSUMED motor constants), at two placement angles:
//! ```
//! use nalgebra::Vector3;
//! use pkm_motors::Regeneration;
//! use pkm_pathplace::orthoglide::{FEED_RATE, SAMPLING_STEP, orthoglide_5axis_problem};
//! use pkm_pathplace::{PathSamples, Placement, ToolPath};
//!
//! let rectangle = PathSamples::rectangle(0.06, 0.03, FEED_RATE, SAMPLING_STEP)?;
//! let tilt = 20f64.to_radians();
//! let direction = Vector3::new(tilt.sin(), 0.0, -tilt.cos());
//! let tool = ToolPath::with_direction(&rectangle, direction)?;
//! let problem = orthoglide_5axis_problem(tool, 0.1)?;
//! let a = problem.evaluate(&[0.0, 0.0, -0.05, 0.0, 0.0, 0.0])?;
//! let b = problem.evaluate(&[0.0, 0.0, -0.05, 1.0, 0.0, 0.0])?;
//! assert_eq!(a.energy.len(), 5); // arm X, Y, Z, then the wrist's two motors
//! // turning the placement turns the tool direction: the wrist joints move elsewhere
//! assert!((a.joint_range[3].0 - b.joint_range[3].0).abs() > 1e-3);
//! assert!(a.total_energy(Regeneration::Dissipated) > 0.0);
//! # Ok::<(), pkm_pathplace::PathPlaceError>(())
//! ```

use nalgebra::{Rotation3, Vector3};
use pkm_dynamics::{CuttingForces, ExternalWrench, OrienterDynamics};
use pkm_kinematics::composition::ToolComposition;
use pkm_kinematics::trajectory::{ToolState, ToolTrajectory};
use pkm_kinematics::{KinematicsError, ParameterError, ResourceLimits, WorkingMode};
use pkm_motors::{DriveChain, Regeneration};

use crate::error::{PathPlaceError, Result, ensure_positive};
use crate::evaluate::{
    ActuatorLog, Placement, PlacementProblem, PlacementReport, require_electric,
};
use crate::model::{PlacementDynamics, ensure_limits, feed_force};
use crate::path::{PathSamples, check_samples};
use crate::variables::{PlacementVariables, placement_of};

/// A 5-axis tool path in its frame `F_p`: tool-tip motion and unit tool direction (from the
/// wrist centre to the tip) with its first two time derivatives, at strictly increasing
/// times.
///
/// With `serde`, the path deserializes through [`ToolPath::new`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ToolPathFields")
)]
pub struct ToolPath {
    states: Vec<ToolState>,
}

pkm_kinematics::deserialize_through!(
    ToolPath,
    ToolPathFields {
        states: Vec<ToolState>,
    },
    PathPlaceError,
    |f| ToolPath::new(f.states)
);

impl ToolPath {
    /// Checks and stores the states: at least two, finite, strictly increasing time, unit
    /// directions (to 1e-9).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] naming the first bad sample (its index as the
    /// value), [`PathPlaceError::DimensionMismatch`] for fewer than two.
    pub fn new(states: Vec<ToolState>) -> Result<Self> {
        // the tip motion is checked as a 3-axis path
        check_samples(states.len(), states.iter().map(|s| &s.tip))?;
        for (k, s) in states.iter().enumerate() {
            let finite = s
                .direction
                .iter()
                .chain(&s.direction_rate)
                .chain(&s.direction_acceleration)
                .all(|v| v.is_finite());
            if !finite || (s.direction.norm() - 1.0).abs() > 1e-9 {
                return Err(PathPlaceError::Parameter(ParameterError {
                    name: "tool path sample",
                    value: k as f64,
                    reason: "needs a finite unit tool direction and finite derivatives",
                }));
            }
        }
        Ok(Self { states })
    }

    /// `trajectory` (e.g. Traj-I or Traj-II of sec. 3.2) sampled every `step` seconds, both
    /// ends included ([`ToolTrajectory::sample_tool_every`]).
    ///
    /// # Errors
    /// [`PathPlaceError::Kinematics`] from the sampling (a non-positive step) and the
    /// trajectory.
    pub fn from_trajectory(trajectory: &dyn ToolTrajectory, step: f64) -> Result<Self> {
        Self::new(trajectory.sample_tool_every(step)?)
    }

    /// The 3-axis `path` with the tool held along the constant `direction` (any non-zero
    /// length, normalized; `-Z_p` for a vertical tool above the workpiece).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for a zero or non-finite direction.
    pub fn with_direction(path: &PathSamples, direction: Vector3<f64>) -> Result<Self> {
        let norm = ensure_positive("tool direction length", direction.norm())?;
        Self::new(
            path.states()
                .iter()
                .map(|s| ToolState {
                    tip: *s,
                    direction: direction / norm,
                    direction_rate: Vector3::zeros(),
                    direction_acceleration: Vector3::zeros(),
                })
                .collect(),
        )
    }

    /// The samples.
    #[must_use]
    pub fn states(&self) -> &[ToolState] {
        &self.states
    }

    /// The path of the tool tip `P` (the 3-axis part of the tool path).
    ///
    /// # Errors
    /// None in practice (the tips were checked by [`new`](Self::new)).
    pub fn tip_path(&self) -> Result<PathSamples> {
        PathSamples::new(self.states.iter().map(|s| s.tip).collect())
    }

    /// The path of the orienter's centre `W = P - l v` (and its derivatives) in `F_p` on
    /// `machine` ([`ToolComposition::platform_state`], `l` its tool length).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] naming a sample where the offset makes the path
    /// non-finite.
    pub fn centre_path<P, O>(&self, machine: &ToolComposition<P, O>) -> Result<PathSamples> {
        PathSamples::new(
            self.states
                .iter()
                .map(|s| machine.platform_state(s))
                .collect(),
        )
    }
}

/// The orienter of a 5-axis machine with its drives: the dynamic model, its working mode, one
/// drive per actuator and the limits of (4.20) on joint rate (rad/s) and motor torque (N m).
/// Its mounting on the arm's platform is the machine's ([`FiveAxisProblem::new`]).
#[derive(Clone, Debug)]
pub struct Orienter<O> {
    dynamics: O,
    mode: WorkingMode,
    drives: [DriveChain; 2],
    rate: [f64; 2],
    torque: [f64; 2],
}

impl<O: OrienterDynamics> Orienter<O> {
    /// Checks the limits (as [`ActuatorLimits::new`](crate::ActuatorLimits::new): rates in
    /// [`SPEED_DOMAIN`](pkm_kinematics::parameter::SPEED_DOMAIN), torques positive within
    /// [`FORCE_DOMAIN`](pkm_kinematics::parameter::FORCE_DOMAIN)) and that both motors have
    /// electric constants.
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for a limit out of its domain, [`PathPlaceError::Motors`] for a
    /// motor without electric constants.
    pub fn new(
        dynamics: O,
        mode: WorkingMode,
        drives: [DriveChain; 2],
        rate: [f64; 2],
        torque: [f64; 2],
    ) -> Result<Self> {
        ensure_limits(
            ["orienter joint rate limit", "orienter motor torque limit"],
            &rate,
            &torque,
        )?;
        require_electric(&drives)?;
        Ok(Self {
            dynamics,
            mode,
            drives,
            rate,
            torque,
        })
    }

    /// The dynamic model.
    pub fn dynamics(&self) -> &O {
        &self.dynamics
    }
}

/// A 5-axis path placement problem (see the module doc): the machine, a
/// [`ToolComposition`] of the arm as a [`PlacementProblem`] (its drives, limits, working
/// mode, placement variables and regeneration mode are the problem's) and the
/// [`Orienter`]; the tool path; optional cutting forces at the tool tip.
#[derive(Clone, Debug)]
pub struct FiveAxisProblem<D, O> {
    machine: ToolComposition<PlacementProblem<D>, Orienter<O>>,
    tool: ToolPath,
    cutting: Option<(CuttingForces, usize)>,
    resources: ResourceLimits,
}

impl<D: PlacementDynamics, O: OrienterDynamics> FiveAxisProblem<D, O> {
    /// The problem of `tool` (in `F_p`) on `arm` carrying `orienter`, whose base frame is
    /// rotated by `mounting` (`v_orienter = mounting * v_base`), with a tool of length
    /// `tool_length` (m, >= 0) ([`ToolComposition::new`]). The arm's own path is replaced by
    /// the wrist-centre path ([`ToolPath::centre_path`]) and its cutting load, if any, is not
    /// used (see [`with_cutting`](Self::with_cutting)).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for a negative or non-finite tool length (the
    /// composition's `l_tool`) or a wrist-centre path that is not finite.
    pub fn new(
        arm: PlacementProblem<D>,
        orienter: Orienter<O>,
        mounting: Rotation3<f64>,
        tool: ToolPath,
        tool_length: f64,
    ) -> Result<Self> {
        let machine =
            ToolComposition::new(arm, orienter, mounting, tool_length).map_err(|e| match e {
                KinematicsError::Parameter(p) => PathPlaceError::Parameter(p),
                e => PathPlaceError::Kinematics(e),
            })?;
        let centre = tool.centre_path(&machine)?;
        let resources = Placement::resource_limits(machine.positioner());
        Ok(Self {
            machine: machine.map_positioner(|arm| arm.with_path(centre)),
            tool,
            cutting: None,
            resources,
        })
    }

    /// The same problem with other limits on the memory and work of a search
    /// ([`Placement::resource_limits`]; by default the arm's).
    #[must_use]
    pub fn with_resource_limits(mut self, limits: ResourceLimits) -> Self {
        self.resources = limits;
        self
    }

    /// The same problem with the cutting forces `forces` at the tool tip; the arm gets them
    /// at the origin of its body `carrier` (the body that carries the wrist, at the wrist
    /// centre; the platform for the Orthoglide).
    #[must_use]
    pub fn with_cutting(mut self, forces: CuttingForces, carrier: usize) -> Self {
        self.cutting = Some((forces, carrier));
        self
    }

    /// The same problem with other placement variables.
    #[must_use]
    pub fn with_variables(mut self, variables: PlacementVariables) -> Self {
        self.machine = self
            .machine
            .map_positioner(|arm| arm.with_variables(variables));
        self
    }

    /// The machine: the arm's problem carrying the orienter, with the mounting and the tool
    /// length.
    pub fn machine(&self) -> &ToolComposition<PlacementProblem<D>, Orienter<O>> {
        &self.machine
    }

    /// The arm's problem (along the wrist-centre path).
    pub fn arm(&self) -> &PlacementProblem<D> {
        self.machine.positioner()
    }

    /// The orienter and its drives.
    pub fn orienter(&self) -> &Orienter<O> {
        self.machine.orienter()
    }

    /// The tool path in `F_p`.
    pub fn tool_path(&self) -> &ToolPath {
        &self.tool
    }

    /// The cutting force on the tool at the placed tool state `t` (base frame), if any.
    fn cutting_force(&self, k: usize, t: &ToolState) -> Result<Option<Vector3<f64>>> {
        let Some((forces, _)) = &self.cutting else {
            return Ok(None);
        };
        Ok(Some(feed_force(
            forces,
            &-t.direction,
            &t.tip.xdot,
            k,
            t.tip.time,
        )?))
    }
}

impl<D: PlacementDynamics, O: OrienterDynamics> Placement for FiveAxisProblem<D, O> {
    fn variables(&self) -> &PlacementVariables {
        self.arm().variables()
    }

    fn regeneration(&self) -> Regeneration {
        self.arm().regeneration()
    }

    fn actuator_count(&self) -> usize {
        5
    }

    /// The arm along the wrist-centre path under the tip force, then the orienter along the
    /// placed tool directions; the report lists the arm's actuators then the orienter's.
    ///
    /// # Errors
    /// Those of [`PlacementProblem::evaluate`] for the arm; [`PathPlaceError::Orienter`]
    /// naming the sample where the orienter's model fails;
    /// [`PathPlaceError::NoFeedDirection`] for cutting forces at a sample of zero speed.
    fn evaluate(&self, values: &[f64; 6]) -> Result<PlacementReport> {
        let placement = placement_of(values)?;
        let tool: Vec<ToolState> = self
            .tool
            .states()
            .iter()
            .map(|t| placement.tool_state_to_base(t))
            .collect();
        let forces = tool
            .iter()
            .enumerate()
            .map(|(k, t)| self.cutting_force(k, t))
            .collect::<Result<Vec<_>>>()?;
        let carrier = self.cutting.map_or(0, |(_, body)| body);
        let mut report = self.arm().evaluate_with(values, &placement, |k, _| {
            Ok(forces[k]
                .map(|f| ExternalWrench::force_at(carrier, Vector3::zeros(), f))
                .transpose()?)
        })?;
        let o = self.orienter();
        let mounting = self.machine.mounting();
        let mut log = ActuatorLog::new(&o.drives, tool.len());
        for (k, (t, f)) in tool.iter().zip(&forces).enumerate() {
            let at = |e| PathPlaceError::Orienter {
                sample: k,
                time: t.tip.time,
                source: e,
            };
            let (state, tau) = o
                .dynamics
                .direction_dynamics(
                    &self.machine.orienter_motion(t),
                    o.mode,
                    f.map(|f| mounting * f),
                    self.machine.tool_length(),
                )
                .map_err(at)?;
            log.push(t.tip.time, &state, &tau)?;
        }
        report.append_actuators(log.finish(
            &o.dynamics.orienter_joint_limits(),
            (&o.rate, &o.torque),
            3,
        )?);
        Ok(report)
    }

    fn resource_limits(&self) -> ResourceLimits {
        self.resources
    }
}
