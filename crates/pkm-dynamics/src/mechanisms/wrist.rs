//! Dynamics of the 2-dof spherical wrist of the Orthoglide 5-axis (thesis sec. 3.3.2-3.3.4,
//! Tables 3.6-3.7, Annex A).

use nalgebra::{Matrix3, Rotation3, SMatrix, Unit, Vector2, Vector3};
pub use pkm_kinematics::mechanisms::wrist::pan_tilt_motion;
use pkm_kinematics::mechanisms::wrist::{
    DirectionMotion, WristBody, WristMotion, direction_motion,
};
use pkm_kinematics::{JointLimits, Mechanism, SphericalWrist, Vector, WorkingMode};

use crate::body::RigidBody;
use crate::error::{Result, ensure_finite, ensure_non_negative, ensure_positive};
use crate::inverse::{DynamicsSample, InverseDynamics, virtual_work};
use crate::kinematics::{BodyKinematics, BodyMotion};
use crate::load::{ExternalWrench, Gravity, THESIS_GRAVITY};
use crate::orienter::OrienterDynamics;
use crate::state::MotionState;

/// Conversion of the inertia entries of Table 3.6 to kg m^2: printed as "10^-3 kg m^2",
/// their magnitudes are g mm^2 (erratum 4).
const TABLE_3_6_INERTIA_UNIT: f64 = 1e-9;

/// Mass properties of one moving link of the wrist as Table 3.6 gives them: mass, centre of
/// mass `l` and inertia tensor, both in the link's frame `(e_i, e_j, e_i x e_j)` (see
/// [`WristBody::axes`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct WristLink {
    /// Mass `m` (kg).
    pub mass: f64,
    /// `(l_ei, l_ej, l_eixej)` (m): centre of mass from the wrist centre.
    pub centre_of_mass: Vector3<f64>,
    /// Inertia tensor about the centre of mass in `(e_i, e_j, e_i x e_j)` axes (kg m^2).
    pub inertia: Matrix3<f64>,
}

/// Parameters of the wrist dynamics: the four links (Table 3.6) and the two actuators
/// (Table 3.7), whose rotors turn at `eta_k` times the joint rate.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct WristDynamicsParams {
    /// Proximal I (turns about `e_1`, frame `(e_1, e_3, e_1 x e_3)`).
    pub proximal_1: WristLink,
    /// Proximal II (turns about `e_2`, frame `(e_2, e_4, e_2 x e_4)`).
    pub proximal_2: WristLink,
    /// Terminal (frame `(e_3, e_5, e_3 x e_5)`), carries the tool.
    pub terminal: WristLink,
    /// Distal (frame `(e_4, e_5, e_4 x e_5)`).
    pub distal: WristLink,
    /// Rotor inertias `K^m1`, `K^m2` about their axes (kg m^2).
    pub rotor_inertia: [f64; 2],
    /// Reduction ratios `eta_1`, `eta_2` (rotor rate / joint rate).
    pub reduction: [f64; 2],
}

impl WristDynamicsParams {
    /// Tables 3.6 and 3.7 with errata 4-5: inertias read in g mm^2, rotor inertia
    /// 0.00262 kg m^2. The reduction ratios are not given: the catalogue inertia of the
    /// FFA 20-80 is read as referred to the output shaft, i.e. `eta = 1` (see
    /// `docs/validation/dynamics.md`).
    #[must_use]
    pub fn orthoglide() -> Self {
        let link = |mass: f64, l: [f64; 3], i: [f64; 9]| WristLink {
            mass,
            centre_of_mass: Vector3::from(l),
            inertia: Matrix3::from_row_slice(&i) * TABLE_3_6_INERTIA_UNIT,
        };
        Self {
            terminal: link(
                4.026,
                [0.0, -0.015, 0.0],
                [
                    11877753.77,
                    -13179.19,
                    4277.05,
                    -13179.19,
                    6250584.07,
                    16030.45,
                    4277.05,
                    16030.45,
                    11891806.12,
                ],
            ),
            proximal_1: link(
                1.178,
                [0.0, -0.015, 0.0],
                [
                    6520212.98,
                    -0.01,
                    0.01,
                    -0.01,
                    10613268.62,
                    0.0,
                    0.01,
                    0.0,
                    4359403.54,
                ],
            ),
            proximal_2: link(
                1.7159,
                [0.0, 0.0, 0.072],
                [
                    13018906.53,
                    2.01,
                    -0.37,
                    2.01,
                    16870339.12,
                    -6371.34,
                    -0.37,
                    -6371.34,
                    29589152.59,
                ],
            ),
            distal: link(
                0.04094,
                [0.0, -0.120, 0.0],
                [600144.89, 0.0, 0.0, 0.0, 5550.32, 0.0, 0.0, 0.0, 602694.90],
            ),
            rotor_inertia: [0.00262; 2],
            reduction: [1.0; 2],
        }
    }
}

/// Index of each body of [`WristDynamics`] (for [`ExternalWrench`]).
pub mod wrist_body {
    /// Proximal I.
    pub const PROXIMAL_1: usize = 0;
    /// Proximal II.
    pub const PROXIMAL_2: usize = 1;
    /// Terminal (carries the tool).
    pub const TERMINAL: usize = 2;
    /// Distal.
    pub const DISTAL: usize = 3;
    /// Rotor of actuator 1 (about `e_1`).
    pub const ROTOR_1: usize = 4;
    /// Rotor of actuator 2 (about `e_2`).
    pub const ROTOR_2: usize = 5;
}

/// Rigid-body model of the 2-dof spherical wrist on [`SphericalWrist`]: proximal I and II,
/// terminal, distal and the two actuator rotors (bodies in the order of [`wrist_body`]), in the
/// wrist base frame `R_1` with its origin at the wrist centre.
///
/// With `serde`, the model is stored as `wrist`, `params` and `gravity`, and its bodies are
/// rebuilt from them by [`WristDynamics::new`] on deserialization (so a hand-edited link of
/// negative mass is refused, and the bodies cannot disagree with the parameters).
///
/// The rotors are thin discs (axial moment `K^m`, transverse `K^m / 2`, which never matter
/// since a rotor only spins about its fixed axis) turning at `eta_k theta_k_dot` about `e_k`;
/// their inertia reflected to the joint is `eta_k^2 K^mk`, the term `K^mk eta_k^2` of
/// (3.14q-r) with erratum 6. Gravity is (A.1), `g = (0, -9.81, 0)` in `R_1`, unless changed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(into = "WristDynamicsFields", try_from = "WristDynamicsFields")
)]
pub struct WristDynamics {
    wrist: SphericalWrist,
    params: WristDynamicsParams,
    bodies: [RigidBody; 6],
    gravity: Gravity,
}

/// The stored fields of a [`WristDynamics`] (the bodies follow from them).
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct WristDynamicsFields {
    wrist: SphericalWrist,
    params: WristDynamicsParams,
    gravity: Gravity,
}

#[cfg(feature = "serde")]
impl TryFrom<WristDynamicsFields> for WristDynamics {
    type Error = crate::DynamicsError;
    fn try_from(f: WristDynamicsFields) -> Result<Self> {
        Ok(Self::new(f.wrist, f.params)?.with_gravity(f.gravity))
    }
}

#[cfg(feature = "serde")]
impl From<WristDynamics> for WristDynamicsFields {
    fn from(d: WristDynamics) -> Self {
        Self {
            wrist: d.wrist,
            params: d.params,
            gravity: d.gravity,
        }
    }
}

impl WristDynamics {
    /// The model of `wrist` with the mass properties `params`.
    ///
    /// # Errors
    /// Those of [`RigidBody::new`] for a non-physical link, and
    /// [`DynamicsError::Parameter`](crate::DynamicsError::Parameter) for a
    /// negative rotor inertia or a non-positive reduction ratio.
    pub fn new(wrist: SphericalWrist, params: WristDynamicsParams) -> Result<Self> {
        let link = |l: &WristLink| RigidBody::new(l.mass, l.centre_of_mass, l.inertia);
        let rotor = |k: usize| -> Result<RigidBody> {
            let i = ensure_non_negative("K^m", params.rotor_inertia[k])?;
            ensure_positive("eta", params.reduction[k])?;
            RigidBody::new(
                0.0,
                Vector3::zeros(),
                Matrix3::from_diagonal(&Vector3::new(0.5 * i, 0.5 * i, i)),
            )
        };
        Ok(Self {
            wrist,
            params,
            bodies: [
                link(&params.proximal_1)?,
                link(&params.proximal_2)?,
                link(&params.terminal)?,
                link(&params.distal)?,
                rotor(0)?,
                rotor(1)?,
            ],
            gravity: Gravity::new(Vector3::new(0.0, -THESIS_GRAVITY, 0.0))?,
        })
    }

    /// The Orthoglide 5-axis wrist with Tables 3.6-3.7 ([`WristDynamicsParams::orthoglide`]).
    ///
    /// # Errors
    /// None in practice (the table values are physical).
    pub fn orthoglide() -> Result<Self> {
        Self::new(
            SphericalWrist::orthoglide(),
            WristDynamicsParams::orthoglide(),
        )
    }

    /// The same model under the gravity field `gravity` (in `R_1`).
    #[must_use]
    pub fn with_gravity(mut self, gravity: Gravity) -> Self {
        self.gravity = gravity;
        self
    }

    /// The mass properties.
    #[must_use]
    pub fn params(&self) -> &WristDynamicsParams {
        &self.params
    }

    /// The motion state for a motion `d` of the unit tool direction in `R_1` (e.g. from a
    /// [`ToolTrajectory`](pkm_kinematics::trajectory::ToolTrajectory) mapped by
    /// [`SphericalWrist::orthoglide_mounting`]), in working mode `mode`: pan/tilt angles
    /// (3.7-3.8) and their derivatives, actuated angles and their analytic rates and
    /// accelerations (Annex A).
    ///
    /// # Errors
    /// Those of [`SphericalWrist::motion_of_direction`]; a singular pan/tilt parameterization
    /// (`v = +-Z_1`) gives [`KinematicsError::InvalidDirection`](pkm_kinematics::KinematicsError::InvalidDirection)
    /// (from [`pan_tilt_motion`]).
    pub fn state(&self, d: &DirectionMotion, mode: WorkingMode) -> Result<MotionState<2>> {
        state_of(d, &self.wrist.motion_of_direction(d, mode)?)
    }

    /// [`state`](Self::state) and [`InverseDynamics::evaluate`] at it under `wrenches`, with
    /// the wrist's joint motion (Annex A) solved once instead of twice: what a loop over the
    /// samples of a tool trajectory needs (5-axis path placement).
    ///
    /// # Errors
    /// Those of [`state`](Self::state) and of [`InverseDynamics::evaluate`].
    pub fn evaluate_direction(
        &self,
        d: &DirectionMotion,
        mode: WorkingMode,
        wrenches: &[ExternalWrench],
    ) -> Result<(MotionState<2>, DynamicsSample<2>)> {
        let motion = self.wrist.motion_of_direction(d, mode)?;
        let state = state_of(d, &motion)?;
        let at = AtMotion {
            model: self,
            motion: &motion,
        };
        let sample = virtual_work(&at, &state, wrenches)?;
        Ok((state, sample))
    }

    /// The body motions of [`BodyKinematics::for_each_body_motion`] for the wrist kinematics
    /// `motion`: the links' angular velocity Jacobians are
    /// [`WristMotion::angular_jacobians`], the rotors' `eta_k e_k` on their own actuator.
    fn visit_bodies(
        &self,
        motion: &WristMotion,
        visit: &mut dyn FnMut(usize, &BodyMotion<2>),
    ) -> Result<()> {
        // the links' body indices (`wrist_body`) are their order in `WristBody::ALL`
        let jacobians = motion.angular_jacobians()?;
        for (index, (body, jacobian)) in WristBody::ALL.into_iter().zip(jacobians).enumerate() {
            let rates = motion.body(body);
            visit(
                index,
                &BodyMotion::rotating(
                    motion.body_frame(body),
                    rates.omega,
                    rates.omega_dot,
                    jacobian,
                ),
            );
        }
        for k in 0..2 {
            let axis = motion.e[k];
            let eta = self.params.reduction[k];
            let spin =
                Rotation3::from_axis_angle(&Unit::new_unchecked(axis), eta * motion.theta[k]);
            let mut jacobian = SMatrix::<f64, 3, 2>::zeros();
            jacobian.set_column(k, &(axis * eta));
            visit(
                4 + k,
                &BodyMotion::rotating(
                    spin * frame_about(&axis),
                    axis * (eta * motion.theta_dot[k]),
                    axis * (eta * motion.theta_ddot[k]),
                    jacobian,
                ),
            );
        }
        Ok(())
    }

    /// The complete wrist kinematics (Annex A) at `state`.
    ///
    /// # Errors
    /// Those of [`direction_motion`] and [`SphericalWrist::motion_at_joints`].
    pub fn motion(&self, state: &MotionState<2>) -> Result<WristMotion> {
        let d = direction_motion(state.x(), state.xdot(), state.xddot())?;
        Ok(self.wrist.motion_at_joints(&d, state.q())?)
    }

    /// The machining force of (3.16) at the tool tip, at distance `l_c` (m) from the wrist
    /// centre along the tool axis `e_5`: components `f_c = (F_ce3, F_ce5, F_ce3xe5)` (N) along
    /// `e_3`, `e_5` and `e_3 x e_5`, applied to the terminal (3.17). The force is the one the
    /// workpiece exerts on the tool.
    ///
    /// # Errors
    /// [`DynamicsError::NonFinite`](crate::DynamicsError::NonFinite) and
    /// [`DynamicsError::Parameter`](crate::DynamicsError::Parameter) for a
    /// negative `l_c`; those of [`WristDynamics::motion`].
    pub fn machining_wrench(
        &self,
        state: &MotionState<2>,
        f_c: &Vector3<f64>,
        l_c: f64,
    ) -> Result<ExternalWrench> {
        ensure_finite("machining force", f_c.as_slice())?;
        ensure_non_negative("L_c", l_c)?;
        let m = self.motion(state)?;
        let (e3, e5) = (m.e[2], m.e[4]);
        let force = e3 * f_c[0] + e5 * f_c[1] + e3.cross(&e5) * f_c[2];
        // the terminal frame is (e_3, e_5, e_3 x e_5): e_5 is its y axis
        ExternalWrench::force_at(wrist_body::TERMINAL, Vector3::new(0.0, l_c, 0.0), force)
    }
}

/// A frame with `z` along the unit vector `axis`.
fn frame_about(axis: &Vector3<f64>) -> Rotation3<f64> {
    Rotation3::rotation_between(&Vector3::z(), axis).unwrap_or_else(|| {
        // axis = -z
        Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    })
}

/// The wrist of the Orthoglide 5-axis as an orienter: [`WristDynamics::evaluate_direction`]
/// (the joint motion solved once, the virtual-work torques with the rotors) with the tip force
/// applied to the terminal body at `(0, l, 0)` of its frame (`e_5`, the tool direction, is its
/// `y` axis); no joint bounds (the thesis gives none).
impl OrienterDynamics for WristDynamics {
    fn direction_dynamics(
        &self,
        d: &DirectionMotion,
        mode: WorkingMode,
        tip_force: Option<Vector3<f64>>,
        tool_length: f64,
    ) -> Result<(MotionState<2>, Vector<2>)> {
        let wrench = tip_force
            .map(|f| {
                ExternalWrench::force_at(
                    wrist_body::TERMINAL,
                    Vector3::new(0.0, tool_length, 0.0),
                    f,
                )
            })
            .transpose()?;
        let (state, sample) = self.evaluate_direction(d, mode, wrench.as_slice())?;
        Ok((state, sample.actuator_forces))
    }

    fn orienter_joint_limits(&self) -> JointLimits<2> {
        self.wrist.joint_limits()
    }
}

impl BodyKinematics<2> for WristDynamics {
    type Mechanism = SphericalWrist;

    fn mechanism(&self) -> &SphericalWrist {
        &self.wrist
    }

    fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }

    /// Every body turns about the wrist centre (origin fixed). Angular velocities and
    /// accelerations are those of Annex A (A.14-A.17); the angular Jacobian columns are the
    /// angular velocities for unit actuated rates, by linearity of the velocity model.
    fn for_each_body_motion(
        &self,
        state: &MotionState<2>,
        visit: &mut dyn FnMut(usize, &BodyMotion<2>),
    ) -> Result<()> {
        self.visit_bodies(&self.motion(state)?, visit)
    }
}

impl InverseDynamics<2> for WristDynamics {
    fn gravity(&self) -> Gravity {
        self.gravity
    }
}

/// The motion state of a direction motion `d` whose wrist kinematics is `motion`.
fn state_of(d: &DirectionMotion, motion: &WristMotion) -> Result<MotionState<2>> {
    let (x, xdot, xddot) = pan_tilt_motion(d)?;
    MotionState::new(
        x,
        xdot,
        xddot,
        motion.theta.fixed_rows::<2>(0).into_owned(),
        motion.theta_dot.fixed_rows::<2>(0).into_owned(),
        motion.theta_ddot.fixed_rows::<2>(0).into_owned(),
    )
}

/// The wrist with its kinematics already solved for one state, so that the generic virtual
/// work ([`virtual_work`]) reuses it ([`WristDynamics::evaluate_direction`]).
struct AtMotion<'a> {
    model: &'a WristDynamics,
    motion: &'a WristMotion,
}

impl BodyKinematics<2> for AtMotion<'_> {
    type Mechanism = SphericalWrist;

    fn mechanism(&self) -> &SphericalWrist {
        &self.model.wrist
    }

    fn bodies(&self) -> &[RigidBody] {
        &self.model.bodies
    }

    /// The stored kinematics: `state` must be the one they were solved for (as in
    /// [`WristDynamics::evaluate_direction`], the only user).
    fn for_each_body_motion(
        &self,
        _state: &MotionState<2>,
        visit: &mut dyn FnMut(usize, &BodyMotion<2>),
    ) -> Result<()> {
        self.model.visit_bodies(self.motion, visit)
    }
}

impl InverseDynamics<2> for AtMotion<'_> {
    fn gravity(&self) -> Gravity {
        self.model.gravity
    }
}

/// Which moment of the inertial forces the Newton-Euler model takes about the wrist centre.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum MomentBalance {
    /// Consistent rigid-body mechanics: about the fixed centre `O`, each link needs
    /// `I_c omega_dot + omega x I_c omega + r_c x m (a_c - g)`. Agrees with virtual work.
    Consistent,
    /// As printed in (3.9d-f) to (3.12d-f) with (A.24): the inertial term `k = I omega_dot +
    /// omega x I omega` and the gravity moment `l x f_g` about `O`, but not the moment
    /// `r_c x m a_c` of the inertial force of an offset centre of mass (exact only if the
    /// inertia tensors of Table 3.6 were taken about `O`, which the tests show they cannot
    /// all be). Kept to compare with Tables 3.8-3.9.
    AsPrinted,
}

/// Result of the wrist's Newton-Euler model: actuator torques and the joint reactions.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NewtonEulerSolution {
    /// Actuator torques `(P_e1, R_e2)` (N m), rotor terms `K^mk eta_k^2 theta_k_ddot`
    /// included (3.14q-r, 3.18q-r with erratum 6).
    pub torques: Vector<2>,
    /// Moment about the wrist centre (N m, `R_1`) transmitted by each joint, in the order
    /// base-proximal I (`e_1`), proximal I-terminal (`e_3`), distal-terminal (`e_5`),
    /// proximal II-distal (`e_4`), base-proximal II (`e_2`); each acts on the second body
    /// named. Its component along the joint axis is the actuator torque for `e_1`, `e_2`
    /// (without the rotor term) and zero for the passive joints.
    pub joint_moments: [Vector3<f64>; 5],
}

impl WristDynamics {
    /// The Newton-Euler model of sec. 3.3.2 (free bodies of figs. 3.11-3.15, solved in the
    /// order of 3.14a-r): with all joint axes through the fixed centre `O`, the moment
    /// balance about `O` of the terminal `T`, distal `D`, proximal I `P1` and proximal II
    /// `P2` reads `mu_3 + mu_5 = H_T`, `mu_4 - mu_5 = H_D`, `mu_1 - mu_3 = H_P1`,
    /// `mu_2 - mu_4 = H_P2`, where `mu_k` is the moment transmitted by joint `e_k` and
    /// `H` the moment each link needs (see [`MomentBalance`]). The passive joints transmit
    /// no moment about their axes, `mu_3 . e_3 = mu_5 . e_5 = mu_4 . e_4 = 0`, which fixes
    /// the terminal-distal interaction `mu_5` (the role of 3.14a-c), then
    /// `P_e1 = mu_1 . e_1` and `R_e2 = mu_2 . e_2` (3.14q-r).
    ///
    /// The machining force `f_c` (components along `e_3`, `e_5`, `e_3 x e_5`, N) acts at the
    /// tool tip `L_c e_5` (3.16-3.18). The joint reaction *forces* are hyperstatic in this
    /// spherical formulation (the thesis makes them isostatic by modelling the
    /// distal-terminal joint as spherical and the distal-proximal II joint as planar); they do
    /// not enter the torques and are not returned.
    ///
    /// # Errors
    /// Those of [`WristDynamics::motion`]; [`KinematicsError::Singular`](pkm_kinematics::KinematicsError::Singular)
    /// (parallel) when `e_3, e_4, e_5` are coplanar.
    pub fn newton_euler(
        &self,
        state: &MotionState<2>,
        machining: Option<(Vector3<f64>, f64)>,
        balance: MomentBalance,
    ) -> Result<NewtonEulerSolution> {
        let m = self.motion(state)?;
        let g = self.gravity.vector();
        let need = |index: usize, body: WristBody| {
            let link = &self.bodies[index];
            let rates = m.body(body);
            let frame = m.body_frame(body);
            let r = frame * link.centre_of_mass();
            let inertia = frame.matrix() * link.inertia() * frame.matrix().transpose();
            let (w, alpha) = (rates.omega, rates.omega_dot);
            let a_c = alpha.cross(&r) + w.cross(&w.cross(&r));
            let euler = inertia * alpha + w.cross(&(inertia * w));
            match balance {
                MomentBalance::Consistent => euler + r.cross(&((a_c - g) * link.mass())),
                MomentBalance::AsPrinted => euler - r.cross(&(g * link.mass())),
            }
        };
        let mut h_t = need(wrist_body::TERMINAL, WristBody::Terminal);
        if let Some((f_c, l_c)) = machining {
            ensure_finite("machining force", f_c.as_slice())?;
            ensure_non_negative("L_c", l_c)?;
            let (e3, e5) = (m.e[2], m.e[4]);
            let force = e3 * f_c[0] + e5 * f_c[1] + e3.cross(&e5) * f_c[2];
            h_t -= (e5 * l_c).cross(&force);
        }
        let h_d = need(wrist_body::DISTAL, WristBody::Distal);
        let h_p1 = need(wrist_body::PROXIMAL_1, WristBody::ProximalI);
        let h_p2 = need(wrist_body::PROXIMAL_2, WristBody::ProximalII);
        let (e1, e2, e3, e4, e5) = (m.e[0], m.e[1], m.e[2], m.e[3], m.e[4]);
        // mu_5 . e_3 = H_T . e_3, mu_5 . e_5 = 0, mu_5 . e_4 = -H_D . e_4
        let normals = Matrix3::from_rows(&[e3.transpose(), e5.transpose(), e4.transpose()]);
        let rhs = Vector3::new(h_t.dot(&e3), 0.0, -h_d.dot(&e4));
        let mu_5 =
            normals
                .lu()
                .solve(&rhs)
                .ok_or_else(|| pkm_kinematics::KinematicsError::Singular {
                    kind: pkm_kinematics::Singularity::Parallel,
                    inverse_condition: pkm_kinematics::inverse_condition_number(&normals),
                })?;
        let mu_3 = h_t - mu_5;
        let mu_4 = h_d + mu_5;
        let mu_1 = h_p1 + mu_3;
        let mu_2 = h_p2 + mu_4;
        let rotor = |k: usize| {
            let eta = self.params.reduction[k];
            self.params.rotor_inertia[k] * eta * eta * state.qddot()[k]
        };
        Ok(NewtonEulerSolution {
            torques: Vector2::new(mu_1.dot(&e1) + rotor(0), mu_2.dot(&e2) + rotor(1)),
            joint_moments: [mu_1, mu_3, mu_5, mu_4, mu_2],
        })
    }
}
