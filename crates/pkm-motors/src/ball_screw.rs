//! Ball screws: the rotary-to-linear stage of a prismatic actuator (Table 3.12).

use std::f64::consts::{PI, TAU};

use crate::domain::ensure_length;
use crate::error::{MotorsError, Result, ensure_efficiency, ensure_non_negative, ensure_positive};

/// Unchecked parameters of a ball screw; [`BallScrew::new`] checks them.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct BallScrewSpec {
    /// Diameter (m), `2 r_bs`.
    pub diameter: f64,
    /// Length `l_bs` (m).
    pub length: f64,
    /// Lead `p_bs` (m per revolution; the "pitch" of Table 3.12 for a single-start screw).
    pub lead: f64,
    /// Material density `d_bs` (kg/m^3), 7870 for steel.
    pub density: f64,
    /// Friction moment `M_f` (N m) at the screw shaft.
    pub friction_torque: f64,
    /// Efficiency `e_bs` in `(0, 1]`.
    pub efficiency: f64,
}

/// A validated ball screw, modelled as a solid cylinder (Table 3.12).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "BallScrewSpec", into = "BallScrewSpec")
)]
pub struct BallScrew {
    spec: BallScrewSpec,
}

impl BallScrew {
    /// Checks the parameters: diameter, length and lead in
    /// [`LENGTH_DOMAIN_M`](crate::LENGTH_DOMAIN_M), positive density, non-negative
    /// friction torque, efficiency in `(0, 1]`.
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] naming the offending value (e.g. a zero or negative
    /// `lead`).
    pub fn new(spec: BallScrewSpec) -> Result<Self> {
        ensure_length("diameter", spec.diameter)?;
        ensure_length("length", spec.length)?;
        ensure_length("lead", spec.lead)?;
        ensure_positive("density", spec.density)?;
        ensure_non_negative("friction_torque", spec.friction_torque)?;
        ensure_efficiency("efficiency", spec.efficiency)?;
        Ok(Self { spec })
    }

    /// The ball screw of the Orthoglide 5-axis (sec. 3.4.3.1, Table 3.12): steel, 0.025 m
    /// diameter, 0.800 m long, 0.025 m lead, 0.5 N m friction moment, 85 % efficiency.
    #[must_use]
    pub fn orthoglide() -> Self {
        Self {
            spec: BallScrewSpec {
                diameter: 0.025,
                length: 0.800,
                lead: 0.025,
                density: 7870.0,
                friction_torque: 0.5,
                efficiency: 0.85,
            },
        }
    }

    /// The same screw with another lead (m), e.g. for a design sweep.
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] for a lead outside
    /// [`LENGTH_DOMAIN_M`](crate::LENGTH_DOMAIN_M).
    pub fn with_lead(&self, lead: f64) -> Result<Self> {
        Self::new(BallScrewSpec {
            lead,
            ..self.spec.clone()
        })
    }

    /// Lead `p_bs` (m/rev).
    #[must_use]
    pub fn lead(&self) -> f64 {
        self.spec.lead
    }

    /// Radius `r_bs` (m).
    #[must_use]
    pub fn radius(&self) -> f64 {
        0.5 * self.spec.diameter
    }

    /// Efficiency `e_bs`.
    #[must_use]
    pub fn efficiency(&self) -> f64 {
        self.spec.efficiency
    }

    /// Friction moment `M_f` (N m).
    #[must_use]
    pub fn friction_torque(&self) -> f64 {
        self.spec.friction_torque
    }

    /// Mass `m_bs = pi r_bs^2 l_bs d_bs` (kg), Table 3.12.
    #[must_use]
    pub fn mass(&self) -> f64 {
        let r = self.radius();
        PI * r * r * self.spec.length * self.spec.density
    }

    /// Moment of inertia about the screw axis `I_bs = m_bs r_bs^2 / 2` (kg m^2), Table 3.12.
    #[must_use]
    pub fn inertia(&self) -> f64 {
        let r = self.radius();
        0.5 * self.mass() * r * r
    }

    /// Friction force `F_f = 2 pi e_bs M_f / p_bs` (N), Table 3.12: the friction moment
    /// expressed as an equivalent axial force at the nut, as the thesis writes it.
    #[must_use]
    pub fn friction_force(&self) -> f64 {
        TAU * self.spec.efficiency * self.spec.friction_torque / self.spec.lead
    }

    /// Transmission factor `v = 2 pi / p_bs` (rad/m), sec. 3.4.3.3: screw angular speed per
    /// unit of nut speed.
    #[must_use]
    pub fn transmission_factor(&self) -> f64 {
        TAU / self.spec.lead
    }

    /// The parameters this screw was built from.
    #[must_use]
    pub fn spec(&self) -> &BallScrewSpec {
        &self.spec
    }
}

impl TryFrom<BallScrewSpec> for BallScrew {
    type Error = MotorsError;
    fn try_from(spec: BallScrewSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<BallScrew> for BallScrewSpec {
    fn from(b: BallScrew) -> Self {
        b.spec
    }
}
