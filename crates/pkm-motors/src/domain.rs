//! The domains of the physical parameters of motors and drives: finite ranges, wider than any
//! motor, screw or gearbox sold, outside which the sizing arithmetic (reflected inertias
//! `eta^2 J`, speeds `eta omega`, powers `tau omega`, copper losses `R (tau / K_t)^2`)
//! overflows or vanishes. Constructors check every parameter against its domain and name it
//! in the error, so that an extreme value fails where it enters. This crate depends on no
//! other `pkm` crate, hence its own constants (the length domain is that of the mechanisms'
//! geometry, `pkm_kinematics::parameter::LENGTH_DOMAIN_M`).

use crate::error::{MotorsError, Result};

/// The domain of a length of a drive (a ball screw's diameter and length, its lead in m per
/// revolution), in m: from a nanometre to a thousand kilometres. Outside it the
/// transmission factor `2 pi / p_bs` and the screw's inertia `pi d l r^4 / 2` overflow or
/// vanish.
pub const LENGTH_DOMAIN_M: (f64, f64) = (1e-9, 1e6);

/// The domain of a motor torque (continuous, peak), in N m: from a micronewton metre
/// (watch motors) to `1e6` N m (the largest torque motors are near `1e5`).
pub const TORQUE_DOMAIN_NM: (f64, f64) = (1e-6, 1e6);

/// The domain of a motor speed (rated, maximum), in rad/s: from `1e-3` rad/s to `1e5` rad/s
/// (about 955 000 rpm, above any spindle).
pub const SPEED_DOMAIN_RAD_PER_S: (f64, f64) = (1e-3, 1e5);

/// The domain of a rotor inertia, in kg m^2: from `1e-12` (micro motors are near `1e-9`) to
/// `1e3`.
pub const ROTOR_INERTIA_DOMAIN_KG_M2: (f64, f64) = (1e-12, 1e3);

/// The domain of an inertia that may be absent (a transmission's, a coupling's, a load's),
/// in kg m^2: from 0 to `1e3`.
pub const INERTIA_DOMAIN_KG_M2: (f64, f64) = (0.0, 1e3);

/// The domain of a rated power, in W: from a milliwatt to 100 MW.
pub const POWER_DOMAIN_W: (f64, f64) = (1e-3, 1e8);

/// The domain of a supply voltage, in V: from a millivolt to 100 kV.
pub const VOLTAGE_DOMAIN_V: (f64, f64) = (1e-3, 1e5);

/// The domain of a torque constant `K_t` (N m/A) or a back-EMF constant `K_e` (V s/rad):
/// from `1e-6` to `1e3`.
pub const MOTOR_CONSTANT_DOMAIN: (f64, f64) = (1e-6, 1e3);

/// The domain of a winding resistance, in ohm: from 0 (superconducting) to `1e6`.
pub const RESISTANCE_DOMAIN_OHM: (f64, f64) = (0.0, 1e6);

/// The domain of a winding inductance, in H: from 0 to `1e3`.
pub const INDUCTANCE_DOMAIN_H: (f64, f64) = (0.0, 1e3);

/// `value` if it lies in `domain` (closed), else the error naming `name` with `reason`.
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter (NaN is never within).
pub fn ensure_within(
    name: &'static str,
    value: f64,
    (min, max): (f64, f64),
    reason: &'static str,
) -> Result<f64> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(MotorsError::InvalidParameter {
            name,
            value,
            reason,
        })
    }
}

/// Checks that a length lies in [`LENGTH_DOMAIN_M`].
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_length(name: &'static str, value: f64) -> Result<f64> {
    ensure_within(
        name,
        value,
        LENGTH_DOMAIN_M,
        "must be a length between 1e-9 m and 1e6 m",
    )
}

/// Checks that a torque lies in [`TORQUE_DOMAIN_NM`].
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_torque(name: &'static str, value: f64) -> Result<f64> {
    ensure_within(
        name,
        value,
        TORQUE_DOMAIN_NM,
        "must be a torque between 1e-6 N m and 1e6 N m",
    )
}

/// Checks that a speed lies in [`SPEED_DOMAIN_RAD_PER_S`].
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_speed(name: &'static str, value: f64) -> Result<f64> {
    ensure_within(
        name,
        value,
        SPEED_DOMAIN_RAD_PER_S,
        "must be a speed between 1e-3 rad/s and 1e5 rad/s",
    )
}

/// Checks that an inertia that may be absent lies in [`INERTIA_DOMAIN_KG_M2`].
///
/// # Errors
/// [`MotorsError::InvalidParameter`] naming the parameter.
pub fn ensure_inertia(name: &'static str, value: f64) -> Result<f64> {
    ensure_within(
        name,
        value,
        INERTIA_DOMAIN_KG_M2,
        "must be an inertia between 0 and 1e3 kg m^2",
    )
}
