//! The chapter-3 motor selection workflow (thesis sec. 3.4.3-3.4.4) on the Orthoglide 5-axis
//! arm of Table 3.11 (`pkm-dynamics`):
//!
//! 1. actuator velocities, accelerations and forces along Traj-I (semicircle in the vertical
//!    `XZ` plane, `phi = 0`) and Traj-II (horizontal circle) at radii `R` (Tables 3.15-3.18:
//!    0.200, 0.100, 0.050, 0.025 m) and `V_p` (1 m/s), from the inverse dynamic model
//!    (gravity `-Z_b`);
//! 2. for each motor and belt ratio `eta` (the thesis: M1-M4 of Table 3.13, `eta` = 2 and
//!    4/3) a drive chain with the Orthoglide ball screw (Table 3.12) taken as ideal (no
//!    friction, efficiency 1; the thesis does not say that Tables 3.15-3.16 include them), the
//!    drive inertia added to the force either by eq. (3.22) as printed (`M_a = v^2 I_mr`, what
//!    Tables 3.15-3.16 used) or energy-consistently (`M_a = (eta v)^2 I_mr`);
//! 3. [`select`] with the thesis' checks: reflected inertia (3.23), output speed (3.25) for
//!    the required speed, peak power against the rated power (sec. 3.4.3.5);
//! 4. the payload margin of M3 (sec. 3.4.4, Table 3.17).
//!
//! [`run`] runs steps 1-3 for any [`MotorStudyParams`] (the `pkm motors` command maps its
//! TOML file onto them); [`reproduce`] runs the thesis' study and puts our numbers beside
//! Tables 3.15-3.17 in a [`Report`]. The model is not the thesis' (Guegan 2003, not given):
//! the comparison is discussed in `docs/validation/motor_selection.md`.
//!
//! # Example
//! ```
//! use pkm_thesis::motor_selection::{MotorStudyParams, run};
//!
//! let mut params = MotorStudyParams::thesis()?;
//! params.radii = vec![0.1];
//! params.samples = 50;
//! let study = run(&params)?;
//! // M1-M4 x eta = 2, 4/3, ranked: candidates passing every check first
//! assert_eq!(study.candidates.len(), 8);
//! assert!(study.selection.choice().is_none_or(|c| c.passed()));
//! let report = study.report()?;
//! assert!(study.candidates.iter().all(|c| report.markdown.contains(&c.label)));
//! # Ok::<(), pkm_thesis::ThesisError>(())
//! ```

use pkm_kinematics::{ParameterError, ensure_positive};
use std::fmt::Write;

use pkm_dynamics::{
    BodyKinematics, InverseDynamics, MotionState, OrthoglideDynamics, OrthoglideMasses,
};
use pkm_kinematics::trajectory::{ToolTrajectory, TrajectoryI, TrajectoryII};
use pkm_kinematics::{Orthoglide, WorkingMode};
use pkm_motors::{
    Actuator, BallScrew, BallScrewSpec, Catalogue, Check, DriveChain, DutyCycle, InertiaReflection,
    Motor, MotorsError, PayloadMargin, SelectionReport, SizingCriteria, Transmission,
    candidate_grid, payload_study, power_growth_rate, select,
};
use pkm_report::svg::{Plot, Series, Style};
use pkm_report::{Report, markdown_table, relative_difference};

use crate::error::Result;
use crate::presets::{TABLE_3_13_MOTORS, table_3_13_motors};

/// Trajectory radii of Tables 3.15-3.18 (m).
pub const RADII: [f64; 4] = [0.200, 0.100, 0.050, 0.025];
/// End-effector speed `V_p` of the test trajectories (m/s, sec. 3.2).
pub const SPEED: f64 = 1.0;
/// Samples per trajectory of [`reproduce`] (the peaks move by less than 1e-4 relative
/// between 200 and 400 samples, see `tests/motor_selection.rs`).
pub const SAMPLES: usize = 400;
/// The belt reduction ratios of sec. 3.4.3.3 and 3.4.3.5.
pub const RATIOS: [f64; 2] = [2.0, 4.0 / 3.0];
/// Motors M1-M4 of Table 3.13.
pub const MOTORS: [&str; 4] = TABLE_3_13_MOTORS;
/// Mass changes of the wrist in Tables 3.17-3.18 (kg).
pub const MASS_CHANGES: [f64; 4] = [0.0, 5.0, 10.0, 15.0];

/// The two test trajectories of sec. 3.2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TestTrajectory {
    /// Traj-I: semicircle in the vertical plane at `phi = 0` (the `XZ` plane: the `Y`
    /// actuator barely moves, as `F_2`, `P_2` of Table 3.15 show).
    I,
    /// Traj-II: full circle in the horizontal `XY` plane (`gamma = 45 deg`; the tool angle
    /// does not change the arm's motion).
    II,
}

/// One trajectory at one radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Which trajectory.
    pub trajectory: TestTrajectory,
    /// Radius `R` (m).
    pub radius: f64,
}

/// Traj-I then Traj-II at every radius of `radii` (m): with [`RADII`], the eight cases of
/// Tables 3.15-3.16.
#[must_use]
pub fn cases_of(radii: &[f64]) -> Vec<Case> {
    [TestTrajectory::I, TestTrajectory::II]
        .into_iter()
        .flat_map(|trajectory| radii.iter().map(move |&radius| Case { trajectory, radius }))
        .collect()
}

/// The eight cases of Tables 3.15-3.16, Traj-I then Traj-II at every radius of [`RADII`].
#[must_use]
pub fn cases() -> Vec<Case> {
    cases_of(&RADII)
}

/// The Orthoglide 5-axis arm of Table 3.11 with the wrist mass increased by `extra_mass` (kg).
///
/// # Errors
/// [`ThesisError::Parameter`](crate::ThesisError::Parameter) naming `extra_mass` when its
/// magnitude exceeds the largest mass of
/// [`MASS_DOMAIN_KG`](pkm_kinematics::parameter::MASS_DOMAIN_KG); those of the model's
/// constructors (a negative total mass).
pub fn arm(extra_mass: f64) -> Result<OrthoglideDynamics> {
    let (_, max) = pkm_kinematics::parameter::MASS_DOMAIN_KG;
    if !(-max..=max).contains(&extra_mass) {
        return Err(pkm_kinematics::ParameterError::new(
            "extra_mass",
            extra_mass,
            "must be a mass between -1e6 kg and 1e6 kg",
        )
        .into());
    }
    let masses = OrthoglideMasses {
        platform: OrthoglideMasses::ORTHOGLIDE_5AXIS.platform + extra_mass,
        ..OrthoglideMasses::ORTHOGLIDE_5AXIS
    };
    Ok(OrthoglideDynamics::new(
        Orthoglide::orthoglide_5axis()?,
        masses,
    )?)
}

/// Duty cycles of the three actuators (joint rates, accelerations and the forces of the
/// inverse dynamic model, without drive inertia) along `case` at `speed` (m/s), centred on
/// the cube centre, with `samples` samples.
///
/// # Errors
/// Those of the trajectory, kinematics and dynamics (e.g. a radius that leaves the
/// workspace), and of [`DutyCycle::new`].
pub fn duty_cycles(
    model: &OrthoglideDynamics,
    case: Case,
    speed: f64,
    samples: usize,
) -> Result<[DutyCycle; 3]> {
    let robot = model.mechanism();
    let c = robot.workspace().centre();
    let trajectory: Box<dyn ToolTrajectory> = match case.trajectory {
        TestTrajectory::I => Box::new(TrajectoryI::new(c, case.radius, 0.0, speed)?),
        TestTrajectory::II => Box::new(TrajectoryII::new(
            c,
            case.radius,
            45f64.to_radians(),
            speed,
        )?),
    };
    // sampled first: the sampler checks the count against its budget before allocating
    let tools = trajectory.sample_tool(samples)?;
    let (mut t, mut v, mut a, mut f) = (
        Vec::with_capacity(tools.len()),
        [(); 3].map(|()| Vec::with_capacity(tools.len())),
        [(); 3].map(|()| Vec::with_capacity(tools.len())),
        [(); 3].map(|()| Vec::with_capacity(tools.len())),
    );
    for tool in tools {
        let s = tool.tip;
        let state = MotionState::from_operational(robot, s.x, s.xdot, s.xddot, WorkingMode(0))?;
        let tau = model.actuator_forces(&state, &[])?;
        t.push(s.time);
        for i in 0..3 {
            v[i].push(state.qdot()[i]);
            a[i].push(state.qddot()[i]);
            f[i].push(tau[i]);
        }
    }
    let [v0, v1, v2] = v;
    let [a0, a1, a2] = a;
    let [f0, f1, f2] = f;
    Ok([
        DutyCycle::new(t.clone(), v0, a0, f0)?,
        DutyCycle::new(t.clone(), v1, a1, f1)?,
        DutyCycle::new(t, v2, a2, f2)?,
    ])
}

/// The duty cycles of every case of `cases` for `model`.
///
/// # Errors
/// Those of [`duty_cycles`].
pub fn duty_cycles_of(
    model: &OrthoglideDynamics,
    cases: &[Case],
    speed: f64,
    samples: usize,
) -> Result<Vec<[DutyCycle; 3]>> {
    cases
        .iter()
        .map(|&case| duty_cycles(model, case, speed, samples))
        .collect()
}

/// The duty cycles of every case, in the order of [`cases`], for the arm with `extra_mass`.
///
/// # Errors
/// Those of [`arm`] and [`duty_cycles`].
pub fn all_duty_cycles(extra_mass: f64, samples: usize) -> Result<Vec<[DutyCycle; 3]>> {
    duty_cycles_of(&arm(extra_mass)?, &cases(), SPEED, samples)
}

/// The Orthoglide ball screw of Table 3.12 (same `I_bs`) without friction and with efficiency
/// 1: the actuator power is then the motor shaft power.
///
/// # Errors
/// None in practice (the values are valid).
pub fn ideal_screw() -> Result<BallScrew> {
    Ok(BallScrew::new(BallScrewSpec {
        friction_torque: 0.0,
        efficiency: 1.0,
        ..BallScrew::orthoglide().spec().clone()
    })?)
}

/// The checks of sec. 3.4.3.4-3.4.3.5: inertia test (3.23) with the factor 1.5, output speed
/// (3.25) for the required [`SPEED`], peak power against the rated power.
#[must_use]
pub fn criteria() -> SizingCriteria {
    SizingCriteria {
        inertia_factor: 1.5,
        required_speed: Some(SPEED),
        checks: vec![
            Check::ReflectedInertia,
            Check::OutputSpeed,
            Check::PeakPower,
        ],
    }
}

/// Every parameter of a motor selection study on the Orthoglide 5-axis arm.
#[derive(Clone, Debug, PartialEq)]
pub struct MotorStudyParams {
    /// The motors to try, in order.
    pub motors: Vec<Motor>,
    /// Belt reduction ratios `eta` (motor rate / screw rate) to try with each motor.
    pub ratios: Vec<f64>,
    /// The ball screw of every actuator.
    pub screw: BallScrew,
    /// How the drive inertia enters the actuator force.
    pub reflection: InertiaReflection,
    /// The sizing checks.
    pub criteria: SizingCriteria,
    /// Radii of Traj-I and Traj-II (m).
    pub radii: Vec<f64>,
    /// End-effector speed `V_p` (m/s).
    pub speed: f64,
    /// Samples per trajectory (>= 2).
    pub samples: usize,
    /// Mass added to the wrist of Table 3.11 (kg).
    pub extra_mass: f64,
}

impl MotorStudyParams {
    /// The study of sec. 3.4.3: M1-M4, `eta` = 2 and 4/3, the ideal Orthoglide screw, eq.
    /// (3.22) as printed, [`criteria`], [`RADII`] at [`SPEED`], [`SAMPLES`] samples, no added
    /// mass.
    ///
    /// # Errors
    /// Those of the embedded catalogue (none in practice).
    pub fn thesis() -> Result<Self> {
        Ok(Self {
            motors: table_3_13_motors()?,
            ratios: RATIOS.to_vec(),
            screw: ideal_screw()?,
            reflection: InertiaReflection::ThesisEq322,
            criteria: criteria(),
            radii: RADII.to_vec(),
            speed: SPEED,
            samples: SAMPLES,
            extra_mass: 0.0,
        })
    }

    /// The motors named `names` from `catalogue`.
    ///
    /// # Errors
    /// [`MotorsError`] naming an unknown motor.
    pub fn motors_from(catalogue: &Catalogue, names: &[String]) -> Result<Vec<Motor>> {
        Ok(names
            .iter()
            .map(|name| catalogue.motor(name).cloned())
            .collect::<Result<Vec<_>, MotorsError>>()?)
    }

    fn validate(&self) -> Result<()> {
        let invalid = |name, value, reason| Err(ParameterError::new(name, value, reason).into());
        if self.samples < 2 {
            return invalid("samples", self.samples as f64, "at least 2");
        }
        if self.radii.is_empty() {
            return invalid("radii", 0.0, "at least one radius (none given)");
        }
        for &r in &self.radii {
            ensure_positive("radii", r)?;
        }
        ensure_positive("speed", self.speed)?;
        if !self.extra_mass.is_finite() {
            return invalid("extra_mass", self.extra_mass, "a finite mass (kg)");
        }
        Ok(())
    }
}

/// Peak `|actuator force|` (N, drive inertia included as the chain's convention says) and peak
/// `|actuator power|` (W) of each actuator: one row of Tables 3.15-3.16 for one trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peaks {
    /// `F_1`, `F_2`, `F_3` (N).
    pub force: [f64; 3],
    /// `P_1`, `P_2`, `P_3` (W).
    pub power: [f64; 3],
}

fn peak_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// The [`Peaks`] of the three actuators of one case through `chain`.
#[must_use]
pub fn peaks(chain: &DriveChain, cycles: &[DutyCycle; 3]) -> Peaks {
    let demands = cycles.each_ref().map(|c| chain.demand(c));
    Peaks {
        force: demands.each_ref().map(|d| peak_abs(&d.actuator_force)),
        power: demands.each_ref().map(|d| peak_abs(&d.actuator_power)),
    }
}

/// The [`Peaks`] of the three actuators of one case through `chain`, read as Tables
/// 3.15-3.16 read them: the screw friction force `friction_force` (N; `F_f = 2 pi e_bs M_f /
/// p_bs` = 106.8 N for the screw of Table 3.12, [`BallScrew::friction_force`]) added to the
/// actuator force against the motion, `F + M_a xddot + F_f sgn(xdot)` (no friction at rest),
/// and the power `F xdot` of that force. Our default ([`peaks`]) leaves `F_f` out: the
/// thesis does not say that its forces include it, but its `F_2` column (an actuator that
/// barely moves) exceeds ours by 103-107 N in every row.
#[must_use]
pub fn peaks_with_friction(
    chain: &DriveChain,
    cycles: &[DutyCycle; 3],
    friction_force: f64,
) -> Peaks {
    let demands = cycles.each_ref().map(|c| chain.demand(c));
    let with_friction = |i: usize| -> (Vec<f64>, Vec<f64>) {
        cycles[i]
            .velocity()
            .iter()
            .zip(&demands[i].actuator_force)
            .map(|(&v, &f)| {
                let f = if v == 0.0 {
                    f
                } else {
                    f + friction_force * v.signum()
                };
                (f, f * v)
            })
            .unzip()
    };
    let loaded = [0, 1, 2].map(with_friction);
    Peaks {
        force: loaded.each_ref().map(|(f, _)| peak_abs(f)),
        power: loaded.each_ref().map(|(_, p)| peak_abs(p)),
    }
}

/// One candidate drive of a study and its peaks per case.
#[derive(Clone, Debug, PartialEq)]
pub struct CandidateDrive {
    /// `"<motor>, eta = <ratio>"`.
    pub label: String,
    /// The drive chain.
    pub chain: DriveChain,
    /// Its [`Peaks`] for each case of the study, in the order of [`MotorStudy::cases`].
    pub peaks: Vec<Peaks>,
}

/// The result of [`run`].
#[derive(Clone, Debug, PartialEq)]
pub struct MotorStudy {
    /// The cases (Traj-I then Traj-II at every radius).
    pub cases: Vec<Case>,
    /// Every motor x ratio, motor-major, with its peaks.
    pub candidates: Vec<CandidateDrive>,
    /// The ranked sizing verdicts over every actuator of every case.
    pub selection: SelectionReport,
    /// How the drive inertia entered the forces.
    pub reflection: InertiaReflection,
}

/// Builds the candidate grid of `params`.
fn grid(params: &MotorStudyParams) -> Result<Vec<(String, DriveChain)>> {
    let belts = params
        .ratios
        .iter()
        .map(|&eta| Transmission::belt(eta, 1.0))
        .collect::<Result<Vec<_>, MotorsError>>()?;
    Ok(candidate_grid(
        &params.motors,
        &belts,
        &Actuator::Linear(params.screw.clone()),
        params.reflection,
    )?)
}

/// Runs steps 1-3 of the workflow for `params`: duty cycles of every case, every candidate's
/// peaks, and [`select`] over every actuator of every case.
///
/// # Errors
/// [`ThesisError::Parameter`](crate::ThesisError::Parameter) for an empty or non-positive radius list, a speed that is
/// not positive or fewer than 2 samples; those of the models (e.g. a radius that leaves the
/// workspace) and of [`select`].
pub fn run(params: &MotorStudyParams) -> Result<MotorStudy> {
    params.validate()?;
    let cases = cases_of(&params.radii);
    let cycles = duty_cycles_of(
        &arm(params.extra_mass)?,
        &cases,
        params.speed,
        params.samples,
    )?;
    let grid = grid(params)?;
    let pairs: Vec<(&str, &DriveChain)> = grid.iter().map(|(l, c)| (l.as_str(), c)).collect();
    let flat: Vec<DutyCycle> = cycles.iter().flatten().cloned().collect();
    let selection = select(&pairs, &flat, &params.criteria)?;
    let candidates = grid
        .into_iter()
        .map(|(label, chain)| {
            let peaks = cycles.iter().map(|c| peaks(&chain, c)).collect();
            CandidateDrive {
                label,
                chain,
                peaks,
            }
        })
        .collect();
    Ok(MotorStudy {
        cases,
        candidates,
        selection,
        reflection: params.reflection,
    })
}

/// Runs [`select`] on the eight candidates of the thesis (M1-M4 x `eta` = 2, 4/3, ideal
/// screw, [`criteria`]) over every actuator of every case of `cycles`.
///
/// # Errors
/// Those of the catalogue and of [`select`].
pub fn selection(
    cycles: &[[DutyCycle; 3]],
    reflection: InertiaReflection,
) -> Result<SelectionReport> {
    let params = MotorStudyParams {
        reflection,
        ..MotorStudyParams::thesis()?
    };
    let grid = grid(&params)?;
    let pairs: Vec<(&str, &DriveChain)> = grid.iter().map(|(l, c)| (l.as_str(), c)).collect();
    let flat: Vec<DutyCycle> = cycles.iter().flatten().cloned().collect();
    Ok(select(&pairs, &flat, &params.criteria)?)
}

/// A drive of motor `motor` (index into [`MOTORS`]) with the belt `eta` and the ideal screw.
///
/// # Errors
/// [`ThesisError::Parameter`](crate::ThesisError::Parameter) for an index outside M1-M4; those of the catalogue and
/// of [`DriveChain::new`].
pub fn drive(motor: usize, eta: f64, reflection: InertiaReflection) -> Result<DriveChain> {
    let motor = table_3_13_motors()?
        .into_iter()
        .nth(motor)
        .ok_or(ParameterError::new(
            "motor",
            motor as f64,
            "an index of M1-M4 (0 to 3)",
        ))?;
    Ok(DriveChain::new(
        motor,
        Transmission::belt(eta, 1.0)?,
        Actuator::Linear(ideal_screw()?),
    )?
    .with_inertia_reflection(reflection))
}

/// Peak actuator power (W) over the three actuators and both trajectories at `radius`, for
/// the arm carrying `extra_mass` (kg) more, through `chain`: the power that sec. 3.4.4 compares
/// with the rated power.
///
/// # Errors
/// Those of [`arm`] and [`duty_cycles`].
pub fn worst_power(
    chain: &DriveChain,
    radius: f64,
    extra_mass: f64,
    samples: usize,
) -> Result<f64> {
    let model = arm(extra_mass)?;
    let mut worst: f64 = 0.0;
    for trajectory in [TestTrajectory::I, TestTrajectory::II] {
        let cycles = duty_cycles(&model, Case { trajectory, radius }, SPEED, samples)?;
        worst = peaks(chain, &cycles)
            .power
            .into_iter()
            .fold(worst, f64::max);
    }
    Ok(worst)
}

/// Table 3.17 for one drive: peak actuator powers `[traj][radius][actuator][mass change]` (W)
/// over [`MASS_CHANGES`].
///
/// # Errors
/// Those of [`all_duty_cycles`].
pub fn payload_powers(chain: &DriveChain, samples: usize) -> Result<[[[[f64; 4]; 3]; 4]; 2]> {
    let mut out = [[[[0.0; 4]; 3]; 4]; 2];
    for (m, &dm) in MASS_CHANGES.iter().enumerate() {
        for (k, cycles) in all_duty_cycles(dm, samples)?.iter().enumerate() {
            let p = peaks(chain, cycles).power;
            for (i, &pi) in p.iter().enumerate() {
                out[k / 4][k % 4][i][m] = pi;
            }
        }
    }
    Ok(out)
}

/// Table 3.15 (`eta = 2`), rows M1-M4: per radius (order of [`RADII`]), `[F_1, F_2,
/// F_3, P_1, P_2, P_3]` of Traj-I then of Traj-II (N, W). The first radius of M1 is printed
/// "20": read 0.200.
pub const TABLE_3_15: [[[f64; 12]; 4]; 4] = [
    [
        [
            329., 136., 652., 220., 20., 650., 327., 327., 632., 220., 210., 80.,
        ],
        [
            624., 146., 658., 340., 20., 660., 625., 625., 633., 380., 340., 80.,
        ],
        [
            1155., 161., 782., 580., 20., 680., 1162., 1159., 646., 670., 580., 80.,
        ],
        [
            2187., 188., 1945., 1040., 20., 1000., 2206., 2195., 669., 1250., 1040., 80.,
        ],
    ],
    [
        [
            342., 135., 676., 220., 20., 680., 340., 340., 656., 230., 220., 80.,
        ],
        [
            648., 144., 681., 350., 20., 680., 650., 649., 649., 390., 350., 80.,
        ],
        [
            1201., 157., 852., 600., 20., 690., 1208., 1204., 657., 700., 600., 80.,
        ],
        [
            2276., 181., 2101., 1080., 20., 1070., 2294., 2284., 669., 1300., 1090., 80.,
        ],
    ],
    [
        [
            356., 134., 702., 230., 20., 700., 354., 354., 680., 230., 220., 80.,
        ],
        [
            673., 142., 705., 360., 20., 710., 675., 674., 675., 400., 370., 80.,
        ],
        [
            1248., 153., 924., 620., 20., 710., 1255., 1251., 673., 720., 630., 80.,
        ],
        [
            2367., 173., 2262., 1130., 20., 1150., 2385., 2375., 671., 1350., 1130., 80.,
        ],
    ],
    [
        [
            414., 135., 809., 250., 20., 810., 413., 413., 784., 260., 250., 90.,
        ],
        [
            778., 137., 804., 420., 20., 810., 780., 779., 789., 460., 420., 90.,
        ],
        [
            1446., 138., 1229., 720., 20., 790., 1453., 1450., 810., 820., 720., 90.,
        ],
        [
            2751., 141., 2937., 1320., 20., 1470., 2769., 2760., 854., 1540., 1320., 90.,
        ],
    ],
];

/// Table 3.16 (`eta = 4/3`), rows M3 and M4, laid out as [`TABLE_3_15`].
pub const TABLE_3_16: [[[f64; 12]; 4]; 2] = [
    [
        [
            386., 134., 757., 240., 20., 760., 384., 384., 733., 250., 240., 90.,
        ],
        [
            727., 138., 756., 390., 20., 760., 729., 728., 734., 430., 390., 90.,
        ],
        [
            1350., 145., 1081., 670., 20., 750., 1356., 1353., 743., 770., 670., 90.,
        ],
        [
            2565., 156., 2609., 1230., 20., 1310., 2582., 2573., 765., 1450., 1230., 90.,
        ],
    ],
    [
        [
            444., 138., 864., 270., 20., 860., 443., 443., 837., 280., 260., 100.,
        ],
        [
            832., 138., 855., 440., 20., 850., 834., 833., 848., 480., 440., 100.,
        ],
        [
            1547., 141., 1386., 770., 20., 830., 1555., 1551., 880., 870., 770., 100.,
        ],
        [
            2949., 147., 3285., 1420., 20., 1640., 2966., 2957., 948., 1640., 1420., 100.,
        ],
    ],
];

/// Table 3.17 (M3, `eta = 2`): `dP/dm` (W/kg) per radius, `[P_1, P_2, P_3]` of Traj-I then
/// Traj-II.
pub const TABLE_3_17_RATES: [[f64; 6]; 4] = [
    [2.33, 0.10, 10.15, 2.18, 2.20, 1.26],
    [5.02, 0.12, 10.65, 5.83, 5.01, 1.22],
    [9.53, 0.17, 11.51, 12.14, 9.50, 1.21],
    [18.14, 0.30, 16.36, 24.20, 18.18, 1.23],
];

/// Sec. 3.4.4 for M3 (`eta = 2`) at R = 0.025 m: peak power at the nominal mass (W), its
/// growth rate (W/kg) and the payload margin (kg).
pub const SECTION_3_4_4_MARGIN: [f64; 3] = [1349.0, 24.2, 10.4];

/// The thesis' row of Table 3.15/3.16 for motor `m` (index into [`MOTORS`]) at ratio index
/// `k` of [`RATIOS`], if the thesis gives one.
#[must_use]
pub fn thesis_block(m: usize, k: usize) -> Option<&'static [[f64; 12]; 4]> {
    match k {
        0 => TABLE_3_15.get(m),
        1 => m.checked_sub(2).and_then(|i| TABLE_3_16.get(i)),
        _ => None,
    }
}

/// The result of [`reproduce`].
#[derive(Clone, Debug, PartialEq)]
pub struct ThesisMotorSelection {
    /// The study of sec. 3.4.3 with eq. (3.22) as printed (Tables 3.15-3.16).
    pub printed: MotorStudy,
    /// The same with the energy-consistent reflection.
    pub energy_consistent: MotorStudy,
    /// The peaks of [`printed`](Self::printed)'s candidates (same order, per case) with the
    /// thesis' reading of the screw friction ([`peaks_with_friction`] with the `F_f` of
    /// Table 3.12): like with like for Tables 3.15-3.16.
    pub printed_with_friction: Vec<Vec<Peaks>>,
    /// Table 3.17 (M3, `eta = 2`): peak powers `[traj][radius][actuator][mass change]` (W).
    pub payload_powers: [[[[f64; 4]; 3]; 4]; 2],
    /// Table 3.17: `dP/dm` (W/kg), laid out as [`TABLE_3_17_RATES`].
    pub payload_rates: [[f64; 6]; 4],
    /// Sec. 3.4.4: the payload margin of M3 (`eta = 2`) at R = 0.025 m.
    pub margin: PayloadMargin,
}

/// Runs the thesis' chapter-3 study with `samples` samples per trajectory ([`SAMPLES`] for
/// the published run): both inertia reflections, Table 3.17 and the payload margin of M3.
///
/// # Errors
/// Those of [`run`], [`payload_powers`] and [`payload_study`].
pub fn reproduce(samples: usize) -> Result<ThesisMotorSelection> {
    let params = MotorStudyParams {
        samples,
        ..MotorStudyParams::thesis()?
    };
    let printed = run(&params)?;
    let energy_consistent = run(&MotorStudyParams {
        reflection: InertiaReflection::EnergyConsistent,
        ..params.clone()
    })?;
    let friction = BallScrew::orthoglide().friction_force();
    let cycles = duty_cycles_of(
        &arm(params.extra_mass)?,
        &printed.cases,
        params.speed,
        params.samples,
    )?;
    let printed_with_friction = printed
        .candidates
        .iter()
        .map(|c| {
            cycles
                .iter()
                .map(|cycle| peaks_with_friction(&c.chain, cycle, friction))
                .collect()
        })
        .collect();
    let m3 = drive(2, 2.0, InertiaReflection::ThesisEq322)?;
    let powers = payload_powers(&m3, samples)?;
    let mut rates = [[0.0; 6]; 4];
    for (r, row) in rates.iter_mut().enumerate() {
        for j in 0..2 {
            for i in 0..3 {
                row[3 * j + i] = power_growth_rate(&MASS_CHANGES, &powers[j][r][i])?;
            }
        }
    }
    let margin = payload_study(m3.motor().rated_power(), &MASS_CHANGES, |dm| {
        worst_power(&m3, 0.025, dm, samples)
    })?;
    Ok(ThesisMotorSelection {
        printed,
        energy_consistent,
        printed_with_friction,
        payload_powers: powers,
        payload_rates: rates,
        margin,
    })
}

fn reflection_name(reflection: InertiaReflection) -> &'static str {
    match reflection {
        InertiaReflection::ThesisEq322 => "eq. (3.22) as printed",
        InertiaReflection::EnergyConsistent => "energy-consistent",
        InertiaReflection::InForce => "in the forces",
    }
}

impl MotorStudy {
    /// Peak values `[F_1, F_2, F_3, P_1, P_2, P_3]` of candidate `c` for the Traj-I and
    /// Traj-II cases at radius index `r` (the layout of [`TABLE_3_15`]).
    fn row(&self, c: &CandidateDrive, r: usize) -> [f64; 12] {
        self.row_of(&c.peaks, r)
    }

    /// [`row`](Self::row) of the per-case peaks `peaks` (in the order of the cases).
    fn row_of(&self, peaks: &[Peaks], r: usize) -> [f64; 12] {
        let n = self.cases.len() / 2;
        let (one, two) = (peaks[r], peaks[n + r]);
        let mut out = [0.0; 12];
        for (dst, src) in out.iter_mut().zip(
            one.force
                .iter()
                .chain(&one.power)
                .chain(&two.force)
                .chain(&two.power),
        ) {
            *dst = *src;
        }
        out
    }

    /// Markdown table of the sizing verdicts: pass/fail and the margin of every check.
    fn selection_table(&self) -> String {
        let checks: Vec<Check> = self
            .selection
            .candidates
            .first()
            .map(|c| c.checks.iter().map(|r| r.check).collect())
            .unwrap_or_default();
        let mut header = vec!["candidate".to_owned(), "verdict".to_owned()];
        header.extend(checks.iter().map(|c| format!("{c:?} margin")));
        header.push("peak power [W]".to_owned());
        let rows: Vec<Vec<String>> = self
            .selection
            .candidates
            .iter()
            .map(|c| {
                let mut row = vec![
                    c.label.clone(),
                    if c.passed() { "pass" } else { "FAIL" }.to_owned(),
                ];
                row.extend(checks.iter().map(|&k| {
                    c.check(k)
                        .map_or("-".to_owned(), |r| format!("{:+.3}", r.margin))
                }));
                row.push(
                    c.check(Check::PeakPower)
                        .map_or("-".to_owned(), |r| format!("{:.0}", r.demand)),
                );
                row
            })
            .collect();
        let h: Vec<&str> = header.iter().map(String::as_str).collect();
        let mut out = markdown_table(&h, &rows);
        match self.selection.choice() {
            Some(c) => {
                let _ = writeln!(out, "\nChoice: **{}**.", c.label);
            }
            None => out.push_str("\nNo candidate passes every check.\n"),
        }
        out
    }

    /// CSV of every candidate's peaks: `candidate,trajectory,radius_m,F1_N,...,P3_W`.
    fn peaks_csv(&self) -> String {
        let mut out = String::from("candidate,trajectory,radius_m,F1_N,F2_N,F3_N,P1_W,P2_W,P3_W\n");
        for c in &self.candidates {
            for (case, p) in self.cases.iter().zip(&c.peaks) {
                let _ = writeln!(
                    out,
                    "{},{:?},{},{},{},{},{},{},{}",
                    c.label,
                    case.trajectory,
                    case.radius,
                    p.force[0],
                    p.force[1],
                    p.force[2],
                    p.power[0],
                    p.power[1],
                    p.power[2]
                );
            }
        }
        out
    }

    /// Peak actuator power against the radius, one series per candidate and trajectory.
    fn power_plot(&self, title: &str) -> Plot {
        let series = self
            .candidates
            .iter()
            .flat_map(|c| {
                [TestTrajectory::I, TestTrajectory::II].map(|traj| Series {
                    name: format!("{} Traj-{traj:?}", c.label),
                    points: self
                        .cases
                        .iter()
                        .zip(&c.peaks)
                        .filter(|(case, _)| case.trajectory == traj)
                        .map(|(case, p)| {
                            [case.radius, p.power.iter().fold(0.0, |m: f64, x| m.max(*x))]
                        })
                        .collect(),
                    style: Style::Line,
                })
            })
            .collect();
        Plot {
            title: title.to_owned(),
            x_label: "R [m]".to_owned(),
            y_label: "peak actuator power [W]".to_owned(),
            series,
        }
    }

    /// The study as a report section: the verdicts, every candidate's peaks (table and
    /// `<prefix>peaks.csv`) and the peak power against the radius (`<prefix>power.svg`).
    ///
    /// # Errors
    /// [`ThesisError::Report`](crate::ThesisError::Report) (none in practice: the file names are distinct).
    pub fn report(&self) -> Result<Report> {
        self.report_with_prefix("motors_")
    }

    fn report_with_prefix(&self, prefix: &str) -> Result<Report> {
        let mut report = Report::new();
        let name = reflection_name(self.reflection);
        let _ = writeln!(
            report.markdown,
            "### Motor selection, drive inertia by {name}\n\n{}",
            self.selection_table()
        );
        let n = self.cases.len() / 2;
        let rows: Vec<Vec<String>> = self
            .candidates
            .iter()
            .flat_map(|c| {
                (0..n).map(move |r| {
                    let mut row = vec![c.label.clone(), format!("{:.3}", self.cases[r].radius)];
                    row.extend(self.row(c, r).iter().map(|v| format!("{v:.0}")));
                    row
                })
            })
            .collect();
        let _ = writeln!(
            report.markdown,
            "\nPeak actuator forces (N) and powers (W):\n\n{}",
            markdown_table(&PEAK_HEADER, &rows)
        );
        let csv = format!("{prefix}peaks.csv");
        let svg = format!("{prefix}power.svg");
        let _ = writeln!(
            report.markdown,
            "Data: [{csv}]({csv}).\n\n![peak power]({svg})\n"
        );
        report.add_file(csv, self.peaks_csv())?;
        report.add_file(
            svg,
            self.power_plot(&format!("Peak actuator power, {name}"))
                .to_svg(900.0, 520.0),
        )?;
        Ok(report)
    }
}

const PEAK_HEADER: [&str; 14] = [
    "candidate",
    "R [m]",
    "I F1",
    "I F2",
    "I F3",
    "I P1",
    "I P2",
    "I P3",
    "II F1",
    "II F2",
    "II F3",
    "II P1",
    "II P2",
    "II P3",
];

impl ThesisMotorSelection {
    /// Tables 3.15-3.16: for each motor and ratio, our row above the thesis' row and the
    /// relative difference of each cell.
    fn tables_3_15_3_16(&self) -> String {
        let mut out = String::from(
            "### Tables 3.15-3.16: peak actuator forces (N) and powers (W), eq. (3.22) as printed\n\n\
             Rows `ours` (ideal screw, our default), `ours + F_f` (the thesis' reading: the \
             screw friction force `F_f = 2 pi e_bs M_f / p_bs` of Table 3.12 added to the \
             actuator force against the motion, `F + F_f sgn(v)`), `thesis`, and the relative \
             differences `diff` (ours) and `diff + F_f` to the thesis; `I`/`II` are \
             Traj-I/Traj-II.\n\n",
        );
        let _ = writeln!(
            out,
            "`F_f` = {:.1} N.\n",
            BallScrew::orthoglide().friction_force()
        );
        let mut header = vec!["drive", "R [m]", "row"];
        header.extend(&PEAK_HEADER[2..]);
        let mut rows = Vec::new();
        let nr = self.printed.candidates.len() / RATIOS.len().max(1);
        for m in 0..nr {
            for k in 0..RATIOS.len() {
                let Some(c) = self.printed.candidates.get(m * RATIOS.len() + k) else {
                    continue;
                };
                let thesis = thesis_block(m, k);
                let friction = self.printed_with_friction.get(m * RATIOS.len() + k);
                for (r, &radius) in RADII.iter().enumerate() {
                    let ours = self.printed.row(c, r);
                    let with_f = friction.map(|p| self.printed.row_of(p, r));
                    let values = |label: &str, v: &[f64; 12]| {
                        let mut row = vec![String::new(), String::new(), label.to_owned()];
                        row.extend(v.iter().map(|v| format!("{v:.0}")));
                        row
                    };
                    let diffs = |label: &str, v: &[f64; 12], t: &[f64; 12]| {
                        let mut row = vec![String::new(), String::new(), label.to_owned()];
                        row.extend(v.iter().zip(t).map(|(o, t)| relative_difference(*o, *t)));
                        row
                    };
                    let mut first = values("ours", &ours);
                    first[0].clone_from(&c.label);
                    first[1] = format!("{radius:.3}");
                    rows.push(first);
                    if let Some(f) = &with_f {
                        rows.push(values("ours + F_f", f));
                    }
                    if let Some(t) = thesis {
                        rows.push(values("thesis", &t[r]));
                        rows.push(diffs("diff", &ours, &t[r]));
                        if let Some(f) = &with_f {
                            rows.push(diffs("diff + F_f", f, &t[r]));
                        }
                    }
                }
            }
        }
        out.push_str(&markdown_table(&header, &rows));
        out
    }

    /// The power check of sec. 3.4.3.5 under both readings of the screw friction: per
    /// candidate, the peak actuator power over every actuator and case, ours, ours with
    /// `F_f`, the thesis' (largest power cell of its rows of Tables 3.15-3.16) and the rated
    /// power.
    fn friction_power_table(&self) -> String {
        let worst = |peaks: &[Peaks]| peaks.iter().flat_map(|p| p.power).fold(0.0_f64, f64::max);
        let nr = RATIOS.len().max(1);
        let rows: Vec<Vec<String>> = self
            .printed
            .candidates
            .iter()
            .zip(&self.printed_with_friction)
            .enumerate()
            .map(|(i, (c, f))| {
                let rated = c.chain.motor().rated_power();
                let (ours, with_f) = (worst(&c.peaks), worst(f));
                let thesis = thesis_block(i / nr, i % nr).map(|t| {
                    t.iter()
                        .flat_map(|row| [row[3], row[4], row[5], row[9], row[10], row[11]])
                        .fold(0.0_f64, f64::max)
                });
                let verdict = |p: f64| if p <= rated { "pass" } else { "FAIL" };
                vec![
                    c.label.clone(),
                    format!("{ours:.0} ({})", verdict(ours)),
                    format!("{with_f:.0} ({})", verdict(with_f)),
                    thesis.map_or("-".to_owned(), |t| format!("{t:.0} ({})", verdict(t))),
                    format!("{rated:.0}"),
                ]
            })
            .collect();
        format!(
            "\nPeak actuator power over all cases against the rated power (eq. 3.22 as \
             printed), under both readings of the screw friction:\n\n{}",
            markdown_table(
                &[
                    "candidate",
                    "ours [W]",
                    "ours + F_f [W]",
                    "thesis [W]",
                    "rated [W]"
                ],
                &rows
            )
        )
    }

    /// Table 3.17 and the payload margin of sec. 3.4.4, ours beside the thesis.
    fn table_3_17(&self) -> String {
        let mut out = String::from(
            "### Table 3.17: growth of the peak power with the wrist mass, M3, eta = 2\n\n",
        );
        let header = [
            "R [m]",
            "trajectory",
            "actuator",
            "P at dm = 0/5/10/15 kg [W]",
            "dP/dm ours [W/kg]",
            "dP/dm thesis [W/kg]",
            "diff",
        ];
        let mut rows = Vec::new();
        for (r, &radius) in RADII.iter().enumerate() {
            for (j, traj) in ["I", "II"].iter().enumerate() {
                for i in 0..3 {
                    let p = &self.payload_powers[j][r][i];
                    let (ours, thesis) = (
                        self.payload_rates[r][3 * j + i],
                        TABLE_3_17_RATES[r][3 * j + i],
                    );
                    rows.push(vec![
                        format!("{radius:.3}"),
                        (*traj).to_owned(),
                        format!("{}", i + 1),
                        format!("{:.0}/{:.0}/{:.0}/{:.0}", p[0], p[1], p[2], p[3]),
                        format!("{ours:.2}"),
                        format!("{thesis:.2}"),
                        relative_difference(ours, thesis),
                    ]);
                }
            }
        }
        out.push_str(&markdown_table(&header, &rows));
        let m = &self.margin;
        let [p, rate, extra] = SECTION_3_4_4_MARGIN;
        let margin_rows = vec![
            vec![
                "peak power at dm = 0 [W]".to_owned(),
                format!("{:.0}", m.base_power),
                format!("{p:.0}"),
                relative_difference(m.base_power, p),
            ],
            vec![
                "dP/dm [W/kg]".to_owned(),
                format!("{:.2}", m.rate),
                format!("{rate:.1}"),
                relative_difference(m.rate, rate),
            ],
            vec![
                "payload margin [kg]".to_owned(),
                format!("{:.1}", m.extra_mass),
                format!("{extra:.1}"),
                relative_difference(m.extra_mass, extra),
            ],
        ];
        let _ = writeln!(
            out,
            "\nSec. 3.4.4, M3 (eta = 2) at R = 0.025 m:\n\n{}",
            markdown_table(&["quantity", "ours", "thesis", "diff"], &margin_rows)
        );
        out
    }

    /// Peak `F_1` of Traj-I against the radius for each motor at `eta = 2`: ours and Table
    /// 3.15, one series each.
    fn force_plot(&self) -> Plot {
        let mut series = Vec::new();
        for (m, name) in MOTORS.iter().enumerate() {
            let Some(c) = self.printed.candidates.get(m * RATIOS.len()) else {
                continue;
            };
            series.push(Series {
                name: format!("{name} ours"),
                points: RADII
                    .iter()
                    .enumerate()
                    .map(|(r, &radius)| [radius, self.printed.row(c, r)[0]])
                    .collect(),
                style: Style::Line,
            });
            series.push(Series {
                name: format!("{name} Table 3.15"),
                points: RADII
                    .iter()
                    .zip(&TABLE_3_15[m])
                    .map(|(&radius, t)| [radius, t[0]])
                    .collect(),
                style: Style::Highlight,
            });
        }
        Plot {
            title: "Traj-I peak F_1, eta = 2 (Table 3.15)".to_owned(),
            x_label: "R [m]".to_owned(),
            y_label: "peak |F_1| [N]".to_owned(),
            series,
        }
    }

    /// The chapter-3 report: Tables 3.15-3.17 ours beside the thesis, the sizing verdicts
    /// under both reflections, the data as CSV and two figures.
    ///
    /// # Errors
    /// [`ThesisError::Report`](crate::ThesisError::Report) (none in practice: the file names are distinct).
    pub fn report(&self) -> Result<Report> {
        let mut report = Report::new();
        report.markdown.push_str(
            "## Chapter 3: motor selection of the Orthoglide 5-axis (sec. 3.4.3-3.4.4)\n\n\
             Model: arm of Table 3.11 (not the thesis' model of Guegan 2003), ideal ball screw \
             of Table 3.12, motors M1-M4 of Table 3.13; see `docs/validation/motor_selection.md`.\n\n",
        );
        report.markdown.push_str(&self.tables_3_15_3_16());
        report.markdown.push_str(&self.friction_power_table());
        report
            .markdown
            .push_str("\n![Traj-I peak F_1](ch3_fig_force_table_3_15.svg)\n\n");
        report.add_file(
            "ch3_fig_force_table_3_15.svg",
            self.force_plot().to_svg(900.0, 520.0),
        )?;
        report.append(self.printed.report_with_prefix("ch3_printed_")?)?;
        report.append(self.energy_consistent.report_with_prefix("ch3_energy_")?)?;
        report.markdown.push_str(&self.table_3_17());
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ThesisError;

    #[test]
    fn invalid_parameters_are_named() {
        let mut params = MotorStudyParams::thesis().unwrap();
        params.samples = 1;
        assert!(matches!(
            run(&params),
            Err(ThesisError::Parameter(ParameterError {
                name: "samples",
                ..
            }))
        ));
        params.samples = 10;
        params.radii = vec![0.1, -0.2];
        assert!(matches!(
            run(&params),
            Err(ThesisError::Parameter(ParameterError { name: "radii", .. }))
        ));
        assert!(drive(4, 2.0, InertiaReflection::ThesisEq322).is_err());
    }

    /// The report of a small study holds one series per candidate and trajectory.
    #[test]
    fn report_plots_every_candidate() {
        let mut params = MotorStudyParams::thesis().unwrap();
        params.radii = vec![0.1, 0.05];
        params.samples = 40;
        let study = run(&params).unwrap();
        let report = study.report().unwrap();
        let svg = report
            .files
            .iter()
            .find(|f| f.name.ends_with(".svg"))
            .unwrap();
        assert_eq!(
            svg.contents.matches("class=\"series\"").count(),
            2 * study.candidates.len()
        );
        assert_eq!(study.candidates.len(), 8);
    }
}
