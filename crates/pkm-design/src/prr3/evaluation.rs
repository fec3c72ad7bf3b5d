//! The evaluation of one 3-PRR design: moving mass, the regular workspace and its home
//! posture, the normalized constraints g1-g7 at the centre, the optional objectives over the
//! workspace, and the re-check of a result on a finer grid.

use pkm_dynamics::{Prr3Dynamics, Prr3Masses};
use pkm_kinematics::na::Vector3;
use pkm_kinematics::workspace::{ShellSearch, ShellWorkspace};
use pkm_kinematics::{Mechanism, RegularWorkspaceSearch};

use super::pose::best_conditioned;
use super::{
    HomePosture, Infeasibility, PoseFailure, Prr3Models, Prr3Objective, Prr3Study,
    peak_actuator_force,
};

/// The evaluation of one 3-PRR design, with every physical value.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Prr3Evaluation {
    /// `[R, r, L_b, r_j, r_p]` (m).
    pub design: [f64; 5],
    /// The working mode used.
    pub working_mode: u32,
    /// Mass in motion `m_t` (kg), (2.45)-(2.46), if the design could be assessed.
    pub moving_mass: Option<f64>,
    /// Regular workspace radius `R_w` (m); `None` if not even the home posture is admissible.
    pub workspace_radius: Option<f64>,
    /// Home posture `(x_c, y_c, phi_c)` (m, m, rad).
    pub home: Option<[f64; 3]>,
    /// Normalized constraints at the home posture, worst over the orientations: g1 (2.49),
    /// g2 (2.50), g3 (2.51), g4-g6 (2.54), and g7 (interference) if checked.
    pub constraints: Vec<f64>,
    /// Mean `1/kappa(J~)` over the regular workspace (if that objective is selected).
    pub global_conditioning: Option<f64>,
    /// Worst `k_xy^min` (N/m) over the regular workspace (if that objective is selected).
    pub worst_stiffness: Option<f64>,
    /// Lowest first natural frequency (Hz) over the regular workspace (if selected).
    pub first_frequency: Option<f64>,
    /// Peak static actuator force (N) over the regular workspace (if selected).
    pub peak_actuator_force: Option<f64>,
    /// The constraint that bounds the workspace: the first failing pose beyond `R_w`.
    pub limited_by: Option<PoseFailure>,
    /// Why the design is infeasible, if it is.
    pub infeasibility: Option<Infeasibility>,
    /// Number of poses evaluated by the workspace search.
    pub poses_evaluated: usize,
}

impl Prr3Evaluation {
    /// Whether the design is feasible (it has a non-empty regular workspace).
    #[must_use]
    pub fn is_feasible(&self) -> bool {
        self.infeasibility.is_none()
    }
}

impl Prr3Study {
    /// Evaluates the design `x = [R, r, L_b, r_j, r_p (, mode)]`: never panics, never NaN.
    #[must_use]
    pub fn evaluate(&self, x: &[f64]) -> Prr3Evaluation {
        let mut e = Prr3Evaluation {
            design: [f64::NAN; 5],
            working_mode: 0,
            moving_mass: None,
            workspace_radius: None,
            home: None,
            constraints: Vec::new(),
            global_conditioning: None,
            worst_stiffness: None,
            first_frequency: None,
            peak_actuator_force: None,
            limited_by: None,
            infeasibility: None,
            poses_evaluated: 0,
        };
        let (d, mode) = match self.decode(x) {
            Ok(v) => v,
            Err(reason) => {
                e.infeasibility = Some(reason);
                return e;
            }
        };
        e.design = d;
        e.working_mode = mode;
        match self.moving_mass(&d) {
            Ok(mass) => e.moving_mass = Some(mass),
            Err(err) => {
                e.infeasibility = Some(Infeasibility::Model {
                    reason: err.to_string(),
                });
                return e;
            }
        }
        let n_pose = if self.interference.is_some() { 6 } else { 5 };
        let margin = d[2] + d[1] - 0.5 * d[0];
        let g1 = -margin / d[0];
        let penalty = |g1: f64| {
            let mut g = vec![g1];
            g.extend(std::iter::repeat_n(1.0, n_pose));
            g
        };
        if margin < 0.0 {
            e.constraints = penalty(g1);
            e.infeasibility = Some(Infeasibility::Assembly { margin });
            return e;
        }
        let models = match self.models(&d, mode) {
            Ok(m) => m,
            Err(err) => {
                e.constraints = penalty(g1);
                e.infeasibility = Some(Infeasibility::Model {
                    reason: err.to_string(),
                });
                return e;
            }
        };
        let lattice = self.lattice(&models);
        let mut search = ShellSearch::new(&lattice, |pose| self.check_pose(&models, pose));
        let found = match self.params.home {
            // when no orientation holds at the centre, the best-conditioned one is kept with
            // its failure (so the optimizer still sees how far the design is from feasibility)
            HomePosture::MaxRegularWorkspace { x, y, step } => {
                let race = search.race(x, y, step);
                Some(race.best.unwrap_or_else(|| ShellWorkspace {
                    home: best_conditioned(&models, x, y, step).unwrap_or(Vector3::new(x, y, 0.0)),
                    shells: None,
                    failure: race.centre_failure,
                }))
            }
            _ => self
                .home_posture(&models)
                .map(|home| search.workspace_at(home)),
        };
        let Some(mut found) = found else {
            e.constraints = penalty(g1);
            e.infeasibility = Some(Infeasibility::Centre {
                failure: PoseFailure::Unreachable { leg: 0 },
            });
            return e;
        };
        search.robust(&mut found);
        let count = search.poses_checked();
        let home = found.home;
        e.home = Some([home[0], home[1], home[2]]);
        // worst constraint values over the (fine) orientations at the centre
        let mut g = vec![g1];
        g.extend(std::iter::repeat_n(f64::NEG_INFINITY, n_pose));
        for &o in &lattice.fine {
            let pose = home + Vector3::new(0.0, 0.0, o);
            for (gi, v) in g[1..].iter_mut().zip(self.pose_constraints(&models, &pose)) {
                *gi = gi.max(v);
            }
        }
        e.constraints = g;
        e.poses_evaluated = count;
        e.limited_by = found.failure;
        let Some(shells) = found.shells else {
            if let Some(failure) = e.limited_by {
                e.infeasibility = Some(Infeasibility::Centre { failure });
            }
            return e;
        };
        let radius = shells as f64 * lattice.step;
        let search = self.search(&models, &home, 1);
        e.workspace_radius = Some(radius);
        let wants = |o| self.params.objectives.contains(&o);
        if wants(Prr3Objective::GlobalConditioning) || wants(Prr3Objective::WorstStiffness) {
            let (mut sum, mut count, mut worst) = (0.0, 0usize, f64::INFINITY);
            for pose in search.poses_within(radius) {
                if let Ok(v) = self.pose_values(&models, &pose) {
                    sum += v.inverse_condition;
                    count += 1;
                    worst = worst.min(v.stiffness.k_xy_min);
                }
            }
            if count > 0 {
                e.global_conditioning = Some(sum / count as f64);
                e.worst_stiffness = Some(worst);
            }
        }
        if wants(Prr3Objective::FirstNaturalFrequency) {
            e.first_frequency = self.worst_over(&models, &search, radius, f64::min, |x, q| {
                self.first_frequency(&models, &d, x, q)
            });
        }
        if wants(Prr3Objective::PeakActuatorForce) {
            e.peak_actuator_force = self.worst_over(&models, &search, radius, f64::max, |x, q| {
                peak_actuator_force(models.robot(), x, q)
            });
        }
        e
    }

    /// `fold` of `value(x, q)` over the poses of the regular workspace of radius `radius`;
    /// `None` if a pose has no value (an error of the model at an admissible pose).
    fn worst_over(
        &self,
        m: &Prr3Models,
        search: &RegularWorkspaceSearch<3>,
        radius: f64,
        fold: fn(f64, f64) -> f64,
        value: impl Fn(&Vector3<f64>, &Vector3<f64>) -> Option<f64>,
    ) -> Option<f64> {
        search
            .poses_within(radius)
            .iter()
            .map(|x| {
                let q = m.robot().inverse_kinematics(x, m.mode).ok()?;
                value(x, &q).filter(|v| v.is_finite())
            })
            .try_fold(None, |acc: Option<f64>, v| {
                v.map(|v| Some(acc.map_or(v, |a| fold(a, v))))
            })
            .flatten()
    }

    /// First natural frequency `f_n1` (Hz), (2.9)-(2.11), of design `d` at `(x, q)`: the
    /// in-plane block `(x, y, rot_z)` of the stiffness (2.37) against the operational mass
    /// matrix (2.29). `None` if a model fails (e.g. a singular pose).
    pub fn first_frequency(
        &self,
        m: &Prr3Models,
        d: &[f64; 5],
        x: &Vector3<f64>,
        q: &Vector3<f64>,
    ) -> Option<f64> {
        use pkm_dynamics::InverseDynamics;
        let k6 = m.stiffness.stiffness(x, q).ok()?;
        let idx = pkm_stiffness::Prr3Stiffness::IN_PLANE;
        let k = pkm_kinematics::na::Matrix3::from_fn(|r, c| k6[(idx[r], idx[c])]);
        let masses = Prr3Masses::new(
            d[3],
            d[4],
            self.params.material.density(),
            self.params.slider_mass,
        )
        .ok()?;
        let dynamics = Prr3Dynamics::new(*m.robot(), masses).ok()?;
        let zero = Vector3::zeros();
        let state = pkm_dynamics::MotionState::new(*x, zero, zero, *q, zero, zero).ok()?;
        let mass = dynamics.operational_mass_matrix(&state).ok()?;
        let modes = pkm_stiffness::natural_frequencies(&k, &mass).ok()?;
        Some(modes.first_frequency())
    }

    /// Re-evaluates a design on a grid `refine` times finer (step and orientation spacing):
    /// whether every pose of its regular workspace still satisfies every constraint. `false`
    /// for an infeasible design.
    #[must_use]
    pub fn verify(&self, x: &[f64], refine: usize) -> bool {
        let e = self.evaluate(x);
        let (Some(radius), Some(home), Ok(models)) =
            (e.workspace_radius, e.home, self.models_of(x))
        else {
            return false;
        };
        let search = self.search(&models, &Vector3::from(home), refine);
        search
            .poses_within(radius)
            .iter()
            .all(|pose| self.check_pose(&models, pose).is_ok())
    }

    /// The value of objective `o` the optimizer sees (the worst finite value when it is
    /// missing: `f64::MAX` for a minimized one, 0 for a maximized one).
    pub(super) fn objective_value(&self, e: &Prr3Evaluation, o: Prr3Objective) -> f64 {
        match o {
            Prr3Objective::MovingMass => e.moving_mass.unwrap_or(f64::MAX),
            Prr3Objective::WorkspaceRadius => e.workspace_radius.unwrap_or(0.0),
            Prr3Objective::GlobalConditioning => e.global_conditioning.unwrap_or(0.0),
            Prr3Objective::WorstStiffness => e.worst_stiffness.unwrap_or(0.0),
            Prr3Objective::FirstNaturalFrequency => e.first_frequency.unwrap_or(0.0),
            Prr3Objective::PeakActuatorForce => e.peak_actuator_force.unwrap_or(f64::MAX),
        }
    }
}
