//! The one order of 6-vectors and 6x6 matrices in the workspace: **angular part first, then
//! linear**, as `pkm-kinematics`' twists `(omega; v)` and the body Jacobians of `pkm-dynamics`.
//!
//! * twists `(omega; v)` and small displacements or deflections `(delta_theta; delta_p)`
//!   (rad; m);
//! * wrenches `(moment; force)` (N m; N), so that the power of a wrench on a twist is their
//!   plain dot product;
//! * 6x6 stiffness and compliance matrices with rows and columns
//!   `(rot_x, rot_y, rot_z, x, y, z)`, and 6-row Jacobians with their angular rows first.
//!
//! The constants name the first index of each 3-block, so that code reads
//! `k.fixed_view::<3, 3>(LINEAR, LINEAR)` (the translational block) rather than a bare index.
//!
//! ```
//! use pkm_stiffness::six_vector::{ANGULAR, LINEAR, from_parts};
//! use nalgebra::Vector3;
//! let wrench = from_parts(&Vector3::new(0.0, 0.0, 2.0), &Vector3::new(100.0, 0.0, 0.0));
//! assert_eq!(wrench[ANGULAR + 2], 2.0); // moment about z (N m)
//! assert_eq!(wrench[LINEAR], 100.0); // force along x (N)
//! ```

use nalgebra::{Vector3, Vector6};

/// Index of the first angular component (`omega_x`, `delta_theta_x`, moment `m_x`, `rot_x`).
pub const ANGULAR: usize = 0;

/// Index of the first linear component (`v_x`, `delta_p_x`, force `f_x`, `x`).
pub const LINEAR: usize = 3;

/// The 6-vector `(angular; linear)` from its two parts.
#[must_use]
pub fn from_parts(angular: &Vector3<f64>, linear: &Vector3<f64>) -> Vector6<f64> {
    let mut v = Vector6::zeros();
    v.fixed_rows_mut::<3>(ANGULAR).copy_from(angular);
    v.fixed_rows_mut::<3>(LINEAR).copy_from(linear);
    v
}
