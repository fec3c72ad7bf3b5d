//! `pkm.Mechanism`: the thesis presets and described mechanisms, with inverse kinematics,
//! Jacobians and `1/kappa` over arrays of poses.

use std::path::PathBuf;

use numpy::PyArray1;
use pkm::kinematics::{
    ChainMechanism, ChainModel, KinematicsError, Matrix, Mechanism as _, Orthoglide, Prr3,
    SphericalWrist, WorkingMode, inverse_condition_number, normalize_jacobian,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;
use crate::input::{self, ArrayArg, Rows};
use crate::output::{self, WithMask};
use crate::rows;

/// The mechanisms the bindings dispatch to: the hand-written thesis models and the
/// described mechanisms of 2, 3 and 6 operational coordinates.
#[derive(Clone, Debug)]
pub enum Kind {
    /// The 3-PRR, `x = (x_P, y_P, phi)` (m, m, rad), `q = rho` (m).
    Prr3(Prr3),
    /// The Orthoglide 3-axis, `x = (x, y, z)` (m), `q = rho` (m).
    Orthoglide(Orthoglide),
    /// The spherical wrist, `x = (pan, tilt)` (rad), `q` (rad).
    Wrist(SphericalWrist),
    /// A described mechanism with 2 operational coordinates.
    Chain2(ChainMechanism<2>),
    /// A described mechanism with 3 operational coordinates.
    Chain3(ChainMechanism<3>),
    /// A described mechanism with 6 operational coordinates.
    Chain6(ChainMechanism<6>),
}

/// `$body` with `$m` bound to the mechanism of `$kind`, whatever its type.
macro_rules! dispatch {
    ($kind:expr, $m:ident => $body:expr) => {
        match $kind {
            Kind::Prr3($m) => $body,
            Kind::Orthoglide($m) => $body,
            Kind::Wrist($m) => $body,
            Kind::Chain2($m) => $body,
            Kind::Chain3($m) => $body,
            Kind::Chain6($m) => $body,
        }
    };
}

/// What the kinematics of the rows gives, row-major, with the rows that failed masked.
#[derive(Clone, Debug, Default)]
pub struct Analysis {
    /// Actuated joint positions, `n x N` (m or rad); zeros where `ok` is false.
    pub q: Vec<f64>,
    /// Kinematic Jacobians `J = B^-1 A` (eq. 2.29), `n x N x N`; zeros where `ok` is false.
    pub jacobian: Vec<f64>,
    /// `1/kappa` of the normalized Jacobian (eq. 2.31, 2.3), `n`; zero where `ok` is false.
    pub inverse_condition: Vec<f64>,
    /// Whether the row was evaluated (reachable, and not serially singular when the
    /// Jacobian is asked for).
    pub ok: Vec<bool>,
    /// The first failure and its row.
    pub first_error: Option<(usize, KinematicsError)>,
}

/// The inverse kinematics of every row of `poses` in `mode`, and with `full` the Jacobian
/// and `1/kappa` of the normalized Jacobian.
fn analyze<const N: usize, M: pkm::kinematics::Mechanism<N>>(
    m: &M,
    poses: &Rows,
    mode: WorkingMode,
    full: bool,
) -> Analysis {
    let (op, joints, l_ch) = (
        m.operational_kinds(),
        m.joint_kinds(),
        m.characteristic_length(),
    );
    let results = rows::map(poses.len(), |i| {
        let x = poses.vector::<N>(i);
        let q = m.inverse_kinematics(&x, mode)?;
        if !full {
            return Ok((q, Matrix::<N>::zeros(), 0.0));
        }
        let j = m.jacobian(&x, &q)?;
        let ic = inverse_condition_number(&normalize_jacobian(&j, &op, &joints, l_ch));
        Ok((q, j, ic))
    });
    let n = results.len();
    let mut out = Analysis {
        q: Vec::with_capacity(n * N),
        jacobian: Vec::with_capacity(if full { n * N * N } else { 0 }),
        inverse_condition: Vec::with_capacity(n),
        ok: Vec::with_capacity(n),
        first_error: None,
    };
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok((q, j, ic)) => {
                out.q.extend(q.iter());
                if full {
                    out.jacobian.extend(
                        (0..N)
                            .flat_map(|r| (0..N).map(move |c| (r, c)))
                            .map(|rc| j[rc]),
                    );
                }
                out.inverse_condition.push(ic);
                out.ok.push(true);
            }
            Err(e) => {
                out.q.extend([0.0; N]);
                if full {
                    out.jacobian.extend(std::iter::repeat_n(0.0, N * N));
                }
                out.inverse_condition.push(0.0);
                out.ok.push(false);
                if out.first_error.is_none() {
                    out.first_error = Some((i, e));
                }
            }
        }
    }
    out
}

/// A mechanism: a thesis preset (`Mechanism.prr3()`, `Mechanism.orthoglide_3axis()`,
/// `Mechanism.wrist()`) or a description file (`Mechanism.from_file(path)`).
///
/// Poses are rows of a 2-D array of shape `(n, dof)` in SI units: `(x_P, y_P, phi)` (m, m,
/// rad) for the 3-PRR, `(x, y, z)` (m) for the Orthoglide, `(pan, tilt)` (rad) for the wrist,
/// the description's operational coordinates for a described mechanism. A pose that cannot be
/// evaluated (unreachable, serially singular) is not an error: its row is zero and its entry
/// of the boolean mask `ok` is False, unless `strict=True`, which raises `KinematicsError` for
/// the first such row with the Rust message. Wrong shapes and NaN or infinite entries raise
/// `InputError`; an invalid working mode raises `KinematicsError`.
#[pyclass(module = "pkm._pkm", frozen)]
#[derive(Clone, Debug)]
pub struct Mechanism {
    /// The model.
    pub kind: Kind,
    /// A short name (the preset's, or the file's path).
    pub name: String,
}

impl Mechanism {
    /// The checked rows and mode of a vectorized call.
    fn prepare(&self, poses: &ArrayArg<'_>, mode: u32) -> PyResult<(Rows, WorkingMode)> {
        let mode = WorkingMode(mode);
        dispatch!(&self.kind, m => m.check_mode(mode)).map_err(error::kinematics)?;
        Ok((input::rows(poses, Some(self.dof()), "poses")?, mode))
    }

    /// [`analyze`] of the rows, the GIL released; with `strict`, the first failure raised.
    fn run(
        &self,
        py: Python<'_>,
        poses: &ArrayArg<'_>,
        mode: u32,
        full: bool,
        strict: bool,
    ) -> PyResult<Analysis> {
        let (rows, mode) = self.prepare(poses, mode)?;
        let a = py.detach(|| dispatch!(&self.kind, m => analyze(m, &rows, mode, full)));
        match (&a.first_error, strict) {
            (Some((row, e)), true) => Err(error::at_row(*row, e, error::kinematics)),
            _ => Ok(a),
        }
    }
}

#[pymethods]
impl Mechanism {
    /// The 3-PRR of thesis sec. 2.3 with base radius `R`, platform radius `r` and bar length
    /// `L_b` (m); the defaults are design I of Table 2.4.
    #[staticmethod]
    #[pyo3(signature = (base_radius = 1.412, platform_radius = 0.319, bar_length = 0.620))]
    fn prr3(base_radius: f64, platform_radius: f64, bar_length: f64) -> PyResult<Self> {
        let robot =
            Prr3::new(base_radius, platform_radius, bar_length).map_err(error::kinematics)?;
        Ok(Self {
            kind: Kind::Prr3(robot),
            name: "prr3".into(),
        })
    }

    /// The Orthoglide 3-axis of thesis Table 4.1 (prismatic actuators, poses `(x, y, z)` in m).
    #[staticmethod]
    fn orthoglide_3axis() -> PyResult<Self> {
        Ok(Self {
            kind: Kind::Orthoglide(Orthoglide::orthoglide_3axis().map_err(error::kinematics)?),
            name: "orthoglide_3axis".into(),
        })
    }

    /// The 2-dof spherical wrist of the Orthoglide 5-axis (thesis sec. 3.2, Table 3.3),
    /// poses `(pan, tilt)` in rad.
    #[staticmethod]
    fn wrist() -> Self {
        Self {
            kind: Kind::Wrist(SphericalWrist::orthoglide()),
            name: "wrist".into(),
        }
    }

    /// The mechanism of a TOML description file (`examples/mechanisms/*.toml`) whose
    /// operational space has 2, 3 or 6 coordinates. Raises `KinematicsError` with the Rust
    /// message for an unreadable or invalid file.
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Self> {
        let model = ChainModel::from_toml_file(&path).map_err(error::kinematics)?;
        let kind = match model.space().dof() {
            2 => Kind::Chain2(ChainMechanism::new(model).map_err(error::kinematics)?),
            3 => Kind::Chain3(ChainMechanism::new(model).map_err(error::kinematics)?),
            6 => Kind::Chain6(ChainMechanism::new(model).map_err(error::kinematics)?),
            dof => {
                return Err(error::kinematics(format!(
                    "{}: {dof} operational coordinates; the Python bindings handle 2, 3 and 6",
                    path.display()
                )));
            }
        };
        Ok(Self {
            kind,
            name: path.display().to_string(),
        })
    }

    /// Number of operational coordinates (and of actuated joints).
    #[getter]
    fn dof(&self) -> usize {
        match &self.kind {
            Kind::Prr3(_) | Kind::Orthoglide(_) | Kind::Chain3(_) => 3,
            Kind::Wrist(_) | Kind::Chain2(_) => 2,
            Kind::Chain6(_) => 6,
        }
    }

    /// Number of working modes (inverse kinematics branches), valid modes `0..count`.
    #[getter]
    fn working_mode_count(&self) -> u32 {
        dispatch!(&self.kind, m => m.working_mode_count())
    }

    /// Characteristic length `l_ch` (m) of the normalized Jacobian (eq. 2.31).
    #[getter]
    fn characteristic_length(&self) -> f64 {
        dispatch!(&self.kind, m => m.characteristic_length())
    }

    /// The preset's name or the description's path.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    fn __repr__(&self) -> String {
        format!("Mechanism({:?}, dof={})", self.name, self.dof())
    }

    /// Inverse kinematics of every row of `poses` (shape `(n, dof)`) in working mode `mode`:
    /// `(q, ok)` with `q` of shape `(n, dof)` (m for prismatic, rad for revolute joints) and
    /// `ok` the boolean mask of reachable rows.
    #[pyo3(signature = (poses, mode = 0, strict = false))]
    fn inverse_kinematics<'py>(
        &self,
        py: Python<'py>,
        poses: ArrayArg<'py>,
        mode: u32,
        strict: bool,
    ) -> PyResult<WithMask<'py, PyAny>> {
        let a = self.run(py, &poses, mode, false, strict)?;
        let n = a.ok.len();
        Ok((
            output::shaped(py, a.q, &[n, self.dof()])?,
            output::vec1(py, a.ok),
        ))
    }

    /// Kinematic Jacobians `J = B^-1 A` (eq. 2.29, `qdot = J xdot`) at every row of `poses`
    /// in working mode `mode`: `(J, ok)`, `J` of shape `(n, dof, dof)` in SI units.
    #[pyo3(signature = (poses, mode = 0, strict = false))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        poses: ArrayArg<'py>,
        mode: u32,
        strict: bool,
    ) -> PyResult<WithMask<'py, PyAny>> {
        let a = self.run(py, &poses, mode, true, strict)?;
        let (n, d) = (a.ok.len(), self.dof());
        Ok((
            output::shaped(py, a.jacobian, &[n, d, d])?,
            output::vec1(py, a.ok),
        ))
    }

    /// `1/kappa` (eq. 2.3, in `[0, 1]`) of the normalized Jacobian (eq. 2.31) at every row
    /// of `poses` in working mode `mode`: `(inverse_condition, ok)`, both of shape `(n,)`.
    #[pyo3(signature = (poses, mode = 0, strict = false))]
    fn inverse_condition<'py>(
        &self,
        py: Python<'py>,
        poses: ArrayArg<'py>,
        mode: u32,
        strict: bool,
    ) -> PyResult<WithMask<'py, PyArray1<f64>>> {
        let a = self.run(py, &poses, mode, true, strict)?;
        Ok((
            output::vec1(py, a.inverse_condition),
            output::vec1(py, a.ok),
        ))
    }

    /// Inverse kinematics, Jacobian and `1/kappa` of every row in one pass: a dict with `q`
    /// `(n, dof)`, `jacobian` `(n, dof, dof)`, `inverse_condition` `(n,)` and `ok` `(n,)`.
    #[pyo3(signature = (poses, mode = 0, strict = false))]
    fn kinematics<'py>(
        &self,
        py: Python<'py>,
        poses: ArrayArg<'py>,
        mode: u32,
        strict: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let a = self.run(py, &poses, mode, true, strict)?;
        let (n, d) = (a.ok.len(), self.dof());
        let dict = PyDict::new(py);
        dict.set_item("q", output::shaped(py, a.q, &[n, d])?)?;
        dict.set_item("jacobian", output::shaped(py, a.jacobian, &[n, d, d])?)?;
        dict.set_item("inverse_condition", output::vec1(py, a.inverse_condition))?;
        dict.set_item("ok", output::vec1(py, a.ok))?;
        Ok(dict)
    }
}
