//! Every assembly mode of the planar 3-RPR loop with fixed leg lengths, from one univariate
//! polynomial of degree 6 (Gosselin, Sefrioui and Richard 1992; Gosselin and Merlet 1994).

use nalgebra::{Complex, Matrix3, SMatrix, Vector2, Vector3};

use crate::error::{
    KinematicsError, Result, Singularity, ensure_finite, ensure_finite_result, ensure_non_negative,
};

/// Number of samples of `h` per turn: more than the `2 * 3 + 1` coefficients of `h`.
const SAMPLES: usize = 8;

/// Iterations allowed to the Schur decomposition of the sextic's companion matrix (it
/// converges in a few dozen).
const SCHUR_ITERATIONS: usize = 10_000;

/// Largest imaginary part, relative to `1 + |t|`, of a companion eigenvalue taken as a real
/// root. Newton's method then decides: a complex pair that is not near a real mode fails to
/// close the loop and is dropped.
const REAL_ROOT_TOLERANCE: f64 = 1e-4;

/// Maximum number of Newton iterations that refine a root.
const NEWTON_ITERATIONS: usize = 40;

/// The closed loop of a planar 3-RPR with fixed leg lengths, and every one of its assembly
/// modes.
///
/// A planar platform carries three points `d_i` (in its own frame); with the platform at
/// `x = (p, phi)` they sit at `C_i = p + Rot(phi) d_i`. Leg `i` holds `C_i` at the distance
/// `L_i` from a fixed point `b_i`. This is the forward kinematics of the 3-RPR (leg lengths
/// actuated), and of every planar mechanism that becomes a 3-RPR once its actuators are fixed:
/// the 3-PRR (`b_i` the slider joints, `L_i` the bars), the 3-RRR (`b_i` the elbows).
///
/// # Method
/// For a fixed `phi`, `p` lies at distance `L_i` from the three centres
/// `c_i(phi) = b_i - Rot(phi) d_i`. Subtracting the first circle from the other two gives a
/// linear system `M p = m` (`M = 2 (c_1 - c_0; c_2 - c_0)`,
/// `m_i = |c_i|^2 - |c_0|^2 - L_i^2 + L_0^2`); with `D = det M` and `n = adj(M) m = D p`, the
/// residual
///
/// `h(phi) = |n - D c_0|^2 - L_0^2 D^2`
///
/// vanishes exactly at the assembly modes and has no pole. `h` is a trigonometric polynomial of
/// degree 3 in `phi` (its Fourier coefficients of order 4 to 6, which the products could hold,
/// cancel; the unit tests check it on random geometries): it is determined by its values at
/// eight equally spaced angles, from which a discrete Fourier transform gives its seven
/// coefficients exactly. With `t = tan((phi - phi_0) / 2)`, `(1 + t^2)^3 h` is a real
/// polynomial `S(t)` of degree 6 whose leading coefficient is `h(phi_0 + pi)`; `phi_0 + pi` is
/// the sample of largest `|h|`, which keeps `S` of full degree, with no root at `t = infinity`. The real roots of `S` are the eigenvalues of its
/// companion matrix; each one is refined by Newton's method on the loop closure, and the
/// refined poses are de-duplicated.
///
/// # What is guaranteed
/// Every real assembly mode is a real root of `S`, and `S` has at most six: the method returns
/// all of them, up to the accuracy of the eigenvalues. Two modes closer than that accuracy
/// (at a parallel singularity, where two of them merge) may come back as one. Where the
/// modes form a continuum (the platform moves with the legs fixed), no sample of it is
/// returned as if it were an isolated mode: if `h` vanishes identically, or the three leg
/// circles coincide at a root, [`KinematicsError::Singular`] is returned; a continuum at a
/// single orientation (a platform congruent to the base on three equal legs translates on a
/// circle at `phi = 0`) is a multiple root at which Newton's method stalls, and it is left
/// out of the returned modes.
///
/// # Example
/// ```
/// use pkm_kinematics::mechanisms::Rpr3Loop;
/// use pkm_kinematics::na::Vector2;
///
/// // An equilateral platform on an equilateral base, legs of equal length.
/// let base = [0.0f64, 120.0, 240.0].map(|a| {
///     let a = a.to_radians();
///     Vector2::new(a.cos(), a.sin())
/// });
/// let platform = base.map(|b| b * 0.3);
/// let modes = Rpr3Loop::new(base, platform, [0.8; 3])?.assembly_modes()?;
/// assert!(!modes.is_empty() && modes.len() <= 6);
/// # Ok::<(), pkm_kinematics::KinematicsError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rpr3Loop {
    /// Fixed leg points `b_i` in the base frame (m).
    base: [Vector2<f64>; 3],
    /// Platform points `d_i` in the platform frame (m).
    platform: [Vector2<f64>; 3],
    /// Leg lengths `L_i` (m).
    lengths: [f64; 3],
    /// Length scale of the loop (m), for the tolerances.
    scale: f64,
}

impl Rpr3Loop {
    /// The loop with fixed points `b_i` (base frame), platform points `d_i` (platform frame)
    /// and leg lengths `L_i`, all in m.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] for a non-finite coordinate or length;
    /// [`KinematicsError::Parameter`] for a negative length.
    pub fn new(
        base: [Vector2<f64>; 3],
        platform: [Vector2<f64>; 3],
        lengths: [f64; 3],
    ) -> Result<Self> {
        for point in &base {
            ensure_finite("fixed leg point", point.as_slice())?;
        }
        for point in &platform {
            ensure_finite("platform point", point.as_slice())?;
        }
        for length in lengths {
            ensure_non_negative("leg length", length)?;
        }
        let spread = |points: &[Vector2<f64>; 3]| {
            points
                .iter()
                .map(|p| (p - points[0]).norm())
                .fold(0.0, f64::max)
        };
        let scale = (spread(&base) + spread(&platform) + lengths.iter().sum::<f64>())
            .max(f64::MIN_POSITIVE);
        Ok(Self {
            base,
            platform,
            lengths,
            scale,
        })
    }

    /// The residual `h(phi)` (m^8) whose roots are the assembly modes, and the position
    /// `p = n / D` (m) at `phi` when `D != 0`.
    #[must_use]
    pub fn residual(&self, phi: f64) -> (f64, Option<Vector2<f64>>) {
        let (sin, cos) = phi.sin_cos();
        let rotate = |d: &Vector2<f64>| Vector2::new(cos * d.x - sin * d.y, sin * d.x + cos * d.y);
        let c: [Vector2<f64>; 3] =
            std::array::from_fn(|i| self.base[i] - rotate(&self.platform[i]));
        let (u, v) = (2.0 * (c[1] - c[0]), 2.0 * (c[2] - c[0]));
        let l2 = self.lengths.map(|l| l * l);
        let m1 = c[1].norm_squared() - c[0].norm_squared() - l2[1] + l2[0];
        let m2 = c[2].norm_squared() - c[0].norm_squared() - l2[2] + l2[0];
        let d = u.x * v.y - u.y * v.x;
        let n = Vector2::new(v.y * m1 - u.y * m2, u.x * m2 - v.x * m1);
        let h = (n - c[0] * d).norm_squared() - l2[0] * d * d;
        (h, (d != 0.0).then(|| n / d))
    }

    /// The loop-closure residuals `(|C_i - b_i|^2 - L_i^2) / 2` (m^2) at the pose
    /// `x = (p_x, p_y, phi)`, and their Jacobian.
    fn closure(&self, x: &Vector3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
        let (sin, cos) = x[2].sin_cos();
        let mut f = Vector3::zeros();
        let mut jac = Matrix3::zeros();
        for i in 0..3 {
            let d = self.platform[i];
            let rd = Vector2::new(cos * d.x - sin * d.y, sin * d.x + cos * d.y);
            let w = Vector2::new(x[0], x[1]) + rd - self.base[i];
            f[i] = 0.5 * (w.norm_squared() - self.lengths[i] * self.lengths[i]);
            jac[(i, 0)] = w.x;
            jac[(i, 1)] = w.y;
            // d(Rot(phi) d)/dphi is the quarter turn of Rot(phi) d
            jac[(i, 2)] = w.y * rd.x - w.x * rd.y;
        }
        (f, jac)
    }

    /// Newton's method on the loop closure from `x`; `None` if it does not close the loop.
    fn refine(&self, mut x: Vector3<f64>) -> Option<Vector3<f64>> {
        let tolerance = 1e-12 * self.scale * self.scale;
        for _ in 0..NEWTON_ITERATIONS {
            let (f, jac) = self.closure(&x);
            let step = jac.lu().solve(&f)?;
            x -= step;
            if step.xy().norm() <= 1e-15 * self.scale && step[2].abs() <= 1e-15 {
                break;
            }
        }
        let (f, _) = self.closure(&x);
        (f.amax() <= tolerance && x.iter().all(|c| c.is_finite())).then_some(x)
    }

    /// The position at a root `phi` of `h`: `n / D`, or, where the three centres are
    /// collinear (`D = 0`), an intersection of the two leg circles whose centres are furthest
    /// apart (the one nearer the third circle). `None` if those circles do not meet.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] if the three centres coincide: the platform then
    /// translates on a circle with the legs fixed, a continuum of assembly modes.
    fn position(&self, phi: f64) -> Result<Option<Vector2<f64>>> {
        let (_, p) = self.residual(phi);
        if let Some(p) = p.filter(|p| p.iter().all(|c| c.is_finite())) {
            return Ok(Some(p));
        }
        let (sin, cos) = phi.sin_cos();
        let centres: [Vector2<f64>; 3] = std::array::from_fn(|i| {
            let d = self.platform[i];
            self.base[i] - Vector2::new(cos * d.x - sin * d.y, sin * d.x + cos * d.y)
        });
        let [(i, j, k), ..] = {
            let mut pairs = [(0, 1, 2), (0, 2, 1), (1, 2, 0)];
            pairs.sort_by(|a, b| {
                let gap = |p: &(usize, usize, usize)| (centres[p.1] - centres[p.0]).norm();
                gap(b).total_cmp(&gap(a))
            });
            pairs
        };
        let gap = centres[j] - centres[i];
        let dist = gap.norm();
        if dist <= 1e-14 * self.scale {
            return Err(KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: 0.0,
            });
        }
        let (li, lj, lk) = (self.lengths[i], self.lengths[j], self.lengths[k]);
        let along = (dist * dist + li * li - lj * lj) / (2.0 * dist);
        if along.abs() > li * (1.0 + 1e-9) {
            return Ok(None);
        }
        let across = (li * li - along * along).max(0.0).sqrt();
        let (e, n) = (gap / dist, Vector2::new(-gap.y, gap.x) / dist);
        let base = centres[i] + e * along;
        let miss = |p: &Vector2<f64>| ((p - centres[k]).norm() - lk).abs();
        let (plus, minus) = (base + n * across, base - n * across);
        Ok(Some(if miss(&plus) <= miss(&minus) {
            plus
        } else {
            minus
        }))
    }

    /// The real roots `phi` (rad) of `h`, at most six.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] if `h` vanishes identically;
    /// [`KinematicsError::Overflow`] if its coefficients overflow and
    /// [`KinematicsError::NoConvergence`] if the eigenvalues of its companion matrix are not
    /// found.
    pub fn residual_roots(&self) -> Result<Vec<f64>> {
        let step = std::f64::consts::TAU / SAMPLES as f64;
        let samples: [f64; SAMPLES] = std::array::from_fn(|j| self.residual(step * j as f64).0);
        let (peak, &h_peak) = samples
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .unwrap_or((0, &0.0));
        if !h_peak.is_finite() {
            return Err(KinematicsError::NonFinite {
                what: "assembly residual",
                index: peak,
                value: h_peak,
            });
        }
        if h_peak == 0.0 {
            return Err(KinematicsError::Singular {
                kind: Singularity::Parallel,
                inverse_condition: 0.0,
            });
        }
        // Fourier coefficients a_k, k = -3..=3, of h(phi_0 + theta) with phi_0 + pi at the
        // largest sample: a_k = e^{i k phi_0} / 8 sum_j h_j e^{-i k phi_j}.
        let phi0 = step * peak as f64 - std::f64::consts::PI;
        let coefficient = |k: i32| {
            let sum: Complex<f64> = samples
                .iter()
                .enumerate()
                .map(|(j, &h)| Complex::from_polar(h, -f64::from(k) * step * j as f64))
                .sum();
            sum * Complex::from_polar(1.0 / SAMPLES as f64, f64::from(k) * phi0)
        };
        let poly = sextic(std::array::from_fn(|k| coefficient(k as i32 - 3)));
        // companion matrix of the monic sextic; poly[6] = h(phi_0 + pi) = h_peak != 0
        let mut companion = SMatrix::<f64, 6, 6>::zeros();
        for row in 1..6 {
            companion[(row, row - 1)] = 1.0;
        }
        for row in 0..6 {
            companion[(row, 5)] = -poly[row] / poly[6];
        }
        // coefficients that overflow (joint positions of 1e154 m) would make the Schur
        // iteration run forever; it is also bounded, as a non-finite input is not its only
        // way not to converge
        ensure_finite_result("assembly sextic", companion.as_slice())?;
        let schur = nalgebra::Schur::try_new(companion, f64::EPSILON, SCHUR_ITERATIONS).ok_or(
            KinematicsError::NoConvergence {
                iterations: SCHUR_ITERATIONS,
                residual: f64::NAN,
            },
        )?;
        let mut roots: Vec<f64> = schur
            .complex_eigenvalues()
            .iter()
            .filter(|t| t.im.abs() <= REAL_ROOT_TOLERANCE * (1.0 + t.re.abs()))
            .map(|t| phi0 + 2.0 * t.re.atan())
            .collect();
        roots.sort_by(f64::total_cmp);
        Ok(roots)
    }

    /// Every real assembly mode `x = (p_x, p_y, phi)` (m, m, rad, `phi` in `(-pi, pi]`), at
    /// most six, ordered by `phi`. An empty vector means the loop cannot be closed.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] at an architecture singularity (see the
    /// [type docs](Rpr3Loop)); [`KinematicsError::NonFinite`] if the residual overflows.
    pub fn assembly_modes(&self) -> Result<Vec<Vector3<f64>>> {
        let mut modes: Vec<Vector3<f64>> = Vec::with_capacity(6);
        for phi in self.residual_roots()? {
            let Some(p) = self.position(phi)? else {
                continue;
            };
            let Some(mut x) = self.refine(Vector3::new(p.x, p.y, phi)) else {
                continue;
            };
            x[2] = wrap_angle(x[2]);
            let duplicate = modes.iter().any(|m| {
                (m.xy() - x.xy()).norm() <= 1e-10 * self.scale
                    && wrap_angle(m[2] - x[2]).abs() <= 1e-10
            });
            if !duplicate {
                modes.push(x);
            }
        }
        modes.sort_by(|a, b| a[2].total_cmp(&b[2]));
        Ok(modes)
    }
}

/// The real coefficients `s_0..s_6` (ascending powers of `t`) of
/// `S(t) = (1 + t^2)^3 sum_k a_k e^{i k theta}` with `t = tan(theta / 2)`, from the Fourier
/// coefficients `a[k + 3] = a_k`, `k = -3..=3`.
///
/// Since `e^{i theta} = (1 + i t) / (1 - i t)` and `1 + t^2 = (1 + i t)(1 - i t)`, each term
/// is `a_k (1 + i t)^{3 + k} (1 - i t)^{3 - k}`; for a real `h` (`a_{-k}` the conjugate of
/// `a_k`) the imaginary parts cancel.
fn sextic(a: [Complex<f64>; 7]) -> [f64; 7] {
    // powers of (1 + i t) and (1 - i t), ascending coefficients
    let mut plus = [[Complex::new(0.0, 0.0); 7]; 7];
    let mut minus = plus;
    plus[0][0] = Complex::new(1.0, 0.0);
    minus[0][0] = Complex::new(1.0, 0.0);
    for n in 1..7 {
        for c in 0..7 {
            let shifted = if c > 0 {
                plus[n - 1][c - 1]
            } else {
                Complex::new(0.0, 0.0)
            };
            plus[n][c] = plus[n - 1][c] + shifted * Complex::new(0.0, 1.0);
            let shifted = if c > 0 {
                minus[n - 1][c - 1]
            } else {
                Complex::new(0.0, 0.0)
            };
            minus[n][c] = minus[n - 1][c] - shifted * Complex::new(0.0, 1.0);
        }
    }
    let mut s = [0.0; 7];
    for (index, coefficient) in a.iter().enumerate() {
        let (p, m) = (&plus[index], &minus[6 - index]);
        for i in 0..7 {
            for j in 0..7 - i {
                s[i + j] += (coefficient * p[i] * m[j]).re;
            }
        }
    }
    s
}

/// `phi` wrapped to `(-pi, pi]`.
pub(crate) fn wrap_angle(phi: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let wrapped = (phi + std::f64::consts::PI).rem_euclid(two_pi) - std::f64::consts::PI;
    if wrapped <= -std::f64::consts::PI {
        wrapped + two_pi
    } else {
        wrapped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator, so that the unit tests need no dependency.
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    fn random_loop(state: &mut u64) -> Rpr3Loop {
        let base = std::array::from_fn(|_| Vector2::new(lcg(state), lcg(state)));
        let platform = std::array::from_fn(|_| Vector2::new(lcg(state), lcg(state)) * 0.5);
        let lengths = std::array::from_fn(|_| 0.5 + lcg(state).abs());
        Rpr3Loop::new(base, platform, lengths).unwrap()
    }

    #[test]
    fn residual_is_a_trigonometric_polynomial_of_degree_three() {
        // the eight-sample reconstruction must equal h at angles between the samples, which
        // fails if h had a Fourier component of order 4 or more
        let mut state = 7;
        for _ in 0..50 {
            let lp = random_loop(&mut state);
            let step = std::f64::consts::TAU / SAMPLES as f64;
            let samples: Vec<f64> = (0..SAMPLES)
                .map(|j| lp.residual(step * j as f64).0)
                .collect();
            let norm = samples.iter().map(|h| h.abs()).fold(0.0, f64::max);
            for probe in 0..20 {
                let phi = 0.37 + 0.29 * f64::from(probe);
                // trigonometric interpolation with the order-4 term split evenly
                let mut value = 0.0;
                for k in -4i32..=4 {
                    let weight = if k.abs() == 4 { 0.5 } else { 1.0 };
                    let a: Complex<f64> = samples
                        .iter()
                        .enumerate()
                        .map(|(j, &h)| Complex::from_polar(h, -f64::from(k) * step * j as f64))
                        .sum::<Complex<f64>>()
                        / SAMPLES as f64;
                    value += weight * (a * Complex::from_polar(1.0, f64::from(k) * phi)).re;
                }
                let exact = lp.residual(phi).0;
                assert!((value - exact).abs() <= 1e-10 * norm, "{value} vs {exact}");
            }
        }
    }

    #[test]
    fn sextic_matches_the_residual() {
        let mut state = 11;
        let lp = random_loop(&mut state);
        let step = std::f64::consts::TAU / SAMPLES as f64;
        let samples: Vec<f64> = (0..SAMPLES)
            .map(|j| lp.residual(step * j as f64).0)
            .collect();
        let a: [Complex<f64>; 7] = std::array::from_fn(|index| {
            let k = index as i32 - 3;
            samples
                .iter()
                .enumerate()
                .map(|(j, &h)| Complex::from_polar(h, -f64::from(k) * step * j as f64))
                .sum::<Complex<f64>>()
                / SAMPLES as f64
        });
        let s = sextic(a);
        for t in [-3.0, -0.4, 0.0, 0.7, 2.5] {
            let poly: f64 = s.iter().rev().fold(0.0, |acc, c| acc * t + c);
            let theta = 2.0 * f64::atan(t);
            let direct = lp.residual(theta).0 * (1.0 + t * t).powi(3);
            assert!(
                (poly - direct).abs() <= 1e-10 * direct.abs().max(1.0),
                "{poly} vs {direct}"
            );
        }
    }
}
