//! `pkm.Dynamics`: inverse dynamics and energies of the 3-PRR and of the Orthoglide 3-axis
//! along a sampled trajectory.

use pkm::dynamics::{
    DynamicsError, Gravity, InverseDynamics, MotionState, OrthoglideDynamics, Prr3Dynamics,
    Prr3Masses,
};
use pkm::kinematics::na::Vector3;
use pkm::kinematics::{Prr3, WorkingMode};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;
use crate::input::{self, ArrayArg, Rows};
use crate::output;
use crate::rows;

/// The rigid-body models the bindings dispatch to.
#[derive(Clone, Debug)]
enum Model {
    Prr3(Box<Prr3Dynamics>),
    Orthoglide(Box<OrthoglideDynamics>),
}

/// Values per sample: `q, qdot, qddot, tau` (3 each), `T, V, dE/dt, P_ext, P_act` and the
/// shaking force and linear momentum (3 each).
const WIDTH: usize = 3 * 4 + 5 + 3 * 2;

/// The names, widths and units of the returned columns, in the order of [`sample`].
const COLUMNS: [(&str, usize); 11] = [
    ("q", 3),
    ("qdot", 3),
    ("qddot", 3),
    ("actuator_forces", 3),
    ("kinetic_energy", 1),
    ("potential_energy", 1),
    ("energy_rate", 1),
    ("external_power", 1),
    ("actuator_power", 1),
    ("shaking_force", 3),
    ("linear_momentum", 3),
];

/// The values of one sample `(x, xdot, xddot)` in `mode`.
fn sample<D: InverseDynamics<3>>(
    d: &D,
    x: [&[f64]; 3],
    mode: WorkingMode,
) -> Result<[f64; WIDTH], DynamicsError> {
    let v = |s: &[f64]| pkm::kinematics::Vector::<3>::from_column_slice(s);
    let state = MotionState::from_operational(d.mechanism(), v(x[0]), v(x[1]), v(x[2]), mode)?;
    let s = d.evaluate(&state, &[])?;
    let mut out = [0.0; WIDTH];
    let parts: [&[f64]; 11] = [
        state.q().as_slice(),
        state.qdot().as_slice(),
        state.qddot().as_slice(),
        s.actuator_forces.as_slice(),
        &[s.kinetic_energy],
        &[s.potential_energy],
        &[s.energy_rate],
        &[s.external_power],
        &[s.actuator_power(&state)],
        s.shaking_force.as_slice(),
        s.linear_momentum.as_slice(),
    ];
    for (slot, value) in out.iter_mut().zip(parts.iter().flat_map(|p| p.iter())) {
        *slot = *value;
    }
    Ok(out)
}

/// A rigid-body model: `Dynamics.prr3(...)` (thesis sec. 2.5.2.1, gravity zero by default:
/// a horizontal plane) or `Dynamics.orthoglide_3axis()` (masses of Table 4.3, gravity
/// `-9.81 z` m/s^2 by default).
///
/// `inverse_dynamics(x, xdot, xddot, mode)` takes the operational positions, velocities and
/// accelerations of `n` samples as `(n, 3)` arrays (m, m/s, m/s^2; rad, rad/s, rad/s^2 for an
/// orientation) and raises `DynamicsError` (with the Rust message and the sample) if a sample
/// cannot be evaluated: a trajectory is evaluated whole.
#[pyclass(module = "pkm._pkm", frozen)]
#[derive(Clone, Debug)]
pub struct Dynamics {
    model: Model,
}

/// The gravity field `g` (m/s^2), or `default` without one.
fn gravity(g: Option<[f64; 3]>, default: Gravity) -> PyResult<Gravity> {
    g.map_or(Ok(default), |g| {
        Gravity::new(Vector3::from(g)).map_err(error::dynamics)
    })
}

#[pymethods]
impl Dynamics {
    /// The 3-PRR of base radius `R`, platform radius `r`, bar length `L_b`, bar radius
    /// `r_j`, platform bar radius `r_p` (m), density `d` (kg/m^3) and slider mass `m_s` (kg),
    /// under `gravity` (m/s^2, default none). Defaults: design I of Table 2.4, steel and the
    /// slider mass 0.34 kg of the design study.
    #[staticmethod]
    #[pyo3(signature = (
        base_radius = 1.412, platform_radius = 0.319, bar_length = 0.620,
        leg_radius = 0.026, platform_bar_radius = 0.023, density = 7850.0,
        slider_mass = 0.34, gravity = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn prr3(
        base_radius: f64,
        platform_radius: f64,
        bar_length: f64,
        leg_radius: f64,
        platform_bar_radius: f64,
        density: f64,
        slider_mass: f64,
        gravity: Option<[f64; 3]>,
    ) -> PyResult<Self> {
        let robot =
            Prr3::new(base_radius, platform_radius, bar_length).map_err(error::kinematics)?;
        let masses = Prr3Masses::new(leg_radius, platform_bar_radius, density, slider_mass)
            .map_err(error::dynamics)?;
        let model = Prr3Dynamics::new(robot, masses)
            .map_err(error::dynamics)?
            .with_gravity(self::gravity(gravity, Gravity::zero())?);
        Ok(Self {
            model: Model::Prr3(Box::new(model)),
        })
    }

    /// The Orthoglide 3-axis with the leg masses of Table 4.3 under `gravity` (m/s^2,
    /// default `(0, 0, -9.81)`).
    #[staticmethod]
    #[pyo3(signature = (gravity = None))]
    fn orthoglide_3axis(gravity: Option<[f64; 3]>) -> PyResult<Self> {
        let model = OrthoglideDynamics::orthoglide_3axis()
            .map_err(error::dynamics)?
            .with_gravity(self::gravity(gravity, Gravity::down_z())?);
        Ok(Self {
            model: Model::Orthoglide(Box::new(model)),
        })
    }

    /// Inverse dynamics along the samples `(x, xdot, xddot)` (each `(n, 3)`) in working mode
    /// `mode`: a dict of arrays `q`, `qdot`, `qddot` (joints: m, m/s, m/s^2),
    /// `actuator_forces` (N), `shaking_force` (N, eq. 4.24) and `linear_momentum` (kg m/s),
    /// each `(n, 3)`, and `kinetic_energy`, `potential_energy` (J), `energy_rate`,
    /// `external_power` and `actuator_power` (W), each `(n,)`.
    #[pyo3(signature = (x, xdot, xddot, mode = 0))]
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        x: ArrayArg<'py>,
        xdot: ArrayArg<'py>,
        xddot: ArrayArg<'py>,
        mode: u32,
    ) -> PyResult<Bound<'py, PyDict>> {
        let x: Rows = input::rows(&x, Some(3), "x")?;
        let xdot: Rows = input::rows(&xdot, Some(3), "xdot")?;
        let xddot: Rows = input::rows(&xddot, Some(3), "xddot")?;
        input::same_length(&[("x", &x), ("xdot", &xdot), ("xddot", &xddot)])?;
        let mode = WorkingMode(mode);
        let out = py.detach(|| {
            rows::masked(rows::map(x.len(), |i| {
                let s = [x.row(i), xdot.row(i), xddot.row(i)];
                match &self.model {
                    Model::Prr3(d) => sample(d.as_ref(), s, mode),
                    Model::Orthoglide(d) => sample(d.as_ref(), s, mode),
                }
            }))
        });
        if let Some((row, e)) = &out.first_error {
            return Err(error::dynamics(format!("sample {row}: {e}")));
        }
        let n = out.ok.len();
        let dict = PyDict::new(py);
        let mut start = 0;
        for (name, width) in COLUMNS {
            let column: Vec<f64> = (0..n)
                .flat_map(|i| out.values[i * WIDTH + start..i * WIDTH + start + width].iter())
                .copied()
                .collect();
            let shape: &[usize] = if width == 1 { &[n] } else { &[n, width] };
            dict.set_item(name, output::shaped(py, column, shape)?)?;
            start += width;
        }
        Ok(dict)
    }
}
