//! Accuracy: deflections under a wrench and stiffness indices (eq. 2.4, 2.52-2.54).
//!
//! All functions take a 6x6 Cartesian stiffness matrix `K` ordered
//! `(rot_x, rot_y, rot_z, x, y, z)` ([`crate::six_vector`]; N m/rad, N/rad, N/m) and work on
//! its compliance
//! `C = K^-1`: a force alone (no torque) deflects the platform by `C_tt f`, a torque alone
//! rotates it by `C_rr tau`, the platform being free to move in every other direction.
//! They are allocation-free, so an optimizer can call them at every grid point.

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector6};

use crate::error::{Result, StiffnessError, ensure_finite, ensure_finite_result};
use crate::six_vector::{ANGULAR, LINEAR};
use crate::vjm::smallest_relative_eigenvalue;

/// `C = K^-1` by Cholesky factorization.
fn compliance(k: &Matrix6<f64>) -> Result<Matrix6<f64>> {
    ensure_finite("stiffness matrix", k.as_slice())?;
    k.cholesky()
        .map(|c| c.inverse())
        .ok_or_else(|| StiffnessError::NotPositiveDefinite {
            what: "Cartesian stiffness",
            smallest: smallest_relative_eigenvalue(&DMatrix::from_column_slice(6, 6, k.as_slice())),
        })
}

/// Eq. (2.4) solved for the deflection: `delta_X = K^-1 F = (delta_theta; delta_p)` (rad; m)
/// under the wrench `F = (moment; force)` (N m; N) at the reference point.
///
/// # Errors
/// [`StiffnessError::NotPositiveDefinite`] if `K` is singular (a singular posture);
/// [`StiffnessError::NonFinite`] for non-finite inputs; [`StiffnessError::Overflow`] when
/// a stiffness of extreme scale makes the deflection overflow.
pub fn deflection(k: &Matrix6<f64>, wrench: &Vector6<f64>) -> Result<Vector6<f64>> {
    ensure_finite("wrench", wrench.as_slice())?;
    let d = compliance(k)? * wrench;
    ensure_finite_result("deflection", d.as_slice())?;
    Ok(d)
}

/// The pose-wise stiffness indices of a planar manipulator used in (2.52)-(2.54).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PlanarStiffness {
    /// `k_xy^min` (N/m): the worst in-plane translational stiffness, `|F_xy| / |delta_xy|`
    /// minimized over the direction of an in-plane force, i.e. `1 / sigma_max(C_xy)` (2.54a).
    pub k_xy_min: f64,
    /// `k_z = F_z / delta_z = 1 / C_zz` (N/m) (2.54b).
    pub k_z: f64,
    /// `k_phi_z = tau_z / delta_phi_z = 1 / C_phiz,phiz` (N m/rad) (2.54c).
    pub k_phi_z: f64,
}

/// The indices of (2.54) from a Cartesian stiffness matrix.
///
/// Only five entries of `C = K^-1` are needed: with `K = L L^T` (Cholesky),
/// `C_ij = (L^-1 e_i) . (L^-1 e_j)`, so four forward substitutions (columns x, y, z and
/// rot_z of `L^-1`, in the order of [`crate::six_vector`]) replace the full inverse, on fixed-size arrays (this runs at every pose
/// of a regular-workspace search).
///
/// # Errors
/// As [`deflection`].
pub fn planar_stiffness(k: &Matrix6<f64>) -> Result<PlanarStiffness> {
    ensure_finite("stiffness matrix", k.as_slice())?;
    let l = cholesky6(k).ok_or_else(|| StiffnessError::NotPositiveDefinite {
        what: "Cartesian stiffness",
        smallest: smallest_relative_eigenvalue(&DMatrix::from_column_slice(6, 6, k.as_slice())),
    })?;
    let [x, y, z, rot_z] =
        [LINEAR, LINEAR + 1, LINEAR + 2, ANGULAR + 2].map(|j| inverse_column(&l, j));
    let dot = |a: &[f64; 6], b: &[f64; 6]| a.iter().zip(b).map(|(u, v)| u * v).sum::<f64>();
    let indices = PlanarStiffness::from_compliances(
        [dot(&x, &x), dot(&x, &y), dot(&y, &y)],
        dot(&z, &z),
        dot(&rot_z, &rot_z),
    );
    // a positive definite K of extreme scale can still overflow its compliances
    ensure_finite_result(
        "planar stiffness",
        &[indices.k_xy_min, indices.k_z, indices.k_phi_z],
    )?;
    Ok(indices)
}

impl PlanarStiffness {
    /// The indices from the compliance entries they need: `c_xy = [C_xx, C_xy, C_yy]`,
    /// `C_zz` and `C_phiz,phiz`.
    pub(crate) fn from_compliances(c_xy: [f64; 3], c_zz: f64, c_phi_phi: f64) -> Self {
        let [c00, c01, c11] = c_xy;
        // largest eigenvalue of the symmetric 2x2 block C_xy, in closed form
        let half_trace = 0.5 * (c00 + c11);
        let radius = (0.25 * (c00 - c11).powi(2) + c01.powi(2)).sqrt();
        Self {
            k_xy_min: 1.0 / (half_trace + radius),
            k_z: 1.0 / c_zz,
            k_phi_z: 1.0 / c_phi_phi,
        }
    }
}

/// The lower Cholesky factor `L` (`K = L L^T`, rows of the array) of the symmetric matrix `k`
/// (its lower triangle is read), or `None` if `k` is not positive definite.
fn cholesky6(k: &Matrix6<f64>) -> Option<[[f64; 6]; 6]> {
    let mut l = [[0.0; 6]; 6];
    for j in 0..6 {
        let d = k[(j, j)] - (0..j).map(|p| l[j][p] * l[j][p]).sum::<f64>();
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let pivot = d.sqrt();
        l[j][j] = pivot;
        for i in j + 1..6 {
            l[i][j] = (k[(i, j)] - (0..j).map(|p| l[i][p] * l[j][p]).sum::<f64>()) / pivot;
        }
    }
    Some(l)
}

/// Column `j` of `L^-1` by forward substitution (`L` lower triangular with a positive diagonal).
fn inverse_column(l: &[[f64; 6]; 6], j: usize) -> [f64; 6] {
    let mut y = [0.0; 6];
    for i in j..6 {
        let rhs = if i == j { 1.0 } else { 0.0 };
        y[i] = (rhs - (j..i).map(|p| l[i][p] * y[p]).sum::<f64>()) / l[i][i];
    }
    y
}

/// Worst and best translational and rotational stiffness in 6-D (sec. 2.2.6).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct StiffnessRange {
    /// Worst translational stiffness `1 / sigma_max(C_tt)` (N/m): a force in the worst
    /// direction, no torque.
    pub translational_min: f64,
    /// Best translational stiffness `1 / sigma_min(C_tt)` (N/m).
    pub translational_max: f64,
    /// Worst rotational stiffness `1 / sigma_max(C_rr)` (N m/rad): a torque, no force.
    pub rotational_min: f64,
    /// Best rotational stiffness `1 / sigma_min(C_rr)` (N m/rad).
    pub rotational_max: f64,
}

/// The worst/best translational and rotational stiffness of `K`: positive and finite, or an
/// error.
///
/// # Errors
/// As [`deflection`]; [`StiffnessError::NotPositiveDefinite`] also when `K` is so
/// ill-conditioned (or so extreme in scale) that a block of the computed compliance is not
/// positive definite or not finite.
pub fn stiffness_range(k: &Matrix6<f64>) -> Result<StiffnessRange> {
    let c = compliance(k)?;
    // With `K` positive definite, both diagonal blocks of `C` are too; an ill-conditioned `K`
    // can still give a block with a zero or negative computed eigenvalue, whose inverse would
    // be an infinite or negative "stiffness": refused instead.
    let extremes = |block: Matrix3<f64>, what| {
        let values = block.symmetric_eigenvalues();
        let (min, max) = (values.min(), values.max());
        if min > 0.0 && max.is_finite() && (1.0 / min).is_finite() {
            Ok((1.0 / max, 1.0 / min))
        } else {
            Err(StiffnessError::NotPositiveDefinite {
                what,
                smallest: min / max.abs(),
            })
        }
    };
    let (translational_min, translational_max) = extremes(
        c.fixed_view::<3, 3>(LINEAR, LINEAR).into_owned(),
        "translational compliance of the Cartesian stiffness",
    )?;
    let (rotational_min, rotational_max) = extremes(
        c.fixed_view::<3, 3>(ANGULAR, ANGULAR).into_owned(),
        "rotational compliance of the Cartesian stiffness",
    )?;
    Ok(StiffnessRange {
        translational_min,
        translational_max,
        rotational_min,
        rotational_max,
    })
}

/// Required stiffness of (2.54), as constraints `g <= 0` for an optimizer (2.55, g4-g6).
///
/// [`AccuracyRequirements::thesis`] takes `|F_xy| = F_z = 100 N`, `tau_z = 100 N m` and the
/// allowed errors (2.53): `k_xy >= 10^6 N/m`, `k_z >= 10^5 N/m`, and, for `k_phi_z`, the value
/// those numbers imply, `100 / (pi/180) = 5729.6 N m/rad`; the thesis prints
/// `10 / (pi/180)` in (2.54c) and (2.55), see erratum 11. Pass `10.0 / 1f64.to_radians()` to
/// [`AccuracyRequirements::new`] for the printed value.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RawRequirements", into = "RawRequirements")
)]
pub struct AccuracyRequirements {
    k_xy_min: f64,
    k_z_min: f64,
    k_phi_z_min: f64,
}

/// The serialized form of [`AccuracyRequirements`], validated on conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
struct RawRequirements {
    k_xy_min: f64,
    k_z_min: f64,
    k_phi_z_min: f64,
}

impl TryFrom<RawRequirements> for AccuracyRequirements {
    type Error = StiffnessError;
    fn try_from(raw: RawRequirements) -> Result<Self> {
        Self::new(raw.k_xy_min, raw.k_z_min, raw.k_phi_z_min)
    }
}

impl From<AccuracyRequirements> for RawRequirements {
    fn from(r: AccuracyRequirements) -> Self {
        Self {
            k_xy_min: r.k_xy_min,
            k_z_min: r.k_z_min,
            k_phi_z_min: r.k_phi_z_min,
        }
    }
}

impl AccuracyRequirements {
    /// Requirements on `k_xy^min` (N/m), `k_z` (N/m) and `k_phi_z` (N m/rad).
    ///
    /// # Errors
    /// [`StiffnessError::Parameter`] if a threshold lies outside
    /// [`STIFFNESS_DOMAIN`](pkm_kinematics::parameter::STIFFNESS_DOMAIN) (`constraints`
    /// divides by the thresholds, which must neither vanish nor overflow).
    pub fn new(k_xy_min: f64, k_z_min: f64, k_phi_z_min: f64) -> Result<Self> {
        use pkm_kinematics::ensure_stiffness;
        Ok(Self {
            k_xy_min: ensure_stiffness("k_xy_min", k_xy_min)?,
            k_z_min: ensure_stiffness("k_z_min", k_z_min)?,
            k_phi_z_min: ensure_stiffness("k_phi_z_min", k_phi_z_min)?,
        })
    }

    /// The thesis' requirements (2.53)-(2.54), erratum 11 resolved as explained above.
    #[must_use]
    pub fn thesis() -> Self {
        Self {
            k_xy_min: 1e6,
            k_z_min: 1e5,
            k_phi_z_min: 100.0 / 1f64.to_radians(),
        }
    }

    /// Thresholds `(k_xy^min, k_z, k_phi_z)`.
    #[must_use]
    pub fn thresholds(&self) -> [f64; 3] {
        [self.k_xy_min, self.k_z_min, self.k_phi_z_min]
    }

    /// Normalized constraint values `g = 1 - k / k_required` for (g4, g5, g6) of (2.55):
    /// feasible when `<= 0`.
    #[must_use]
    pub fn constraints(&self, indices: &PlanarStiffness) -> [f64; 3] {
        [
            1.0 - indices.k_xy_min / self.k_xy_min,
            1.0 - indices.k_z / self.k_z_min,
            1.0 - indices.k_phi_z / self.k_phi_z_min,
        ]
    }

    /// Whether all three requirements hold.
    #[must_use]
    pub fn satisfied(&self, indices: &PlanarStiffness) -> bool {
        self.constraints(indices).iter().all(|&g| g <= 0.0)
    }
}
