//! Joint-space profiles of any [`Mechanism`] along a sampled trajectory.

use crate::error::{KinematicsError, Result};
use crate::linalg::Vector;
use crate::mechanism::{Mechanism, WorkingMode};

use super::sampling::OperationalState;

/// Actuated joint positions (m or rad), rates and accelerations at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct JointSample<const N: usize> {
    /// Time (s).
    pub time: f64,
    /// Joint positions `q`.
    pub q: Vector<N>,
    /// Joint rates `qdot`.
    pub qdot: Vector<N>,
    /// Joint accelerations `qddot`.
    pub qddot: Vector<N>,
}

/// Joint positions, rates and accelerations along a trajectory, one [`JointSample`] per
/// operational sample.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct JointProfile<const N: usize> {
    /// The samples, in time order.
    pub samples: Vec<JointSample<N>>,
}

impl<const N: usize> JointProfile<N> {
    fn fold_abs(&self, pick: impl Fn(&JointSample<N>) -> Vector<N>) -> Vector<N> {
        self.samples.iter().fold(Vector::<N>::zeros(), |acc, s| {
            acc.zip_map(&pick(s), |a, b| a.max(b.abs()))
        })
    }

    /// Largest `|qdot_i|` of each joint over the samples (the "max absolute velocity" of
    /// Tables 3.8 and 3.10).
    #[must_use]
    pub fn peak_rates(&self) -> Vector<N> {
        self.fold_abs(|s| s.qdot)
    }

    /// Largest `|qddot_i|` of each joint over the samples.
    #[must_use]
    pub fn peak_accelerations(&self) -> Vector<N> {
        self.fold_abs(|s| s.qddot)
    }

    /// Smallest and largest position of each joint over the samples (the stroke used).
    #[must_use]
    pub fn position_range(&self) -> (Vector<N>, Vector<N>) {
        let init = (
            Vector::<N>::repeat(f64::INFINITY),
            Vector::<N>::repeat(f64::NEG_INFINITY),
        );
        self.samples.iter().fold(init, |(lo, hi), s| {
            (lo.zip_map(&s.q, f64::min), hi.zip_map(&s.q, f64::max))
        })
    }
}

/// Joint positions (inverse kinematics in working mode `mode`), rates `qdot = J xdot`
/// (eq. 2.29) and accelerations ([`Mechanism::joint_accelerations`]) of `mechanism` at every
/// operational state of `states`, checking the joint limits.
///
/// For a translational mechanism fed with the samples of a
/// [`Trajectory`](super::Trajectory), this is the computation behind Table 3.10 (for the
/// Orthoglide) and Figs. 3.29-3.31.
///
/// # Errors
/// [`KinematicsError::AtSample`] naming the first failing sample and its time, with the
/// cause inside: [`KinematicsError::JointLimit`] when the trajectory leaves the joint bounds
/// (it names the joint and the limit), [`KinematicsError::Unreachable`],
/// [`KinematicsError::Singular`], [`KinematicsError::NonFinite`].
pub fn joint_profile<M, const N: usize>(
    mechanism: &M,
    states: &[OperationalState<N>],
    mode: WorkingMode,
) -> Result<JointProfile<N>>
where
    M: Mechanism<N> + ?Sized,
{
    let samples = states
        .iter()
        .enumerate()
        .map(|(sample, state)| {
            joint_sample(mechanism, state, mode).map_err(|e| KinematicsError::AtSample {
                sample,
                time: state.time,
                source: Box::new(e),
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(JointProfile { samples })
}

/// One [`JointSample`] (limits checked) for one operational state.
pub(crate) fn joint_sample<M, const N: usize>(
    mechanism: &M,
    state: &OperationalState<N>,
    mode: WorkingMode,
) -> Result<JointSample<N>>
where
    M: Mechanism<N> + ?Sized,
{
    let q = mechanism.inverse_kinematics_within_limits(&state.x, mode)?;
    let qdot = mechanism.joint_rates(&state.x, &q, &state.xdot)?;
    Ok(JointSample {
        time: state.time,
        q,
        qdot,
        qddot: mechanism.joint_accelerations_at_rates(
            &state.x,
            &q,
            &state.xdot,
            &qdot,
            &state.xddot,
        )?,
    })
}
