//! Dynamics of the 3-PRR planar manipulator: sliders, bars and platform (sec. 2.5.2.1).

use nalgebra::{
    Isometry3, Matrix2x3, Rotation3, SMatrix, Translation3, UnitQuaternion, Vector2, Vector3,
};
use pkm_kinematics::{Mechanism, Prr3};

use crate::body::RigidBody;
use crate::error::Result;
use crate::inverse::InverseDynamics;
use crate::kinematics::{BodyKinematics, BodyMotion};
use crate::load::Gravity;
use crate::state::MotionState;

/// Section radii, density and slider mass of a 3-PRR (design variables `r_j`, `r_p` of
/// eq. 2.44, density `d` and slider mass `m_s` of eq. 2.45-2.46).
///
/// With `serde`, it deserializes through [`Prr3Masses::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "Prr3MassesFields")
)]
pub struct Prr3Masses {
    bar_radius: f64,
    platform_bar_radius: f64,
    density: f64,
    slider_mass: f64,
}

/// The serialized fields of [`Prr3Masses`], checked by [`Prr3Masses::new`].
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Prr3MassesFields {
    bar_radius: f64,
    platform_bar_radius: f64,
    density: f64,
    slider_mass: f64,
}

#[cfg(feature = "serde")]
impl TryFrom<Prr3MassesFields> for Prr3Masses {
    type Error = crate::DynamicsError;
    fn try_from(f: Prr3MassesFields) -> Result<Self> {
        Self::new(
            f.bar_radius,
            f.platform_bar_radius,
            f.density,
            f.slider_mass,
        )
    }
}

impl Prr3Masses {
    /// Bars of circular section of radius `r_j` (m), platform made of three bars of radius
    /// `r_p` (m), material of density `d` (kg/m^3; the thesis uses steel, 7850 kg/m^3) and
    /// moving mass `m_s` (kg) of each slider. The thesis does not give `m_s`; Table 2.4's
    /// masses imply about 0.34 kg for design I (see `docs/validation/dynamics.md`).
    ///
    /// # Errors
    /// [`DynamicsError::Parameter`](crate::DynamicsError::Parameter) for a
    /// negative radius, a radius above
    /// [`LENGTH_DOMAIN_M`](pkm_kinematics::parameter::LENGTH_DOMAIN_M), a density outside
    /// [`DENSITY_DOMAIN_KG_PER_M3`](pkm_kinematics::parameter::DENSITY_DOMAIN_KG_PER_M3) or
    /// a slider mass outside [`MASS_DOMAIN_KG`](pkm_kinematics::parameter::MASS_DOMAIN_KG).
    pub fn new(
        bar_radius: f64,
        platform_bar_radius: f64,
        density: f64,
        slider_mass: f64,
    ) -> Result<Self> {
        Ok(Self {
            bar_radius: pkm_kinematics::ensure_length_or_zero("r_j", bar_radius)?,
            platform_bar_radius: pkm_kinematics::ensure_length_or_zero("r_p", platform_bar_radius)?,
            density: pkm_kinematics::ensure_density("d", density)?,
            slider_mass: pkm_kinematics::ensure_mass("m_s", slider_mass)?,
        })
    }

    /// Bar section radius `r_j` (m).
    #[must_use]
    pub fn bar_radius(&self) -> f64 {
        self.bar_radius
    }

    /// Platform bar section radius `r_p` (m).
    #[must_use]
    pub fn platform_bar_radius(&self) -> f64 {
        self.platform_bar_radius
    }

    /// Density `d` (kg/m^3).
    #[must_use]
    pub fn density(&self) -> f64 {
        self.density
    }

    /// Slider moving mass `m_s` (kg).
    #[must_use]
    pub fn slider_mass(&self) -> f64 {
        self.slider_mass
    }
}

/// Number of bodies of the 3-PRR model.
const BODY_COUNT: usize = 7;

/// Rigid-body model of the 3-PRR (thesis sec. 2.3 and 2.5.2.1) in the plane `z = 0` of the
/// base frame.
///
/// Bodies (indices for [`ExternalWrench`](crate::ExternalWrench)):
/// * `0..3`: slider `i`, a point mass `m_s` at `B_i`, translating along `a_i`;
/// * `3..6`: bar `i`, a solid cylinder of radius `r_j` and length `L_b` (mass
///   `m_b = pi r_j^2 L_b d`, eq. 2.46) from `B_i` to `C_i`, body frame at `B_i` with `x`
///   along `b_i`;
/// * `6`: the platform, three solid bars of radius `r_p` and length `r` from `P` to the
///   `C_i` (mass `m_pf = 3 pi r_p^2 r d`), body frame at `P` rotated by `phi` about `z`.
///
/// Eq. (2.46) prints `m_pf = pi r_p^2 r d`, one bar, while the text says the platform is made
/// of three bars; the masses of Table 2.4 are reproduced with three (see the tests).
/// Gravity is zero by default (a horizontal plane); see [`Prr3Dynamics::with_gravity`].
///
/// With `serde`, the model is stored as `robot`, `masses` and `gravity`, and its bodies are
/// rebuilt from them on deserialization (they cannot disagree with the masses).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(into = "Prr3DynamicsFields", try_from = "Prr3DynamicsFields")
)]
pub struct Prr3Dynamics {
    robot: Prr3,
    masses: Prr3Masses,
    bodies: [RigidBody; BODY_COUNT],
    gravity: Gravity,
}

/// The serialized form of [`Prr3Dynamics`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Prr3DynamicsFields {
    robot: Prr3,
    masses: Prr3Masses,
    gravity: Gravity,
}

#[cfg(feature = "serde")]
impl TryFrom<Prr3DynamicsFields> for Prr3Dynamics {
    type Error = crate::DynamicsError;
    fn try_from(f: Prr3DynamicsFields) -> Result<Self> {
        Ok(Self::new(f.robot, f.masses)?.with_gravity(f.gravity))
    }
}

#[cfg(feature = "serde")]
impl From<Prr3Dynamics> for Prr3DynamicsFields {
    fn from(d: Prr3Dynamics) -> Self {
        Self {
            robot: d.robot,
            masses: d.masses,
            gravity: d.gravity,
        }
    }
}

impl Prr3Dynamics {
    /// The rigid-body model of `robot` with the section radii, density and slider mass
    /// `masses`, without gravity.
    ///
    /// # Errors
    /// Those of [`RigidBody`] constructors (not expected for validated inputs).
    pub fn new(robot: Prr3, masses: Prr3Masses) -> Result<Self> {
        let slider = RigidBody::point_mass(masses.slider_mass, Vector3::zeros())?;
        let l_b = robot.bar_length();
        let bar = RigidBody::cylinder_from_density(
            masses.density,
            masses.bar_radius,
            l_b,
            Vector3::new(0.5 * l_b, 0.0, 0.0),
            0,
        )?;
        let r = robot.platform_radius();
        let platform_bar = RigidBody::cylinder_from_density(
            masses.density,
            masses.platform_bar_radius,
            r,
            Vector3::new(0.5 * r, 0.0, 0.0),
            0,
        )?;
        let parts: [(RigidBody, Isometry3<f64>); 3] = std::array::from_fn(|leg| {
            let e = robot.platform_direction(leg, 0.0);
            let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), e.y.atan2(e.x));
            (
                platform_bar,
                Isometry3::from_parts(Translation3::identity(), rotation),
            )
        });
        let platform = RigidBody::assembled(&parts)?;
        Ok(Self {
            robot,
            masses,
            bodies: [slider, slider, slider, bar, bar, bar, platform],
            gravity: Gravity::zero(),
        })
    }

    /// The same model under the gravity field `gravity` (e.g. a vertical plane).
    #[must_use]
    pub fn with_gravity(mut self, gravity: Gravity) -> Self {
        self.gravity = gravity;
        self
    }

    /// Section radii, density and slider mass.
    #[must_use]
    pub fn masses(&self) -> &Prr3Masses {
        &self.masses
    }

    /// Mass in motion `m_t = m_pf + 3 m_b + 3 m_s` (kg), eq. (2.45).
    #[must_use]
    pub fn moving_mass(&self) -> f64 {
        self.bodies.iter().map(RigidBody::mass).sum()
    }
}

/// Embeds a planar vector in the plane `z = 0`.
fn planar(v: Vector2<f64>) -> Vector3<f64> {
    Vector3::new(v.x, v.y, 0.0)
}

/// `E v`: `v` turned by a quarter turn in the plane.
fn perp(v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Rotation by `angle` about the base `z` axis.
fn about_z(angle: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), angle)
}

impl BodyKinematics<3> for Prr3Dynamics {
    type Mechanism = Prr3;

    fn mechanism(&self) -> &Prr3 {
        &self.robot
    }

    fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }

    /// Planar kinematics: `xdot = A^-1 B qdot` (eq. 2.28), `Cdot_i = pdot + r phidot E e_i`,
    /// bar angular rate `(E b_i) . (Cdot_i - Bdot_i) / L_b`, and their time derivatives.
    fn for_each_body_motion(
        &self,
        state: &MotionState<3>,
        visit: &mut dyn FnMut(usize, &BodyMotion<3>),
    ) -> Result<()> {
        let (x, q) = (state.x(), state.q());
        let (xdot, xddot) = (state.xdot(), state.xddot());
        let (qdot, qddot) = (state.qdot(), state.qddot());
        let forward = self.robot.jacobians(x, q)?.forward_kinematic()?;
        let (r, l_b) = (self.robot.platform_radius(), self.robot.bar_length());
        let legs = self.robot.legs(x, q);
        for (i, leg) in legs.iter().enumerate() {
            let mut jac = SMatrix::<f64, 3, 3>::zeros();
            jac.fixed_view_mut::<2, 1>(0, i).copy_from(&leg.a);
            let slider = BodyMotion::translating(
                planar(leg.b_point),
                planar(leg.a * qdot[i]),
                planar(leg.a * qddot[i]),
                jac,
            );
            visit(i, &slider);
        }
        for (i, leg) in legs.iter().enumerate() {
            let (ee, nb) = (perp(leg.e), perp(leg.b));
            let c_dot = xdot.xy() + ee * (r * xdot[2]);
            let c_ddot = xddot.xy() + ee * (r * xddot[2]) - leg.e * (r * xdot[2] * xdot[2]);
            let b_dot = leg.a * qdot[i];
            let b_ddot = leg.a * qddot[i];
            let rate = nb.dot(&(c_dot - b_dot)) / l_b;
            let accel = nb.dot(&(c_ddot - b_ddot)) / l_b;
            // Cdot_i = [1_2 | r E e_i] A^-1 B qdot
            let c_map = Matrix2x3::new(1.0, 0.0, r * ee.x, 0.0, 1.0, r * ee.y) * forward;
            let mut rate_row = nb.transpose() * c_map / l_b;
            rate_row[i] -= nb.dot(&leg.a) / l_b;
            let mut jacobian = SMatrix::<f64, 6, 3>::zeros();
            jacobian.fixed_view_mut::<1, 3>(2, 0).copy_from(&rate_row);
            jacobian.fixed_view_mut::<2, 1>(3, i).copy_from(&leg.a);
            let bar = BodyMotion {
                rotation: about_z(leg.b.y.atan2(leg.b.x)),
                origin: planar(leg.b_point),
                angular_velocity: Vector3::new(0.0, 0.0, rate),
                linear_velocity: planar(b_dot),
                angular_acceleration: Vector3::new(0.0, 0.0, accel),
                linear_acceleration: planar(b_ddot),
                jacobian,
            };
            visit(3 + i, &bar);
        }
        let mut jacobian = SMatrix::<f64, 6, 3>::zeros();
        jacobian
            .fixed_view_mut::<1, 3>(2, 0)
            .copy_from(&forward.fixed_rows::<1>(2));
        jacobian
            .fixed_view_mut::<2, 3>(3, 0)
            .copy_from(&forward.fixed_rows::<2>(0));
        let platform = BodyMotion {
            rotation: about_z(x[2]),
            origin: Vector3::new(x[0], x[1], 0.0),
            angular_velocity: Vector3::new(0.0, 0.0, xdot[2]),
            linear_velocity: Vector3::new(xdot[0], xdot[1], 0.0),
            angular_acceleration: Vector3::new(0.0, 0.0, xddot[2]),
            linear_acceleration: Vector3::new(xddot[0], xddot[1], 0.0),
            jacobian,
        };
        visit(6, &platform);
        Ok(())
    }
}

impl InverseDynamics<3> for Prr3Dynamics {
    fn gravity(&self) -> Gravity {
        self.gravity
    }
}
