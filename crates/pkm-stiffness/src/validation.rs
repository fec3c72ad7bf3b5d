//! Contract checks a user can run on their own stiffness model: the virtual joint method
//! against matrix structural analysis of the same structure (issue 15, item 5).
//!
//! The two methods share the beams' compliance (2.35) and nothing else: the VJM solves the
//! kinetostatics of each serial leg (2.33, 2.36) and sums the legs (2.37); the MSA assembles
//! the element stiffnesses of the whole frame and condenses it on the platform. A wrong spring,
//! a beam placed, oriented or sized differently in one path, a joint about the wrong axis
//! changes one and not the other. Run [`chain_vjm_against_msa`] on a [`ChainStiffness`] at
//! configurations of your own (or [`sample_configurations`]), and expect a pass at `1e-9`:
//! the two agree to round-off (about `1e-12` on the shipped descriptions).
//!
//! # Example
//! ```
//! # #[cfg(feature = "serde")] {
//! use pkm_kinematics::chain::{ChainMechanism, ChainModel};
//! use pkm_stiffness::ChainStiffness;
//! use pkm_stiffness::validation::{chain_vjm_against_msa, sample_configurations};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/mechanisms/prr3_stiffness.toml");
//! let model = ChainModel::from_toml_file(std::path::Path::new(path)).unwrap();
//! let stiffness = ChainStiffness::new(ChainMechanism::<3>::new(model).unwrap())?;
//! let configurations = sample_configurations(stiffness.robot(), 8, 0.1, 7);
//! let report = chain_vjm_against_msa(&stiffness, &configurations, 1e-9)?;
//! assert!(report.passed(), "{report:?}");
//! # }
//! # Ok::<(), pkm_stiffness::StiffnessError>(())
//! ```

use nalgebra::Matrix6;
use pkm_kinematics::chain::ChainMechanism;
use pkm_kinematics::{CoordinateKind, Mechanism, Vector, WorkingMode};

use crate::StiffnessModel;
use crate::chain::ChainStiffness;
use crate::error::{Result, ensure_positive};
use crate::msa::{FrameStructure, NodeId};
use crate::six_vector::ANGULAR;

/// The outcome of [`vjm_against_msa`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VjmMsaReport {
    /// Number of configurations compared.
    pub configurations: usize,
    /// Largest relative difference `|D (K_vjm - K_msa) D| / |D K_msa D|` (Frobenius norms,
    /// `D` scaling the angular rows and columns by the length scale so that every entry is in
    /// N/m).
    pub worst_relative_difference: f64,
    /// Index of the configuration where it occurs.
    pub worst_configuration: usize,
    /// The tolerance of the check.
    pub tolerance: f64,
}

impl VjmMsaReport {
    /// Whether every configuration agreed within the tolerance (and there was one).
    #[must_use]
    pub fn passed(&self) -> bool {
        self.configurations > 0 && self.worst_relative_difference <= self.tolerance
    }
}

/// Compares the VJM stiffness of `vjm` with the condensed MSA stiffness of the structures that
/// `msa` builds, at each configuration `(x, q)`, the angular rows and columns scaled by
/// `length_scale` (m, e.g. the characteristic length).
///
/// # Errors
/// [`crate::StiffnessError::Parameter`] for a non-positive length scale or tolerance; the
/// first error of either model at a configuration (a user's configurations should be
/// assembled and regular).
pub fn vjm_against_msa<const N: usize, M, F>(
    vjm: &M,
    msa: F,
    configurations: &[(Vector<N>, Vector<N>)],
    length_scale: f64,
    tolerance: f64,
) -> Result<VjmMsaReport>
where
    M: StiffnessModel<N>,
    F: Fn(&Vector<N>, &Vector<N>) -> Result<(FrameStructure, NodeId)>,
{
    let l = ensure_positive("length scale", length_scale)?;
    let tolerance = ensure_positive("tolerance", tolerance)?;
    let scale = Matrix6::from_diagonal(&nalgebra::Vector6::from_fn(|i, _| {
        if (ANGULAR..ANGULAR + 3).contains(&i) {
            1.0 / l
        } else {
            1.0
        }
    }));
    let mut report = VjmMsaReport {
        configurations: configurations.len(),
        worst_relative_difference: 0.0,
        worst_configuration: 0,
        tolerance,
    };
    for (index, (x, q)) in configurations.iter().enumerate() {
        let k_vjm = scale * vjm.cartesian_stiffness(x, q)? * scale;
        let (frame, platform) = msa(x, q)?;
        let k_msa = scale * frame.condensed_stiffness(platform)? * scale;
        let difference = (k_vjm - k_msa).norm() / k_msa.norm();
        // a NaN difference is a failure, never a pass
        if difference.is_nan() || difference > report.worst_relative_difference {
            report.worst_relative_difference = if difference.is_nan() {
                f64::INFINITY
            } else {
                difference
            };
            report.worst_configuration = index;
        }
    }
    Ok(report)
}

/// [`vjm_against_msa`] for a described mechanism: its VJM against its own MSA
/// ([`ChainStiffness::msa_structure`]), angular parts scaled by its characteristic length.
///
/// # Errors
/// As [`vjm_against_msa`].
pub fn chain_vjm_against_msa<const N: usize>(
    model: &ChainStiffness<N>,
    configurations: &[(Vector<N>, Vector<N>)],
    tolerance: f64,
) -> Result<VjmMsaReport> {
    vjm_against_msa(
        model,
        |x, q| model.msa_structure(x, q),
        configurations,
        model.robot().model().characteristic_length(),
        tolerance,
    )
}

/// Up to `count` assembled configurations `(x, q)` of `robot`: poses drawn uniformly around its
/// home pose (linear coordinates within `spread` times the characteristic length, angular ones
/// within `spread` rad), each in the first working mode that reaches it; the draws are a
/// fixed sequence of `seed` (a SplitMix64 stream), and at most `8 count` poses are tried.
#[must_use]
pub fn sample_configurations<const N: usize>(
    robot: &ChainMechanism<N>,
    count: usize,
    spread: f64,
    seed: u64,
) -> Vec<(Vector<N>, Vector<N>)> {
    let model = robot.model();
    let home = model.home();
    let l = model.characteristic_length();
    let kinds = robot.operational_kinds();
    let mut state = seed;
    let mut uniform = move || {
        // SplitMix64 (Steele, Lea and Flood 2014), mapped to [-1, 1)
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        #[allow(clippy::cast_precision_loss, reason = "53 bits of a 64-bit draw")]
        let unit = (z >> 11) as f64 / (1u64 << 53) as f64;
        2.0 * unit - 1.0
    };
    let mut configurations = Vec::with_capacity(count);
    for _ in 0..count.saturating_mul(8) {
        if configurations.len() == count {
            break;
        }
        let x = Vector::<N>::from_fn(|j, _| {
            let centre = home.get(j).copied().unwrap_or(0.0);
            let range = match kinds[j] {
                CoordinateKind::Linear => spread * l,
                CoordinateKind::Angular => spread,
            };
            centre + range * uniform()
        });
        let reached = (0..robot.working_mode_count())
            .find_map(|mode| robot.inverse_kinematics(&x, WorkingMode(mode)).ok());
        if let Some(q) = reached {
            configurations.push((x, q));
        }
    }
    configurations
}
