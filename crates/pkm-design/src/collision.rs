//! Leg-collision and interference checks of the 3-PRR (the next step named in sec. 2.6, after
//! Lou et al. 2008): the settings here, the check itself with parry3d (feature `collision`,
//! on by default) in `capsules`: bars, platform links and sliders as capsules in the plane
//! `z = 0`. Without the feature a study that asks for the check is refused with a
//! [`DesignError::Parameter`](crate::DesignError::Parameter).

use crate::error::{Result, ensure_positive};

#[cfg(feature = "collision")]
mod capsules;
#[cfg(feature = "collision")]
pub(crate) use capsules::Interference;

/// The slider (moving carriage of a prismatic actuator) as a capsule along `a_i` centred at
/// `B_i`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SliderShape {
    /// Half length along the actuator (m).
    pub half_length: f64,
    /// Radius (m).
    pub radius: f64,
}

/// Settings of the interference check: the required clearance and the optional sliders.
/// The bar and platform-link radii are the design's `r_j` and `r_p`. The default is zero
/// clearance and no sliders.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct CollisionSettings {
    /// Smallest allowed distance between the surfaces of two non-adjacent links (m).
    pub clearance: f64,
    /// The sliders, if they are checked too.
    pub slider: Option<SliderShape>,
}

impl CollisionSettings {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`DesignError::Parameter`](crate::DesignError::Parameter) for a negative
    /// or non-finite clearance or a non-positive slider size.
    pub fn validate(&self) -> Result<()> {
        pkm_kinematics::ensure_non_negative("clearance", self.clearance)?;
        if let Some(s) = self.slider {
            ensure_positive("slider half_length", s.half_length)?;
            ensure_positive("slider radius", s.radius)?;
        }
        Ok(())
    }
}

/// Without the `collision` feature there is no interference check: the type has no value,
/// and [`Interference::new`] refuses every setting.
#[cfg(not(feature = "collision"))]
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Interference {}

#[cfg(not(feature = "collision"))]
impl Interference {
    /// # Errors
    /// Always [`DesignError::Parameter`](crate::DesignError::Parameter): the check needs the
    /// `collision` feature.
    pub(crate) fn new(settings: CollisionSettings) -> Result<Self> {
        Err(pkm_kinematics::ParameterError {
            name: "collisions",
            value: settings.clearance,
            reason: "the interference check needs the `collision` feature of pkm-design",
        }
        .into())
    }

    pub(crate) fn margin(
        &self,
        _legs: &[pkm_kinematics::Prr3Leg; 3],
        _p: &pkm_kinematics::na::Vector2<f64>,
        _bar_radius: f64,
        _link_radius: f64,
    ) -> f64 {
        match *self {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_settings_are_rejected() {
        assert!(
            CollisionSettings {
                clearance: -1.0,
                slider: None
            }
            .validate()
            .is_err()
        );
        let slider = Some(SliderShape {
            half_length: 0.0,
            radius: 0.01,
        });
        assert!(
            CollisionSettings {
                clearance: 0.0,
                slider
            }
            .validate()
            .is_err()
        );
        assert!(CollisionSettings::default().validate().is_ok());
    }
}
