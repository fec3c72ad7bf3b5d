//! Payload margin: how peak power grows with extra platform mass and how much mass a motor can
//! still carry (sec. 3.4.4, Tables 3.17-3.18).

use crate::error::{MotorsError, Result, ensure_finite, ensure_finite_result, ensure_positive};

/// Power growth of one actuator with the platform mass and the mass it can still carry.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PayloadMargin {
    /// Peak power at the first mass change of the study (W), normally `dm = 0`.
    pub base_power: f64,
    /// Average rate of change of peak power `dP/dm` (W/kg): the least-squares slope over the
    /// mass changes (for the thesis' evenly spaced, nearly linear data it is the `dP/dm`
    /// column of Tables 3.17-3.18).
    pub rate: f64,
    /// Rated power of the motor (W).
    pub rated_power: f64,
    /// Extra mass the motor can still carry, `(P_rated - P_base) / rate` (kg); negative when
    /// the motor is already short of power, `+inf` when the power does not grow with mass.
    pub extra_mass: f64,
}

/// Least-squares slope of `power` (W) against `mass` (kg): the average rate of change of
/// power of Tables 3.17-3.18 (W/kg).
///
/// # Errors
/// [`MotorsError::LengthMismatch`], [`MotorsError::TooFewSamples`] (fewer than two masses),
/// [`MotorsError::NonFinite`], [`MotorsError::InvalidParameter`] when all masses are equal,
/// or [`MotorsError::Overflow`] when the slope overflows.
pub fn power_growth_rate(mass: &[f64], power: &[f64]) -> Result<f64> {
    let n = mass.len();
    if power.len() != n {
        return Err(MotorsError::LengthMismatch {
            what: "power",
            expected: n,
            found: power.len(),
        });
    }
    if n < 2 {
        return Err(MotorsError::TooFewSamples {
            found: n,
            required: 2,
        });
    }
    ensure_finite("mass", mass)?;
    ensure_finite("power", power)?;
    let nf = n as f64;
    let mm = mass.iter().sum::<f64>() / nf;
    let pm = power.iter().sum::<f64>() / nf;
    let sxx: f64 = mass.iter().map(|m| (m - mm) * (m - mm)).sum();
    if sxx == 0.0 {
        return Err(MotorsError::InvalidParameter {
            name: "mass",
            value: mm,
            reason: "the mass changes must not all be equal",
        });
    }
    let sxy: f64 = mass
        .iter()
        .zip(power)
        .map(|(m, p)| (m - mm) * (p - pm))
        .sum();
    // masses or powers near f64::MAX overflow the sums
    let rate = sxy / sxx;
    ensure_finite_result("power growth rate", &[rate])?;
    Ok(rate)
}

/// Payload margin of a motor of rated power `rated_power` (W) from its peak powers `power`
/// (W) at the mass changes `mass` (kg): the rate of [`power_growth_rate`] and the extra mass
/// `(P_rated - P(mass[0])) / rate` (sec. 3.4.4: `251 / 24.2 = 10.4 kg` for M3).
///
/// # Errors
/// As [`power_growth_rate`], and [`MotorsError::InvalidParameter`] for a rated power that is
/// not finite and > 0.
pub fn payload_margin(rated_power: f64, mass: &[f64], power: &[f64]) -> Result<PayloadMargin> {
    ensure_positive("rated_power", rated_power)?;
    let rate = power_growth_rate(mass, power)?;
    let base_power = power[0];
    let spare = rated_power - base_power;
    let extra_mass = if rate > 0.0 {
        // a rated power near f64::MAX overflows the margin
        let m = spare / rate;
        ensure_finite_result("payload margin", &[m])?;
        m
    } else if spare >= 0.0 {
        f64::INFINITY
    } else {
        f64::NEG_INFINITY
    };
    Ok(PayloadMargin {
        base_power,
        rate,
        rated_power,
        extra_mass,
    })
}

/// Runs a payload study: evaluates the peak power at every mass change with `peak_power`
/// (typically: add `dm` to the platform of a dynamic model, run the trajectories, take the
/// peak actuator power) and returns the margin of [`payload_margin`].
///
/// # Errors
/// The first error of `peak_power`, then those of [`payload_margin`].
pub fn payload_study<E>(
    rated_power: f64,
    mass: &[f64],
    mut peak_power: impl FnMut(f64) -> std::result::Result<f64, E>,
) -> std::result::Result<PayloadMargin, E>
where
    E: From<MotorsError>,
{
    let power = mass
        .iter()
        .map(|&dm| peak_power(dm))
        .collect::<std::result::Result<Vec<_>, E>>()?;
    Ok(payload_margin(rated_power, mass, &power)?)
}
