//! Contract checks of a [`BodyKinematics`] / [`InverseDynamics`] implementation against finite
//! differences along a motion: what the crate's tests run on every model, public so that a
//! researcher who writes a model (or a description) can run them on theirs.
//!
//! * [`body_kinematics`]: each body's twist against central differences of its pose, each
//!   acceleration against central differences of its twist, each velocity Jacobian against
//!   the twist it maps (`J qdot` against `(omega; v_O)`);
//! * [`energy_balance`]: the actuator power `tau . qdot` against `dE/dt - P_ext`, with
//!   `E = T + V` at the states `t +- h` differenced, so that it does not depend on the
//!   accelerations that produced `tau`.
//!
//! Prefer these to the power balance of one [`DynamicsSample`](crate::DynamicsSample) alone
//! (`tau . qdot == energy_rate - external_power`): both sides of that balance come from the
//! same body accelerations, so a wrong acceleration term (a centripetal term dropped from one
//! body) leaves it exact to rounding while the true energy rate is off (tests/validation.rs).
//! A mass property wrong everywhere in a model is a consistent model of other bodies: no
//! contract check sees it; compare with a second model (as the chain descriptions are
//! compared with the hand-written models).
//!
//! A motion is a function of time giving a [`MotionState`] (e.g. from
//! [`MotionState::from_operational`] along a trajectory); it must be smooth (twice
//! differentiable) around the times checked. Central differences with step `h` err by
//! `O(h^2)` plus rounding `O(eps / h)`; `h = 1e-5` (in the motion's time unit, s) and a
//! tolerance of `1e-6` suit the thesis trajectories.

use nalgebra::Vector3;

use crate::error::Result;
use crate::inverse::InverseDynamics;
use crate::kinematics::{BodyKinematics, BodyMotion};
use crate::load::ExternalWrench;
use crate::state::MotionState;

/// A motion of a mechanism: the state at time `t` (s).
pub type StateAt<'a, const N: usize> = &'a dyn Fn(f64) -> Result<MotionState<N>>;

/// The worst relative error of one check over the bodies and times checked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Worst {
    /// Largest relative error (dimensionless).
    pub error: f64,
    /// The body where it occurs (`None` for a check over the whole mechanism, or when
    /// nothing was checked).
    pub body: Option<usize>,
    /// The time where it occurs (s).
    pub time: f64,
}

impl Worst {
    fn record(&mut self, error: f64, body: Option<usize>, time: f64) {
        // a NaN error is the worst, and stays
        if !self.error.is_nan() && (error.is_nan() || error > self.error) {
            *self = Self { error, body, time };
        }
    }

    fn merge(&mut self, other: &Self) {
        self.record(other.error, other.body, other.time);
    }

    /// Whether the error is at most `tolerance` (a NaN error fails).
    #[must_use]
    pub fn passes(&self, tolerance: f64) -> bool {
        self.error <= tolerance
    }
}

/// The result of [`body_kinematics`]: the worst relative error of each check.
///
/// Each error is that of the angular or of the linear part, whichever is larger, relative to
/// the largest magnitude of that part over the bodies at that time (floor `1e-9` of the
/// unit), so that a body at rest is judged against the motion of the others.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyKinematicsReport {
    /// Twist `(omega; v_O)` against central differences of the pose.
    pub twist: Worst,
    /// Accelerations against central differences of the twist.
    pub acceleration: Worst,
    /// `J qdot` against the twist.
    pub jacobian: Worst,
}

impl BodyKinematicsReport {
    /// Whether every check is within `tolerance`.
    #[must_use]
    pub fn passes(&self, tolerance: f64) -> bool {
        self.twist.passes(tolerance)
            && self.acceleration.passes(tolerance)
            && self.jacobian.passes(tolerance)
    }

    fn merge(&mut self, other: &Self) {
        self.twist.merge(&other.twist);
        self.acceleration.merge(&other.acceleration);
        self.jacobian.merge(&other.jacobian);
    }
}

/// The largest of the relative errors of the angular and linear parts, `(d_w, d_v)` against
/// the scales `(s_w, s_v)`.
fn relative((d_w, d_v): (f64, f64), (s_w, s_v): (f64, f64)) -> f64 {
    const FLOOR: f64 = 1e-9;
    (d_w / s_w.max(FLOOR)).max(d_v / s_v.max(FLOOR))
}

/// Checks one instant `t` (see [`body_kinematics`]).
fn body_kinematics_at<const N: usize, B: BodyKinematics<N> + ?Sized>(
    model: &B,
    motion: StateAt<'_, N>,
    t: f64,
    h: f64,
) -> Result<BodyKinematicsReport> {
    let state = motion(t)?;
    let now = model.body_motions(&state)?;
    let plus = model.body_motions(&motion(t + h)?)?;
    let minus = model.body_motions(&motion(t - h)?)?;
    let scale = |f: &dyn Fn(&BodyMotion<N>) -> (f64, f64)| {
        now.iter().fold((0.0f64, 0.0f64), |(a, b), m| {
            let (x, y) = f(m);
            (a.max(x), b.max(y))
        })
    };
    let twist_scale = scale(&|m| (m.angular_velocity.norm(), m.linear_velocity.norm()));
    let accel_scale = scale(&|m| (m.angular_acceleration.norm(), m.linear_acceleration.norm()));
    let mut report = BodyKinematicsReport::default();
    for (index, ((m, p), n)) in now.iter().zip(&plus).zip(&minus).enumerate() {
        let body = Some(index);
        // R(t + h) R(t - h)^T = exp([omega] 2h) to O(h^3); its skew part is
        // sin(2h |omega|) [omega / |omega|]x (an angle from the trace would lose half the digits)
        let turn = (p.rotation * n.rotation.inverse()).into_inner();
        let skew = (turn - turn.transpose()) * 0.5;
        let omega_fd = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]) / (2.0 * h);
        let v_fd = (p.origin - n.origin) / (2.0 * h);
        let twist_error = (
            (omega_fd - m.angular_velocity).norm(),
            (v_fd - m.linear_velocity).norm(),
        );
        report
            .twist
            .record(relative(twist_error, twist_scale), body, t);
        let alpha_fd = (p.angular_velocity - n.angular_velocity) / (2.0 * h);
        let a_fd = (p.linear_velocity - n.linear_velocity) / (2.0 * h);
        let accel_error = (
            (alpha_fd - m.angular_acceleration).norm(),
            (a_fd - m.linear_acceleration).norm(),
        );
        report
            .acceleration
            .record(relative(accel_error, accel_scale), body, t);
        let mapped = m.jacobian * state.qdot();
        let w: Vector3<f64> = mapped.fixed_rows::<3>(0).into_owned();
        let v: Vector3<f64> = mapped.fixed_rows::<3>(3).into_owned();
        let jacobian_error = (
            (w - m.angular_velocity).norm(),
            (v - m.linear_velocity).norm(),
        );
        report
            .jacobian
            .record(relative(jacobian_error, twist_scale), body, t);
    }
    Ok(report)
}

/// The body-kinematics contract of `model` along `motion` at the times `times` (s), by
/// central differences of step `h` (s): the worst relative error of each check and where it
/// occurs (see [`BodyKinematicsReport`]).
///
/// # Errors
/// Those of `motion` and of [`BodyKinematics::for_each_body_motion`] at `t` and `t +- h`.
pub fn body_kinematics<const N: usize, B: BodyKinematics<N> + ?Sized>(
    model: &B,
    motion: StateAt<'_, N>,
    times: &[f64],
    h: f64,
) -> Result<BodyKinematicsReport> {
    let mut report = BodyKinematicsReport::default();
    for &t in times {
        report.merge(&body_kinematics_at(model, motion, t, h)?);
    }
    Ok(report)
}

/// The result of [`energy_balance`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyReport {
    /// Worst `|tau . qdot - (dE/dt - P_ext)|` relative to the largest of `sum |tau_i qdot_i|`,
    /// `|dE/dt|` and `|P_ext|` at that time (floor `1e-9` W).
    pub balance: Worst,
}

impl EnergyReport {
    /// Whether the balance is within `tolerance`.
    #[must_use]
    pub fn passes(&self, tolerance: f64) -> bool {
        self.balance.passes(tolerance)
    }
}

/// The energy contract of `model` along `motion` at the times `times` (s) under the constant
/// external wrenches `wrenches`: `tau . qdot = dE/dt - P_ext` with `dE/dt` the central
/// difference (step `h`, s) of `E = T + V` at `t +- h`, independent of the accelerations
/// that produced `tau`.
///
/// # Errors
/// Those of `motion` and of [`InverseDynamics::evaluate`] at `t` and `t +- h`.
pub fn energy_balance<const N: usize, D: InverseDynamics<N> + ?Sized>(
    model: &D,
    motion: StateAt<'_, N>,
    times: &[f64],
    h: f64,
    wrenches: &[ExternalWrench],
) -> Result<EnergyReport> {
    let energy = |t: f64| -> Result<f64> {
        let s = model.evaluate(&motion(t)?, &[])?;
        Ok(s.kinetic_energy + s.potential_energy)
    };
    let mut report = EnergyReport::default();
    for &t in times {
        let state = motion(t)?;
        let sample = model.evaluate(&state, wrenches)?;
        let rate = (energy(t + h)? - energy(t - h)?) / (2.0 * h);
        let power = sample.actuator_power(&state);
        let terms: f64 = sample
            .actuator_forces
            .iter()
            .zip(state.qdot().iter())
            .map(|(f, v)| (f * v).abs())
            .sum();
        let scale = terms
            .max(rate.abs())
            .max(sample.external_power.abs())
            .max(1e-9);
        let error = (power - (rate - sample.external_power)).abs() / scale;
        report.balance.record(error, None, t);
    }
    Ok(report)
}
