//! The 3-PRR dimensional synthesis of thesis sec. 2.5, problem (2.55).
//!
//! One room per concern, each a private module re-exported here:
//!
//! * `params`: the parameters of a study ([`Prr3StudyParams`]) and their check;
//! * `infeasibility`: why a design is infeasible ([`Infeasibility`]) and which constraint
//!   fails at a pose ([`PoseFailure`]);
//! * `models`: the models of one design ([`Prr3Models`]);
//! * `pose`: the pose-wise constraints g2-g7 ([`Prr3Study::check_pose`],
//!   [`Prr3Study::pose_constraints`]) and the static actuator forces;
//! * `workspace`: the home posture and the lattice of the regular-workspace race, which is
//!   [`pkm_kinematics::workspace::ShellSearch`] (any planar design family can use it);
//! * `evaluation`: the evaluation of a design ([`Prr3Study::evaluate`], [`Prr3Evaluation`]);
//!
//! and here the study itself, the [`DesignFamily`] the optimizers see.

use pkm_moo::Variable;

use crate::collision::Interference;
use crate::error::Result;
use crate::synthesis::{Assessment, DesignFamily, ObjectiveSpec};

mod evaluation;
mod infeasibility;
mod models;
mod params;
mod pose;
mod workspace;

pub use evaluation::Prr3Evaluation;
pub use infeasibility::{Infeasibility, PoseFailure};
pub use models::Prr3Models;
pub use params::{
    HomePosture, MIN_INVERSE_CONDITION_DOMAIN, Prr3Bounds, Prr3Objective, Prr3StudyParams,
    THESIS_WRENCH, VARIABLE_NAMES, WorkingModeChoice,
};
pub use pose::peak_actuator_force;

/// The 3-PRR synthesis study (2.55) with validated parameters.
///
/// # Example
/// Design I of Table 2.4 under the default model:
/// ```
/// use pkm_design::{Prr3Study, Prr3StudyParams};
/// let study = Prr3Study::new(Prr3StudyParams::default())?;
/// let e = study.evaluate(&[1.412, 0.319, 0.620, 0.026, 0.023]);
/// let m_t = e.moving_mass.unwrap_or(f64::NAN);
/// assert!((m_t - 44.5).abs() < 0.5); // Table 2.4, design I (m_s was chosen from it)
/// # Ok::<(), pkm_design::DesignError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Prr3Study {
    params: Prr3StudyParams,
    interference: Option<Interference>,
}

impl Prr3Study {
    /// A study from its parameters.
    ///
    /// # Errors
    /// Those of [`Prr3StudyParams::validate`].
    pub fn new(params: Prr3StudyParams) -> Result<Self> {
        params.validate()?;
        let interference = params.collisions.map(Interference::new).transpose()?;
        Ok(Self {
            params,
            interference,
        })
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &Prr3StudyParams {
        &self.params
    }

    /// Number of design variables: 5, or 6 with the working mode as a variable.
    #[must_use]
    pub fn dimension(&self) -> usize {
        match self.params.working_mode {
            WorkingModeChoice::Fixed(_) => 5,
            WorkingModeChoice::DesignVariable => 6,
        }
    }
}

impl DesignFamily for Prr3Study {
    fn variables(&self) -> Vec<Variable> {
        let b = &self.params.bounds;
        let mut vars: Vec<Variable> = (0..5)
            .map(|k| Variable::real(b.lower[k], b.upper[k]))
            .collect();
        if self.params.working_mode == WorkingModeChoice::DesignVariable {
            vars.push(Variable::integer(0, 7));
        }
        vars
    }

    fn objectives(&self) -> Vec<ObjectiveSpec> {
        self.params.objectives.iter().map(|o| o.spec()).collect()
    }

    fn constraint_names(&self) -> Vec<&'static str> {
        let mut names = vec![
            "g1 assembly",
            "g2 joint limits",
            "g3 conditioning",
            "g4 k_xy",
            "g5 k_z",
            "g6 k_phi_z",
        ];
        if self.interference.is_some() {
            names.push("g7 interference");
        }
        names
    }

    fn resource_limits(&self) -> pkm_kinematics::ResourceLimits {
        self.params.limits
    }

    fn assess(&self, x: &[f64]) -> Assessment {
        let e = self.evaluate(x);
        let assessed = e.moving_mass.is_some() && !e.constraints.is_empty();
        Assessment {
            objectives: if assessed {
                self.params
                    .objectives
                    .iter()
                    .map(|&o| self.objective_value(&e, o))
                    .collect()
            } else {
                Vec::new()
            },
            constraints: if assessed {
                e.constraints.clone()
            } else {
                Vec::new()
            },
            infeasibility: e.infeasibility.map(|i| i.to_string()),
        }
    }
}
