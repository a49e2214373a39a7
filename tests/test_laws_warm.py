"""The warm closed loop's SVD of D (fx_svd3n_gram) from starts near the answer, where its short
paths run: the Newton-Schulz re-orthonormalisation of a start orthonormal to <= 1e-8
(orth3_near; orth3_cross beyond), the small-rotation series of sym3_rot and the side-by-side
last sweep (sym3_tiny).  Reuses the C build and the helpers of tests/test_laws.py.
"""
from __future__ import annotations

import ctypes as C

import numpy as np

from test_laws import PD, R, lib, ptr  # noqa: F401


def _svd_gram(lib, D, U0):
    f = lib.fx_svd3n_gram
    f.restype, f.argtypes = C.c_int, [PD, C.c_int, PD, PD, PD, PD, PD]
    N = D.shape[1]
    U, S, Vt, Bt = np.zeros(9), np.zeros(3), np.zeros(3 * N), np.zeros(3 * N)
    u0 = None if U0 is None else ptr(np.ascontiguousarray(U0, float).ravel().copy())
    assert f(ptr(np.ascontiguousarray(D)), N, u0, ptr(U), ptr(S), ptr(Vt), ptr(Bt)) == 0
    return U.reshape(3, 3), S, Bt.reshape(N, 3)


def _rotation(axis, angle):
    """Rodrigues: the rotation by angle about the unit axis."""
    k = axis / np.linalg.norm(axis)
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * (K @ K)


def test_svd3n_gram_from_near_starts_matches_numpy(lib):
    """Starts U_ref G (G a rotation by 1e-12 .. 1e-3 rad: the last-sweep-at-once and the series
    paths) and U_ref + noise (1e-12 .. 1e-9: not orthonormal, re-orthonormalised by the
    Newton-Schulz step; 1e-6: by the cross product), on generic D (singular values 0.4 .. 1
    sigma_11) and on D with sigma_11 ~ sigma_22 (1e-12 .. 1e-8 relative) and sigma_33 ~ 0
    (1e-13 .. 1e-9 sigma_11), 3 / 4 / 5 devices: S equals numpy's to 4e-15 sigma_11, U is orthogonal to 1e-14, Bt = D^T U to 1e-14
    sigma_11 and the SDA output D^T U W U^T l_r numpy's (laws_ref.cmg_invert) to 1e-12 of its
    largest entry (observed 5e-15).  Fails if the Newton-Schulz step or the series leave U
    non-orthogonal (tried: a sign of the step, a series coefficient, a column of the last sweep)."""
    rng = np.random.default_rng(81)
    worst = 0.0
    for k in range(60):
        N = (4, 3, 5)[k % 3]
        Uq = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        Vq = np.linalg.qr(rng.normal(size=(N, N)))[0][:3]
        s1 = 10 ** rng.uniform(-1, 1)
        if k % 2:
            s = np.array([s1, s1 * (1 - 10 ** rng.uniform(-12, -8)), s1 * 10 ** rng.uniform(-13, -9)])
        else:
            s = np.sort(s1 * rng.uniform(0.4, 1.0, size=3))[::-1]      # generic, well conditioned
            s[0] = s1
        D = np.ascontiguousarray(Uq @ np.diag(s) @ Vq)
        alpha = (0.1, 0.3, 1.0)[(k // 2) % 3] * s1 ** 2
        l_r = rng.normal(size=3)
        ref_dd = R.cmg_invert(D, R.INV_SDA, alpha, l_r)
        scale = np.max(np.abs(ref_dd))
        Un, sn, _ = np.linalg.svd(D)
        starts = [Un @ _rotation(rng.normal(size=3), 10 ** rng.uniform(-12, -9)),
                  Un @ _rotation(rng.normal(size=3), 10 ** rng.uniform(-7, -3)),
                  Un + 10 ** rng.uniform(-12, -9) * rng.normal(size=(3, 3)),
                  Un + 1e-6 * rng.normal(size=(3, 3))]
        for U0 in starts:
            U, S, Bt = _svd_gram(lib, D, U0)
            assert np.max(np.abs(S - sn)) <= 4e-15 * sn[0], (k, S, sn)
            assert np.max(np.abs(U.T @ U - np.eye(3))) <= 1e-14, k
            assert np.max(np.abs(Bt - D.T @ U)) <= 1e-14 * sn[0], k
            w = np.array([1 / S[0] ** 2, 1 / S[1] ** 2, 1 / (S[2] ** 2 + alpha)])
            out = Bt @ (w * (U.T @ l_r))                        # the SDA sum of invert_core
            err = np.max(np.abs(out - ref_dd)) / scale
            worst = max(worst, err)
            assert err <= 1e-12, (k, err)
    assert worst > 0.0                                          # compared, not skipped
