//! Drive chains: from actuator-side motion and force to motor speed and torque.

use crate::ball_screw::BallScrew;
use crate::domain::ensure_inertia;
use crate::duty_cycle::DutyCycle;
use crate::electric::{EnergyBreakdown, energy_unchecked};
use crate::error::{Result, ensure_finite, ensure_finite_result};
use crate::motor::Motor;
use crate::transmission::Transmission;

/// The last stage of a drive chain, which sets the actuator-side unit.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Actuator {
    /// A prismatic actuator driven by a ball screw: actuator velocity in m/s, force in N.
    Linear(BallScrew),
    /// A revolute actuator at the transmission output: rad/s and N m. `load_inertia` (kg
    /// m^2, >= 0) is the inertia of the output parts that belong to the drive (the analogue of
    /// the screw's `I_bs`, reflected by `1/eta^2` in eq. 3.21).
    Rotary {
        /// Inertia of the drive's output-side parts (kg m^2).
        load_inertia: f64,
    },
}

/// How the inertia of the drive's own rotating parts enters the actuator force.
///
/// The thesis reflects it to the motor shaft as `I_mr = I_rotor + I_coupling + I_bs/eta^2`
/// (eq. 3.21), then writes the equivalent actuator mass as `M_a = v^2 I_mr` (eq. 3.22), `v =
/// 2 pi / p_bs`. The kinetic energy of rotor and screw, `(I_rotor omega_m^2 + I_bs omega_s^2)/2`
/// with `omega_m = eta v xdot` and `omega_s = v xdot`, gives instead `M_a = (eta v)^2 I_mr`.
/// The two differ by `eta^2`, and they move in opposite directions with `eta`: with (3.22) as
/// printed a smaller reduction increases the actuator inertia, which is what Tables 3.15-3.16
/// show (see `docs/validation/motors.md`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum InertiaReflection {
    /// `M_a = (eta v)^2 I_mr`: consistent with the kinetic energy of the drive (default).
    /// The motor torque gets `I_mr * omega_m_dot`.
    #[default]
    EnergyConsistent,
    /// `M_a = v^2 I_mr`, eq. (3.22) as printed and as used for Tables 3.15-3.16; only for
    /// reproducing the thesis. `M_a * xddot` is added to the actuator force.
    ThesisEq322,
    /// The duty cycle's forces already contain the drive's inertia (e.g. the dynamic model
    /// added `M_a` to the moving masses): nothing is added.
    InForce,
}

/// Motor-side and actuator-side demand of one duty cycle through a drive chain.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MotorDemand {
    /// Time instants (s), those of the duty cycle.
    pub t: Vec<f64>,
    /// Motor speed `omega_m` (rad/s).
    pub speed: Vec<f64>,
    /// Motor acceleration (rad/s^2).
    pub acceleration: Vec<f64>,
    /// Motor torque `tau` (N m): load through the efficiencies, friction and drive inertia.
    pub torque: Vec<f64>,
    /// Actuator force including the drive inertia as the [`InertiaReflection`] puts it
    /// there (N or N m).
    pub actuator_force: Vec<f64>,
    /// Actuator-side mechanical power `actuator_force * velocity` (W): the "actuator power"
    /// of Tables 3.15-3.17.
    pub actuator_power: Vec<f64>,
    /// Motor shaft power `tau * omega_m` (W).
    pub motor_power: Vec<f64>,
}

/// A motor, a speed reduction and an actuator stage: maps actuator-side motion and force to
/// motor speed and torque (sec. 3.4.3.3).
///
/// For a sample with actuator velocity `xdot`, acceleration `xddot` and force `F`:
///
/// * motor speed `omega_m = k xdot`, with `k = eta v` (linear, `v = 2 pi / p_bs`) or `k =
///   eta` (rotary); the actuator speed for a motor speed is eq. (3.25);
/// * torque at the screw shaft `tau_s = F / (v e_bs) + M_f sgn(xdot)` when the screw is
///   driven (`F xdot >= 0`, motoring) and `F e_bs / v + M_f sgn(xdot)` when it back-drives the
///   motor (generating); rotary: `tau_s = F`;
/// * motor torque `tau = tau_s / (eta e_t)` (motoring) or `tau_s e_t / eta` (generating),
///   plus the inertia term of the chosen [`InertiaReflection`].
///
/// The inertial torques of the drive's own parts are not reduced by the efficiencies; holding
/// (`xdot = 0`) is treated as motoring, the conservative side.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RawDriveChain")
)]
pub struct DriveChain {
    motor: Motor,
    transmission: Transmission,
    actuator: Actuator,
    coupling_inertia: f64,
    reflection: InertiaReflection,
}

impl DriveChain {
    /// A drive chain with a null coupling inertia (as in sec. 3.4.3.3) and the
    /// energy-consistent inertia reflection.
    ///
    /// # Errors
    /// [`crate::MotorsError::InvalidParameter`] for a rotary `load_inertia` outside
    /// [`INERTIA_DOMAIN_KG_M2`](crate::INERTIA_DOMAIN_KG_M2).
    pub fn new(motor: Motor, transmission: Transmission, actuator: Actuator) -> Result<Self> {
        if let Actuator::Rotary { load_inertia } = actuator {
            ensure_inertia("load_inertia", load_inertia)?;
        }
        Ok(Self {
            motor,
            transmission,
            actuator,
            coupling_inertia: 0.0,
            reflection: InertiaReflection::default(),
        })
    }

    /// Sets the coupling inertia `I_coupling` of eq. (3.21) (kg m^2, motor side).
    ///
    /// # Errors
    /// [`crate::MotorsError::InvalidParameter`] for a value outside
    /// [`INERTIA_DOMAIN_KG_M2`](crate::INERTIA_DOMAIN_KG_M2).
    pub fn with_coupling_inertia(mut self, inertia: f64) -> Result<Self> {
        self.coupling_inertia = ensure_inertia("coupling_inertia", inertia)?;
        Ok(self)
    }

    /// Sets how the drive inertia enters the actuator force.
    #[must_use]
    pub fn with_inertia_reflection(mut self, reflection: InertiaReflection) -> Self {
        self.reflection = reflection;
        self
    }

    /// The motor.
    #[must_use]
    pub fn motor(&self) -> &Motor {
        &self.motor
    }

    /// The speed reduction.
    #[must_use]
    pub fn transmission(&self) -> &Transmission {
        &self.transmission
    }

    /// The actuator stage.
    #[must_use]
    pub fn actuator(&self) -> &Actuator {
        &self.actuator
    }

    /// The inertia reflection convention.
    #[must_use]
    pub fn inertia_reflection(&self) -> InertiaReflection {
        self.reflection
    }

    /// Screw (or output) angular speed per unit of actuator speed: `v = 2 pi / p_bs` (rad/m)
    /// for a ball screw, 1 for a rotary actuator.
    #[must_use]
    pub fn stage_factor(&self) -> f64 {
        match &self.actuator {
            Actuator::Linear(screw) => screw.transmission_factor(),
            Actuator::Rotary { .. } => 1.0,
        }
    }

    /// Motor speed per unit of actuator speed, `k = eta v` (rad/m) or `eta`.
    #[must_use]
    pub fn kinematic_ratio(&self) -> f64 {
        self.transmission.ratio() * self.stage_factor()
    }

    /// Inertia of the load-side parts of the drive (kg m^2): the screw's `I_bs` or the rotary
    /// `load_inertia`.
    #[must_use]
    pub fn load_inertia(&self) -> f64 {
        match &self.actuator {
            Actuator::Linear(screw) => screw.inertia(),
            Actuator::Rotary { load_inertia } => *load_inertia,
        }
    }

    /// Inertia reflected to the motor shaft, eq. (3.21): `I_mr = I_rotor + I_coupling +
    /// I_transmission + I_load / eta^2` (kg m^2).
    #[must_use]
    pub fn reflected_inertia(&self) -> f64 {
        let eta = self.transmission.ratio();
        self.motor.rotor_inertia()
            + self.coupling_inertia
            + self.transmission.inertia()
            + self.load_inertia() / (eta * eta)
    }

    /// Equivalent actuator inertia `M_a` (kg or kg m^2) under the chosen convention:
    /// `(eta v)^2 I_mr` (energy-consistent), `v^2 I_mr` (eq. 3.22 as printed) or 0 (already in
    /// the force).
    #[must_use]
    pub fn actuator_inertia(&self) -> f64 {
        let i_mr = self.reflected_inertia();
        match self.reflection {
            InertiaReflection::EnergyConsistent => self.kinematic_ratio().powi(2) * i_mr,
            InertiaReflection::ThesisEq322 => self.stage_factor().powi(2) * i_mr,
            InertiaReflection::InForce => 0.0,
        }
    }

    /// Actuator speed reached at motor speed `omega_m` (rad/s), eq. (3.25): `V_out = V_m p_bs
    /// / (60 eta)` with `V_m` in rpm, i.e. `omega_m / k` (m/s or rad/s).
    #[must_use]
    pub fn output_speed(&self, omega_m: f64) -> f64 {
        omega_m / self.kinematic_ratio()
    }

    /// Motor speed, acceleration and torque for one sample (rad/s, rad/s^2, N m), and the
    /// actuator force with the drive inertia added as the convention says; inputs in the
    /// actuator-side units of [`DutyCycle`].
    ///
    /// # Errors
    /// [`crate::MotorsError::NonFinite`] for a NaN or infinite input.
    pub fn motor_state(&self, xdot: f64, xddot: f64, force: f64) -> Result<MotorState> {
        self.motor_map().motor_state(xdot, xddot, force)
    }

    /// The per-sample map of [`DriveChain::motor_state`] with its constants computed once, for
    /// loops over many samples (a duty cycle, a placed path).
    #[must_use]
    pub fn motor_map(&self) -> MotorMap {
        let (e_s, friction) = match &self.actuator {
            Actuator::Linear(screw) => (screw.efficiency(), screw.friction_torque()),
            Actuator::Rotary { .. } => (1.0, 0.0),
        };
        let k = self.kinematic_ratio();
        let (force_inertia, rotor_inertia) = match self.reflection {
            InertiaReflection::EnergyConsistent => (0.0, self.reflected_inertia() * k),
            InertiaReflection::ThesisEq322 => (self.actuator_inertia(), 0.0),
            InertiaReflection::InForce => (0.0, 0.0),
        };
        MotorMap {
            k,
            v: self.stage_factor(),
            eta: self.transmission.ratio(),
            e_t: self.transmission.efficiency(),
            e_s,
            friction,
            force_inertia,
            rotor_inertia,
            actuator_inertia: self.actuator_inertia(),
        }
    }

    /// Motor and actuator demand over a duty cycle.
    #[must_use]
    pub fn demand(&self, cycle: &DutyCycle) -> MotorDemand {
        let n = cycle.len();
        let mut d = MotorDemand {
            t: cycle.t().to_vec(),
            speed: Vec::with_capacity(n),
            acceleration: Vec::with_capacity(n),
            torque: Vec::with_capacity(n),
            actuator_force: Vec::with_capacity(n),
            actuator_power: Vec::with_capacity(n),
            motor_power: Vec::with_capacity(n),
        };
        let coef = self.motor_map();
        for ((&xd, &xdd), &f) in cycle
            .velocity()
            .iter()
            .zip(cycle.acceleration())
            .zip(cycle.force())
        {
            let s = coef.state(xd, xdd, f);
            d.speed.push(s.speed);
            d.acceleration.push(s.acceleration);
            d.torque.push(s.torque);
            d.actuator_force.push(s.actuator_force);
            d.actuator_power.push(s.actuator_force * xd);
            d.motor_power.push(s.torque * s.speed);
        }
        d
    }

    /// Electric energy of the motor over a duty cycle, eqs. (4.4)-(4.10) and (4.23), from the
    /// motor torque and speed of [`DriveChain::demand`].
    ///
    /// # Errors
    /// [`crate::MotorsError::MissingElectricConstants`] when the motor's data sheet has no
    /// electric constants.
    pub fn electric_energy(&self, cycle: &DutyCycle) -> Result<EnergyBreakdown> {
        let c = self.motor.require_electric()?;
        let d = self.demand(cycle);
        Ok(energy_unchecked(c, &d.t, &d.torque, &d.speed))
    }
}

/// Motor-side state of one sample (see [`DriveChain::motor_state`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MotorState {
    /// Motor speed (rad/s).
    pub speed: f64,
    /// Motor acceleration (rad/s^2).
    pub acceleration: f64,
    /// Motor torque (N m).
    pub torque: f64,
    /// Actuator force with the drive inertia as the convention puts it (N or N m).
    pub actuator_force: f64,
}

/// The serialized form of a [`DriveChain`], checked on deserialization.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct RawDriveChain {
    motor: Motor,
    transmission: Transmission,
    actuator: Actuator,
    coupling_inertia: f64,
    reflection: InertiaReflection,
}

#[cfg(feature = "serde")]
impl TryFrom<RawDriveChain> for DriveChain {
    type Error = crate::MotorsError;
    fn try_from(r: RawDriveChain) -> Result<Self> {
        Ok(DriveChain::new(r.motor, r.transmission, r.actuator)?
            .with_coupling_inertia(r.coupling_inertia)?
            .with_inertia_reflection(r.reflection))
    }
}

/// The per-sample map of [`DriveChain::motor_state`] with the drive's constants computed
/// once ([`DriveChain::motor_map`]; see the model in [`DriveChain`]'s doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorMap {
    /// Motor speed per actuator speed.
    k: f64,
    /// Screw (or output) speed per actuator speed.
    v: f64,
    /// Transmission ratio.
    eta: f64,
    /// Transmission efficiency.
    e_t: f64,
    /// Screw efficiency (1 for a rotary actuator).
    e_s: f64,
    /// Screw friction moment (N m).
    friction: f64,
    /// Drive inertia added to the force that goes through the efficiencies (eq. 3.22 reading).
    force_inertia: f64,
    /// Motor torque per unit actuator acceleration, outside the efficiencies.
    rotor_inertia: f64,
    /// `M_a` of the chosen convention, for the reported actuator force.
    actuator_inertia: f64,
}

impl MotorMap {
    /// [`DriveChain::motor_state`] of the drive this map was made from.
    ///
    /// # Errors
    /// [`crate::MotorsError::NonFinite`] for a NaN or infinite input.
    pub fn motor_state(&self, xdot: f64, xddot: f64, force: f64) -> Result<MotorState> {
        ensure_finite(
            "motor_state input (velocity, acceleration, force)",
            &[xdot, xddot, force],
        )?;
        let state = self.state(xdot, xddot, force);
        // finite but huge motions overflow the motor side
        ensure_finite_result(
            "motor state (speed, acceleration, torque, force)",
            &[
                state.speed,
                state.acceleration,
                state.torque,
                state.actuator_force,
            ],
        )?;
        Ok(state)
    }

    /// The map for inputs known to be finite.
    fn state(&self, xdot: f64, xddot: f64, force: f64) -> MotorState {
        let load = force + self.force_inertia * xddot;
        let screw_load = if load * xdot >= 0.0 {
            load / (self.v * self.e_s)
        } else {
            load * self.e_s / self.v
        };
        let friction = if xdot == 0.0 {
            0.0
        } else {
            self.friction * xdot.signum()
        };
        let tau_s = screw_load + friction;
        let tau_load = if tau_s * xdot >= 0.0 {
            tau_s / (self.eta * self.e_t)
        } else {
            tau_s * self.e_t / self.eta
        };
        MotorState {
            speed: self.k * xdot,
            acceleration: self.k * xddot,
            torque: tau_load + self.rotor_inertia * xddot,
            actuator_force: force + self.actuator_inertia * xddot,
        }
    }
}
