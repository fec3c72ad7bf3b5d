//! `pkm.Prr3Stiffness`: the Cartesian stiffness of the 3-PRR (thesis sec. 2.3.5, eq. 2.37)
//! and its accuracy indices (2.54) over arrays of poses.

use pkm::kinematics::{Mechanism as _, Prr3, WorkingMode};
use pkm::stiffness::{Prr3Stiffness as Model, StiffnessError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;
use crate::input::{self, ArrayArg, Rows};
use crate::output::{self, WithMask};
use crate::rows::{self, Masked};

/// The thesis' stiffness model of the 3-PRR: steel, solid circular legs of radius `r_j` and
/// platform bars of radius `r_p` (m), rigid actuators (`Prr3Stiffness::thesis`). The defaults
/// are design I of Table 2.4 (`R = 1.412`, `r = 0.319`, `L_b = 0.620`, `r_j = 0.026`,
/// `r_p = 0.023` m).
///
/// Poses are rows `(x_P, y_P, phi)` (m, m, rad) of an `(n, 3)` array; the inverse kinematics
/// in working mode `mode` gives the configuration. A row that cannot be evaluated is zero
/// with `ok` False (or, with `strict=True`, raises `StiffnessError` with the Rust message).
#[pyclass(module = "pkm._pkm", frozen)]
#[derive(Clone, Debug)]
pub struct Prr3Stiffness {
    model: Model,
}

impl Prr3Stiffness {
    /// `f` at every row of `poses` in `mode`, the GIL released.
    fn run<const W: usize>(
        &self,
        py: Python<'_>,
        poses: &ArrayArg<'_>,
        mode: u32,
        strict: bool,
        f: impl Fn(&Model, &pkm::kinematics::Vector<3>, WorkingMode) -> Result<[f64; W], StiffnessError>
        + Sync
        + Send,
    ) -> PyResult<Masked<StiffnessError>> {
        let rows: Rows = input::rows(poses, Some(3), "poses")?;
        let mode = WorkingMode(mode);
        let out = py.detach(|| {
            rows::masked(rows::map(rows.len(), |i| {
                f(&self.model, &rows.vector::<3>(i), mode)
            }))
        });
        match (&out.first_error, strict) {
            (Some((row, e)), true) => Err(error::at_row(*row, e, error::stiffness)),
            _ => Ok(out),
        }
    }
}

#[pymethods]
impl Prr3Stiffness {
    #[new]
    #[pyo3(signature = (
        base_radius = 1.412, platform_radius = 0.319, bar_length = 0.620,
        leg_radius = 0.026, platform_bar_radius = 0.023
    ))]
    fn new(
        base_radius: f64,
        platform_radius: f64,
        bar_length: f64,
        leg_radius: f64,
        platform_bar_radius: f64,
    ) -> PyResult<Self> {
        let robot =
            Prr3::new(base_radius, platform_radius, bar_length).map_err(error::kinematics)?;
        let model =
            Model::thesis(robot, leg_radius, platform_bar_radius).map_err(error::stiffness)?;
        Ok(Self { model })
    }

    /// The 6x6 Cartesian stiffness matrices `K` (eq. 2.37) at every row of `poses`: `(K, ok)`
    /// with `K` of shape `(n, 6, 6)`, at the platform centre `P`, base axes, ordered angular
    /// first as every 6-vector of pkm, `(rot_x, rot_y, rot_z, x, y, z)`; units N m/rad, N/rad,
    /// N/m.
    #[pyo3(signature = (poses, mode = 0, strict = false))]
    fn stiffness<'py>(
        &self,
        py: Python<'py>,
        poses: ArrayArg<'py>,
        mode: u32,
        strict: bool,
    ) -> PyResult<WithMask<'py, PyAny>> {
        let out = self.run(py, &poses, mode, strict, |m, x, mode| {
            let k = m.stiffness_at(x, mode)?;
            Ok::<[f64; 36], StiffnessError>(std::array::from_fn(|i| k[(i / 6, i % 6)]))
        })?;
        let n = out.ok.len();
        Ok((
            output::shaped(py, out.values, &[n, 6, 6])?,
            output::vec1(py, out.ok),
        ))
    }

    /// The accuracy indices (2.54) at every row of `poses`: a dict of `(n,)` arrays
    /// `k_xy_min` (N/m, smallest in-plane translational stiffness), `k_z` (N/m, out of
    /// plane), `k_phi_z` (N m/rad, about `z`) and the mask `ok`.
    #[pyo3(signature = (poses, mode = 0, strict = false))]
    fn accuracy<'py>(
        &self,
        py: Python<'py>,
        poses: ArrayArg<'py>,
        mode: u32,
        strict: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let out = self.run(py, &poses, mode, strict, |m, x, mode| {
            let q = m.robot().inverse_kinematics(x, mode)?;
            let s = m.planar_stiffness(x, &q)?;
            Ok::<[f64; 3], StiffnessError>([s.k_xy_min, s.k_z, s.k_phi_z])
        })?;
        let dict = PyDict::new(py);
        for (k, name) in ["k_xy_min", "k_z", "k_phi_z"].into_iter().enumerate() {
            let column: Vec<f64> = out.values.iter().skip(k).step_by(3).copied().collect();
            dict.set_item(name, output::vec1(py, column))?;
        }
        dict.set_item("ok", output::vec1(py, out.ok))?;
        Ok(dict)
    }
}
