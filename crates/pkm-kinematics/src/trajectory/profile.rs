//! Speed profiles along a path: the time law `s(t)` of the arc length.

use crate::error::{KinematicsError, Result, ensure_finite, ensure_finite_result, ensure_positive};
use crate::parameter::{ensure_acceleration, ensure_speed};

/// How fast a path of given length is traversed.
///
/// * [`SpeedProfile::Constant`]: constant speed from start to end, as in the thesis
///   (sec. 3.2, 4.3.2: "the velocity of the end-effector along the path is constant"). The
///   speed jumps from and to zero at the ends; the acceleration is zero along a straight line.
/// * [`SpeedProfile::Trapezoidal`]: rest to rest, bounded speed and acceleration (the
///   acceleration is piecewise constant).
/// * [`SpeedProfile::JerkLimited`]: rest to rest, bounded speed, acceleration and jerk
///   (seven-phase "S-curve"; the acceleration is continuous).
///
/// When the path is too short to reach `max_speed` (or `max_acceleration`), the peak is
/// lowered so that the limits still hold; they are never exceeded.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SpeedProfile {
    /// Constant speed (m/s).
    Constant {
        /// Speed `V_p` (m/s), > 0.
        speed: f64,
    },
    /// Trapezoidal speed: acceleration `max_acceleration`, cruise at `max_speed`, deceleration.
    Trapezoidal {
        /// Speed bound (m/s), > 0.
        max_speed: f64,
        /// Acceleration bound (m/s^2), > 0.
        max_acceleration: f64,
    },
    /// Jerk-limited (S-curve) speed.
    JerkLimited {
        /// Speed bound (m/s), > 0.
        max_speed: f64,
        /// Acceleration bound (m/s^2), > 0.
        max_acceleration: f64,
        /// Jerk bound (m/s^3), > 0.
        max_jerk: f64,
    },
}

/// Arc length, speed and tangential acceleration at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ArcLengthState {
    /// Arc length `s` (m).
    pub s: f64,
    /// Speed `ds/dt` (m/s).
    pub speed: f64,
    /// Tangential acceleration `d^2s/dt^2` (m/s^2).
    pub acceleration: f64,
}

/// One phase of constant jerk.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
struct Phase {
    start: f64,
    duration: f64,
    s0: f64,
    v0: f64,
    a0: f64,
    jerk: f64,
}

impl Phase {
    fn at(&self, tau: f64) -> ArcLengthState {
        let (v0, a0, j) = (self.v0, self.a0, self.jerk);
        ArcLengthState {
            s: self.s0 + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0)),
            speed: v0 + tau * (a0 + tau * j / 2.0),
            acceleration: a0 + tau * j,
        }
    }
}

/// A planned time law `s(t)`, `t` in `[0, duration]`, for one path length: piecewise cubic
/// (constant jerk per phase), built by [`SpeedProfile::plan`].
///
/// With `serde`, a law serializes (as a result) but does not deserialize: plan it again
/// from its [`SpeedProfile`], which is what a [`Trajectory`](super::Trajectory) stores.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TimeLaw {
    phases: Vec<Phase>,
    length: f64,
    duration: f64,
}

impl TimeLaw {
    /// Builds the law from phases `(duration, acceleration at the phase start, jerk)`,
    /// starting at `s = 0` with speed `v0`; `s` and the speed are continuous, the
    /// acceleration may jump between phases. Phases of zero duration are skipped.
    fn from_phases(length: f64, v0: f64, spec: &[(f64, f64, f64)]) -> Self {
        let mut phases = Vec::with_capacity(spec.len());
        let (mut s0, mut speed, mut start) = (0.0, v0, 0.0);
        for &(duration, a0, jerk) in spec.iter().filter(|(d, _, _)| *d > 0.0) {
            let phase = Phase {
                start,
                duration,
                s0,
                v0: speed,
                a0,
                jerk,
            };
            let end = phase.at(duration);
            (s0, speed, start) = (end.s, end.speed, start + duration);
            phases.push(phase);
        }
        Self {
            phases,
            length,
            duration: start,
        }
    }

    /// Total time (s).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Path length the law was planned for (m).
    #[must_use]
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Largest speed reached (m/s).
    #[must_use]
    pub fn peak_speed(&self) -> f64 {
        self.phases
            .iter()
            .flat_map(|p| [p.at(0.0).speed, p.at(p.duration).speed])
            .fold(0.0, f64::max)
    }

    /// `s`, `ds/dt`, `d^2s/dt^2` at time `t` (s), clamped to `[0, duration]`. The arc length
    /// is clamped to `[0, length]` against rounding.
    #[must_use]
    pub fn at(&self, t: f64) -> ArcLengthState {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.duration)
        };
        let k = self
            .phases
            .partition_point(|p| p.start + p.duration < t)
            .min(self.phases.len().saturating_sub(1));
        self.phases.get(k).map_or(
            ArcLengthState {
                s: 0.0,
                speed: 0.0,
                acceleration: 0.0,
            },
            |p| {
                let mut state = p.at((t - p.start).min(p.duration));
                state.s = state.s.clamp(0.0, self.length);
                state
            },
        )
    }
}

impl SpeedProfile {
    /// Constant speed `V_p` (m/s), checked.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for a non-positive speed.
    pub fn constant(speed: f64) -> Result<Self> {
        let profile = Self::Constant { speed };
        profile.validate()?;
        Ok(profile)
    }

    /// Checks that every bound is finite and positive, speeds within
    /// [`SPEED_DOMAIN`](crate::parameter::SPEED_DOMAIN) and accelerations within
    /// [`ACCELERATION_DOMAIN`](crate::parameter::ACCELERATION_DOMAIN).
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] naming the offending bound.
    pub fn validate(&self) -> Result<()> {
        let acceleration =
            |a| -> Result<f64> { Ok(ensure_acceleration("a_max", ensure_positive("a_max", a)?)?) };
        match *self {
            Self::Constant { speed } => {
                ensure_speed("V_p", speed)?;
            }
            Self::Trapezoidal {
                max_speed,
                max_acceleration,
            } => {
                ensure_speed("v_max", max_speed)?;
                acceleration(max_acceleration)?;
            }
            Self::JerkLimited {
                max_speed,
                max_acceleration,
                max_jerk,
            } => {
                ensure_speed("v_max", max_speed)?;
                acceleration(max_acceleration)?;
                ensure_positive("j_max", max_jerk)?;
            }
        }
        Ok(())
    }

    /// Plans the time law for a path of `length` (m), from rest to rest except for
    /// [`SpeedProfile::Constant`].
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for a non-positive bound,
    /// [`KinematicsError::DegeneratePath`] (segment 0) for a non-positive length,
    /// [`KinematicsError::Overflow`] when the duration overflows (bounds tiny against the
    /// length).
    pub fn plan(&self, length: f64) -> Result<TimeLaw> {
        self.validate()?;
        ensure_finite("path length", &[length])?;
        if length <= 0.0 {
            return Err(KinematicsError::DegeneratePath { segment: 0, length });
        }
        let law = match *self {
            Self::Constant { speed } => {
                TimeLaw::from_phases(length, speed, &[(length / speed, 0.0, 0.0)])
            }
            Self::Trapezoidal {
                max_speed,
                max_acceleration: a,
            } => {
                // Peak speed: v_max, or sqrt(a L) when the path is too short to cruise.
                let v = max_speed.min((a * length).sqrt());
                let ta = v / a;
                let cruise = (length - v * ta) / v;
                TimeLaw::from_phases(
                    length,
                    0.0,
                    &[(ta, a, 0.0), (cruise.max(0.0), 0.0, 0.0), (ta, -a, 0.0)],
                )
            }
            Self::JerkLimited {
                max_speed,
                max_acceleration,
                max_jerk: j,
            } => {
                let (v, a) = jerk_limited_peak(length, max_speed, max_acceleration, j);
                let tj = a / j;
                let tc = (v / a - tj).max(0.0);
                // Distance covered while accelerating from 0 to v (and, by symmetry, back).
                let s_acc = v * (2.0 * tj + tc) / 2.0;
                let cruise = ((length - 2.0 * s_acc) / v).max(0.0);
                TimeLaw::from_phases(
                    length,
                    0.0,
                    &[
                        (tj, 0.0, j),
                        (tc, a, 0.0),
                        (tj, a, -j),
                        (cruise, 0.0, 0.0),
                        (tj, 0.0, -j),
                        (tc, -a, 0.0),
                        (tj, -a, j),
                    ],
                )
            }
        };
        // a speed or acceleration bound tiny against the length (1e-308 m/s) overflows it
        ensure_finite_result("trajectory duration", &[law.duration()])?;
        Ok(law)
    }
}

/// Peak speed and peak acceleration of a rest-to-rest jerk-limited motion over `length`.
fn jerk_limited_peak(length: f64, v_max: f64, a_max: f64, j: f64) -> (f64, f64) {
    // Distance to accelerate from 0 to v and back: 2 s_acc(v), with
    //   s_acc = v (v / a + a / j) / 2      if v >= a^2 / j (constant-acceleration phase),
    //   s_acc = v sqrt(v / j)               otherwise (a_peak = sqrt(v j)).
    let stop = |v: f64| {
        if v * j >= a_max * a_max {
            v * (v / a_max + a_max / j)
        } else {
            2.0 * v * (v / j).sqrt()
        }
    };
    let v = if stop(v_max) <= length {
        v_max
    } else {
        // Largest v with stop(v) = L: try the constant-acceleration branch first.
        let v_a =
            0.5 * a_max * (-a_max / j + (a_max * a_max / (j * j) + 4.0 * length / a_max).sqrt());
        if v_a * j >= a_max * a_max {
            v_a
        } else {
            (0.5 * length * j.sqrt()).powf(2.0 / 3.0)
        }
    };
    (v, a_max.min((v * j).sqrt()))
}
