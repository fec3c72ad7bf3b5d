//! Motor data sheets: mechanical ratings, electric constants, gearmotors.

use crate::domain::{
    INDUCTANCE_DOMAIN_H, MOTOR_CONSTANT_DOMAIN, POWER_DOMAIN_W, RESISTANCE_DOMAIN_OHM,
    ROTOR_INERTIA_DOMAIN_KG_M2, VOLTAGE_DOMAIN_V, ensure_speed, ensure_torque, ensure_within,
};
use crate::drive::{Actuator, DriveChain};
use crate::error::{MotorsError, Result, ensure_efficiency, ensure_positive};
use crate::transmission::{Transmission, TransmissionKind, TransmissionSpec};

/// Converts a speed in revolutions per minute to rad/s.
#[must_use]
pub fn rpm_to_rad_per_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0
}

/// Converts a speed in rad/s to revolutions per minute.
#[must_use]
pub fn rad_per_s_to_rpm(omega: f64) -> f64 {
    omega * 60.0 / std::f64::consts::TAU
}

/// Unchecked electric constants of a brushless (synchronous) servomotor, as written in a data
/// sheet converted to SI; [`ElectricConstants::new`] checks them.
///
/// The electric model (eqs. 4.4-4.9, 4.23) is written per phase: `I` is the rms phase current,
/// `V_e` the rms phase back-EMF, `R` and `L` the phase (line-to-neutral) resistance and
/// inductance. Data sheets often give line-to-line values: for a star winding, divide `R_LL`
/// and `L_LL` by 2 and `K_E,LL` by `sqrt(3)`.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct ElectricSpec {
    /// Torque constant `K_t` (N m/A), eq. (4.4): `I = tau / K_t`.
    pub torque_constant: f64,
    /// Back-EMF constant `K_e` (V s/rad), eq. (4.5): `V_e = K_e omega`.
    pub back_emf_constant: f64,
    /// Phase resistance `R` (ohm), eq. (4.6).
    pub resistance: f64,
    /// Phase inductance `L` (H), eq. (4.7); may be 0.
    pub inductance: f64,
    /// Number of phases, the factor of eq. (4.23) (3 for the thesis' motors).
    pub phases: u32,
}

/// Validated electric constants of a motor (see [`ElectricSpec`] for the meaning of each).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ElectricSpec", into = "ElectricSpec")
)]
pub struct ElectricConstants {
    spec: ElectricSpec,
}

impl ElectricConstants {
    /// Checks the constants against their domains ([`MOTOR_CONSTANT_DOMAIN`] for `K_t` and
    /// `K_e`, [`RESISTANCE_DOMAIN_OHM`], [`INDUCTANCE_DOMAIN_H`]) and at least one phase.
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] naming the first offending constant.
    pub fn new(spec: ElectricSpec) -> Result<Self> {
        let constant = "must lie between 1e-6 and 1e3 (N m/A or V s/rad)";
        ensure_within(
            "torque_constant",
            spec.torque_constant,
            MOTOR_CONSTANT_DOMAIN,
            constant,
        )?;
        ensure_within(
            "back_emf_constant",
            spec.back_emf_constant,
            MOTOR_CONSTANT_DOMAIN,
            constant,
        )?;
        ensure_within(
            "resistance",
            spec.resistance,
            RESISTANCE_DOMAIN_OHM,
            "must lie between 0 and 1e6 ohm",
        )?;
        ensure_within(
            "inductance",
            spec.inductance,
            INDUCTANCE_DOMAIN_H,
            "must lie between 0 and 1e3 H",
        )?;
        if spec.phases == 0 {
            return Err(MotorsError::InvalidParameter {
                name: "phases",
                value: 0.0,
                reason: "a motor has at least one phase",
            });
        }
        Ok(Self { spec })
    }

    /// Torque constant `K_t` (N m/A).
    #[must_use]
    pub fn torque_constant(&self) -> f64 {
        self.spec.torque_constant
    }

    /// Back-EMF constant `K_e` (V s/rad).
    #[must_use]
    pub fn back_emf_constant(&self) -> f64 {
        self.spec.back_emf_constant
    }

    /// Phase resistance `R` (ohm).
    #[must_use]
    pub fn resistance(&self) -> f64 {
        self.spec.resistance
    }

    /// Phase inductance `L` (H).
    #[must_use]
    pub fn inductance(&self) -> f64 {
        self.spec.inductance
    }

    /// Number of phases (the factor 3 of eq. 4.23).
    #[must_use]
    pub fn phases(&self) -> u32 {
        self.spec.phases
    }

    /// `phases * K_e / K_t`: the ratio of electromotive power `phases * V_e I` (eqs. 4.8,
    /// 4.23) to mechanical power `tau omega`.
    ///
    /// It is 1 for a consistent data set (for a sinusoidal 3-phase machine with rms
    /// quantities, `K_t = 3 K_e`); a value far from 1 means the constants were copied with
    /// inconsistent conventions (line-to-line against phase, peak against rms) and the energy
    /// of eq. (4.10) will not balance the mechanical work.
    #[must_use]
    pub fn power_balance_ratio(&self) -> f64 {
        f64::from(self.spec.phases) * self.spec.back_emf_constant / self.spec.torque_constant
    }
}

impl TryFrom<ElectricSpec> for ElectricConstants {
    type Error = MotorsError;
    fn try_from(spec: ElectricSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<ElectricConstants> for ElectricSpec {
    fn from(c: ElectricConstants) -> Self {
        c.spec
    }
}

/// Unchecked data sheet of a servomotor in SI units; [`Motor::new`] checks it.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct MotorSpec {
    /// Model name (e.g. `"MPP0923D"`).
    pub name: String,
    /// Rated (nominal) speed (rad/s); the speed `V_m` of eq. (3.25).
    pub rated_speed: f64,
    /// Maximum speed (rad/s), `>= rated_speed`.
    pub max_speed: f64,
    /// Rated or continuous (stall) torque (N m): the bound of the RMS torque check.
    pub continuous_torque: f64,
    /// Peak (maximum) torque (N m), `>= continuous_torque`.
    pub peak_torque: f64,
    /// Rotor moment of inertia `I_rotor` (kg m^2), eq. (3.21).
    pub rotor_inertia: f64,
    /// Rated power (W): the bound of the peak power check (sec. 3.4.3.5).
    pub rated_power: f64,
    /// Supply voltage (V), if known.
    pub voltage: Option<f64>,
    /// Electric constants for the energy model (eqs. 4.4-4.11), if known.
    pub electric: Option<ElectricSpec>,
    /// Where the data come from (a table of the thesis, a data sheet, "assumed: ...").
    pub source: String,
}

/// A validated motor data sheet (see [`MotorSpec`] for the meaning of each field).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "MotorSpec", into = "MotorSpec")
)]
pub struct Motor {
    spec: MotorSpec,
    electric: Option<ElectricConstants>,
}

impl Motor {
    /// Checks a data sheet: speeds, torques, rotor inertia, power and voltage within their
    /// domains ([`SPEED_DOMAIN_RAD_PER_S`](crate::SPEED_DOMAIN_RAD_PER_S),
    /// [`TORQUE_DOMAIN_NM`](crate::TORQUE_DOMAIN_NM),
    /// [`ROTOR_INERTIA_DOMAIN_KG_M2`], [`POWER_DOMAIN_W`], [`VOLTAGE_DOMAIN_V`]),
    /// `max_speed >= rated_speed`, `peak_torque >= continuous_torque`, valid electric
    /// constants.
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] naming the offending value.
    pub fn new(spec: MotorSpec) -> Result<Self> {
        ensure_speed("rated_speed", spec.rated_speed)?;
        ensure_speed("max_speed", spec.max_speed)?;
        if spec.max_speed < spec.rated_speed {
            return Err(MotorsError::InvalidParameter {
                name: "max_speed",
                value: spec.max_speed,
                reason: "must be >= rated_speed",
            });
        }
        ensure_torque("continuous_torque", spec.continuous_torque)?;
        ensure_torque("peak_torque", spec.peak_torque)?;
        if spec.peak_torque < spec.continuous_torque {
            return Err(MotorsError::InvalidParameter {
                name: "peak_torque",
                value: spec.peak_torque,
                reason: "must be >= continuous_torque",
            });
        }
        ensure_within(
            "rotor_inertia",
            spec.rotor_inertia,
            ROTOR_INERTIA_DOMAIN_KG_M2,
            "must be an inertia between 1e-12 and 1e3 kg m^2",
        )?;
        ensure_within(
            "rated_power",
            spec.rated_power,
            POWER_DOMAIN_W,
            "must be a power between 1e-3 W and 1e8 W",
        )?;
        if let Some(v) = spec.voltage {
            ensure_within(
                "voltage",
                v,
                VOLTAGE_DOMAIN_V,
                "must be a voltage between 1e-3 V and 1e5 V",
            )?;
        }
        let electric = spec
            .electric
            .clone()
            .map(ElectricConstants::new)
            .transpose()?;
        Ok(Self { spec, electric })
    }

    /// Model name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// Rated speed (rad/s).
    #[must_use]
    pub fn rated_speed(&self) -> f64 {
        self.spec.rated_speed
    }

    /// Maximum speed (rad/s).
    #[must_use]
    pub fn max_speed(&self) -> f64 {
        self.spec.max_speed
    }

    /// Continuous (rated) torque (N m).
    #[must_use]
    pub fn continuous_torque(&self) -> f64 {
        self.spec.continuous_torque
    }

    /// Peak torque (N m).
    #[must_use]
    pub fn peak_torque(&self) -> f64 {
        self.spec.peak_torque
    }

    /// Rotor inertia (kg m^2).
    #[must_use]
    pub fn rotor_inertia(&self) -> f64 {
        self.spec.rotor_inertia
    }

    /// Rated power (W).
    #[must_use]
    pub fn rated_power(&self) -> f64 {
        self.spec.rated_power
    }

    /// Supply voltage (V), if known.
    #[must_use]
    pub fn voltage(&self) -> Option<f64> {
        self.spec.voltage
    }

    /// Where the data come from.
    #[must_use]
    pub fn source(&self) -> &str {
        &self.spec.source
    }

    /// Electric constants, if the data sheet has them.
    #[must_use]
    pub fn electric(&self) -> Option<&ElectricConstants> {
        self.electric.as_ref()
    }

    /// Electric constants, or the error the energy model reports without them.
    ///
    /// # Errors
    /// [`MotorsError::MissingElectricConstants`] naming the motor.
    pub fn require_electric(&self) -> Result<&ElectricConstants> {
        self.electric
            .as_ref()
            .ok_or_else(|| MotorsError::MissingElectricConstants {
                motor: self.spec.name.clone(),
            })
    }

    /// The data sheet this motor was built from.
    #[must_use]
    pub fn spec(&self) -> &MotorSpec {
        &self.spec
    }
}

impl TryFrom<MotorSpec> for Motor {
    type Error = MotorsError;
    fn try_from(spec: MotorSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<Motor> for MotorSpec {
    fn from(m: Motor) -> Self {
        m.spec
    }
}

/// Which shaft a gearmotor's catalogue inertia refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum InertiaSide {
    /// The motor (input, high-speed) shaft.
    Motor,
    /// The output (low-speed) shaft: divided by `ratio^2` to get the motor-side inertia.
    Output,
}

/// Unchecked data sheet of a gearmotor: a motor with a built-in reduction (e.g. the FFA 20-80
/// harmonic drive of Table 3.7), whose torques are given at the output shaft and speeds at the
/// motor shaft, as in Table 3.7.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct GearmotorSpec {
    /// Model name.
    pub name: String,
    /// Built-in reduction ratio `eta` (motor speed / output speed), > 0.
    pub ratio: f64,
    /// Efficiency of the built-in reduction, in `(0, 1]`.
    pub efficiency: f64,
    /// Rated speed of the motor shaft (rad/s).
    pub rated_speed: f64,
    /// Maximum speed of the motor shaft (rad/s).
    pub max_speed: f64,
    /// Continuous torque at the output shaft (N m).
    pub output_continuous_torque: f64,
    /// Maximum torque at the output shaft (N m).
    pub output_peak_torque: f64,
    /// Moment of inertia (kg m^2), referred to `inertia_side`.
    pub inertia: f64,
    /// Which shaft `inertia` refers to.
    pub inertia_side: InertiaSide,
    /// Rated power (W).
    pub rated_power: f64,
    /// Supply voltage (V), if known.
    pub voltage: Option<f64>,
    /// Electric constants of the motor, if known.
    pub electric: Option<ElectricSpec>,
    /// Where the data come from.
    pub source: String,
}

/// A validated gearmotor: an equivalent [`Motor`] (motor-side ratings) and its built-in
/// [`Transmission`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "GearmotorSpec", into = "GearmotorSpec")
)]
pub struct Gearmotor {
    spec: GearmotorSpec,
    motor: Motor,
    gear: Transmission,
}

impl Gearmotor {
    /// Checks the data sheet and splits it into motor and reduction.
    ///
    /// The motor-side torques are the output torques divided by `ratio * efficiency` (the
    /// motor must also cover the gear losses); the motor-side inertia is `inertia /
    /// ratio^2` when it is given at the output.
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] naming the offending value.
    pub fn new(spec: GearmotorSpec) -> Result<Self> {
        let ratio = ensure_positive("ratio", spec.ratio)?;
        let efficiency = ensure_efficiency("efficiency", spec.efficiency)?;
        let inertia = ensure_positive("inertia", spec.inertia)?;
        let rotor_inertia = match spec.inertia_side {
            InertiaSide::Motor => inertia,
            InertiaSide::Output => inertia / (ratio * ratio),
        };
        let motor = Motor::new(MotorSpec {
            name: spec.name.clone(),
            rated_speed: spec.rated_speed,
            max_speed: spec.max_speed,
            continuous_torque: spec.output_continuous_torque / (ratio * efficiency),
            peak_torque: spec.output_peak_torque / (ratio * efficiency),
            rotor_inertia,
            rated_power: spec.rated_power,
            voltage: spec.voltage,
            electric: spec.electric.clone(),
            source: spec.source.clone(),
        })?;
        let gear = Transmission::new(TransmissionSpec {
            kind: TransmissionKind::Gearbox,
            ratio,
            efficiency,
            inertia: 0.0,
        })?;
        Ok(Self { spec, motor, gear })
    }

    /// Model name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// The equivalent motor (motor-side ratings).
    #[must_use]
    pub fn motor(&self) -> &Motor {
        &self.motor
    }

    /// The built-in reduction.
    #[must_use]
    pub fn gear(&self) -> &Transmission {
        &self.gear
    }

    /// Continuous torque at the output shaft (N m).
    #[must_use]
    pub fn output_continuous_torque(&self) -> f64 {
        self.spec.output_continuous_torque
    }

    /// Maximum torque at the output shaft (N m).
    #[must_use]
    pub fn output_peak_torque(&self) -> f64 {
        self.spec.output_peak_torque
    }

    /// Rated output speed (rad/s): motor rated speed / ratio.
    #[must_use]
    pub fn output_rated_speed(&self) -> f64 {
        self.spec.rated_speed / self.spec.ratio
    }

    /// Maximum output speed (rad/s): motor maximum speed / ratio.
    #[must_use]
    pub fn output_max_speed(&self) -> f64 {
        self.spec.max_speed / self.spec.ratio
    }

    /// A drive chain of this gearmotor: its equivalent motor, its built-in reduction followed
    /// by `after` (a further belt or gearbox, if any), and `actuator` (usually
    /// [`Actuator::Rotary`], whose unit is then the output shaft's: rad/s and N m).
    ///
    /// # Errors
    /// The errors of [`DriveChain::new`].
    pub fn drive_chain(
        &self,
        after: Option<&Transmission>,
        actuator: Actuator,
    ) -> Result<DriveChain> {
        let transmission = match after {
            Some(t) => self.gear.then(t),
            None => self.gear.clone(),
        };
        DriveChain::new(self.motor.clone(), transmission, actuator)
    }

    /// The data sheet this gearmotor was built from.
    #[must_use]
    pub fn spec(&self) -> &GearmotorSpec {
        &self.spec
    }
}

impl TryFrom<GearmotorSpec> for Gearmotor {
    type Error = MotorsError;
    fn try_from(spec: GearmotorSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<Gearmotor> for GearmotorSpec {
    fn from(g: Gearmotor) -> Self {
        g.spec
    }
}
