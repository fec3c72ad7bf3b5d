//! The parameters of a 3-PRR study: the design variables and their bounds (2.44), the working
//! mode, the home posture, the objectives, and every modelling choice the thesis leaves open.

use pkm_kinematics::{ParameterError, ResourceLimits};
use pkm_stiffness::{AccuracyRequirements, ActuatorStiffness, Material};

use crate::collision::CollisionSettings;
use crate::error::{DesignError, Result, ensure_positive};
use crate::synthesis::ObjectiveSpec;
use pkm_moo::Sense;

/// Names of the five continuous design variables of (2.44), in order.
pub const VARIABLE_NAMES: [&str; 5] = ["R", "r", "L_b", "r_j", "r_p"];

/// Bounds of the design variables `[R, r, L_b, r_j, r_p]` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Prr3Bounds {
    /// Lower bounds (m).
    pub lower: [f64; 5],
    /// Upper bounds (m).
    pub upper: [f64; 5],
}

impl Prr3Bounds {
    /// Table 2.2: `R, r, L_b` in `[0.05, 4]` m, `r_j, r_p` in `[0, 0.1]` m.
    #[must_use]
    pub fn thesis() -> Self {
        Self {
            lower: [0.05, 0.05, 0.05, 0.0, 0.0],
            upper: [4.0, 4.0, 4.0, 0.1, 0.1],
        }
    }
}

/// How the working mode (bit `i` = root of leg `i`, see [`Prr3`](pkm_kinematics::Prr3)) is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WorkingModeChoice {
    /// One mode for every design (the thesis does not say which; the default is mode 0).
    Fixed(u32),
    /// The mode is a sixth, integer design variable in `0..=7` (the thesis' future work).
    DesignVariable,
}

/// The home posture `(x_c, y_c, phi_c)` of the regular workspace, which the thesis does not
/// give (ERRATA, gaps).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum HomePosture {
    /// A fixed centre (m, m) and orientation (rad).
    Fixed {
        /// `x_c` (m).
        x: f64,
        /// `y_c` (m).
        y: f64,
        /// `phi_c` (rad).
        phi: f64,
    },
    /// The centre `(x, y)` (m) and the orientation that maximizes `1/kappa(J~)` there, found
    /// on a grid of `step` (rad) over a full turn (the default: `O`, 0.5 deg).
    BestConditioned {
        /// `x_c` (m).
        x: f64,
        /// `y_c` (m).
        y: f64,
        /// Grid step of the orientation search (rad).
        step: f64,
    },
    /// The centre `(x, y)` (m) and the orientation `phi_c` that maximizes the regular
    /// workspace radius `R_w` under every pose-wise constraint (g2-g6, and interference if
    /// checked), on a grid of `step` (rad) over a full turn (the default: `O`, 5 deg). Ties
    /// keep the first orientation found.
    ///
    /// The candidates are compared as a race: once a record `K` (shells passed) is held, a
    /// challenger is first tested on the poses that eliminated earlier challengers and on
    /// shell `K + 1`, and is dropped at its first failing pose, so a losing orientation
    /// usually costs a few pose checks instead of a full workspace search.
    MaxRegularWorkspace {
        /// `x_c` (m).
        x: f64,
        /// `y_c` (m).
        y: f64,
        /// Grid step of the orientation search (rad).
        step: f64,
    },
}

impl Default for HomePosture {
    fn default() -> Self {
        Self::MaxRegularWorkspace {
            x: 0.0,
            y: 0.0,
            step: 5f64.to_radians(),
        }
    }
}

/// The objectives a 3-PRR study can optimize.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Prr3Objective {
    /// Mass in motion `m_t` (kg), eqs. (2.45)-(2.47), minimized.
    MovingMass,
    /// Regular workspace radius `R_w` (m), eq. (2.48), maximized.
    WorkspaceRadius,
    /// Global conditioning index: mean of `1/kappa(J~)` over the poses of the regular
    /// workspace (sec. 2.2.2), maximized.
    GlobalConditioning,
    /// Worst in-plane stiffness `k_xy^min` (N/m) over the regular workspace, maximized.
    WorstStiffness,
    /// Lowest first natural frequency `f_n1` (Hz), eqs. (2.9)-(2.11), over the poses of the
    /// regular workspace, maximized: the in-plane stiffness `K` (2.37) restricted to
    /// `(x, y, phi_z)` against the operational mass matrix `M_x = J^T M_q J` (2.29) of
    /// `pkm_dynamics::Prr3Dynamics` (sliders, bars, platform).
    FirstNaturalFrequency,
    /// Peak static actuator force (N) over the poses of the regular workspace under the
    /// wrench of sec. 2.5.3.3 ([`THESIS_WRENCH`]: an in-plane force of 100 N in any
    /// direction and a moment of 100 N m about `z`, either sign), minimized:
    /// `tau = (A^-1 B)^T w` by virtual work (`tau . qdot = w . xdot`), and for leg `i`
    /// `max_w |tau_i| = F |j_i,xy| + T |j_i,phi|` with `j_i` the `i`-th column of `A^-1 B`.
    PeakActuatorForce,
}

/// The wrench of sec. 2.5.3.3: in-plane force magnitude `F_xy` (N) and moment `tau_z` (N m).
pub const THESIS_WRENCH: [f64; 2] = [100.0, 100.0];

impl Prr3Objective {
    /// The name, unit and sense of the objective.
    pub(super) fn spec(self) -> ObjectiveSpec {
        let (name, unit, sense) = match self {
            Self::MovingMass => ("m_t", "kg", Sense::Minimize),
            Self::WorkspaceRadius => ("R_w", "m", Sense::Maximize),
            Self::GlobalConditioning => ("GCI", "-", Sense::Maximize),
            Self::WorstStiffness => ("k_xy_min", "N/m", Sense::Maximize),
            Self::FirstNaturalFrequency => ("f_n1", "Hz", Sense::Maximize),
            Self::PeakActuatorForce => ("tau_max", "N", Sense::Minimize),
        };
        ObjectiveSpec { name, unit, sense }
    }
}

/// The domain of the threshold `min_inverse_condition` of g3 (2.51): from `1e-6` to `1`
/// (`1/kappa` never exceeds 1). g3 divides by the threshold, so below `1e-6` it would grow
/// beyond `1e6` and, for a subnormal threshold, overflow.
pub const MIN_INVERSE_CONDITION_DOMAIN: (f64, f64) = (1e-6, 1.0);

/// Every parameter of a 3-PRR study; [`Prr3Study::new`](super::Prr3Study::new) validates them.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Prr3StudyParams {
    /// Bounds of `[R, r, L_b, r_j, r_p]` (Table 2.2).
    pub bounds: Prr3Bounds,
    /// Material of bars and platform (steel: `E = 210 GPa`, `d = 7850 kg/m^3`, sec. 2.5.5,
    /// and `nu = 0.3`, which the thesis does not state).
    pub material: Material,
    /// Moving mass of each slider `m_s` (kg), eq. (2.45); not given by the thesis.
    pub slider_mass: f64,
    /// Actuator stiffness `K_act` (2.34); not given by the thesis.
    pub actuator: ActuatorStiffness,
    /// Stiffness requirements g4-g6 (2.54), erratum 11 resolved by the threshold chosen there.
    pub requirements: AccuracyRequirements,
    /// Smallest admissible `1/kappa(J~)`, g3 (2.51): 0.1; within
    /// [`MIN_INVERSE_CONDITION_DOMAIN`].
    pub min_inverse_condition: f64,
    /// Orientation range `Delta phi` swept at every position (rad): 20 deg (sec. 2.5.2.2).
    pub orientation_range: f64,
    /// Number of orientation samples over `Delta phi`, end points included.
    pub orientation_samples: usize,
    /// Lattice step of the workspace search as a fraction of `R` (the thesis does not give its
    /// discretization).
    pub relative_step: f64,
    /// The working mode.
    pub working_mode: WorkingModeChoice,
    /// The home posture.
    pub home: HomePosture,
    /// Leg-interference check, if any (sec. 2.6).
    pub collisions: Option<CollisionSettings>,
    /// The objectives, in order.
    pub objectives: Vec<Prr3Objective>,
    /// The memory and work one design evaluation may spend (default
    /// [`ResourceLimits::default`]); [`validate`](Self::validate) checks the estimates of
    /// [`evaluation_estimate`](Self::evaluation_estimate) against them.
    #[cfg_attr(feature = "serde", serde(default))]
    pub limits: ResourceLimits,
}

impl Default for Prr3StudyParams {
    /// The thesis' problem (2.55) with the gaps filled as documented in `docs/validation`:
    /// `m_s = 0.34 kg`, rigid actuators, steel with `nu = 0.3`, `k_phi_z >= 100/(pi/180)`,
    /// working mode 0, centre `O` with the `R_w`-maximizing orientation, 5 orientation
    /// samples over 20 deg, step `R/50`, no interference check, objectives `(m_t, R_w)`.
    fn default() -> Self {
        Self {
            bounds: Prr3Bounds::thesis(),
            material: Material::steel(),
            slider_mass: 0.34,
            actuator: ActuatorStiffness::Rigid,
            requirements: AccuracyRequirements::thesis(),
            min_inverse_condition: 0.1,
            orientation_range: 20f64.to_radians(),
            orientation_samples: 5,
            relative_step: 1.0 / 50.0,
            working_mode: WorkingModeChoice::Fixed(0),
            home: HomePosture::default(),
            collisions: None,
            objectives: vec![Prr3Objective::MovingMass, Prr3Objective::WorkspaceRadius],
            limits: ResourceLimits::default(),
        }
    }
}

impl Prr3StudyParams {
    /// Checks the parameters ([`Prr3Study::new`](super::Prr3Study::new) calls it).
    ///
    /// # Errors
    /// [`DesignError::Parameter`] for bounds that are not finite with
    /// `0 <= lower <= upper` (and `R, r, L_b` bounds positive), a slider mass outside
    /// [`MASS_DOMAIN_KG`](pkm_kinematics::parameter::MASS_DOMAIN_KG), a
    /// threshold outside [`MIN_INVERSE_CONDITION_DOMAIN`], a negative orientation range, zero orientation samples, a
    /// step outside `(0, 1)`, a working mode outside `0..8`, a home posture whose centre lies
    /// beyond `1e6` m (the magnitude of [`LENGTH_DOMAIN_M`](pkm_kinematics::parameter::LENGTH_DOMAIN_M))
    /// or whose angle lies beyond `1e3` rad, bad
    /// interference settings, or no objective;
    /// [`DesignError::Kinematics`] with
    /// [`KinematicsError::OverBudget`](pkm_kinematics::KinematicsError::OverBudget) when
    /// one evaluation would need more memory or work than [`limits`](Self::limits) allow
    /// (e.g. `relative_step = 1e-9` or `orientation_samples = 1e9`; raise `limits` if the
    /// resolution is meant).
    pub fn validate(&self) -> Result<()> {
        let b = &self.bounds;
        for (k, &name) in VARIABLE_NAMES.iter().enumerate() {
            let min = if k < 3 { f64::MIN_POSITIVE } else { 0.0 };
            if !(b.upper[k].is_finite() && (min..=b.upper[k]).contains(&b.lower[k])) {
                return Err(DesignError::Parameter(ParameterError {
                    name,
                    value: b.lower[k],
                    reason: "bounds must be finite with 0 <= lower <= upper (lower > 0 for R, r, L_b)",
                }));
            }
        }
        pkm_kinematics::ensure_mass("slider_mass", self.slider_mass)?;
        let (min, max) = MIN_INVERSE_CONDITION_DOMAIN;
        if !(min..=max).contains(&self.min_inverse_condition) {
            return Err(DesignError::Parameter(ParameterError {
                name: "min_inverse_condition",
                value: self.min_inverse_condition,
                reason: "must lie between 1e-6 and 1",
            }));
        }
        pkm_kinematics::ensure_angle("orientation_range", self.orientation_range)?;
        if self.orientation_range < 0.0 || self.orientation_samples == 0 {
            return Err(DesignError::Parameter(ParameterError {
                name: "orientation_range",
                value: self.orientation_range,
                reason: "needs a finite range >= 0 and at least one sample",
            }));
        }
        if ensure_positive("relative_step", self.relative_step)? >= 1.0 {
            return Err(DesignError::Parameter(ParameterError {
                name: "relative_step",
                value: self.relative_step,
                reason: "must be below 1",
            }));
        }
        if let WorkingModeChoice::Fixed(m) = self.working_mode
            && m >= 8
        {
            return Err(DesignError::Parameter(ParameterError {
                name: "working_mode",
                value: f64::from(m),
                reason: "must be in 0..8",
            }));
        }
        // the centre's coordinates, either sign, within the length domain's magnitude
        let (_, max_length) = pkm_kinematics::parameter::LENGTH_DOMAIN_M;
        let within = |c: f64| c.abs() <= max_length;
        let home_ok = match self.home {
            HomePosture::Fixed { x, y, phi } => {
                within(x) && within(y) && pkm_kinematics::ensure_angle("home.phi", phi).is_ok()
            }
            HomePosture::BestConditioned { x, y, step }
            | HomePosture::MaxRegularWorkspace { x, y, step } => {
                within(x) && within(y) && step > 0.0 && step.is_finite()
            }
        };
        if !home_ok {
            return Err(DesignError::Parameter(ParameterError {
                name: "home",
                value: f64::NAN,
                reason: "home posture needs |x|, |y| <= 1e6 m, |phi| <= 1e3 rad and a positive search step",
            }));
        }
        if let Some(s) = &self.collisions {
            s.validate()?;
        }
        if self.objectives.is_empty() {
            return Err(DesignError::Parameter(ParameterError {
                name: "objectives",
                value: 0.0,
                reason: "need at least one objective",
            }));
        }
        let (bytes, work) = self.evaluation_estimate();
        self.limits
            .check_memory("3-PRR design evaluation memory (bytes)", bytes)?;
        self.limits
            .check_work("3-PRR design evaluation (poses checked)", work)?;
        Ok(())
    }

    /// Estimated memory (bytes) and work (poses checked) of one design evaluation, from the
    /// lattice step, the orientation samples and the home search, before anything is
    /// allocated:
    ///
    /// * the workspace search checks at most the `pi (S + 1)^2` lattice positions of its
    ///   `S = floor(1 / relative_step)` shells, at each the `2 n - 1` orientations of the
    ///   fine grid (`n` = `orientation_samples`), and holds one shell of `2 pi (S + 1)`
    ///   points (48 bytes each) and the `3 n` orientation samples (8 bytes each);
    /// * a home search ([`HomePosture::BestConditioned`], [`HomePosture::MaxRegularWorkspace`])
    ///   adds its `2 pi / step` candidate orientations (8 bytes each, one pose each; the
    ///   race stops a losing candidate at its first failing pose).
    ///
    /// The re-check on a grid refined `k` times ([`Prr3Study::verify`](super::Prr3Study::verify))
    /// costs about `k^3` times the search.
    #[must_use]
    pub fn evaluation_estimate(&self) -> (f64, f64) {
        let tau = 2.0 * std::f64::consts::PI;
        let shells = (1.0 / self.relative_step).floor() + 1.0;
        let n = self.orientation_samples as f64;
        let fine = (2.0 * n - 1.0).max(1.0);
        let candidates = match self.home {
            HomePosture::Fixed { .. } => 0.0,
            HomePosture::BestConditioned { step, .. }
            | HomePosture::MaxRegularWorkspace { step, .. } => (tau / step).ceil(),
        };
        let bytes = tau * shells * 48.0 + 3.0 * n * 8.0 + candidates * 8.0;
        let work = 0.5 * tau * shells * shells * fine + candidates;
        (bytes, work)
    }
}
