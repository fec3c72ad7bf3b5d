//! Speed reductions between motor and actuator: belts, gearboxes, couplings.

use crate::domain::{ensure_inertia, ensure_within};
use crate::error::{MotorsError, Result, ensure_efficiency};

/// What kind of reduction a [`Transmission`] is (for reports; the model is the same).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum TransmissionKind {
    /// Direct coupling (ratio 1).
    Direct,
    /// Timing belt (sec. 3.4.3.3: `eta = 2` or `4/3` on the Orthoglide).
    Belt,
    /// Gearbox, planetary or harmonic drive.
    Gearbox,
    /// Several reductions in series ([`Transmission::then`]).
    Series,
}

/// Unchecked parameters of a reduction; [`Transmission::new`] checks them.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct TransmissionSpec {
    /// Kind of reduction.
    pub kind: TransmissionKind,
    /// Reduction ratio `eta` = motor speed / output speed (eq. 3.21, 3.25), > 0.
    pub ratio: f64,
    /// Efficiency in `(0, 1]`, applied to the power that crosses it.
    pub efficiency: f64,
    /// Inertia of the reduction's own parts referred to the motor shaft (kg m^2), >= 0
    /// (pulleys, gears; the `I_coupling` of eq. 3.21 when it is not null).
    pub inertia: f64,
}

/// A validated speed reduction (see [`TransmissionSpec`]).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "TransmissionSpec", into = "TransmissionSpec")
)]
pub struct Transmission {
    spec: TransmissionSpec,
}

/// The domain of a reduction ratio `eta`: from 1/1000 to 10 000, wider than any belt,
/// gearbox or harmonic drive stage (and their combinations) sold. Beyond it the reflected
/// inertias `eta^2 J` and motor speeds `eta omega` of the sizing overflow or vanish, and a
/// selection would report infinite or NaN margins.
pub const RATIO_DOMAIN: (f64, f64) = (1e-3, 1e4);

impl Transmission {
    /// Checks the parameters: ratio in [`RATIO_DOMAIN`], efficiency in `(0, 1]`, inertia in
    /// [`INERTIA_DOMAIN_KG_M2`](crate::INERTIA_DOMAIN_KG_M2).
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] naming the offending value.
    pub fn new(spec: TransmissionSpec) -> Result<Self> {
        ensure_within(
            "ratio",
            spec.ratio,
            RATIO_DOMAIN,
            "must be between 1e-3 and 1e4",
        )?;
        ensure_efficiency("efficiency", spec.efficiency)?;
        ensure_inertia("inertia", spec.inertia)?;
        Ok(Self { spec })
    }

    /// A direct, lossless coupling without inertia (ratio 1).
    #[must_use]
    pub fn direct() -> Self {
        Self {
            spec: TransmissionSpec {
                kind: TransmissionKind::Direct,
                ratio: 1.0,
                efficiency: 1.0,
                inertia: 0.0,
            },
        }
    }

    /// A belt of ratio `eta` and efficiency `efficiency`, of negligible inertia (the
    /// Orthoglide's timing belt, sec. 3.4.3.3).
    ///
    /// # Errors
    /// [`MotorsError::InvalidParameter`] for a ratio <= 0 or an efficiency outside `(0, 1]`.
    pub fn belt(ratio: f64, efficiency: f64) -> Result<Self> {
        Self::new(TransmissionSpec {
            kind: TransmissionKind::Belt,
            ratio,
            efficiency,
            inertia: 0.0,
        })
    }

    /// This reduction followed by `next` (closer to the load): ratios and efficiencies
    /// multiply, and `next`'s motor-side inertia is reflected through this ratio (`/eta^2`).
    #[must_use]
    pub fn then(&self, next: &Transmission) -> Transmission {
        let eta = self.spec.ratio;
        Transmission {
            spec: TransmissionSpec {
                kind: TransmissionKind::Series,
                ratio: eta * next.spec.ratio,
                efficiency: self.spec.efficiency * next.spec.efficiency,
                inertia: self.spec.inertia + next.spec.inertia / (eta * eta),
            },
        }
    }

    /// Kind of reduction.
    #[must_use]
    pub fn kind(&self) -> TransmissionKind {
        self.spec.kind
    }

    /// Ratio `eta` (motor speed / output speed).
    #[must_use]
    pub fn ratio(&self) -> f64 {
        self.spec.ratio
    }

    /// Efficiency.
    #[must_use]
    pub fn efficiency(&self) -> f64 {
        self.spec.efficiency
    }

    /// Own inertia referred to the motor shaft (kg m^2).
    #[must_use]
    pub fn inertia(&self) -> f64 {
        self.spec.inertia
    }
}

impl TryFrom<TransmissionSpec> for Transmission {
    type Error = MotorsError;
    fn try_from(spec: TransmissionSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<Transmission> for TransmissionSpec {
    fn from(t: Transmission) -> Self {
        t.spec
    }
}
