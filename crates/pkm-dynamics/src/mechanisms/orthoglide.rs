//! Dynamics of the Orthoglide 3-axis: sliders, legs and platform (thesis sec. 3.4.2, 4.3.1.2,
//! Tables 3.11 and 4.3, Annex B).

use nalgebra::{Matrix3, Rotation3, SMatrix, Vector3};
use pkm_kinematics::mechanisms::{LegElement, LegGeometry, LegKinematics};
use pkm_kinematics::{
    KinematicsError, Mechanism, Orthoglide, Singularity, inverse_condition_number,
};

use crate::body::RigidBody;
use crate::error::{DynamicsError, Result, ensure_finite_result};
use crate::inverse::{DynamicsSample, InverseDynamics, apply_wrench, check_wrenches};
use crate::kinematics::{BodyKinematics, BodyMotion};
pub use crate::load::CuttingForces;
use crate::load::{ExternalWrench, Gravity, cutting_wrench};
use crate::state::MotionState;

/// The seven moving elements of a leg that are bodies of the model, in body order: body
/// `7 i + j` of leg `i` is element `LEG_ELEMENTS[j]` (the end-effector point of each leg is
/// the platform, counted once).
pub const LEG_ELEMENTS: [LegElement; 7] = [
    LegElement::Actuator,
    LegElement::Foot,
    LegElement::FootSide,
    LegElement::FirstBar,
    LegElement::SecondBar,
    LegElement::PlatformSide,
    LegElement::PlatformLink,
];

/// Bodies per leg.
const PER_LEG: usize = LEG_ELEMENTS.len();
/// Index of the platform body.
pub const PLATFORM: usize = 3 * PER_LEG;

/// Masses and inertia data of one leg and of the platform (Table 4.3 or Table 3.11).
///
/// The elements are those of sec. 4.3.1.2 and fig. 4.6: moving part of the actuator `m_a`,
/// foot `m_1`, small sides of the parallelogram `m_2` (on the foot) and `m_5` (on the
/// platform side), long sides `m_3`, `m_4`, link `m_6`, and the platform (or carried wrist)
/// `m_p`. The long sides are slender rods of length `L_b` along the link; the small sides
/// are rods of length `d` along their rotation axis, with a radius of gyration about it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OrthoglideMasses {
    /// `m_a` (kg): moving part of the prismatic actuator.
    pub actuator: f64,
    /// `m_1` (kg): foot.
    pub foot: f64,
    /// `m_2` (kg): small side on the foot.
    pub foot_side: f64,
    /// `m_3 = m_4` (kg): each long side.
    pub bar: f64,
    /// `m_5` (kg): small side on the platform side.
    pub platform_side: f64,
    /// `m_6` (kg): link from the parallelogram to the platform.
    pub platform_link: f64,
    /// `m_p` (kg): platform, or the carried wrist.
    pub platform: f64,
    /// Radius of gyration of the small sides about their rotation axis (m); `0` for slender
    /// rods.
    pub side_gyration_radius: f64,
}

impl OrthoglideMasses {
    /// Table 4.3 (Orthoglide 3-axis leg): `m_a = 0.300`, `m_1 = 0.248`, `m_2 = m_5 = 0.095`,
    /// `m_3 = m_4 = 0.117`, `m_6 = 0.010`, `m_p = 0.932` kg; slender small sides.
    pub const ORTHOGLIDE_3AXIS: Self = Self {
        actuator: 0.300,
        foot: 0.248,
        foot_side: 0.095,
        bar: 0.117,
        platform_side: 0.095,
        platform_link: 0.010,
        platform: 0.932,
        side_gyration_radius: 0.0,
    };

    /// Table 3.11 (Orthoglide 5-axis arm, after Guegan 2003), read onto the elements of
    /// fig. 4.6: `M_1i = 6 kg` the carriage (actuator), `M_2i = M_4i = 2.4 kg` the small
    /// sides (radius of gyration `rho_gyr = 0.0705 m` about their axis), `M_3i = M_7i =
    /// 1.8 kg` the long sides, `M_p = 22.86 kg` the platform carrying the wrist; no foot and
    /// no link (`L_f = e = 0` in [`Orthoglide::orthoglide_5axis`]).
    pub const ORTHOGLIDE_5AXIS: Self = Self {
        actuator: 6.0,
        foot: 0.0,
        foot_side: 2.4,
        bar: 1.8,
        platform_side: 2.4,
        platform_link: 0.0,
        platform: 22.86,
        side_gyration_radius: 0.0705,
    };
}

/// Rigid-body model of the Orthoglide 3-axis on [`Orthoglide`] (Annex B leg geometry): for
/// each leg `i` (`X`, `Y`, `Z`), the bodies `7 i + j` for the elements [`LEG_ELEMENTS`]`[j]`
/// from `Actuator` to `PlatformLink`, then the platform ([`PLATFORM`], index 21), a point mass
/// at `P` (it translates).
///
/// The thesis' model (Guegan 2003, SYMORO+) is not given; this one is the virtual work over
/// the elements of Annex B. Gravity defaults to `-Z_b` ([`Gravity::down_z`]); the thesis does
/// not give its direction.
///
/// [`InverseDynamics::evaluate`] is specialized (see
/// [`evaluate_with_leg_forces`](Self::evaluate_with_leg_forces)); the other methods use the
/// generic virtual work over [`BodyKinematics::for_each_body_motion`], and the tests check
/// that both agree. Deserializing one rebuilds it from an [`OrthoglideDynamicsParams`], with
/// the checks of [`OrthoglideDynamics::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        try_from = "OrthoglideDynamicsParams",
        into = "OrthoglideDynamicsParams"
    )
)]
pub struct OrthoglideDynamics {
    robot: Orthoglide,
    masses: OrthoglideMasses,
    bodies: [RigidBody; PLATFORM + 1],
    gravity: Gravity,
    /// Mass moments of one leg (the three legs are identical), from `bodies`.
    leg: LegMoments,
}

/// The defining parameters of an [`OrthoglideDynamics`] (its serialized form).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct OrthoglideDynamicsParams {
    /// The kinematic model.
    pub robot: Orthoglide,
    /// The masses.
    pub masses: OrthoglideMasses,
    /// The gravity field (base frame).
    pub gravity: Gravity,
}

impl TryFrom<OrthoglideDynamicsParams> for OrthoglideDynamics {
    type Error = DynamicsError;

    fn try_from(p: OrthoglideDynamicsParams) -> Result<Self> {
        Ok(Self::new(p.robot, p.masses)?.with_gravity(p.gravity))
    }
}

impl From<OrthoglideDynamics> for OrthoglideDynamicsParams {
    fn from(model: OrthoglideDynamics) -> Self {
        Self {
            robot: model.robot,
            masses: model.masses,
            gravity: model.gravity,
        }
    }
}

/// Everything the Orthoglide model gives at one motion state, in one pass
/// ([`OrthoglideDynamics::evaluate_with_leg_forces`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OrthoglideSample {
    /// Actuator forces, energies, energy rate, external power, shaking force (4.24) and
    /// linear momentum, as [`InverseDynamics::evaluate`] gives them.
    pub dynamics: DynamicsSample<3>,
    /// Shaking force at the base point `A_i` of each leg, eq. (4.25) as printed (N, base
    /// frame), see [`OrthoglideDynamics::leg_shaking_forces`].
    pub leg_shaking_forces: [Vector3<f64>; 3],
}

/// How an element turns (Annex B).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Spin {
    /// Translates with the slider or the platform.
    None,
    /// A small side of the parallelogram: turns about the leg `y` axis.
    Side,
    /// A long side: also turns in the plane of the parallelogram.
    Bar,
}

/// Where the centre of an element of leg `i` is, and how the element turns (Annex B,
/// B.1-B.7): `c = rho_i e_i + along_axis e_i + along_y y_i + fraction (p - rho_i e_i)`, so
/// that it moves with `(1 - fraction)` times the slider `B_i` plus `fraction` times `P`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Placement {
    along_axis: f64,
    along_y: f64,
    fraction: f64,
    spin: Spin,
}

/// The placements of the elements [`LEG_ELEMENTS`] for the leg geometry `g`: the leg origin
/// `A_i = -(L_f cos(lambda) + e) e_i - L_f sin(lambda) y_i`, the foot end `-e e_i`, the
/// long sides at `d/2` and `3 d/2` along `y_i` half-way along the link, the link `M_6` from
/// the platform side to `P` (as [`Orthoglide::leg_kinematics`]).
fn placements(g: &LegGeometry) -> [Placement; PER_LEG] {
    let (sl, cl) = g.foot_angle.sin_cos();
    let (l_f, d, e) = (g.foot_length, g.parallelogram_width, g.platform_offset);
    let at = |along_axis: f64, along_y: f64, fraction: f64, spin: Spin| Placement {
        along_axis,
        along_y,
        fraction,
        spin,
    };
    [
        at(-(l_f * cl + e), -l_f * sl, 0.0, Spin::None),
        at(-(0.5 * l_f * cl + e), -0.5 * l_f * sl, 0.0, Spin::None),
        at(-e, 0.0, 0.0, Spin::Side),
        at(-e, 0.5 * d, 0.5, Spin::Bar),
        at(-e, 1.5 * d, 0.5, Spin::Bar),
        at(-e, 0.0, 1.0, Spin::Side),
        at(-0.5 * e, 0.0, 1.0, Spin::None),
    ]
}

/// The mass data of one leg that the fused evaluation needs, summed over its seven bodies
/// `j` (centres of mass at the body-frame origins, fraction `k_j` along the link).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct LegMoments {
    /// `(sum m_j, sum m_j k_j, sum m_j k_j^2)` (kg).
    mass: [f64; 3],
    /// `sum m_j (along_axis_j, along_y_j)` (kg m).
    offset: [f64; 2],
    /// Axial and transverse moments of the two small sides together (kg m^2), axis `y_i`.
    sides: [f64; 2],
    /// Axial and transverse moments of the two long sides together (kg m^2), axis `u`.
    bars: [f64; 2],
}

impl LegMoments {
    fn new(leg: &[RigidBody], placements: &[Placement; PER_LEG]) -> Self {
        let mut out = Self::default();
        for (body, place) in leg.iter().zip(placements) {
            let (m, k, i) = (body.mass(), place.fraction, body.inertia());
            out.mass[0] += m;
            out.mass[1] += m * k;
            out.mass[2] += m * k * k;
            out.offset[0] += m * place.along_axis;
            out.offset[1] += m * place.along_y;
            // the small sides have their axis along body y, the long sides along body x
            match place.spin {
                Spin::None => {}
                Spin::Side => {
                    out.sides[0] += i[(1, 1)];
                    out.sides[1] += i[(0, 0)];
                }
                Spin::Bar => {
                    out.bars[0] += i[(0, 0)];
                    out.bars[1] += i[(1, 1)];
                }
            }
        }
        out
    }
}

/// Link direction and passive-joint motion of one leg (Annex B, B.4-B.6), base frame.
struct LinkMotion {
    /// `u = (p - rho_i e_i) / L_b` and its first two time derivatives.
    u: Vector3<f64>,
    /// `cos q3 = |u x y_i| > 0`.
    cos_q3: f64,
    /// Gradients of `q2` and `q3` with respect to `u`.
    grad_q2: Vector3<f64>,
    grad_q3: Vector3<f64>,
    /// Axis `n` of the rotation `q3` of the long sides.
    n: Vector3<f64>,
    /// Angular velocity and acceleration of the small sides and of the long sides.
    side: (Vector3<f64>, Vector3<f64>),
    bar: (Vector3<f64>, Vector3<f64>),
}

/// Moment `I alpha + omega x I omega` (N m), kinetic energy `omega . I omega / 2` (J) and
/// power `omega . I alpha` (W) of a body whose inertia about its centre of mass is
/// axisymmetric, `I = I_t 1 + (I_a - I_t) a a^T` (axial and transverse moments
/// `[I_a, I_t]`, kg m^2; unit axis `a`, base frame).
#[inline]
fn axisymmetric(
    [axial, transverse]: [f64; 2],
    a: &Vector3<f64>,
    (w, alpha): &(Vector3<f64>, Vector3<f64>),
) -> (Vector3<f64>, f64, f64) {
    let excess = axial - transverse;
    let (aw, aa) = (a.dot(w), a.dot(alpha));
    let moment = alpha * transverse + a * (excess * aa) + w.cross(a) * (excess * aw);
    let kinetic = 0.5 * (transverse * w.norm_squared() + excess * aw * aw);
    let power = transverse * w.dot(alpha) + excess * aw * aa;
    (moment, kinetic, power)
}

impl OrthoglideDynamics {
    /// The model of `robot` with the masses `masses`.
    ///
    /// # Errors
    /// [`DynamicsError::Parameter`] for a mass outside
    /// [`MASS_DOMAIN_KG`](pkm_kinematics::parameter::MASS_DOMAIN_KG) or a gyration radius
    /// that is negative or above
    /// [`LENGTH_DOMAIN_M`](pkm_kinematics::parameter::LENGTH_DOMAIN_M).
    pub fn new(robot: Orthoglide, masses: OrthoglideMasses) -> Result<Self> {
        let m = masses;
        for (name, v) in [
            ("m_a", m.actuator),
            ("m_1", m.foot),
            ("m_2", m.foot_side),
            ("m_3", m.bar),
            ("m_5", m.platform_side),
            ("m_6", m.platform_link),
            ("m_p", m.platform),
        ] {
            pkm_kinematics::ensure_mass(name, v)?;
        }
        pkm_kinematics::ensure_length_or_zero("rho_gyr", m.side_gyration_radius)?;
        let geometry = robot.leg_geometry();
        let (l_b, d) = (robot.link_length(), geometry.parallelogram_width);
        let point = |mass: f64| RigidBody::point_mass(mass, Vector3::zeros());
        // long sides: slender rods along body x (their frame has x along the link)
        let bar = RigidBody::cylinder(m.bar, 0.0, l_b, Vector3::zeros(), 0)?;
        // small sides: rods along body y (their rotation axis), with the gyration radius
        let side = |mass: f64| {
            let transverse = mass * d * d / 12.0;
            let axial = mass * m.side_gyration_radius * m.side_gyration_radius;
            RigidBody::new(
                mass,
                Vector3::zeros(),
                Matrix3::from_diagonal(&Vector3::new(
                    transverse.max(0.5 * axial),
                    axial,
                    transverse.max(0.5 * axial),
                )),
            )
        };
        let leg = [
            point(m.actuator)?,
            point(m.foot)?,
            side(m.foot_side)?,
            bar,
            bar,
            side(m.platform_side)?,
            point(m.platform_link)?,
        ];
        let platform = point(m.platform)?;
        let bodies = std::array::from_fn(|k| {
            if k == PLATFORM {
                platform
            } else {
                leg[k % PER_LEG]
            }
        });
        Ok(Self {
            robot,
            masses,
            bodies,
            gravity: Gravity::down_z(),
            leg: LegMoments::new(&leg, &placements(&geometry)),
        })
    }

    /// The Orthoglide 3-axis of Tables 4.1-4.3.
    ///
    /// # Errors
    /// Those of [`Orthoglide::orthoglide_3axis`] (none in practice).
    pub fn orthoglide_3axis() -> Result<Self> {
        Self::new(
            Orthoglide::orthoglide_3axis()?,
            OrthoglideMasses::ORTHOGLIDE_3AXIS,
        )
    }

    /// The Orthoglide 5-axis arm of Table 3.11 carrying the 22.86 kg wrist.
    ///
    /// # Errors
    /// Those of [`Orthoglide::orthoglide_5axis`] (none in practice).
    pub fn orthoglide_5axis() -> Result<Self> {
        Self::new(
            Orthoglide::orthoglide_5axis()?,
            OrthoglideMasses::ORTHOGLIDE_5AXIS,
        )
    }

    /// The same model under the gravity field `gravity` (base frame `F_b`).
    #[must_use]
    pub fn with_gravity(mut self, gravity: Gravity) -> Self {
        self.gravity = gravity;
        self
    }

    /// The masses.
    #[must_use]
    pub fn masses(&self) -> &OrthoglideMasses {
        &self.masses
    }

    /// Annex B kinematics of the three legs at `state` (from its joint values: no inverse
    /// kinematics).
    ///
    /// # Errors
    /// Those of [`Orthoglide::leg_kinematics_at_joints`].
    pub fn legs(&self, state: &MotionState<3>) -> Result<[LegKinematics; 3]> {
        Ok(self.robot.leg_kinematics_at_joints(
            (state.x(), state.xdot(), state.xddot()),
            (state.q(), state.qdot(), state.qddot()),
        )?)
    }

    /// Everything at `state` under gravity and the external wrenches `wrenches`, in one pass
    /// without allocation: the [`DynamicsSample`] of [`InverseDynamics::evaluate`] and the
    /// leg shaking forces of [`leg_shaking_forces`](Self::leg_shaking_forces).
    ///
    /// Virtual work with the slider positions `rho_i` and the platform point `p` as
    /// coordinates: every centre of mass moves with `(1 - k_j)` times its slider plus `k_j`
    /// times `P` ([`LegElement`] placements of Annex B), and the small and long sides turn
    /// with the passive angles `q2`, `q3`, functions of `u = (p - rho_i e_i) / L_b`. Summing
    /// the generalized forces on the sliders `s` and on the platform point `f_p` over the
    /// bodies (with the mass moments `sum m_j k_j^n` of a leg and the closed-form
    /// base-frame inertia of the axisymmetric sides), `tau = s + B^T A^-T f_p` since
    /// `pdot = A^-1 B rhodot` (3.19). Wrenches on the platform enter `f_p`; wrenches on the
    /// other bodies go through [`BodyKinematics::for_each_body_motion`].
    ///
    /// # Errors
    /// [`DynamicsError::NoSuchBody`] for a wrench on a body
    /// that does not exist, [`KinematicsError::Singular`] at a parallel singularity (`A`
    /// singular) or where the link is parallel to the leg's `y` axis, and
    /// [`KinematicsError::NonFinite`].
    pub fn evaluate_with_leg_forces(
        &self,
        state: &MotionState<3>,
        wrenches: &[ExternalWrench],
    ) -> Result<OrthoglideSample> {
        check_wrenches(wrenches, self.bodies.len())?;
        let g = self.gravity.vector();
        let (p, pd, pdd) = (state.x(), state.xdot(), state.xddot());
        let (q, qd, qdd) = (state.q(), state.qdot(), state.qddot());
        let l_b = self.robot.link_length();
        let LegMoments {
            mass: [m0, m1, m2],
            offset,
            sides,
            bars,
        } = self.leg;
        let mp = self.masses.platform;
        let mut out = DynamicsSample::zero();
        out.kinetic_energy = 0.5 * mp * pd.norm_squared();
        out.potential_energy = -mp * g.dot(p);
        out.energy_rate = mp * pd.dot(&(pdd - g));
        out.shaking_force = pdd * mp;
        out.linear_momentum = pd * mp;
        let mut legs = [pdd * mp; 3];
        // generalized forces on the slider coordinates and on the platform point
        let mut slider = Vector3::zeros();
        let mut platform = (pdd - g) * mp;
        let mut links = [Vector3::zeros(); 3];
        for (i, leg_force) in legs.iter_mut().enumerate() {
            let (axis, y) = (unit_axis(i), unit_axis(i + 2));
            let (v_s, a_s) = (axis * qd[i], axis * qdd[i]);
            // motion of P relative to the slider point B_i: L_b (udot, uddot)
            let (w, b) = (pd - v_s, pdd - a_s);
            // slider acceleration against gravity
            let a_sg = a_s - g;
            out.linear_momentum += v_s * m0 + w * m1;
            let shaking = a_s * m0 + b * m1;
            out.shaking_force += shaking;
            *leg_force += shaking;
            out.kinetic_energy +=
                0.5 * (m0 * v_s.norm_squared() + 2.0 * m1 * v_s.dot(&w) + m2 * w.norm_squared());
            out.energy_rate +=
                m0 * v_s.dot(&a_sg) + m1 * (v_s.dot(&b) + w.dot(&a_sg)) + m2 * w.dot(&b);
            let moment_of_mass =
                axis * (m0 * q[i] + offset[0]) + y * offset[1] + (p - axis * q[i]) * m1;
            out.potential_energy -= g.dot(&moment_of_mass);
            slider[i] += (m0 - m1) * a_sg[i] + (m1 - m2) * b[i];
            platform += a_sg * m1 + b * m2;

            let link = link_motion(i, state, l_b)?;
            links[i] = link.u;
            let (side_moment, side_t, side_p) = axisymmetric(sides, &y, &link.side);
            let (bar_moment, bar_t, bar_p) = axisymmetric(bars, &link.u, &link.bar);
            out.kinetic_energy += side_t + bar_t;
            out.energy_rate += side_p + bar_p;
            // the sides turn by -q2 about y, the long sides also by -q3 about n
            let on_q2 = -y.dot(&(side_moment + bar_moment));
            let on_q3 = -link.n.dot(&bar_moment);
            let on_u = (link.grad_q2 * on_q2 + link.grad_q3 * on_q3) / l_b;
            platform += on_u;
            slider[i] -= on_u[i];
        }
        let mut others = false;
        for wrench in wrenches {
            if wrench.body() == PLATFORM {
                // the platform translates: only the force works
                platform -= wrench.force();
                out.external_power += wrench.force().dot(pd);
            } else {
                others = true;
            }
        }
        // A has the rows L_b u_i^T and B = diag(p_i - rho_i) (3.19): solve A^T z = f_p by
        // Cramer's rule, then tau = s + B^T z
        let [u0, u1, u2] = links;
        let adjugate = [u1.cross(&u2), u2.cross(&u0), u0.cross(&u1)];
        let det = l_b * u0.dot(&adjugate[0]);
        if det == 0.0 || !det.is_finite() {
            let a = self.robot.jacobians(p, q)?.a;
            return Err(KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: inverse_condition_number(&a),
            }
            .into());
        }
        out.actuator_forces =
            slider + Vector3::from_fn(|i, _| (p[i] - q[i]) * adjugate[i].dot(&platform) / det);
        if others {
            self.for_each_body_motion(state, &mut |index, motion| {
                for wrench in wrenches
                    .iter()
                    .filter(|w| w.body() == index && index != PLATFORM)
                {
                    apply_wrench(&mut out, motion, wrench);
                }
            })?;
        }
        for force in &legs {
            ensure_finite_result("leg shaking forces", force.as_slice())?;
        }
        Ok(OrthoglideSample {
            dynamics: out.checked()?,
            leg_shaking_forces: legs,
        })
    }

    /// Shaking force at the base point `A_i` of each leg, eq. (4.25):
    /// `f_sh^i = (m_1 + m_a) cddot_1i + m_2 cddot_2i + ... + m_6 cddot_6i + m_p cddot_pi`
    /// (N, base frame; [`LegKinematics::to_leg_frame`] gives the leg-frame components of
    /// (4.26)). As printed, (4.25) counts the platform mass in every leg: the total (4.26) of
    /// these forces exceeds the shaking force (4.24) of the whole mechanism
    /// ([`InverseDynamics::shaking_force`]) by `2 m_p pddot`.
    ///
    /// # Errors
    /// Those of [`evaluate_with_leg_forces`](Self::evaluate_with_leg_forces).
    pub fn leg_shaking_forces(&self, state: &MotionState<3>) -> Result<[Vector3<f64>; 3]> {
        Ok(self
            .evaluate_with_leg_forces(state, &[])?
            .leg_shaking_forces)
    }

    /// Total shaking force in `F_0` by (4.26), the sum of the leg forces of
    /// [`leg_shaking_forces`](Self::leg_shaking_forces), and the magnitudes `F_sh^i` of
    /// (4.27).
    ///
    /// # Errors
    /// Those of [`evaluate_with_leg_forces`](Self::evaluate_with_leg_forces).
    pub fn thesis_shaking_forces(
        &self,
        state: &MotionState<3>,
    ) -> Result<(Vector3<f64>, [f64; 3])> {
        let legs = self.leg_shaking_forces(state)?;
        Ok((legs.iter().sum(), legs.map(|f| f.norm())))
    }

    /// The cutting forces `forces` of sec. 4.3.2 at the tool tip `P` (on the platform) for a
    /// feed along `feed` (the path tangent, need not be unit) and the tool axis `Z_b`; see
    /// [`load::cutting_wrench`](crate::load::cutting_wrench) for another tool axis.
    ///
    /// # Errors
    /// Those of [`CuttingForces::force`]: a non-finite input, or a feed direction of zero
    /// length or along the tool axis.
    pub fn cutting_wrench(
        &self,
        feed: &Vector3<f64>,
        forces: &CuttingForces,
    ) -> Result<ExternalWrench> {
        cutting_wrench(PLATFORM, Vector3::zeros(), &Vector3::z(), feed, forces)
    }
}

/// Link direction and passive joints of leg `i` at `state` (link length `l_b`): leg frame
/// `(x, y, z) = (e_{i+1}, e_{i+2}, e_i)` (as [`Orthoglide::leg_kinematics`]), where
/// `u = (cos q3 cos q2, -sin q3, cos q3 sin q2)`; the small sides turn at `-q2dot y` and the
/// long sides at `-q2dot y - q3dot n` with `n = (-sin q2, 0, cos q2)` (Annex B, B.4-B.6).
///
/// # Errors
/// [`KinematicsError::Singular`] (serial, inverse condition `cos q3`) where the link is
/// parallel to `y` and `q2` is undefined.
#[inline]
fn link_motion(i: usize, state: &MotionState<3>, l_b: f64) -> Result<LinkMotion> {
    let (ix, iy) = ((i + 1) % 3, (i + 2) % 3);
    let axis = unit_axis(i);
    let u = (state.x() - axis * state.q()[i]) / l_b;
    let ud = (state.xdot() - axis * state.qdot()[i]) / l_b;
    let udd = (state.xddot() - axis * state.qddot()[i]) / l_b;
    let c3_2 = u[ix] * u[ix] + u[i] * u[i];
    let c3 = c3_2.sqrt();
    if c3 <= 1e-12 {
        return Err(KinematicsError::Singular {
            kind: Singularity::Serial,
            inverse_condition: c3,
        }
        .into());
    }
    let (s2, c2) = (u[i] / c3, u[ix] / c3);
    let mut grad_q2 = Vector3::zeros();
    grad_q2[ix] = -u[i] / c3_2;
    grad_q2[i] = u[ix] / c3_2;
    let grad_q3 = unit_axis(iy) * (-1.0 / c3);
    let (q2d, q3d) = (grad_q2.dot(&ud), grad_q3.dot(&ud));
    let q3dd = (-u[iy] * q3d * q3d - udd[iy]) / c3;
    let q2dd = grad_q2.dot(&udd) - 2.0 * q2d * (u[ix] * ud[ix] + u[i] * ud[i]) / c3_2;
    let mut n = Vector3::zeros();
    n[ix] = -s2;
    n[i] = c2;
    let mut nd = Vector3::zeros();
    nd[ix] = -c2 * q2d;
    nd[i] = -s2 * q2d;
    let y = unit_axis(iy);
    let (w_side, a_side) = (y * -q2d, y * -q2dd);
    Ok(LinkMotion {
        u,
        cos_q3: c3,
        grad_q2,
        grad_q3,
        n,
        side: (w_side, a_side),
        bar: (w_side - n * q3d, a_side - n * q3dd - nd * q3d),
    })
}

impl BodyKinematics<3> for OrthoglideDynamics {
    type Mechanism = Orthoglide;

    fn mechanism(&self) -> &Orthoglide {
        &self.robot
    }

    fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }

    /// Element motions of Annex B computed directly from the motion state (no inverse
    /// kinematics, no finite differences), with analytic velocity Jacobians: each centre
    /// moves with `(1 - k)` times its slider plus `k` times `P` (see [`LEG_ELEMENTS`] and
    /// [`Orthoglide::leg_kinematics`], against which the tests check every element), so its
    /// Jacobian is `(1 - k) e_i e_i^T + k A^-1 B`; the angular Jacobians follow from the
    /// gradients of `q2`, `q3` with respect to `u` and `udot = (A^-1 B - e_i e_i^T) rhodot / L_b`.
    /// Body frames: the leg frame turned by `-q2` about its `y` axis for the small sides (`y`
    /// along their axis, turning with them), `x` along `u` for the long sides (both are
    /// axisymmetric about these axes), the base frame for the others.
    fn for_each_body_motion(
        &self,
        state: &MotionState<3>,
        visit: &mut dyn FnMut(usize, &BodyMotion<3>),
    ) -> Result<()> {
        let forward = self
            .robot
            .jacobians(state.x(), state.q())?
            .forward_kinematic()?;
        let l_b = self.robot.link_length();
        let (p, pd, pdd) = (state.x(), state.xdot(), state.xddot());
        let (q, qd, qdd) = (state.q(), state.qdot(), state.qddot());
        let places = placements(&self.robot.leg_geometry());
        for i in 0..3 {
            let link = link_motion(i, state, l_b)?;
            let (axis, y) = (unit_axis(i), unit_axis(i + 2));
            // udot = U rhodot
            let mut u_map = forward / l_b;
            u_map.column_mut(i).axpy(-1.0 / l_b, &axis, 1.0);
            let side_jac = -y * (link.grad_q2.transpose() * u_map);
            let bar_jac = side_jac - link.n * (link.grad_q3.transpose() * u_map);
            let leg_frame = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
                unit_axis(i + 1),
                y,
                axis,
            ]));
            // small sides: the leg frame turned by -q2 about y, q2 = atan2(u_z, u_x) in leg axes
            let q2 = link.u[i].atan2(link.u[(i + 1) % 3]);
            let side_frame = leg_frame * Rotation3::from_axis_angle(&Vector3::y_axis(), -q2);
            // long sides: x along u, z along u x y (|u x y| = cos q3 > 0)
            let bar_z = link.u.cross(&y) / link.cos_q3;
            let bar_frame = Rotation3::from_basis_unchecked(&[link.u, bar_z.cross(&link.u), bar_z]);
            for (j, place) in places.iter().enumerate() {
                let k = place.fraction;
                let mut jacobian = SMatrix::<f64, 6, 3>::zeros();
                let mut linear = forward * k;
                linear.column_mut(i).axpy(1.0 - k, &axis, 1.0);
                jacobian.fixed_view_mut::<3, 3>(3, 0).copy_from(&linear);
                let (rotation, (w, a)) = match place.spin {
                    Spin::None => (Rotation3::identity(), (Vector3::zeros(), Vector3::zeros())),
                    Spin::Side => {
                        jacobian.fixed_view_mut::<3, 3>(0, 0).copy_from(&side_jac);
                        (side_frame, link.side)
                    }
                    Spin::Bar => {
                        jacobian.fixed_view_mut::<3, 3>(0, 0).copy_from(&bar_jac);
                        (bar_frame, link.bar)
                    }
                };
                visit(
                    i * PER_LEG + j,
                    &BodyMotion {
                        rotation,
                        origin: axis * (q[i] + place.along_axis)
                            + y * place.along_y
                            + (p - axis * q[i]) * k,
                        angular_velocity: w,
                        linear_velocity: axis * qd[i] + (pd - axis * qd[i]) * k,
                        angular_acceleration: a,
                        linear_acceleration: axis * qdd[i] + (pdd - axis * qdd[i]) * k,
                        jacobian,
                    },
                );
            }
        }
        visit(PLATFORM, &BodyMotion::translating(*p, *pd, *pdd, forward));
        Ok(())
    }
}

/// Base axis `e_(k mod 3)`.
fn unit_axis(k: usize) -> Vector3<f64> {
    let mut e = Vector3::zeros();
    e[k % 3] = 1.0;
    e
}

impl InverseDynamics<3> for OrthoglideDynamics {
    fn gravity(&self) -> Gravity {
        self.gravity
    }

    /// The fused evaluation of
    /// [`evaluate_with_leg_forces`](OrthoglideDynamics::evaluate_with_leg_forces).
    fn evaluate(
        &self,
        state: &MotionState<3>,
        wrenches: &[ExternalWrench],
    ) -> Result<DynamicsSample<3>> {
        Ok(self.evaluate_with_leg_forces(state, wrenches)?.dynamics)
    }
}
