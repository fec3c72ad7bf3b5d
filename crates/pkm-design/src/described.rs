//! Dimensional synthesis of a described family (issue 15, item 4): the design variables are
//! named parameters of a mechanism description, the objectives the mass of its beams and its
//! worst translational stiffness over a few poses, both from the same description
//! ([`ChainStiffness`]). Shown on the 3-RRR of `examples/mechanisms/rrr3_stiffness.toml`,
//! which has no hand-written model.
//!
//! # Example
//! ```
//! # #[cfg(feature = "serde")] {
//! use pkm_design::described::{DescribedFamily, DesignParameter};
//! use pkm_design::Synthesis;
//! use pkm_kinematics::chain::ChainModel;
//! use pkm_kinematics::{WorkingMode, na::Vector3};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/mechanisms/rrr3_stiffness.toml");
//! let model = ChainModel::from_toml_file(std::path::Path::new(path)).unwrap();
//! let family = DescribedFamily::<3>::new(
//!     model,
//!     vec![DesignParameter::new("l2", 0.25, 0.35), DesignParameter::new("r_1", 0.006, 0.014)],
//!     vec![Vector3::zeros(), Vector3::new(0.03, -0.02, 0.1)],
//!     WorkingMode(0),
//! )?;
//! let result = Synthesis::new(family).run_nsga2(8, 3, 1)?;
//! assert!(!result.front.is_empty());
//! # }
//! # Ok::<(), pkm_design::DesignError>(())
//! ```

use pkm_kinematics::chain::{ChainMechanism, ChainModel, Link};
use pkm_kinematics::{Mechanism, Vector, WorkingMode};
use pkm_moo::{Sense, Variable};
use pkm_stiffness::{ChainStiffness, StiffnessModel, stiffness_range};

use crate::error::{DesignError, Result};
use crate::synthesis::{Assessment, DesignFamily, ObjectiveSpec};

/// A design variable: a named parameter of the description and its bounds (m or rad, as the
/// parameter).
#[derive(Clone, Debug, PartialEq)]
pub struct DesignParameter {
    /// Name of the parameter in the description.
    pub name: String,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

impl DesignParameter {
    /// The parameter `name` in `[lower, upper]`.
    #[must_use]
    pub fn new(name: &str, lower: f64, upper: f64) -> Self {
        Self {
            name: name.to_string(),
            lower,
            upper,
        }
    }
}

/// The mass (kg) of every body of a description: the links of all legs, the two bars of each
/// parallelogram, the legs' platform links and the platform body, each its lumped mass and
/// its beams' ([`Link::total_mass`], a beam's `density x area x length`, the masses of
/// [`ChainDynamics`](pkm_dynamics::ChainDynamics) too).
///
/// # Errors
/// None today: a [`ChainModel`] checks its sections and materials when it is built, so
/// every body has a mass. The `Result` stays so that a future check (a body this function
/// cannot weigh) is not a breaking change.
pub fn described_mass(model: &ChainModel) -> Result<f64> {
    let mut mass = model.platform_body().map_or(0.0, Link::total_mass);
    for leg in model.legs() {
        for joint in 0..leg.joint_count() {
            if let Some(link) = leg.link(joint) {
                mass += link.total_mass();
            }
            if let Some(bars) = leg.parallelogram_bars(joint) {
                mass += 2.0 * bars.bar.total_mass();
            }
        }
        if let Some(link) = leg.platform_link() {
            mass += link.total_mass();
        }
    }
    Ok(mass)
}

/// A family of designs of one described mechanism: the parameters `parameters` vary, the
/// objectives are the mass of its bodies ([`described_mass`], kg, minimized) and its worst
/// translational stiffness over `poses` ([`stiffness_range`]'s `translational_min` of the
/// chain VJM, N/m, maximized), and the constraint is that every pose is reached in `mode`
/// (`g = unreached poses / poses`).
#[derive(Clone, Debug)]
pub struct DescribedFamily<const N: usize> {
    model: ChainModel,
    parameters: Vec<DesignParameter>,
    poses: Vec<Vector<N>>,
    mode: WorkingMode,
}

impl<const N: usize> DescribedFamily<N> {
    /// The family of `model` over `parameters`, assessed at `poses` in working mode `mode`.
    ///
    /// # Errors
    /// [`DesignError::Parameter`] for no parameter, no pose or inverted bounds;
    /// [`DesignError::Kinematics`] for a parameter the description does not have or bounds
    /// it rejects (both bounds are tried), a description of another number of operational
    /// coordinates than `N`, or a working mode it does not have;
    /// [`DesignError::Stiffness`] for a description without the bodies the objectives read
    /// (a body with extent and no section: [`ChainStiffness::new`]'s errors), so that such a
    /// family is refused here rather than every design of it failing.
    pub fn new(
        model: ChainModel,
        parameters: Vec<DesignParameter>,
        poses: Vec<Vector<N>>,
        mode: WorkingMode,
    ) -> Result<Self> {
        for (name, count) in [
            ("design parameters", parameters.len()),
            ("poses", poses.len()),
        ] {
            if count == 0 {
                return Err(DesignError::Parameter(pkm_kinematics::ParameterError {
                    name,
                    value: 0.0,
                    reason: "at least one is needed",
                }));
            }
        }
        for p in &parameters {
            if p.lower
                .partial_cmp(&p.upper)
                .is_none_or(std::cmp::Ordering::is_gt)
            {
                return Err(DesignError::Parameter(pkm_kinematics::ParameterError {
                    name: "design parameter bounds",
                    value: p.lower,
                    reason: "lower bound above the upper one (or not a number)",
                }));
            }
            model.with_parameter(&p.name, p.lower)?;
            model.with_parameter(&p.name, p.upper)?;
        }
        described_mass(&model)?;
        ChainStiffness::new(ChainMechanism::<N>::new(model.clone())?)?
            .robot()
            .check_mode(mode)?;
        Ok(Self {
            model,
            parameters,
            poses,
            mode,
        })
    }

    /// The description with the design `x` (one value per parameter, in order).
    ///
    /// # Errors
    /// [`DesignError::DimensionMismatch`] for a design of the wrong length;
    /// [`DesignError::Kinematics`] if the description rejects a value.
    pub fn model_of(&self, x: &[f64]) -> Result<ChainModel> {
        if x.len() != self.parameters.len() {
            return Err(DesignError::DimensionMismatch {
                expected: self.parameters.len(),
                found: x.len(),
            });
        }
        self.parameters
            .iter()
            .zip(x)
            .try_fold(self.model.clone(), |model, (p, &value)| {
                Ok(model.with_parameter(&p.name, value)?)
            })
    }

    /// The objectives `[mass (kg), worst translational stiffness (N/m)]` and the number of
    /// unreached poses of the design `x` (the stiffness over the reached ones; 0 if none).
    ///
    /// # Errors
    /// As [`DescribedFamily::model_of`], [`ChainStiffness::new`] and the stiffness of a
    /// reached pose.
    pub fn evaluate(&self, x: &[f64]) -> Result<([f64; 2], usize)> {
        let model = self.model_of(x)?;
        let mass = described_mass(&model)?;
        let stiffness = ChainStiffness::new(ChainMechanism::<N>::new(model)?)?;
        let mut worst = f64::INFINITY;
        let mut unreached = 0;
        for pose in &self.poses {
            match stiffness.robot().inverse_kinematics(pose, self.mode) {
                Ok(q) => {
                    let k = stiffness.cartesian_stiffness(pose, &q)?;
                    worst = worst.min(stiffness_range(&k)?.translational_min);
                }
                Err(_) => unreached += 1,
            }
        }
        Ok((
            [mass, if worst.is_finite() { worst } else { 0.0 }],
            unreached,
        ))
    }
}

impl<const N: usize> DesignFamily for DescribedFamily<N> {
    fn variables(&self) -> Vec<Variable> {
        self.parameters
            .iter()
            .map(|p| Variable::real(p.lower, p.upper))
            .collect()
    }

    fn objectives(&self) -> Vec<ObjectiveSpec> {
        vec![
            ObjectiveSpec {
                name: "mass",
                unit: "kg",
                sense: Sense::Minimize,
            },
            ObjectiveSpec {
                name: "k_t_min",
                unit: "N/m",
                sense: Sense::Maximize,
            },
        ]
    }

    fn constraint_names(&self) -> Vec<&'static str> {
        vec!["poses_reached"]
    }

    fn assess(&self, x: &[f64]) -> Assessment {
        match self.evaluate(x) {
            Ok((objectives, unreached)) => {
                #[allow(clippy::cast_precision_loss, reason = "counts of poses")]
                let g = unreached as f64 / self.poses.len() as f64;
                Assessment {
                    objectives: objectives.to_vec(),
                    constraints: vec![g],
                    infeasibility: None,
                }
            }
            Err(e) => Assessment {
                objectives: Vec::new(),
                constraints: Vec::new(),
                infeasibility: Some(e.to_string()),
            },
        }
    }
}
