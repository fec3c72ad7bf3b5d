//! The shared parameter error and its validation helpers.
//!
//! Every `pkm` crate above this one validates its parameters once, at construction, with the
//! helpers of this module, and wraps the [`ParameterError`] they return in its own error
//! enum with `#[from]` (`KinematicsError::Parameter`, `StiffnessError::Parameter`, ...), so
//! that a rejected parameter reads the same wherever it was rejected and a caller can match
//! it in one way: `Err(E::Parameter(ParameterError { name: "L_b", .. }))`.

use thiserror::Error;

/// A parameter out of its domain: which one, the rejected value and the condition it
/// violates. Raised by constructors; fix the named parameter and build again.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
#[error("invalid parameter `{name}` = {value}: {reason}")]
pub struct ParameterError {
    /// Name of the parameter as in the thesis or the documentation (e.g. `"L_b"`, `"eta"`).
    pub name: &'static str,
    /// The rejected value, in the parameter's SI unit (a count is given as a float).
    pub value: f64,
    /// Which condition it violates (e.g. `"must be finite and > 0"`).
    pub reason: &'static str,
}

impl ParameterError {
    /// The error for parameter `name` of value `value`, which violates `reason`.
    #[must_use]
    pub const fn new(name: &'static str, value: f64, reason: &'static str) -> Self {
        Self {
            name,
            value,
            reason,
        }
    }
}

/// `value` if it is finite and strictly positive.
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_positive(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::new(name, value, "must be finite and > 0"))
    }
}

/// `value` if it is finite and `>= 0`.
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_non_negative(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::new(name, value, "must be finite and >= 0"))
    }
}

/// `value` if it lies in the closed `domain` `(min, max)`, else the error naming `name`
/// with `reason` (the domain in words).
fn within(
    name: &'static str,
    value: f64,
    (min, max): (f64, f64),
    reason: &'static str,
) -> Result<f64, ParameterError> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(ParameterError::new(name, value, reason))
    }
}

/// The domain of a length of a machine's geometry, in m: from a nanometre to a thousand
/// kilometres. Outside it the products and squares of the kinematic models (areas,
/// `L^2 - d^2` under a square root, Jacobian entries times lengths) leave the range where
/// `f64` keeps the ratios the models need, or overflow; the constructors of the mechanisms
/// reject such lengths where they enter, with the length's own name.
pub const LENGTH_DOMAIN_M: (f64, f64) = (1e-9, 1e6);

/// `value` if it is a length within [`LENGTH_DOMAIN_M`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
///
/// ```
/// use pkm_kinematics::parameter::ensure_length;
/// assert_eq!(ensure_length("L_b", 0.62), Ok(0.62));
/// assert!(ensure_length("r", 1e300).is_err());
/// assert!(ensure_length("r", 0.0).is_err());
/// ```
pub fn ensure_length(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        LENGTH_DOMAIN_M,
        "must be a length between 1e-9 m and 1e6 m",
    )
}

/// `value` if it is zero (an absent offset, a massless bar's radius) or a length within
/// [`LENGTH_DOMAIN_M`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_length_or_zero(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value == 0.0 {
        Ok(value)
    } else {
        within(
            name,
            value,
            LENGTH_DOMAIN_M,
            "must be 0 or a length between 1e-9 m and 1e6 m",
        )
    }
}

/// The domain of a mass, in kg: from zero (a massless link) to a thousand tonnes. Sums of
/// masses, `m v^2` and `m g` stay far from overflow for every speed, acceleration and
/// length of their domains.
pub const MASS_DOMAIN_KG: (f64, f64) = (0.0, 1e6);

/// `value` if it is a mass within [`MASS_DOMAIN_KG`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
///
/// ```
/// use pkm_kinematics::parameter::ensure_mass;
/// assert_eq!(ensure_mass("slider_mass", 0.34), Ok(0.34));
/// assert!(ensure_mass("slider_mass", f64::MAX).is_err());
/// assert!(ensure_mass("slider_mass", -1.0).is_err());
/// ```
pub fn ensure_mass(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        MASS_DOMAIN_KG,
        "must be a mass between 0 kg and 1e6 kg",
    )
}

/// The domain of a moment of inertia (a diagonal entry of an inertia tensor, or a rotor's
/// inertia), in kg m^2: from zero to `1e6` (a thousand tonnes at a metre).
pub const INERTIA_DOMAIN_KG_M2: (f64, f64) = (0.0, 1e6);

/// `value` if it is a moment of inertia within [`INERTIA_DOMAIN_KG_M2`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_inertia(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        INERTIA_DOMAIN_KG_M2,
        "must be a moment of inertia between 0 and 1e6 kg m^2",
    )
}

/// The domain of an elastic modulus (Young's or shear modulus), in Pa: from `1e3` (soft
/// gels) to `1e18`, far above any material (diamond: about `1.2e12`) so that convergence
/// studies can make links nearly rigid. Section stiffnesses `E A / L` and `E I / L^3` of
/// lengths in [`LENGTH_DOMAIN_M`] then stay finite (below `1e80`).
pub const MODULUS_DOMAIN_PA: (f64, f64) = (1e3, 1e18);

/// `value` if it is an elastic modulus within [`MODULUS_DOMAIN_PA`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_modulus(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        MODULUS_DOMAIN_PA,
        "must be a modulus between 1e3 Pa and 1e18 Pa",
    )
}

/// The domain of a lumped stiffness (an actuator's or a joint's), in N/m or N m/rad: from
/// `1e-3` to `1e15`. Its compliance `1/k` and the products with lengths squared of the
/// stiffness models stay finite.
pub const STIFFNESS_DOMAIN: (f64, f64) = (1e-3, 1e15);

/// `value` if it is a stiffness within [`STIFFNESS_DOMAIN`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_stiffness(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        STIFFNESS_DOMAIN,
        "must be a stiffness between 1e-3 and 1e15 (N/m or N m/rad)",
    )
}

/// The domain of a density, in kg/m^3: from `1e-3` (a thin gas) to `1e5` (four times
/// osmium).
pub const DENSITY_DOMAIN_KG_PER_M3: (f64, f64) = (1e-3, 1e5);

/// `value` if it is a density within [`DENSITY_DOMAIN_KG_PER_M3`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_density(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        DENSITY_DOMAIN_KG_PER_M3,
        "must be a density between 1e-3 and 1e5 kg/m^3",
    )
}

/// The domain of a speed (a path speed or a joint-rate limit), in m/s or rad/s: from
/// `1e-9` to `1e4`. A path of a length in [`LENGTH_DOMAIN_M`] at such a speed lasts a
/// duration whose samples can be counted (and budgeted, [`crate::trajectory::MAX_SAMPLES`]).
pub const SPEED_DOMAIN: (f64, f64) = (1e-9, 1e4);

/// `value` if it is a speed within [`SPEED_DOMAIN`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_speed(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        SPEED_DOMAIN,
        "must be a speed between 1e-9 and 1e4 (m/s or rad/s)",
    )
}

/// The domain of an acceleration magnitude (a profile's acceleration, gravity's norm), in
/// m/s^2 or rad/s^2: from zero to `1e6` (a hundred thousand g).
pub const ACCELERATION_DOMAIN: (f64, f64) = (0.0, 1e6);

/// `value` if it is an acceleration magnitude within [`ACCELERATION_DOMAIN`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_acceleration(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        ACCELERATION_DOMAIN,
        "must be an acceleration between 0 and 1e6 (m/s^2 or rad/s^2)",
    )
}

/// The domain of a duration or a time step, in s: from a nanosecond to `1e9` s (thirty
/// years).
pub const TIME_DOMAIN_S: (f64, f64) = (1e-9, 1e9);

/// `value` if it is a duration within [`TIME_DOMAIN_S`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_time(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        TIME_DOMAIN_S,
        "must be a duration between 1e-9 s and 1e9 s",
    )
}

/// The domain of a force component or a torque (a load, a wrench, a motor torque), in N or
/// N m, either sign: `|value| <= 1e9`. Products with lengths, lever arms and Jacobian
/// entries stay finite.
pub const FORCE_DOMAIN: (f64, f64) = (-1e9, 1e9);

/// `value` if it is a force component or a torque within [`FORCE_DOMAIN`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_force(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        FORCE_DOMAIN,
        "must be a force or torque between -1e9 and 1e9 (N or N m)",
    )
}

/// The domain of an angle (an arc angle, an orientation, a range), in rad, either sign:
/// `|value| <= 1e3` (about 160 turns). Beyond it `sin` and `cos` lose the digits the models
/// need.
pub const ANGLE_DOMAIN_RAD: (f64, f64) = (-1e3, 1e3);

/// `value` if it is an angle within [`ANGLE_DOMAIN_RAD`].
///
/// # Errors
/// [`ParameterError`] naming the parameter.
pub fn ensure_angle(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    within(
        name,
        value,
        ANGLE_DOMAIN_RAD,
        "must be an angle between -1e3 rad and 1e3 rad",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each domain check accepts both ends of its domain and rejects values just beyond
    /// them, NaN and the infinities, naming the parameter.
    #[test]
    fn domains_accept_their_ends_and_reject_beyond() {
        type Check = fn(&'static str, f64) -> Result<f64, ParameterError>;
        let checks: [(Check, (f64, f64)); 11] = [
            (ensure_length, LENGTH_DOMAIN_M),
            (ensure_mass, MASS_DOMAIN_KG),
            (ensure_inertia, INERTIA_DOMAIN_KG_M2),
            (ensure_modulus, MODULUS_DOMAIN_PA),
            (ensure_stiffness, STIFFNESS_DOMAIN),
            (ensure_density, DENSITY_DOMAIN_KG_PER_M3),
            (ensure_speed, SPEED_DOMAIN),
            (ensure_acceleration, ACCELERATION_DOMAIN),
            (ensure_time, TIME_DOMAIN_S),
            (ensure_force, FORCE_DOMAIN),
            (ensure_angle, ANGLE_DOMAIN_RAD),
        ];
        for (check, (min, max)) in checks {
            assert_eq!(check("q", min), Ok(min));
            assert_eq!(check("q", max), Ok(max));
            let below = if min == 0.0 {
                -1e-300
            } else {
                min - min.abs() * 1e-9
            };
            for bad in [below, max * (1.0 + 1e-9), f64::NAN, f64::INFINITY, f64::MAX] {
                let e = check("q", bad).unwrap_err();
                assert_eq!(e.name, "q");
                assert!(e.value.is_nan() || e.value == bad);
            }
        }
    }

    /// Each helper accepts its domain and rejects its complement, NaN and the infinities,
    /// naming the parameter and the value.
    #[test]
    fn helpers_accept_their_domain_and_name_what_they_reject() {
        assert_eq!(ensure_positive("L", 0.5), Ok(0.5));
        assert_eq!(ensure_non_negative("L", 0.0), Ok(0.0));
        for bad in [0.0, -1.0, f64::INFINITY] {
            let e = ensure_positive("L", bad).unwrap_err();
            assert_eq!((e.name, e.value), ("L", bad));
        }
        for bad in [-1e-12, f64::NEG_INFINITY, f64::NAN] {
            assert!(ensure_non_negative("m", bad).is_err());
        }
        assert!(ensure_positive("L", f64::NAN).is_err());
        assert_eq!(
            ParameterError::new("r", -1.0, "must be finite and > 0").to_string(),
            "invalid parameter `r` = -1: must be finite and > 0"
        );
    }
}
