//! Python bindings of pkm: the native module `pkm._pkm` of the Python package `pkm`.
//!
//! Built by maturin with PyO3's stable ABI (`abi3-py39`: one wheel for CPython 3.9 and
//! newer). Every vectorized call takes a 2-D array of `n` rows, checks its shape and that it
//! is finite, releases the GIL and evaluates the rows (in parallel with the `parallel`
//! feature; the results do not depend on the number of threads), and returns numpy arrays.
//!
//! * [`mechanism`]: the thesis presets and described mechanisms; inverse kinematics,
//!   Jacobians and `1/kappa` over arrays of poses;
//! * [`stiffness`]: the 3-PRR stiffness model and its accuracy indices (2.54);
//! * [`dynamics`]: inverse dynamics and energies of the 3-PRR and the Orthoglide 3-axis along
//!   sampled trajectories;
//! * [`design`]: the 3-PRR design study (2.55) over a population;
//! * [`described`]: the design family of a described mechanism over named parameters of its
//!   description (mass of its bodies against its worst translational stiffness), over a
//!   population or optimized by NSGA-II, for descriptions of 2, 3 and 6 coordinates;
//! * [`placement`]: the Orthoglide 3-axis path placement (4.29)-(4.30) over a population;
//! * [`error`]: the exception hierarchy (`pkm.PkmError`, a `ValueError`) that carries the
//!   Rust errors' messages;
//! * [`input`], [`output`], [`rows`]: array checks, array building and the row loop.
//!
//! Units are SI throughout (m, rad, kg, N, J, s), as in the Rust crates.
//!
//! The Python modules of the package (`python/pkm`) build on this one: `pkm.pymoo` (a pymoo
//! `Problem` around `Prr3Study`, `DescribedFamily` or `OrthoglidePlacement`) and `pkm.sweep`
//! (design-family sweeps, the 3-PRR's working modes and the shipped described mechanisms, each
//! with its own NSGA-II run, on Dask or in one process with the same fronts).
//!
//! # Cargo features
//! * `parallel` (default): vectorized calls spread their rows over rayon's threads (the
//!   results are the same on any number of threads).
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod described;
pub mod design;
pub mod dynamics;
pub mod error;
pub mod input;
pub mod mechanism;
pub mod output;
pub mod placement;
pub mod rows;
pub mod stiffness;

use pyo3::prelude::*;

/// The native module `pkm._pkm` (re-exported by the package `pkm`).
#[pymodule]
fn _pkm(m: &Bound<'_, PyModule>) -> PyResult<()> {
    error::register(m)?;
    m.add_class::<mechanism::Mechanism>()?;
    m.add_class::<stiffness::Prr3Stiffness>()?;
    m.add_class::<dynamics::Dynamics>()?;
    m.add_class::<design::Prr3Study>()?;
    m.add_class::<described::DescribedFamily>()?;
    m.add_class::<placement::OrthoglidePlacement>()?;

    m.add("PARALLEL", cfg!(feature = "parallel"))?;
    Ok(())
}
