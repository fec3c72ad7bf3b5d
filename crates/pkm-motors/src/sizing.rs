//! Sizing checks of a drive for a set of duty cycles, and the ranking of candidates
//! (sec. 3.4.3.4-3.4.3.5).
//!
//! Every check compares a *demand* with a *limit* and reports the relative margin `(limit -
//! demand) / limit` (positive: passes; 0.25 means 25 % of the limit is left). Over several duty
//! cycles, the demand is the worst one and the report says which cycle it came from.

use crate::drive::{Actuator, DriveChain, InertiaReflection, MotorDemand};
use crate::duty_cycle::DutyCycle;
use crate::error::{MotorsError, Result, ensure_finite_result, ensure_positive};
use crate::motor::Motor;
use crate::transmission::Transmission;

/// One sizing check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Check {
    /// Eq. (3.23): `factor * I_rotor >= I_load / eta^2` (load inertia reflected to the motor).
    ReflectedInertia,
    /// Eq. (3.24): `factor * I_rotor >= I_load` (direct comparison, a rough size test).
    DirectInertia,
    /// Eq. (3.25): the actuator speed at the motor's rated speed covers the required speed.
    OutputSpeed,
    /// Peak motor speed against the maximum speed.
    MaxSpeed,
    /// Peak motor torque against the peak torque.
    PeakTorque,
    /// RMS motor torque over each cycle against the continuous torque (standard practice; not
    /// in the thesis).
    RmsTorque,
    /// Peak motor shaft power `|tau omega|` against the rated power (sec. 3.4.3.5, Tables
    /// 3.15-3.16).
    PeakPower,
}

impl Check {
    /// Every check, in the order of the report.
    pub const ALL: [Check; 7] = [
        Check::ReflectedInertia,
        Check::DirectInertia,
        Check::OutputSpeed,
        Check::MaxSpeed,
        Check::PeakTorque,
        Check::RmsTorque,
        Check::PeakPower,
    ];

    /// The quantity the check compares, as an error names it.
    #[must_use]
    pub fn quantity(self) -> &'static str {
        match self {
            Self::ReflectedInertia => "reflected inertia",
            Self::DirectInertia => "load inertia",
            Self::OutputSpeed => "output speed",
            Self::MaxSpeed => "peak motor speed",
            Self::PeakTorque => "peak motor torque",
            Self::RmsTorque => "RMS motor torque",
            Self::PeakPower => "peak motor power",
        }
    }
}

/// Settings of the sizing checks.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SizingCriteria {
    /// Factor on the rotor inertia in (3.23)-(3.24): 1.5 in the thesis.
    pub inertia_factor: f64,
    /// Actuator speed the drive must reach (m/s or rad/s) for [`Check::OutputSpeed`]; `None`:
    /// the peak `|velocity|` of the duty cycles (the thesis requires 1 m/s).
    pub required_speed: Option<f64>,
    /// Which checks to run.
    pub checks: Vec<Check>,
}

impl Default for SizingCriteria {
    /// The thesis' factor 1.5, the duty cycles' own peak speed, every check.
    fn default() -> Self {
        Self {
            inertia_factor: 1.5,
            required_speed: None,
            checks: Check::ALL.to_vec(),
        }
    }
}

/// Outcome of one check.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CheckResult {
    /// Which check.
    pub check: Check,
    /// Worst demand over the duty cycles (SI unit of the check).
    pub demand: f64,
    /// The limit it is compared with.
    pub limit: f64,
    /// `(limit - demand) / limit`.
    pub margin: f64,
    /// `demand <= limit`.
    pub passed: bool,
    /// Index of the duty cycle with the worst demand (`None` for the inertia checks, which do
    /// not depend on the motion).
    pub worst_cycle: Option<usize>,
}

/// Every check of one candidate drive.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CandidateReport {
    /// The candidate's label.
    pub label: String,
    /// One result per requested check, in the order of [`SizingCriteria::checks`].
    pub checks: Vec<CheckResult>,
}

impl CandidateReport {
    /// True when every check passes.
    #[must_use]
    pub fn passed(&self) -> bool {
        self.checks.iter().all(|c| c.passed)
    }

    /// The smallest margin (the binding check); `+inf` without checks.
    #[must_use]
    pub fn worst_margin(&self) -> f64 {
        self.checks
            .iter()
            .map(|c| c.margin)
            .fold(f64::INFINITY, f64::min)
    }

    /// The result of one check, if it was run.
    #[must_use]
    pub fn check(&self, check: Check) -> Option<&CheckResult> {
        self.checks.iter().find(|c| c.check == check)
    }
}

/// Candidates ranked: those passing every check first, then by decreasing worst margin.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SelectionReport {
    /// The ranked candidates; the first is the choice.
    pub candidates: Vec<CandidateReport>,
}

impl SelectionReport {
    /// The best candidate if it passes every check.
    #[must_use]
    pub fn choice(&self) -> Option<&CandidateReport> {
        self.candidates.first().filter(|c| c.passed())
    }
}

fn result(check: Check, demand: f64, limit: f64, worst_cycle: Option<usize>) -> CheckResult {
    CheckResult {
        check,
        demand,
        limit,
        margin: (limit - demand) / limit,
        passed: demand <= limit,
        worst_cycle,
    }
}

/// Index and value of the largest `f(cycle)`.
fn worst(values: impl Iterator<Item = f64>) -> (Option<usize>, f64) {
    values
        .enumerate()
        .fold((None, f64::NEG_INFINITY), |(bi, bv), (i, v)| {
            if v > bv { (Some(i), v) } else { (bi, bv) }
        })
}

fn peak_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// RMS of a piecewise-linear series over its time span (exact for the interpolant).
fn rms(t: &[f64], v: &[f64]) -> f64 {
    let n = t.len().min(v.len());
    if n < 2 {
        return v.first().map_or(0.0, |x| x.abs());
    }
    let sq: f64 = (0..n - 1)
        .map(|k| (t[k + 1] - t[k]) * (v[k] * v[k] + v[k] * v[k + 1] + v[k + 1] * v[k + 1]) / 3.0)
        .sum();
    (sq / (t[n - 1] - t[0])).sqrt()
}

/// Runs the checks of `criteria` on one drive for a set of duty cycles.
///
/// # Errors
/// [`MotorsError::Empty`] without duty cycles; [`MotorsError::InvalidParameter`] for an
/// inertia factor or required speed that is not finite and > 0; [`MotorsError::Overflow`]
/// naming the check whose demand or margin overflows.
pub fn size(
    label: &str,
    chain: &DriveChain,
    cycles: &[DutyCycle],
    criteria: &SizingCriteria,
) -> Result<CandidateReport> {
    if cycles.is_empty() {
        return Err(MotorsError::Empty {
            what: "duty cycles",
        });
    }
    let factor = ensure_positive("inertia_factor", criteria.inertia_factor)?;
    if let Some(v) = criteria.required_speed {
        ensure_positive("required_speed", v)?;
    }
    let motor = chain.motor();
    let demands: Vec<MotorDemand> = cycles.iter().map(|c| chain.demand(c)).collect();
    let eta = chain.transmission().ratio();
    let inertia_limit = factor * motor.rotor_inertia();
    let checks = criteria
        .checks
        .iter()
        .map(|&check| match check {
            Check::ReflectedInertia => result(
                check,
                chain.load_inertia() / (eta * eta),
                inertia_limit,
                None,
            ),
            Check::DirectInertia => result(check, chain.load_inertia(), inertia_limit, None),
            Check::OutputSpeed => {
                let limit = chain.output_speed(motor.rated_speed());
                match criteria.required_speed {
                    Some(v) => result(check, v, limit, None),
                    None => {
                        let (i, v) = worst(cycles.iter().map(|c| peak_abs(c.velocity())));
                        result(check, v, limit, i)
                    }
                }
            }
            Check::MaxSpeed => {
                let (i, v) = worst(demands.iter().map(|d| peak_abs(&d.speed)));
                result(check, v, motor.max_speed(), i)
            }
            Check::PeakTorque => {
                let (i, v) = worst(demands.iter().map(|d| peak_abs(&d.torque)));
                result(check, v, motor.peak_torque(), i)
            }
            Check::RmsTorque => {
                let (i, v) = worst(demands.iter().map(|d| rms(&d.t, &d.torque)));
                result(check, v, motor.continuous_torque(), i)
            }
            Check::PeakPower => {
                let (i, v) = worst(demands.iter().map(|d| peak_abs(&d.motor_power)));
                result(check, v, motor.rated_power(), i)
            }
        })
        .collect::<Vec<CheckResult>>();
    // a finite duty cycle of huge forces or speeds can overflow a demand
    for c in &checks {
        ensure_finite_result(c.check.quantity(), &[c.demand, c.margin])?;
    }
    Ok(CandidateReport {
        label: label.to_owned(),
        checks,
    })
}

/// Sizes every candidate `(label, drive)` for the same duty cycles and ranks them: passing
/// candidates first, then by decreasing worst margin, then by label.
///
/// # Errors
/// [`MotorsError::Empty`] without candidates or duty cycles, and the errors of [`size`].
pub fn select(
    candidates: &[(&str, &DriveChain)],
    cycles: &[DutyCycle],
    criteria: &SizingCriteria,
) -> Result<SelectionReport> {
    if candidates.is_empty() {
        return Err(MotorsError::Empty { what: "candidates" });
    }
    let mut reports = candidates
        .iter()
        .map(|(label, chain)| size(label, chain, cycles, criteria))
        .collect::<Result<Vec<_>>>()?;
    reports.sort_by(|a, b| {
        b.passed()
            .cmp(&a.passed())
            .then(b.worst_margin().total_cmp(&a.worst_margin()))
            .then_with(|| a.label.cmp(&b.label))
    });
    Ok(SelectionReport {
        candidates: reports,
    })
}

/// Every combination of a motor and a transmission on the same actuator stage, labelled
/// `"<motor>, eta = <ratio>"`: the candidates of sec. 3.4.3 (four motors, `eta = 2` and
/// `4/3`). Use it with [`select`] through `(label.as_str(), &chain)` pairs.
///
/// # Errors
/// [`MotorsError::Empty`] without motors or transmissions, and the errors of
/// [`DriveChain::new`].
pub fn candidate_grid(
    motors: &[Motor],
    transmissions: &[Transmission],
    actuator: &Actuator,
    reflection: InertiaReflection,
) -> Result<Vec<(String, DriveChain)>> {
    if motors.is_empty() {
        return Err(MotorsError::Empty { what: "motors" });
    }
    if transmissions.is_empty() {
        return Err(MotorsError::Empty {
            what: "transmissions",
        });
    }
    motors
        .iter()
        .flat_map(|m| transmissions.iter().map(move |t| (m, t)))
        .map(|(m, t)| {
            let chain = DriveChain::new(m.clone(), t.clone(), actuator.clone())?
                .with_inertia_reflection(reflection);
            Ok((format!("{}, eta = {:.3}", m.name(), t.ratio()), chain))
        })
        .collect()
}
