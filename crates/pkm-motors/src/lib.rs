#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod ball_screw;
pub mod catalogue;
pub mod domain;
pub mod drive;
pub mod duty_cycle;
pub mod electric;
pub mod error;
pub mod motor;
pub mod payload;
pub mod sizing;
pub mod transmission;

pub use ball_screw::{BallScrew, BallScrewSpec};
pub use catalogue::{Catalogue, Entry};
pub use domain::{
    INDUCTANCE_DOMAIN_H, INERTIA_DOMAIN_KG_M2, LENGTH_DOMAIN_M, MOTOR_CONSTANT_DOMAIN,
    POWER_DOMAIN_W, RESISTANCE_DOMAIN_OHM, ROTOR_INERTIA_DOMAIN_KG_M2, SPEED_DOMAIN_RAD_PER_S,
    TORQUE_DOMAIN_NM, VOLTAGE_DOMAIN_V,
};
pub use drive::{Actuator, DriveChain, InertiaReflection, MotorDemand, MotorMap, MotorState};
pub use duty_cycle::DutyCycle;
pub use electric::{EnergyBreakdown, PowerTerms, Regeneration};
pub use error::{MotorsError, Result};
pub use motor::{
    ElectricConstants, ElectricSpec, Gearmotor, GearmotorSpec, InertiaSide, Motor, MotorSpec,
    rad_per_s_to_rpm, rpm_to_rad_per_s,
};
pub use payload::{PayloadMargin, payload_margin, payload_study, power_growth_rate};
pub use sizing::{
    CandidateReport, Check, CheckResult, SelectionReport, SizingCriteria, candidate_grid, select,
    size,
};
pub use transmission::{RATIO_DOMAIN, Transmission, TransmissionKind, TransmissionSpec};
