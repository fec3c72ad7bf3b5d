//! `pkm trajectory FILE.toml`: joint motion and actuator forces of an Orthoglide along a
//! path placed in its workspace (pkm-kinematics' trajectory module, pkm-dynamics' inverse
//! dynamic model).

use std::fmt::Write;
use std::path::Path;

use pkm::dynamics::{BodyKinematics, InverseDynamics, MotionState, OrthoglideDynamics};
use pkm::kinematics::WorkingMode;
use pkm::kinematics::na::Vector3;
use pkm::kinematics::trajectory::{
    EulerAngles, Path as GeometricPath, PathPlacement, SpeedProfile, Trajectory, joint_profile,
};
use pkm::report::svg::{Plot, Series, Style};
use pkm::report::{Report, markdown_table};
use serde::Deserialize;

use crate::config::{Checker, load};
use crate::error::Result;

/// The file `pkm trajectory` reads.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryConfig {
    /// `"orthoglide_3axis"` (Tables 4.1-4.3) or `"orthoglide_5axis_arm"` (Table 3.11).
    pub mechanism: Mechanism,
    /// Working mode (0: the thesis' mode).
    #[serde(default)]
    pub working_mode: u32,
    /// The path, in the path frame `F_p`.
    pub path: PathConfig,
    /// Where `F_p` is in the base frame.
    #[serde(default)]
    pub placement: PlacementConfig,
    /// The speed along the path.
    pub profile: ProfileConfig,
    /// The sampling.
    pub sampling: SamplingConfig,
}

/// The mechanisms `pkm trajectory` knows.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mechanism {
    /// The Orthoglide 3-axis of chapter 4.
    #[serde(rename = "orthoglide_3axis")]
    Orthoglide3axis,
    /// The Orthoglide 5-axis arm of chapter 3 (carrying the 22.86 kg wrist).
    #[serde(rename = "orthoglide_5axis_arm")]
    Orthoglide5axisArm,
}

/// A path: `kind` and the fields that kind needs (m).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathConfig {
    /// `line`, `circle`, `rectangle` or `polyline`.
    pub kind: PathKind,
    /// `line`: start point (m).
    pub start_m: Option<[f64; 3]>,
    /// `line`: end point (m).
    pub end_m: Option<[f64; 3]>,
    /// `circle`: radius (m), in the `X_p Y_p` plane about `O_p`.
    pub radius_m: Option<f64>,
    /// `rectangle`: side along `X_p` (m).
    pub length_m: Option<f64>,
    /// `rectangle`: side along `Y_p` (m).
    pub width_m: Option<f64>,
    /// `polyline`: the points (m).
    pub points_m: Option<Vec<[f64; 3]>>,
}

/// Kinds of path.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PathKind {
    /// A straight line.
    Line,
    /// A full circle.
    Circle,
    /// The rectangle of sec. 4.3.2, centred on `O_p`.
    Rectangle,
    /// Straight lines through points.
    Polyline,
}

/// Placement of the path frame (eqs. 4.1-4.3).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementConfig {
    /// `O_p` in `F_b` (m); default: the centre of the cubic workspace.
    pub origin_m: Option<[f64; 3]>,
    /// `phi, theta, psi` (deg), fig. 4.1(b).
    #[serde(default)]
    pub angles_deg: [f64; 3],
}

/// The speed profile.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileConfig {
    /// `constant`, `trapezoidal` or `jerk_limited`.
    pub kind: ProfileKind,
    /// `constant`: the speed (m/s).
    pub speed_m_per_s: Option<f64>,
    /// `trapezoidal`, `jerk_limited`: speed bound (m/s).
    pub max_speed_m_per_s: Option<f64>,
    /// `trapezoidal`, `jerk_limited`: acceleration bound (m/s^2).
    pub max_acceleration_m_per_s2: Option<f64>,
    /// `jerk_limited`: jerk bound (m/s^3).
    pub max_jerk_m_per_s3: Option<f64>,
    /// Rest at every corner of the path (default false).
    #[serde(default)]
    pub stop_at_corners: bool,
}

/// Kinds of speed profile.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProfileKind {
    /// Constant speed (the thesis').
    Constant,
    /// Trapezoidal, rest to rest.
    Trapezoidal,
    /// Jerk-limited, rest to rest.
    JerkLimited,
}

/// The sampling.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplingConfig {
    /// Time step (s).
    pub step_s: f64,
}

fn vector(v: [f64; 3]) -> Vector3<f64> {
    Vector3::new(v[0], v[1], v[2])
}

/// A required optional field.
fn required<T>(c: &Checker<'_>, field: &str, value: Option<T>) -> Result<T> {
    value.ok_or_else(|| c.error(field, "(missing)", "required by this kind"))
}

impl PathConfig {
    fn build(&self, c: &Checker<'_>) -> Result<GeometricPath> {
        Ok(match self.kind {
            PathKind::Line => GeometricPath::line(
                vector(required(c, "path.start_m", self.start_m)?),
                vector(required(c, "path.end_m", self.end_m)?),
            )?,
            PathKind::Circle => {
                let r = c.positive(
                    "path.radius_m",
                    required(c, "path.radius_m", self.radius_m)?,
                )?;
                GeometricPath::circle(Vector3::zeros(), r, Vector3::x(), Vector3::y())?
            }
            PathKind::Rectangle => GeometricPath::rectangle(
                c.positive(
                    "path.length_m",
                    required(c, "path.length_m", self.length_m)?,
                )?,
                c.positive("path.width_m", required(c, "path.width_m", self.width_m)?)?,
            )?,
            PathKind::Polyline => {
                let points = required(c, "path.points_m", self.points_m.as_ref())?;
                if points.len() < 2 {
                    return Err(c.error("path.points_m", points.len(), "needs at least 2 points"));
                }
                GeometricPath::polyline(&points.iter().map(|&p| vector(p)).collect::<Vec<_>>())?
            }
        })
    }
}

impl ProfileConfig {
    fn build(&self, c: &Checker<'_>) -> Result<SpeedProfile> {
        let get = |field: &str, v: Option<f64>| {
            let name = format!("profile.{field}");
            c.positive(&name, required(c, &name, v)?)
        };
        let profile = match self.kind {
            ProfileKind::Constant => SpeedProfile::Constant {
                speed: get("speed_m_per_s", self.speed_m_per_s)?,
            },
            ProfileKind::Trapezoidal => SpeedProfile::Trapezoidal {
                max_speed: get("max_speed_m_per_s", self.max_speed_m_per_s)?,
                max_acceleration: get("max_acceleration_m_per_s2", self.max_acceleration_m_per_s2)?,
            },
            ProfileKind::JerkLimited => SpeedProfile::JerkLimited {
                max_speed: get("max_speed_m_per_s", self.max_speed_m_per_s)?,
                max_acceleration: get("max_acceleration_m_per_s2", self.max_acceleration_m_per_s2)?,
                max_jerk: get("max_jerk_m_per_s3", self.max_jerk_m_per_s3)?,
            },
        };
        profile.validate()?;
        Ok(profile)
    }
}

/// Result of `pkm trajectory`: the report and the JSON summary.
pub fn run(file: &Path) -> Result<(Report, serde_json::Value)> {
    let cfg: TrajectoryConfig = load(file)?;
    let c = Checker::new(file);
    let dynamics: OrthoglideDynamics = match cfg.mechanism {
        Mechanism::Orthoglide3axis => pkm::thesis::orthoglide_3axis()?,
        Mechanism::Orthoglide5axisArm => pkm::thesis::orthoglide_5axis_arm()?,
    };
    let robot = dynamics.mechanism();
    let path = cfg.path.build(&c)?;
    let profile = cfg.profile.build(&c)?;
    let step = c.positive("sampling.step_s", cfg.sampling.step_s)?;
    let origin = match cfg.placement.origin_m {
        Some(o) => vector(o),
        None => robot.workspace().centre(),
    };
    let [phi, theta, psi] = cfg.placement.angles_deg;
    let placement = PathPlacement::new(
        origin,
        EulerAngles {
            phi: c.finite("placement.angles_deg[0]", phi)?.to_radians(),
            theta: c.finite("placement.angles_deg[1]", theta)?.to_radians(),
            psi: c.finite("placement.angles_deg[2]", psi)?.to_radians(),
        },
    )?;
    let trajectory = if cfg.profile.stop_at_corners {
        Trajectory::stop_at_corners(path, profile)?
    } else {
        Trajectory::new(path, profile)?
    };
    let states: Vec<_> = trajectory
        .sample_every(step)?
        .iter()
        .map(|s| placement.state_to_base(s))
        .collect();
    let mode = WorkingMode(cfg.working_mode);
    let joints = joint_profile(robot, &states, mode)?;
    // the joint motion is already known: no second inverse kinematics per sample
    let forces = states
        .iter()
        .zip(&joints.samples)
        .map(|(s, j)| {
            let state = MotionState::new(s.x, s.xdot, s.xddot, j.q, j.qdot, j.qddot)?;
            Ok(dynamics.actuator_forces(&state, &[])?)
        })
        .collect::<Result<Vec<_>>>()?;

    let mut csv = String::from(
        "t_s,q1_m,q2_m,q3_m,qdot1_m_per_s,qdot2_m_per_s,qdot3_m_per_s,qddot1_m_per_s2,qddot2_m_per_s2,qddot3_m_per_s2,f1_N,f2_N,f3_N\n",
    );
    for (s, f) in joints.samples.iter().zip(&forces) {
        let _ = write!(csv, "{}", s.time);
        for v in
            s.q.iter()
                .chain(s.qdot.iter())
                .chain(s.qddot.iter())
                .chain(f.iter())
        {
            let _ = write!(csv, ",{v}");
        }
        csv.push('\n');
    }
    let peak_force: Vec<f64> = (0..3)
        .map(|i| forces.iter().fold(0.0, |m: f64, f| m.max(f[i].abs())))
        .collect();
    let (lo, hi) = joints.position_range();
    let (rates, accels) = (joints.peak_rates(), joints.peak_accelerations());
    let rows: Vec<Vec<String>> = (0..3)
        .map(|i| {
            vec![
                format!("{}", i + 1),
                format!("{:.4} .. {:.4}", lo[i], hi[i]),
                format!("{:.4}", rates[i]),
                format!("{:.3}", accels[i]),
                format!("{:.2}", peak_force[i]),
            ]
        })
        .collect();
    let mut report = Report::new();
    let _ = writeln!(
        report.markdown,
        "# Trajectory study: {}\n\nMechanism {:?}, working mode {}, {} samples over {:.4} s \
         (step {step} s), path frame origin ({:.4}, {:.4}, {:.4}) m.\n\n{}\n\
         Data: [trajectory.csv](trajectory.csv).\n\n\
         ![joint positions](joint_positions.svg)\n\n![joint rates](joint_rates.svg)\n\n\
         ![actuator forces](actuator_forces.svg)\n",
        file.display(),
        cfg.mechanism,
        cfg.working_mode,
        states.len(),
        trajectory.duration(),
        origin.x,
        origin.y,
        origin.z,
        markdown_table(
            &[
                "joint",
                "stroke [m]",
                "peak rate [m/s]",
                "peak acceleration [m/s^2]",
                "peak force [N]"
            ],
            &rows
        )
    );
    let series = |pick: &dyn Fn(usize, usize) -> f64| -> Vec<Series> {
        (0..3)
            .map(|i| Series {
                name: format!("joint {}", i + 1),
                points: (0..states.len())
                    .map(|k| [joints.samples[k].time, pick(k, i)])
                    .collect(),
                style: Style::Line,
            })
            .collect()
    };
    let plot = |title: &str, y: &str, s: Vec<Series>| {
        Plot {
            title: title.to_owned(),
            x_label: "t [s]".to_owned(),
            y_label: y.to_owned(),
            series: s,
        }
        .to_svg(800.0, 480.0)
    };
    report.add_file("trajectory.csv", csv)?;
    report.add_file(
        "joint_positions.svg",
        plot(
            "Joint positions",
            "q [m]",
            series(&|k, i| joints.samples[k].q[i]),
        ),
    )?;
    report.add_file(
        "joint_rates.svg",
        plot(
            "Joint rates",
            "qdot [m/s]",
            series(&|k, i| joints.samples[k].qdot[i]),
        ),
    )?;
    report.add_file(
        "actuator_forces.svg",
        plot("Actuator forces", "f [N]", series(&|k, i| forces[k][i])),
    )?;
    let summary = serde_json::json!({
        "samples": states.len(),
        "duration_s": trajectory.duration(),
        "peak_rates_m_per_s": rates.as_slice(),
        "peak_accelerations_m_per_s2": accels.as_slice(),
        "peak_forces_n": peak_force,
    });
    Ok((report, summary))
}
