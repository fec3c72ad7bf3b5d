//! The test trajectories I and II of thesis sec. 3.2 (eqs. 3.1-3.5, erratum 2).

use crate::deserialize_through;
use std::f64::consts::{FRAC_PI_6, PI, TAU};

use nalgebra::Vector3;

use super::path::Path;
use super::profile::SpeedProfile;
use super::sampling::{CartesianState, Trajectory};
use super::tool::{ToolState, ToolTrajectory};
use crate::error::{Result, ensure_finite};
use crate::parameter::{ensure_angle, ensure_length, ensure_speed};

/// Angle `psi` (rad) swept at constant speed `V_p` on a circle of radius `R`:
/// `psi = V_p t / R` (eq. 3.3 inverted), clamped to `[0, sweep]`.
fn swept_angle(t: f64, speed: f64, radius: f64, sweep: f64) -> Result<(f64, f64)> {
    ensure_finite("time", &[t])?;
    let rate = speed / radius;
    Ok(((rate * t).clamp(0.0, sweep), rate))
}

/// Position, velocity and acceleration of `c + R (cos psi u + sin psi w)` at constant
/// angular rate.
fn circle_state(
    t: f64,
    centre: &Vector3<f64>,
    radius: f64,
    u: &Vector3<f64>,
    w: &Vector3<f64>,
    psi: f64,
    rate: f64,
) -> CartesianState {
    let (sin, cos) = psi.sin_cos();
    let radial = u * cos + w * sin;
    CartesianState {
        time: t,
        x: centre + radial * radius,
        xdot: (w * cos - u * sin) * (radius * rate),
        xddot: -radial * (radius * rate * rate),
    }
}

/// Trajectory I (sec. 3.2.1, fig. 3.6): a semicircle of radius `R` in the vertical plane at
/// angle `phi` from the `X` axis, centred on `dr`, run at constant speed `V_p`:
///
/// `p = dr + R (cos psi cos phi, cos psi sin phi, sin psi)` (eq. 3.1 with erratum 2),
/// `v = -(cos delta cos phi, cos delta sin phi, sin delta)` (eq. 3.2),
///
/// with `psi = V_p t / R` from 0 to `pi` (eq. 3.3) and the tool angle `delta` varying
/// linearly with `psi` from `pi/6` to `5 pi/6` (the thesis says only that `delta` varies
/// over that range while `psi` goes from 0 to `pi`; sec. 3.3.3 calls the rotation angles of
/// Traj-I "linear"). The end values are parameters ([`TrajectoryI::with_tool_angles`]).
///
/// With `serde`, it deserializes through [`TrajectoryI::new`] and
/// [`TrajectoryI::with_tool_angles`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "TrajectoryIFields")
)]
pub struct TrajectoryI {
    centre: Vector3<f64>,
    radius: f64,
    phi: f64,
    speed: f64,
    delta_start: f64,
    delta_end: f64,
}

deserialize_through!(
    TrajectoryI,
    TrajectoryIFields {
        centre: Vector3<f64>,
        radius: f64,
        phi: f64,
        speed: f64,
        delta_start: f64,
        delta_end: f64,
    },
    |f| TrajectoryI::new(f.centre, f.radius, f.phi, f.speed)?
        .with_tool_angles(f.delta_start, f.delta_end)
);

impl TrajectoryI {
    /// Traj-I centred on `dr` (m), radius `R` (m), plane angle `phi` (rad), speed `V_p` (m/s),
    /// with `delta` from `pi/6` to `5 pi/6`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite),
    /// [`KinematicsError::Parameter`](crate::KinematicsError::Parameter) for a
    /// non-positive radius or speed.
    pub fn new(centre: Vector3<f64>, radius: f64, phi: f64, speed: f64) -> Result<Self> {
        ensure_finite("path centre dr", centre.as_slice())?;
        ensure_angle("phi", phi)?;
        Ok(Self {
            centre,
            radius: ensure_length("R", radius)?,
            phi,
            speed: ensure_speed("V_p", speed)?,
            delta_start: FRAC_PI_6,
            delta_end: 5.0 * FRAC_PI_6,
        })
    }

    /// The same trajectory with the tool angle `delta` going from `start` to `end` (rad).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite).
    pub fn with_tool_angles(mut self, start: f64, end: f64) -> Result<Self> {
        ensure_finite("delta", &[start, end])?;
        self.delta_start = start;
        self.delta_end = end;
        Ok(self)
    }

    fn in_plane_axis(&self) -> Vector3<f64> {
        Vector3::new(self.phi.cos(), self.phi.sin(), 0.0)
    }

    /// The semicircle as a [`Path`].
    ///
    /// # Errors
    /// None in practice (the parameters were checked); those of [`Path::semicircle`].
    pub fn path(&self) -> Result<Path> {
        Path::semicircle(self.centre, self.radius, self.in_plane_axis(), Vector3::z())
    }

    /// The tip motion as a general [`Trajectory`] at constant speed.
    ///
    /// # Errors
    /// As [`TrajectoryI::path`].
    pub fn trajectory(&self) -> Result<Trajectory> {
        Trajectory::new(self.path()?, SpeedProfile::constant(self.speed)?)
    }
}

impl ToolTrajectory for TrajectoryI {
    /// `t = R pi / V_p` (eq. 3.3).
    fn duration(&self) -> f64 {
        self.radius * PI / self.speed
    }

    fn tool_state_at(&self, t: f64) -> Result<ToolState> {
        let (psi, rate) = swept_angle(t, self.speed, self.radius, PI)?;
        let t = t.clamp(0.0, self.duration());
        let u = self.in_plane_axis();
        let tip =
            circle_state(t, &self.centre, self.radius, &u, &Vector3::z(), psi, rate).checked()?;
        let slope = (self.delta_end - self.delta_start) / PI;
        let delta = self.delta_start + slope * psi;
        let delta_rate = slope * rate;
        let (sd, cd) = delta.sin_cos();
        let direction = -(u * cd + Vector3::z() * sd);
        let state = ToolState {
            tip,
            direction,
            direction_rate: (u * sd - Vector3::z() * cd) * delta_rate,
            direction_acceleration: -direction * (delta_rate * delta_rate),
        };
        // tool angles far beyond a turn make the rates overflow
        state.checked()
    }
}

/// Trajectory II (sec. 3.2.2, fig. 3.7): a circle of radius `R` in the horizontal plane
/// centred on `dr`, run at constant speed `V_p`, with the tool at the constant angle `gamma`
/// from the vertical:
///
/// `p = dr + R (cos psi, sin psi, 0)` (eq. 3.4),
/// `v = (sin gamma sin psi, sin gamma cos psi, -cos gamma)` (eq. 3.5),
///
/// with `psi = V_p t / R` from 0 to `2 pi`. As a tool-orientation trajectory (Table 3.8),
/// `v` turns once about `Z` at the rate `V_p / R`, in the opposite sense of the tip.
///
/// With `serde`, it deserializes through [`TrajectoryII::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "TrajectoryIIFields")
)]
pub struct TrajectoryII {
    centre: Vector3<f64>,
    radius: f64,
    gamma: f64,
    speed: f64,
}

deserialize_through!(
    TrajectoryII,
    TrajectoryIIFields {
        centre: Vector3<f64>,
        radius: f64,
        gamma: f64,
        speed: f64,
    },
    |f| TrajectoryII::new(f.centre, f.radius, f.gamma, f.speed)
);

impl TrajectoryII {
    /// Traj-II centred on `dr` (m), radius `R` (m), tool angle `gamma` (rad), speed `V_p`
    /// (m/s).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite),
    /// [`KinematicsError::Parameter`](crate::KinematicsError::Parameter) for a
    /// non-positive radius or speed.
    pub fn new(centre: Vector3<f64>, radius: f64, gamma: f64, speed: f64) -> Result<Self> {
        ensure_finite("path centre dr", centre.as_slice())?;
        ensure_angle("gamma", gamma)?;
        Ok(Self {
            centre,
            radius: ensure_length("R", radius)?,
            gamma,
            speed: ensure_speed("V_p", speed)?,
        })
    }

    /// The circle as a [`Path`].
    ///
    /// # Errors
    /// None in practice (the parameters were checked); those of [`Path::circle`].
    pub fn path(&self) -> Result<Path> {
        Path::circle(self.centre, self.radius, Vector3::x(), Vector3::y())
    }

    /// The tip motion as a general [`Trajectory`] at constant speed.
    ///
    /// # Errors
    /// As [`TrajectoryII::path`].
    pub fn trajectory(&self) -> Result<Trajectory> {
        Trajectory::new(self.path()?, SpeedProfile::constant(self.speed)?)
    }
}

impl ToolTrajectory for TrajectoryII {
    /// `t = 2 pi R / V_p` (sec. 3.2.2).
    fn duration(&self) -> f64 {
        TAU * self.radius / self.speed
    }

    fn tool_state_at(&self, t: f64) -> Result<ToolState> {
        let (psi, rate) = swept_angle(t, self.speed, self.radius, TAU)?;
        let t = t.clamp(0.0, self.duration());
        let tip = circle_state(
            t,
            &self.centre,
            self.radius,
            &Vector3::x(),
            &Vector3::y(),
            psi,
            rate,
        )
        .checked()?;
        let (sp, cp) = psi.sin_cos();
        let (sg, cg) = self.gamma.sin_cos();
        let state = ToolState {
            tip,
            direction: Vector3::new(sg * sp, sg * cp, -cg),
            direction_rate: Vector3::new(cp, -sp, 0.0) * (sg * rate),
            direction_acceleration: -Vector3::new(sp, cp, 0.0) * (sg * rate * rate),
        };
        state.checked()
    }
}
