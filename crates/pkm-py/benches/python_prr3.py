"""Benchmark: inverse kinematics + J + 1/kappa of 100 000 3-PRR poses from Python.

The binding (one call of ``pkm.Mechanism.kinematics``) against a numpy implementation of the
same formulas written for this benchmark (closed-form inverse kinematics eq. 2.14, ``A`` and
``B`` of eq. 2.28, ``J = B^-1 A`` eq. 2.30, the normalized Jacobian eq. 2.31 and
``1/kappa = sigma_min / sigma_max`` by numpy's batched SVD), vectorized over the poses (no
Python loop), in the same run. The numpy results are checked against the binding's first.

Run in the virtualenv where ``pkm`` is installed (release build):

    python crates/pkm-py/benches/python_prr3.py [n] [repeats]

It prints the median times, their ratio and the load average; ``RAYON_NUM_THREADS=1`` runs
the binding on one thread.
"""

import os
import sys
import time

import numpy as np

import pkm

R, r, L_B = 1.412, 0.319, 0.620  # design I of Table 2.4
BASE = np.array([7 * np.pi / 6, 11 * np.pi / 6, np.pi / 2])
ACTUATOR = np.array([0.0, 2 * np.pi / 3, 4 * np.pi / 3])
PLATFORM = np.array([np.pi, 5 * np.pi / 3, np.pi / 3])


def numpy_kinematics(poses, mode):
    """IK, J and 1/kappa of the 3-PRR by numpy (row i fails where ``ok[i]`` is False)."""
    p = poses[:, None, :2]  # (n, 1, 2)
    phi = poses[:, 2:3]  # (n, 1)
    a_pts = R * np.stack([np.cos(BASE), np.sin(BASE)], axis=-1)  # (3, 2)
    a = np.stack([np.cos(ACTUATOR), np.sin(ACTUATOR)], axis=-1)  # (3, 2)
    ang = PLATFORM[None, :] + phi  # (n, 3)
    e = np.stack([np.cos(ang), np.sin(ang)], axis=-1)  # (n, 3, 2)
    w = p + r * e - a_pts  # (n, 3, 2), A_i to C_i
    aw = np.einsum("nij,ij->ni", w, a)
    perp2 = np.maximum(np.einsum("nij,nij->ni", w, w) - aw**2, 0.0)
    disc = L_B**2 - perp2
    ok = (disc >= 0.0).all(axis=1)
    sign = np.where((mode >> np.arange(3)) & 1 == 0, 1.0, -1.0)
    q = aw + sign * np.sqrt(np.maximum(disc, 0.0))  # eq. (2.14)
    b = (w - q[..., None] * a) / L_B  # eq. (2.19)
    b_e_e = b[..., 1] * e[..., 0] - b[..., 0] * e[..., 1]
    pivot = np.einsum("nij,ij->ni", b, a)  # B = diag(b_i . a_i)
    ok &= (np.abs(pivot) >= np.finfo(float).eps).all(axis=1)
    pivot = np.where(ok[:, None], pivot, 1.0)
    jac = np.concatenate([b, (r * b_e_e)[..., None]], axis=-1) / pivot[..., None]  # (2.30)
    normalized = jac.copy()
    normalized[:, :, 2] /= np.sqrt(2.0) * r  # eq. (2.31), l_ch = sqrt(2) r
    s = np.linalg.svd(normalized, compute_uv=False)
    ic = s[:, -1] / s[:, 0]
    return q, jac, ic, ok


def median_time(f, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    rng = np.random.default_rng(2009)
    poses = np.column_stack(
        [rng.uniform(-0.25, 0.25, n), rng.uniform(-0.25, 0.25, n), rng.uniform(0.5, 1.8, n)]
    )
    robot = pkm.Mechanism.prr3(R, r, L_B)

    ours = robot.kinematics(poses, mode=0)
    q, jac, ic, ok = numpy_kinematics(poses, 0)
    assert (ours["ok"] == ok).all(), "masks differ"
    assert ok.mean() > 0.5, "most poses should be reachable"
    np.testing.assert_allclose(ours["q"][ok], q[ok], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ours["jacobian"][ok], jac[ok], rtol=1e-9, atol=1e-12)
    # two SVD algorithms agree on sigma_min to about eps * sigma_max: an absolute tolerance
    # on 1/kappa, which is in [0, 1] (near-singular poses have a large relative error)
    np.testing.assert_allclose(ours["inverse_condition"][ok], ic[ok], rtol=0, atol=1e-9)

    t_binding = median_time(lambda: robot.kinematics(poses, mode=0), repeats)
    t_numpy = median_time(lambda: numpy_kinematics(poses, 0), repeats)
    print(f"poses: {n} ({ok.mean():.1%} reachable), repeats: {repeats} (median)")
    print(f"threads: RAYON_NUM_THREADS={os.environ.get('RAYON_NUM_THREADS', 'unset')}, "
          f"cpus: {os.cpu_count()}, parallel feature: {pkm.PARALLEL}")
    print(f"binding: {t_binding * 1e3:.1f} ms  numpy: {t_numpy * 1e3:.1f} ms  "
          f"ratio numpy/binding: {t_numpy / t_binding:.1f}")
    print(f"load average (1, 5, 15 min): {os.getloadavg()}")


if __name__ == "__main__":
    main()
