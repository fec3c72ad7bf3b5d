//! The path to place, sampled in its own frame `F_p` (sec. 4.2.1, step 4 of sec. 4.2.4.2).

use nalgebra::Vector3;
use pkm_kinematics::trajectory::{CartesianState, MAX_SAMPLES, Path, SpeedProfile, Trajectory};
use pkm_kinematics::{KinematicsError, ParameterError};

use crate::error::{PathPlaceError, Result, ensure_positive};

/// The tool-tip motion along a path in the path frame `F_p`: time (s), position (m),
/// velocity (m/s) and acceleration (m/s^2) at every sample, with strictly increasing time.
///
/// Build it from the rectangle of sec. 4.3.2 ([`PathSamples::rectangle`]), from any
/// [`Trajectory`] of `pkm-kinematics` ([`PathSamples::from_trajectory`]), from explicit states
/// ([`PathSamples::new`]) or from waypoints in a CSV file ([`PathSamples::from_csv_reader`]).
///
/// With `serde`, the samples deserialize through [`PathSamples::new`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "PathSamplesFields")
)]
pub struct PathSamples {
    states: Vec<CartesianState>,
}

pkm_kinematics::deserialize_through!(
    PathSamples,
    PathSamplesFields {
        states: Vec<CartesianState>,
    },
    PathPlaceError,
    |f| PathSamples::new(f.states)
);

impl PathSamples {
    /// Checks and stores the states: at least two, finite, strictly increasing time.
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] naming the first bad time or value.
    pub fn new(states: Vec<CartesianState>) -> Result<Self> {
        check_samples(states.len(), states.iter())?;
        Ok(Self { states })
    }

    /// `trajectory` sampled every `step` seconds (both ends included).
    ///
    /// # Errors
    /// [`PathPlaceError::Kinematics`] from the sampling (non-positive step).
    pub fn from_trajectory(trajectory: &Trajectory, step: f64) -> Result<Self> {
        Self::new(trajectory.sample_every(step)?)
    }

    /// The rectangular test path of sec. 4.3.2 (fig. 4.7a): `length` (m) along `X_p`, `width`
    /// (m) along `Y_p`, centred on `O_p`, travelled once at the constant `speed` (m/s) and
    /// sampled every `step` (s). As in the thesis, the four sides are independent segments:
    /// the velocity turns instantly at the corners (zero acceleration along each side).
    ///
    /// # Errors
    /// [`PathPlaceError::Kinematics`] for a non-positive size, speed or step.
    pub fn rectangle(length: f64, width: f64, speed: f64, step: f64) -> Result<Self> {
        let trajectory = Trajectory::new(
            Path::rectangle(length, width)?,
            SpeedProfile::constant(speed)?,
        )?;
        Self::from_trajectory(&trajectory, step)
    }

    /// The tool held still at `point` (m, in `F_p`) for `duration` (s), sampled every `step`
    /// (s): the zero-speed path whose electric energy is the holding energy.
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for a non-positive duration or step,
    /// [`PathPlaceError::Kinematics`] ([`KinematicsError::OverBudget`]) for more than
    /// [`MAX_SAMPLES`] samples.
    pub fn hold(point: Vector3<f64>, duration: f64, step: f64) -> Result<Self> {
        ensure_positive("duration", duration)?;
        ensure_positive("step", step)?;
        let intervals = (duration / step).ceil().max(1.0);
        // the samples are counted before they are allocated (a huge count was a panic)
        if intervals >= MAX_SAMPLES as f64 {
            return Err(KinematicsError::OverBudget {
                what: "path samples",
                estimate: intervals + 1.0,
                limit: MAX_SAMPLES,
                raise: "a larger `step` (the number of held samples is capped)",
            }
            .into());
        }
        let intervals = intervals as usize;
        Self::new(
            (0..=intervals)
                .map(|k| CartesianState {
                    time: duration * k as f64 / intervals as f64,
                    x: point,
                    xdot: Vector3::zeros(),
                    xddot: Vector3::zeros(),
                })
                .collect(),
        )
    }

    /// A polyline through the waypoints of a CSV file (columns `x, y, z` in m, in `F_p`, with a
    /// header row), travelled at `profile` over the whole polyline and sampled every `step`
    /// (s).
    ///
    /// # Errors
    /// [`PathPlaceError::Csv`] for an unreadable record or a value that is not a number;
    /// [`PathPlaceError::Kinematics`] for a degenerate polyline or a bad profile or step.
    pub fn from_csv_reader<R: std::io::Read>(
        reader: R,
        profile: SpeedProfile,
        step: f64,
    ) -> Result<Self> {
        let mut points = Vec::new();
        for (record, row) in csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(reader)
            .records()
            .enumerate()
        {
            let row = row.map_err(|e| PathPlaceError::Csv {
                record,
                reason: e.to_string(),
            })?;
            if row.len() != 3 {
                return Err(PathPlaceError::Csv {
                    record,
                    reason: format!("expected 3 columns x, y, z, found {}", row.len()),
                });
            }
            let mut p = Vector3::zeros();
            for (c, field) in row.iter().enumerate() {
                p[c] = field.parse::<f64>().map_err(|e| PathPlaceError::Csv {
                    record,
                    reason: format!("column {c} `{field}`: {e}"),
                })?;
            }
            points.push(p);
        }
        let trajectory = Trajectory::new(Path::polyline(&points)?, profile)?;
        Self::from_trajectory(&trajectory, step)
    }

    /// The samples.
    #[must_use]
    pub fn states(&self) -> &[CartesianState] {
        &self.states
    }

    /// Duration `T` (s) from the first to the last sample.
    #[must_use]
    pub fn duration(&self) -> f64 {
        match (self.states.first(), self.states.last()) {
            (Some(a), Some(b)) => b.time - a.time,
            _ => 0.0,
        }
    }

    /// The same motion with the positions, velocities and accelerations mapped by `f` (e.g.
    /// a rotation of the path in its frame).
    #[must_use]
    pub fn map_vectors(&self, f: impl Fn(&Vector3<f64>) -> Vector3<f64>) -> Self {
        Self {
            states: self
                .states
                .iter()
                .map(|s| CartesianState {
                    time: s.time,
                    x: f(&s.x),
                    xdot: f(&s.xdot),
                    xddot: f(&s.xddot),
                })
                .collect(),
        }
    }
}

/// The checks of [`PathSamples::new`] on `count` samples: at least two, finite, strictly
/// increasing time.
///
/// # Errors
/// [`PathPlaceError::Parameter`] naming the first bad time or value,
/// [`PathPlaceError::DimensionMismatch`] for fewer than two.
pub(crate) fn check_samples<'a>(
    count: usize,
    states: impl Iterator<Item = &'a CartesianState>,
) -> Result<()> {
    if count < 2 {
        return Err(PathPlaceError::DimensionMismatch {
            what: "path samples (at least)",
            expected: 2,
            found: count,
        });
    }
    let mut previous = f64::NEG_INFINITY;
    for (k, s) in states.enumerate() {
        let finite = s.time.is_finite()
            && s.x
                .iter()
                .chain(&s.xdot)
                .chain(&s.xddot)
                .all(|v| v.is_finite());
        if !finite {
            return Err(PathPlaceError::Parameter(ParameterError {
                name: "path sample",
                value: k as f64,
                reason: "has a non-finite time, position, velocity or acceleration",
            }));
        }
        if s.time <= previous {
            return Err(PathPlaceError::Parameter(ParameterError {
                name: "path sample time",
                value: s.time,
                reason: "must be strictly increasing",
            }));
        }
        previous = s.time;
    }
    Ok(())
}
