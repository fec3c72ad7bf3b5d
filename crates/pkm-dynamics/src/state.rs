//! The motion state of a mechanism: operational and joint positions, rates and accelerations.

use pkm_kinematics::{Mechanism, Vector, WorkingMode};

use crate::error::{Result, ensure_finite};

/// Positions, rates and accelerations of a mechanism with `N` actuated joints, both in
/// operational coordinates `x` and in joint coordinates `q` (SI units of each coordinate, see
/// [`CoordinateKind`](pkm_kinematics::CoordinateKind)).
///
/// Build it with [`MotionState::from_operational`] (inverse kinematics, `qdot = J xdot`,
/// `qddot` from the time derivative of `A xdot = B qdot`) or, when the joint values come from
/// elsewhere (an analytic model, a measured trajectory), with [`MotionState::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MotionState<const N: usize> {
    x: Vector<N>,
    xdot: Vector<N>,
    xddot: Vector<N>,
    q: Vector<N>,
    qdot: Vector<N>,
    qddot: Vector<N>,
}

impl<const N: usize> MotionState<N> {
    /// A state from all its parts. Consistency with a mechanism (loop closure, velocity model)
    /// is the caller's responsibility.
    ///
    /// # Errors
    /// [`DynamicsError::NonFinite`](crate::DynamicsError::NonFinite) for a non-finite component.
    pub fn new(
        x: Vector<N>,
        xdot: Vector<N>,
        xddot: Vector<N>,
        q: Vector<N>,
        qdot: Vector<N>,
        qddot: Vector<N>,
    ) -> Result<Self> {
        ensure_finite("operational position", x.as_slice())?;
        ensure_finite("operational velocity", xdot.as_slice())?;
        ensure_finite("operational acceleration", xddot.as_slice())?;
        ensure_finite("joint position", q.as_slice())?;
        ensure_finite("joint velocity", qdot.as_slice())?;
        ensure_finite("joint acceleration", qddot.as_slice())?;
        Ok(Self {
            x,
            xdot,
            xddot,
            q,
            qdot,
            qddot,
        })
    }

    /// The state of `mechanism` at the operational position, velocity and acceleration
    /// `(x, xdot, xddot)` in working mode `mode`: `q` by inverse kinematics, `qdot` and `qddot`
    /// by [`Mechanism::joint_rates`] and [`Mechanism::joint_accelerations_at_rates`].
    ///
    /// # Errors
    /// Those of the three kinematic models, wrapped in
    /// [`DynamicsError::Kinematics`](crate::DynamicsError::Kinematics).
    pub fn from_operational<M: Mechanism<N> + ?Sized>(
        mechanism: &M,
        x: Vector<N>,
        xdot: Vector<N>,
        xddot: Vector<N>,
        mode: WorkingMode,
    ) -> Result<Self> {
        let q = mechanism.inverse_kinematics(&x, mode)?;
        let qdot = mechanism.joint_rates(&x, &q, &xdot)?;
        let qddot = mechanism.joint_accelerations_at_rates(&x, &q, &xdot, &qdot, &xddot)?;
        Self::new(x, xdot, xddot, q, qdot, qddot)
    }

    /// The same configuration at rest (zero rates and accelerations).
    #[must_use]
    pub fn at_rest(&self) -> Self {
        Self {
            xdot: Vector::<N>::zeros(),
            xddot: Vector::<N>::zeros(),
            qdot: Vector::<N>::zeros(),
            qddot: Vector::<N>::zeros(),
            ..*self
        }
    }

    /// Operational position `x`.
    #[must_use]
    pub fn x(&self) -> &Vector<N> {
        &self.x
    }

    /// Operational velocity `xdot`.
    #[must_use]
    pub fn xdot(&self) -> &Vector<N> {
        &self.xdot
    }

    /// Operational acceleration `xddot`.
    #[must_use]
    pub fn xddot(&self) -> &Vector<N> {
        &self.xddot
    }

    /// Actuated joint positions `q`.
    #[must_use]
    pub fn q(&self) -> &Vector<N> {
        &self.q
    }

    /// Actuated joint rates `qdot`.
    #[must_use]
    pub fn qdot(&self) -> &Vector<N> {
        &self.qdot
    }

    /// Actuated joint accelerations `qddot`.
    #[must_use]
    pub fn qddot(&self) -> &Vector<N> {
        &self.qddot
    }
}
