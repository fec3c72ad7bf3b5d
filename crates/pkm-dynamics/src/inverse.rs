//! The [`InverseDynamics`] trait and its generic implementation by the principle of virtual work.

use nalgebra::Vector3;
use pkm_kinematics::{Matrix, Mechanism, Vector};

use crate::error::{DynamicsError, Result, ensure_finite_result};
use crate::kinematics::{BodyKinematics, BodyMotion};
use crate::load::{ExternalWrench, Gravity};
use crate::state::MotionState;

/// Everything the inverse dynamics gives at one motion state, computed in one pass over the
/// bodies (see [`InverseDynamics::evaluate`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DynamicsSample<const N: usize> {
    /// Actuator forces/torques `tau` (N or N m, one per actuated joint), positive when they do
    /// positive work on the mechanism for a positive joint rate.
    pub actuator_forces: Vector<N>,
    /// Kinetic energy `T` (J).
    pub kinetic_energy: f64,
    /// Potential energy of gravity `V = -sum m_j g . c_j` (J), zero at the base origin.
    pub potential_energy: f64,
    /// Time derivative of the total energy `d(T + V)/dt` (W), analytic.
    pub energy_rate: f64,
    /// Power of the external wrenches `P_ext` (W).
    pub external_power: f64,
    /// Shaking force `f_sh = sum m_j cddot_j` (N, base frame), eq. (4.24).
    pub shaking_force: Vector3<f64>,
    /// Total linear momentum `sum m_j cdot_j` (kg m/s, base frame); its time derivative is the
    /// shaking force.
    pub linear_momentum: Vector3<f64>,
}

impl<const N: usize> DynamicsSample<N> {
    /// All terms zero: the start of a sum over bodies.
    pub(crate) fn zero() -> Self {
        Self {
            actuator_forces: Vector::<N>::zeros(),
            kinetic_energy: 0.0,
            potential_energy: 0.0,
            energy_rate: 0.0,
            external_power: 0.0,
            shaking_force: Vector3::zeros(),
            linear_momentum: Vector3::zeros(),
        }
    }

    /// The sample if every term is finite: a finite state whose velocities or masses are so
    /// large that a term overflows gives an error naming the term.
    ///
    /// # Errors
    /// [`DynamicsError::Overflow`](crate::DynamicsError::Overflow) naming the first
    /// non-finite term.
    pub(crate) fn checked(self) -> Result<Self> {
        ensure_finite_result("actuator forces", self.actuator_forces.as_slice())?;
        ensure_finite_result(
            "energies and powers",
            &[
                self.kinetic_energy,
                self.potential_energy,
                self.energy_rate,
                self.external_power,
            ],
        )?;
        ensure_finite_result("shaking force", self.shaking_force.as_slice())?;
        ensure_finite_result("linear momentum", self.linear_momentum.as_slice())?;
        Ok(self)
    }

    /// Actuator power `tau . qdot` (W) at `state`: by the power balance it equals
    /// `energy_rate - external_power`.
    #[must_use]
    pub fn actuator_power(&self, state: &MotionState<N>) -> f64 {
        self.actuator_forces.dot(state.qdot())
    }
}

/// Inverse dynamics of a mechanism whose bodies are described by [`BodyKinematics`].
///
/// Only [`gravity`](Self::gravity) is required: every other method has a default
/// implementation by the principle of virtual work (Tsai 2000, the verification method of the
/// thesis' sec. 3.3.3.1 in instantaneous form). For each body `j` with mass `m_j`, inertia
/// `I_j` (base axes), centre-of-mass velocity Jacobian `J_cj` and angular Jacobian `J_wj`,
///
/// `tau = sum_j J_cj^T m_j (cddot_j - g) + J_wj^T (I_j alpha_j + omega_j x I_j omega_j)
///        - sum_k J_pk^T f_k - J_wk^T n_k`,
///
/// the last sum running over the external wrenches `(f_k, n_k)` applied at the points `p_k`.
/// A mechanism may add a specialized model (the wrist's Newton-Euler model, eq. 3.9-3.14); it
/// must agree with this one.
pub trait InverseDynamics<const N: usize>: BodyKinematics<N> {
    /// The gravity field acting on the mechanism (base frame).
    fn gravity(&self) -> Gravity;

    /// Actuator forces, energies, energy rate, external power, shaking force and linear
    /// momentum at `state` under gravity and the external wrenches `wrenches`, in one pass.
    ///
    /// # Errors
    /// [`DynamicsError::NoSuchBody`] for a wrench on a body that does not exist, and the
    /// errors of [`BodyKinematics::for_each_body_motion`].
    fn evaluate(
        &self,
        state: &MotionState<N>,
        wrenches: &[ExternalWrench],
    ) -> Result<DynamicsSample<N>> {
        virtual_work(self, state, wrenches)
    }

    /// Actuator forces/torques (N or N m) at `state` (eq. 3.14q-r and 3.18q-r for the wrist).
    ///
    /// # Errors
    /// Those of [`evaluate`](Self::evaluate).
    fn actuator_forces(
        &self,
        state: &MotionState<N>,
        wrenches: &[ExternalWrench],
    ) -> Result<Vector<N>> {
        Ok(self.evaluate(state, wrenches)?.actuator_forces)
    }

    /// Kinetic energy (J), eq. (A.43-A.48) in general form.
    ///
    /// # Errors
    /// Those of [`evaluate`](Self::evaluate).
    fn kinetic_energy(&self, state: &MotionState<N>) -> Result<f64> {
        Ok(self.evaluate(state, &[])?.kinetic_energy)
    }

    /// Potential energy of gravity (J), zero at the base origin, eq. (A.49-A.52) in general
    /// form.
    ///
    /// # Errors
    /// Those of [`evaluate`](Self::evaluate).
    fn potential_energy(&self, state: &MotionState<N>) -> Result<f64> {
        Ok(self.evaluate(state, &[])?.potential_energy)
    }

    /// Shaking force `f_sh = sum m_j cddot_j` on the base (N), eq. (4.24).
    ///
    /// # Errors
    /// Those of [`evaluate`](Self::evaluate).
    fn shaking_force(&self, state: &MotionState<N>) -> Result<Vector3<f64>> {
        Ok(self.evaluate(state, &[])?.shaking_force)
    }

    /// Joint-space mass matrix `M_q = sum_j m_j J_cj^T J_cj + J_wj^T I_j J_wj` (kg, kg m or
    /// kg m^2 per entry), symmetric positive semi-definite: `T = qdot^T M_q qdot / 2`. Only
    /// the configuration of `state` matters.
    ///
    /// # Errors
    /// Those of [`BodyKinematics::for_each_body_motion`].
    fn joint_mass_matrix(&self, state: &MotionState<N>) -> Result<Matrix<N>> {
        let bodies = self.bodies();
        let mut mass = Matrix::<N>::zeros();
        self.for_each_body_motion(&state.at_rest(), &mut |index, motion| {
            let body = &bodies[index];
            let jc = motion.point_jacobian(&body.centre_of_mass());
            let jw = motion.angular_jacobian();
            mass += jc.transpose() * jc * body.mass()
                + jw.transpose() * motion.world_inertia(body) * jw;
        })?;
        ensure_finite_result("joint mass matrix", mass.as_slice())?;
        Ok(mass)
    }

    /// Operational mass matrix `M_x = J^T M_q J` with `qdot = J xdot` (eq. 2.29), so that
    /// `T = xdot^T M_x xdot / 2`; the mass matrix of the natural frequencies of
    /// `pkm-stiffness`.
    ///
    /// # Errors
    /// Those of [`joint_mass_matrix`](Self::joint_mass_matrix), and a serial singularity.
    fn operational_mass_matrix(&self, state: &MotionState<N>) -> Result<Matrix<N>> {
        let j = self.mechanism().jacobian(state.x(), state.q())?;
        let mq = self.joint_mass_matrix(state)?;
        Ok(j.transpose() * mq * j)
    }
}

/// Checks that every wrench acts on one of the `count` bodies ([`DynamicsError::NoSuchBody`]
/// otherwise).
pub(crate) fn check_wrenches(wrenches: &[ExternalWrench], count: usize) -> Result<()> {
    match wrenches.iter().find(|w| w.body() >= count) {
        Some(w) => Err(DynamicsError::NoSuchBody {
            body: w.body(),
            count,
        }),
        None => Ok(()),
    }
}

/// Adds the virtual work of `wrench`, applied to the body moving with `motion`, to `sample`:
/// `tau -= J_p^T f + J_w^T n` at the point of application `p`, and `P_ext += f . v_p + n . omega`.
pub(crate) fn apply_wrench<const N: usize>(
    sample: &mut DynamicsSample<N>,
    motion: &BodyMotion<N>,
    wrench: &ExternalWrench,
) {
    let p = motion.rotation * wrench.point();
    let w = motion.angular_velocity;
    let jw = motion.jacobian.fixed_rows::<3>(0);
    let jp = motion.jacobian.fixed_rows::<3>(3) - p.cross_matrix() * jw;
    let (f, n) = (wrench.force(), wrench.moment());
    sample.actuator_forces -= jp.tr_mul(&f) + jw.tr_mul(&n);
    sample.external_power += f.dot(&(motion.linear_velocity + w.cross(&p))) + n.dot(&w);
}

/// The principle of virtual work over the bodies of `model` (see [`InverseDynamics`]): the
/// default of [`InverseDynamics::evaluate`], callable on its own to check a mechanism that
/// specializes `evaluate` (as [`OrthoglideDynamics`](crate::OrthoglideDynamics) does).
///
/// # Errors
/// As [`InverseDynamics::evaluate`].
pub fn virtual_work<const N: usize, D: InverseDynamics<N> + ?Sized>(
    model: &D,
    state: &MotionState<N>,
    wrenches: &[ExternalWrench],
) -> Result<DynamicsSample<N>> {
    let bodies = model.bodies();
    check_wrenches(wrenches, bodies.len())?;
    let g = model.gravity().vector();
    let mut sample = DynamicsSample::zero();
    model.for_each_body_motion(state, &mut |index, motion| {
        let body = &bodies[index];
        let m = body.mass();
        let r = motion.rotation * body.centre_of_mass();
        let (w, alpha) = (motion.angular_velocity, motion.angular_acceleration);
        let vc = motion.linear_velocity + w.cross(&r);
        let ac = motion.linear_acceleration + alpha.cross(&r) + w.cross(&w.cross(&r));
        let inertia = motion.world_inertia(body);
        let jw = motion.jacobian.fixed_rows::<3>(0);
        let jv = motion.jacobian.fixed_rows::<3>(3);
        let jc = jv - r.cross_matrix() * jw;
        let i_alpha = inertia * alpha;
        let i_w = inertia * w;
        let force = (ac - g) * m;
        let moment = i_alpha + w.cross(&i_w);
        sample.actuator_forces += jc.tr_mul(&force) + jw.tr_mul(&moment);
        sample.kinetic_energy += 0.5 * (m * vc.norm_squared() + w.dot(&i_w));
        sample.potential_energy -= m * g.dot(&(motion.origin + r));
        sample.energy_rate += m * vc.dot(&(ac - g)) + w.dot(&i_alpha);
        sample.shaking_force += ac * m;
        sample.linear_momentum += vc * m;
        for wrench in wrenches.iter().filter(|w| w.body() == index) {
            apply_wrench(&mut sample, motion, wrench);
        }
    })?;
    sample.checked()
}
