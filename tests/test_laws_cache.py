"""The closed loop's run constants (fx_loop_cache) and the warm-started SVD (fx_svd3n_from).

fx_loop_law_cached must give bit-identical outputs to fx_loop_law for an all-MW cluster (axes,
J of eq. 216 and the eq. 217 / 235 factorisation computed once per run), and fx_svd3n_from the
same SVD as fx_svd3n / numpy at random, near-singular and eq. 272 pyramid matrices from any
starting basis.  Reuses the C build and the helpers of tests/test_laws.py.
"""
from __future__ import annotations

import ctypes as C

import numpy as np

from test_laws import (CCMGP, CMWP, COLP, CSRC, PD, D2R, R, COut, I_hub, _compile,  # noqa: F401
                       assert_out_equal, c_cluster, c_lyap, c_state, c_steer, lib, make_loop, mw_pyramid4,
                       out_arrays, plant_params, ptr, pyramid, rand_lyap, rand_q, rand_state, rand_steer, ref,
                       rel, smallsat_mw)


def _bind(lib):
    f = lib.fx_svd3n_from
    f.restype, f.argtypes = C.c_int, [PD, C.c_int, PD, PD, PD, PD, PD]
    g = lib.fx_loop_law_cached
    g.restype, g.argtypes = C.c_int, [C.c_void_p, C.c_void_p, C.c_double, PD, PD]
    h = lib.fx_loop_law
    h.restype, h.argtypes = C.c_int, [C.c_void_p, C.c_double, PD, PD]
    f = lib.fx_svd3n_gram
    f.restype, f.argtypes = C.c_int, [PD, C.c_int, PD, PD, PD, PD, PD]


def _svd_from(lib, D, U0, fn="fx_svd3n_from"):
    N = D.shape[1]
    U, S, Vt, Bt = np.zeros(9), np.zeros(3), np.zeros(3 * N), np.zeros(3 * N)
    u0 = None if U0 is None else ptr(np.ascontiguousarray(U0, float).ravel().copy())
    assert getattr(lib, fn)(ptr(np.ascontiguousarray(D)), N, u0, ptr(U), ptr(S), ptr(Vt), ptr(Bt)) == 0
    return U.reshape(3, 3), S, Vt.reshape(N, 3), Bt.reshape(N, 3)


def _svd_gram(lib, D, U0):
    return _svd_from(lib, D, U0, "fx_svd3n_gram")


def _check(lib, D, U0, svd=_svd_from):
    N = D.shape[1]
    U, S, Vt, Bt = svd(lib, D, U0)
    Uc, Sc, Vc, Bc = _svd_from(lib, D, None)
    sn = np.linalg.svd(D, compute_uv=False)
    s1 = sn[0]
    assert np.max(np.abs(S[: len(sn)] - sn)) <= 4e-15 * s1, (S, sn)        # numpy's singular values
    assert np.max(np.abs(S - Sc)) <= 4e-15 * s1                             # = the cold start's
    assert np.all(S[N:] == 0.0) and np.all(np.diff(S) <= 0)                 # eq. 252
    assert np.allclose(U.T @ U, np.eye(3), atol=1e-14)
    assert np.max(np.abs(U @ np.diag(S) @ Vt.T - D)) <= 1e-14 * s1         # eq. 251
    assert np.max(np.abs(Bt - D.T @ U)) <= 1e-14 * s1
    # what SDA uses (eqs. 262-263): sum_k Bt_k w_k u_k^T, invariant to the signs of u_k
    w = np.array([1 / S[0] ** 2, 1 / S[1] ** 2 if S[1] > 0 else 0.0, 1 / (S[2] ** 2 + 0.1)])
    wc = np.array([1 / Sc[0] ** 2, 1 / Sc[1] ** 2 if Sc[1] > 0 else 0.0, 1 / (Sc[2] ** 2 + 0.1)])
    if N >= 3 and sn[1] > 1e-3 * s1 and sn[0] - sn[1] > 1e-3 * s1 and sn[1] - sn[2] > 1e-3 * s1:
        P, Pc = Bt @ np.diag(w) @ U.T, Bc @ np.diag(wc) @ Uc.T
        assert np.max(np.abs(P - Pc)) <= 1e-11 * np.max(np.abs(Pc))


def test_svd3n_from_against_numpy_and_the_cold_start(lib, pyramid):
    _bind(lib)
    rng = np.random.default_rng(71)
    for k in range(240):
        N = int(rng.integers(1, 9))
        D = rng.normal(size=(3, N))
        if k % 3 == 1 and N >= 3:                                           # near rank 2
            U, s, Vt = np.linalg.svd(D)
            s[2] *= 10 ** rng.uniform(-12, -4)
            D = U @ np.diag(s) @ Vt[:3]
        if k % 7 == 2 and N >= 2:                                           # exact rank 1
            D = np.outer(rng.normal(size=3), rng.normal(size=N))
        Un = np.linalg.svd(D)[0]
        starts = [np.linalg.qr(rng.normal(size=(3, 3)))[0],                # any orthogonal basis
                  Un + 1e-3 * rng.normal(size=(3, 3)),                      # a nearby D's U, not orthogonal
                  Un[:, ::-1] * np.array([1.0, -1.0, 1.0]),                # permuted, a sign flipped
                  np.zeros((3, 3)),                                         # unusable: the identity
                  np.outer(np.ones(3), [1.0, 1.0, 1.0])]                    # dependent columns: the identity
        for U0 in starts:
            _check(lib, D, U0)
    # unusable starts and NULL are the cold start, bit for bit
    D = rng.normal(size=(3, 4))
    a, b = _svd_from(lib, D, None), _svd_from(lib, D, np.zeros((3, 3)))
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    # the pyramid D of eq. 272 near and at the Table 2 singular angles, from the U one step before
    sc, cl = pyramid
    d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
    for eps in (0.0, 1e-6, 1e-4, 1e-2, 0.3):
        d = d0 + eps * rng.normal(size=4)
        _, D = R.cmg_BD(cl, d, np.zeros(3), R.D_APPROX)
        _, Dp = R.cmg_BD(cl, d + 1e-3 * rng.normal(size=4), np.zeros(3), R.D_APPROX)
        _check(lib, D, _svd_from(lib, Dp, None)[0])


def test_loop_law_cached_is_bit_identical_for_wheels(lib, smallsat_mw):
    """All-MW clusters: the cached axes, J (eq. 216) and the recorded elimination of eq. 217 /
    235 give the same bytes as the uncached loop, call after call (MW Lyapunov, eq. 234, and
    the open-loop SPM of eq. 335, exact and minimum-norm distributions, 3 and 4 wheels)."""
    _bind(lib)
    rng = np.random.default_rng(72)
    nbytes = lib.fx_laws_sizeof(9)
    assert nbytes > 0
    for sc, cl in (smallsat_mw, (smallsat_mw[0], mw_pyramid4())):
        n = cl.n
        Ib = I_hub(sc)
        ccl = c_cluster(lib, cl)
        p = plant_params(cl, Ib)
        for fam, dist in ((0, R.DIST_EXACT), (0, R.DIST_MINNORM), (2, R.DIST_EXACT), (2, R.DIST_MINNORM)):
            if dist == R.DIST_EXACT and n != 3:
                continue
            if fam == 0:
                par = CMWP(lyap=c_lyap(rand_lyap(rng)), dist=dist)
            else:
                par = COLP(kind=R.OL_SPM, t_start=0.0, t_man=50.0, t_r=0.0, theta_spm=0.7, dist=dist)
                par.h_final[:] = list(rng.normal(size=3) * 5)
            loops = [make_loop(lib, ccl, fam, par, "mwrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_hswa=6,
                               x_q=6 + n, v_omega=0, u_gw=6) for _ in range(2)]
            K = (C.c_char * nbytes)()
            nonzero = 0
            for k in range(25):
                x = np.concatenate([rng.normal(size=6) * 0.1, rng.normal(size=n) * 5 + 7, rand_q(rng)])
                u1, u2 = np.zeros(6 + n), np.zeros(6 + n)
                t = 30.0 + 0.5 * k                                  # inside the maneuver
                r1 = lib.fx_loop_law(ref(loops[0]), t, ptr(x), ptr(u1))
                r2 = lib.fx_loop_law_cached(ref(loops[1]), C.cast(K, C.c_void_p), t, ptr(x), ptr(u2))
                assert r1 == r2 == 0, (r1, r2)
                assert np.array_equal(u1, u2)
                assert bytes(loops[0].st) == bytes(loops[1].st)
                assert bytes(loops[0].out) == bytes(loops[1].out)
                nonzero += np.linalg.norm(u1[6:]) > 0
            assert nonzero >= 20, nonzero                                       # the law acted


def test_loop_law_cached_wheels_nonfinite_state_as_uncached(lib, smallsat_mw):
    """All-MW clusters, once the run constants are cached (fx_loop_cache.st_const_ok, only the
    per-call entries of the law state checked): a non-finite x entry (omega, h_swa, q) or time
    still gives the uncached loop's error code, output bytes and state bytes, and the next
    finite call the same result again."""
    _bind(lib)
    rng = np.random.default_rng(73)
    nbytes = lib.fx_laws_sizeof(9)
    sc, cl = smallsat_mw
    n = cl.n
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib)
    for fam in (0, 2):
        if fam == 0:
            par = CMWP(lyap=c_lyap(rand_lyap(rng)), dist=R.DIST_EXACT)
        else:
            par = COLP(kind=R.OL_SPM, t_start=0.0, t_man=50.0, t_r=0.0, theta_spm=0.7, dist=R.DIST_EXACT)
            par.h_final[:] = list(rng.normal(size=3) * 5)
        loops = [make_loop(lib, ccl, fam, par, "mwrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_hswa=6,
                           x_q=6 + n, v_omega=0, u_gw=6) for _ in range(2)]
        K = (C.c_char * nbytes)()
        bad = 0
        for k in range(16):
            x = np.concatenate([rng.normal(size=6) * 0.1, rng.normal(size=n) * 5 + 7, rand_q(rng)])
            t = 30.0 + 0.5 * k
            if k >= 3 and k % 3 == 0:                       # after the constants are cached
                x[[0, 6, 6 + n + 1, 6 + n - 1][(k // 3) % 4]] = (np.nan, np.inf, -np.inf, np.nan)[k % 4]
            elif k >= 3 and k % 3 == 1 and k < 12:
                t = np.nan
            u1, u2 = np.zeros(6 + n), np.zeros(6 + n)
            r1 = lib.fx_loop_law(ref(loops[0]), t, ptr(x), ptr(u1))
            r2 = lib.fx_loop_law_cached(ref(loops[1]), C.cast(K, C.c_void_p), t, ptr(x), ptr(u2))
            assert r1 == r2, (k, r1, r2)
            bad += r1 != 0
            assert np.array_equal(u1, u2, equal_nan=True)
            assert bytes(loops[0].st) == bytes(loops[1].st)
            assert bytes(loops[0].out) == bytes(loops[1].out)
        assert bad >= 6, bad                                 # the non-finite calls failed


def test_sda_at_near_double_and_near_zero_singular_values_matches_numpy(lib):
    """SDA (eqs. 262-263) where the SVD is hardest: sigma_11 and sigma_22 within 1e-8 of each
    other (their singular vectors barely defined) and sigma_33 ~ 0 (1e-13 .. 1e-9 of sigma_11).
    What the law outputs, D^T U W U^T l_r, is defined there: from the cold start (fx_cmg_invert,
    fx_svd3n) and from a nearby D's U (fx_svd3n_from, the closed loop's warm start) it equals the
    numpy reference to 1e-12 (relative to its largest entry), and S equals numpy's to 4e-15
    sigma_11 -- for 4 devices (the unrolled path), 3 and 5 (the general one)."""
    _bind(lib)
    rng = np.random.default_rng(74)
    for k in range(90):
        N = (4, 3, 5)[k % 3]
        Uq = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        Vq = np.linalg.qr(rng.normal(size=(N, N)))[0][:3]
        s1 = 10 ** rng.uniform(-1, 1)
        s = np.array([s1, s1 * (1 - 10 ** rng.uniform(-12, -8)), s1 * 10 ** rng.uniform(-13, -9)])
        D = np.ascontiguousarray(Uq @ np.diag(s) @ Vq)
        alpha = (0.1, 0.3, 1.0)[(k // 3) % 3] * s1 ** 2     # with sigma_33 ~ 0 the error is ~ eps s1^2 / alpha
        l_r = rng.normal(size=3)
        ref_dd = R.cmg_invert(D, R.INV_SDA, alpha, l_r)
        scale = np.max(np.abs(ref_dd))
        dd = np.zeros(N)
        assert lib.fx_cmg_invert(ptr(D.ravel().copy()), N, R.INV_SDA, alpha, ptr(l_r), ptr(dd), None, None) == 0
        assert np.max(np.abs(dd - ref_dd)) <= 1e-12 * scale, (k, np.max(np.abs(dd - ref_dd)) / scale)
        sn = np.linalg.svd(D, compute_uv=False)
        Dp = D + 1e-4 * s1 * rng.normal(size=D.shape)                      # the previous call's D
        for U0 in (None, _svd_from(lib, Dp, None)[0]):
            U, S, _, Bt = _svd_from(lib, D, U0)
            assert np.max(np.abs(S - sn)) <= 4e-15 * sn[0], (k, S, sn)
            w = np.array([1 / S[0] ** 2, 1 / S[1] ** 2, 1 / (S[2] ** 2 + alpha)])
            out = Bt @ (w * (U.T @ l_r))                        # the SDA sum of invert_core
            assert np.max(np.abs(out - ref_dd)) <= 1e-12 * scale, (k, np.max(np.abs(out - ref_dd)) / scale)


def test_svd3n_gram_against_numpy_and_the_one_sided_svd(lib, pyramid):
    """fx_svd3n_gram (the closed loop's SVD of D: the eigenvectors of D D^T by 3x3 Jacobi from a
    start, then one one-sided sweep on U^T D) gives what fx_svd3n / fx_svd3n_from give, on the
    same matrices and starts as test_svd3n_from_against_numpy_and_the_cold_start: S = numpy's
    to 4e-15 S_11, U orthogonal, D = U S V^T and Bt = D^T U to 1e-14, the SDA projector = the
    one-sided SVD's to 1e-11; unusable starts are its identity start, bit for bit."""
    _bind(lib)
    rng = np.random.default_rng(71)
    for k in range(240):
        N = int(rng.integers(1, 9))
        D = rng.normal(size=(3, N))
        if k % 3 == 1 and N >= 3:                                           # near rank 2
            U, s, Vt = np.linalg.svd(D)
            s[2] *= 10 ** rng.uniform(-12, -4)
            D = U @ np.diag(s) @ Vt[:3]
        if k % 7 == 2 and N >= 2:                                           # exact rank 1
            D = np.outer(rng.normal(size=3), rng.normal(size=N))
        Un = np.linalg.svd(D)[0]
        starts = [None,
                  np.linalg.qr(rng.normal(size=(3, 3)))[0],                # any orthogonal basis
                  Un + 1e-3 * rng.normal(size=(3, 3)),                      # a nearby D's U, not orthogonal
                  Un[:, ::-1] * np.array([1.0, -1.0, 1.0]),                # permuted, a sign flipped
                  np.zeros((3, 3)),                                         # unusable: the identity
                  np.outer(np.ones(3), [1.0, 1.0, 1.0])]                    # dependent columns: the identity
        for U0 in starts:
            _check(lib, D, U0, _svd_gram)
    D = rng.normal(size=(3, 4))
    a = _svd_gram(lib, D, None)
    for U0 in (np.zeros((3, 3)), np.outer(np.ones(3), [1.0, 1.0, 1.0]), np.full((3, 3), np.nan)):
        assert all(np.array_equal(x, y) for x, y in zip(a, _svd_gram(lib, D, U0)))
    sc, cl = pyramid                              # eq. 272 near the Table 2 singular angles
    d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
    for eps in (0.0, 1e-6, 1e-4, 1e-2, 0.3):
        d = d0 + eps * rng.normal(size=4)
        _, D = R.cmg_BD(cl, d, np.zeros(3), R.D_APPROX)
        _, Dp = R.cmg_BD(cl, d + 1e-3 * rng.normal(size=4), np.zeros(3), R.D_APPROX)
        _check(lib, D, _svd_gram(lib, Dp, None)[0], _svd_gram)


def test_sda_from_gram_start_at_near_double_and_near_zero_singular_values_matches_numpy(lib):
    """The cases of test_sda_at_near_double_and_near_zero_singular_values_matches_numpy (same
    seed: sigma_11 - sigma_22 within 1e-12..1e-8 relative, sigma_33 1e-13..1e-9 sigma_11, 3/4/5
    devices) through fx_svd3n_gram, from the identity and from a nearby D's U: the SDA output
    D^T U W U^T l_r equals the numpy reference to 1e-12 of its largest entry (observed 2.6e-15;
    without the one-sided sweep after the Gram start 6e-14) and S numpy's to 4e-15 sigma_11."""
    _bind(lib)
    rng = np.random.default_rng(74)
    for k in range(90):
        N = (4, 3, 5)[k % 3]
        Uq = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        Vq = np.linalg.qr(rng.normal(size=(N, N)))[0][:3]
        s1 = 10 ** rng.uniform(-1, 1)
        s = np.array([s1, s1 * (1 - 10 ** rng.uniform(-12, -8)), s1 * 10 ** rng.uniform(-13, -9)])
        D = np.ascontiguousarray(Uq @ np.diag(s) @ Vq)
        alpha = (0.1, 0.3, 1.0)[(k // 3) % 3] * s1 ** 2
        l_r = rng.normal(size=3)
        ref_dd = R.cmg_invert(D, R.INV_SDA, alpha, l_r)
        scale = np.max(np.abs(ref_dd))
        sn = np.linalg.svd(D, compute_uv=False)
        Dp = D + 1e-4 * s1 * rng.normal(size=D.shape)                      # the previous call's D
        for U0 in (None, _svd_gram(lib, Dp, None)[0]):
            U, S, _, Bt = _svd_gram(lib, D, U0)
            assert np.max(np.abs(S - sn)) <= 4e-15 * sn[0], (k, S, sn)
            w = np.array([1 / S[0] ** 2, 1 / S[1] ** 2, 1 / (S[2] ** 2 + alpha)])
            out = Bt @ (w * (U.T @ l_r))                        # the SDA sum of invert_core
            assert np.max(np.abs(out - ref_dd)) <= 1e-12 * scale, (k, np.max(np.abs(out - ref_dd)) / scale)


def test_loop_law_cached_cmg_gram_svd_equals_uncached(lib, pyramid):
    """CMG Lyapunov steering through fx_loop_law_cached (the closed loop's run constants: the SVD
    of D by fx_svd3n_gram from the previous call's U, J of eq. 219 from the run's constant part)
    along slowly moving gimbal angles that pass the Table 2 singular set (S_33 -> 0): every law
    output equals the uncached loop's (fx_svd3n from the identity, eq. 219 summed per call) to
    1e-12 (relative, max-norm), S numpy's singular values of D to 1e-12, and away from the
    singularity (S_33 > 1e-2 S_11) the numpy law to 1e-12 -- SDA and SR (the damped inverses:
    PINV at a singular D amplifies any rounding by S_11^2 / S_33^2) with alpha of eq. 282, D of
    eqs. 242 and 272, diagnostics on and off."""
    _bind(lib)
    rng = np.random.default_rng(75)
    sc, cl = pyramid
    n = cl.n
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib, sc.hub.mass)
    nbytes = lib.fx_laws_sizeof(9)
    d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
    keys = ("l_r", "g_g", "delta_dot_des", "delta_ddot", "omega_dot", "alpha", "S")
    near = 0
    for case in range(8):
        inverse = (R.INV_SDA, R.INV_SDA, R.INV_SR, R.INV_SR)[case % 4]
        steer = rand_steer(rng, n, inverse=inverse, alpha_mode=R.ALPHA_SIGMA, d_mode=case // 4, omdot=0, spc=0)
        lyap = rand_lyap(rng, smooth=0.0)
        cp = CCMGP(lyap=c_lyap(lyap), steer=c_steer(steer))
        cp.steer.skip_diag = case % 2
        loops = [make_loop(lib, ccl, 1, cp, "cmgrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_delta=6 + n,
                           x_q=6 + 2 * n, v_omega=0, v_ddot=6, u_gg=6) for _ in range(2)]
        K = (C.c_char * nbytes)()
        x = np.concatenate([rng.normal(size=6) * 0.005, rng.normal(size=n) * 0.01, d0, rand_q(rng)])
        rate = rng.normal(size=n)
        for k in range(40):                   # the gimbal angles cross the singular set d0 at k = 19.5
            x[6 + n:6 + 2 * n] = d0 + rate * (k - 19.5) * (1e-5 if 16 <= k < 24 else 1e-3)
            u1, u2 = np.zeros(6 + n), np.zeros(6 + n)
            t = 1.0 + 0.005 * k
            r1 = lib.fx_loop_law(ref(loops[0]), t, ptr(x), ptr(u1))
            r2 = lib.fx_loop_law_cached(ref(loops[1]), C.cast(K, C.c_void_p), t, ptr(x), ptr(u2))
            assert r1 == r2, (case, k, r1, r2)
            if r1:
                continue
            o1, o2 = out_arrays(loops[0].out, n), out_arrays(loops[1].out, n)
            for key in keys:
                assert rel(o1[key], o2[key]) <= 1e-12, (case, k, key, o1[key], o2[key])
            assert rel(u1, u2) <= 1e-12 and np.linalg.norm(u2[6:]) > 0
            st = loops[1].st
            rst = R.LawState(t=st.t, omega=np.array(st.omega[:]), q=np.array(st.q[:]), h_c=np.array(st.h_c[:]),
                             J=np.array(st.J[:]).reshape(3, 3), delta=np.array(st.delta[:n]),
                             delta_dot=np.array(st.delta_dot[:n]), h_w=np.array(st.h_w[:n]),
                             omega_dot=np.array(st.omega_dot[:]))
            w = rst.omega + lyap.omega_f
            sn = np.linalg.svd(R.cmg_BD(cl, rst.delta, w, steer.d_mode)[1], compute_uv=False)
            assert rel(o2["S"], sn) <= 1e-12
            near += sn[2] < 1e-4 * sn[0]
            if sn[2] > 1e-2 * sn[0]:
                assert_out_equal(o2, R.law_cmg(cl, R.CMGParams(lyap=lyap, steer=steer), rst), keys=keys,
                                 alpha0=steer.alpha0)
    assert near >= 30, near                    # the sequences did pass close to the singular set


class CLoopCacheHead(C.Structure):
    """The leading int flags of fx_loop_cache (laws.h), to set `general` in a zeroed buffer."""
    _fields_ = [(k, C.c_int) for k in ("have_mw", "lu_dist", "out_clean", "have_U", "cold", "lyap_ok",
                                       "st_const_ok", "have_cmg", "general")]


def test_loop_law_cached_cmg_fast_path_is_bit_identical_to_the_general_chain(lib, pyramid):
    """The warm closed loop's CMG/SDA fast path (law_cmg_fast: the chain law_cmg_ax -> cmg_steer_ax
    -> ... -> cmg_finish written out) gives the same bytes as that chain (fx_loop_cache.general
    set): u, the law outputs and the law state, call after call across the Table 2 singular set,
    for D of eqs. 242 / 272, alpha const / eq. 250 / eq. 282, omega_dot neglected / given; and
    where a call fails (a non-finite omega, time or gimbal angle) the same error code and bytes."""
    _bind(lib)
    rng = np.random.default_rng(76)
    sc, cl = pyramid
    n = cl.n
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib, sc.hub.mass)
    nbytes = lib.fx_laws_sizeof(9)
    assert nbytes >= C.sizeof(CLoopCacheHead)
    d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
    bad = 0
    for case in range(12):
        steer = rand_steer(rng, n, inverse=R.INV_SDA, alpha_mode=case % 3, d_mode=(case // 3) % 2,
                           omdot=(0, 1)[case // 6], spc=0)
        cp = CCMGP(lyap=c_lyap(rand_lyap(rng, smooth=0.0)), steer=c_steer(steer))
        cp.steer.skip_diag = 1
        loops = [make_loop(lib, ccl, 1, cp, "cmgrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_delta=6 + n,
                           x_q=6 + 2 * n, v_omega=0, v_ddot=6, u_gg=6) for _ in range(2)]
        Ks = [(C.c_char * nbytes)() for _ in range(2)]
        CLoopCacheHead.from_buffer(Ks[1]).general = 1
        x = np.concatenate([rng.normal(size=6) * 0.005, rng.normal(size=n) * 0.01, d0, rand_q(rng)])
        rate = rng.normal(size=n)
        for k in range(30):
            xk = x.copy()
            xk[6 + n:6 + 2 * n] = d0 + rate * (k - 14.5) * (1e-5 if 12 <= k < 18 else 1e-3)
            t = 1.0 + 0.005 * k
            if k in (20, 25):
                xk[[0, 6 + n + 1][k == 25]] = np.nan
            if k == 22:
                t = np.inf
            us = [np.zeros(6 + n), np.zeros(6 + n)]
            rcs = [lib.fx_loop_law_cached(ref(L), C.cast(K, C.c_void_p), t, ptr(xk), ptr(u))
                   for L, K, u in zip(loops, Ks, us)]
            assert rcs[0] == rcs[1], (case, k, rcs)
            bad += rcs[0] != 0
            assert us[0].tobytes() == us[1].tobytes(), (case, k)
            assert bytes(loops[0].out) == bytes(loops[1].out), (case, k)
            assert bytes(loops[0].st) == bytes(loops[1].st), (case, k)
            if rcs[0] == 0:
                assert np.linalg.norm(us[0][6:]) > 0
            else:                               # the backward-difference omega_dot carries a NaN omega on
                assert k >= 20, (case, k, rcs)
            if k in (20, 22, 25):
                assert rcs[0] != 0
    assert bad >= 36, bad


def test_laws_native_build_is_bit_identical_to_portable(tmp_path, pyramid):
    """laws.c built for the host as runtime/model.py builds the cached library (-march=native
    -ffp-contract=off) gives the portable build's bits: the SVDs (fx_svd3n_from, fx_svd3n_gram
    from the identity, from any basis and from a nearby D's U, where the rotations are tiny) and
    the CMG law with every inverse.  (GCC 12 fuses a vectorised (c x - s y, s x + c y) pair into
    an FMADDSUB under -march=native even with -ffp-contract=off; the rotations of sym3_rot and
    row_rot are written c x + (-s) y so that it cannot.)"""
    import subprocess
    r = subprocess.run(["gcc", "-march=native", "-ffp-contract=off", "-E", "-x", "c", "-", "-o", "/dev/null"],
                       input="", capture_output=True, text=True)
    if r.returncode != 0:
        import pytest
        pytest.skip("the compiler cannot build for -march=native")
    libs = []
    for tag, extra in (("port", ("-ffp-contract=off",)), ("nat", ("-march=native", "-ffp-contract=off"))):
        so = _compile(tmp_path, [CSRC / "laws.c"], tmp_path / f"liblaws_{tag}.so", extra=extra)
        L = C.CDLL(str(so))
        _bind(L)
        L.fx_law_cmg.restype, L.fx_law_cmg.argtypes = C.c_int, [C.c_void_p] * 4
        L.fx_cluster_finalize.restype, L.fx_cluster_finalize.argtypes = C.c_int, [C.c_void_p]
        libs.append(L)
    rng = np.random.default_rng(77)
    for k in range(200):
        N = (4, 3, 5, 6)[k % 4]
        D = rng.normal(size=(3, N))
        Un = np.linalg.svd(D)[0]
        for U0 in (None, np.linalg.qr(rng.normal(size=(3, 3)))[0], Un + 1e-9 * rng.normal(size=(3, 3))):
            for fn in ("fx_svd3n_from", "fx_svd3n_gram"):
                a, b = (_svd_from(L, D, U0, fn) for L in libs)
                assert all(x.tobytes() == y.tobytes() for x, y in zip(a, b)), (k, fn)
    sc, cl = pyramid
    cls = [c_cluster(L, cl) for L in libs]
    for k in range(60):
        st = rand_state(rng, cl, I_hub(sc), w=0.1)
        cp = R.CMGParams(lyap=rand_lyap(rng, smooth=0.0),
                         steer=rand_steer(rng, cl.n, inverse=(R.INV_PINV, R.INV_SR, R.INV_SDA)[k % 3]))
        outs = []
        for L, ccl in zip(libs, cls):
            o = COut()
            rc = L.fx_law_cmg(ref(ccl), ref(CCMGP(lyap=c_lyap(cp.lyap), steer=c_steer(cp.steer))),
                              ref(c_state(st, cl.n)), ref(o))
            outs.append((rc, bytes(o)))
        assert outs[0] == outs[1], k


def test_loop_backward_difference_omega_dot_at_short_and_tiny_steps(lib, smallsat_mw, pyramid):
    """The closed loop's backward-difference omega_dot (FX_OMDOT_GIVEN's lagged estimate) is
    (omega - omega_prev) times 1/dt, one division per call: equal to the quotient to one
    rounding at ordinary steps, and at a step so short that 1/dt overflows (dt < 2^-1024) the
    quotient itself -- 0 for an unchanged omega, not NaN, and the law still succeeds -- through
    the wheels' and the CMG path, cached and uncached alike."""
    _bind(lib)
    rng = np.random.default_rng(79)
    nbytes = lib.fx_laws_sizeof(9)
    for which in ("mw", "cmg"):
        if which == "mw":
            sc, cl = smallsat_mw
            n = cl.n
            Ib = I_hub(sc)
            p = plant_params(cl, Ib)
            mk = lambda: make_loop(lib, c_cluster(lib, cl), 0, CMWP(lyap=c_lyap(rand_lyap(np.random.default_rng(5))),  # noqa: E731
                                                                     dist=R.DIST_EXACT),
                                   "mwrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_hswa=6, x_q=6 + n, v_omega=0, u_gw=6)
            x_of = lambda w: np.concatenate([w, np.zeros(3), np.full(n, 7.0), [1.0, 0.0, 0.0, 0.0]])  # noqa: E731
        else:
            sc, cl = pyramid
            n = cl.n
            Ib = I_hub(sc)
            p = plant_params(cl, Ib, sc.hub.mass)
            steer = rand_steer(np.random.default_rng(6), n, inverse=R.INV_SDA, alpha_mode=0, d_mode=0, omdot=1, spc=0)
            mk = lambda: make_loop(lib, c_cluster(lib, cl), 1, CCMGP(lyap=c_lyap(rand_lyap(np.random.default_rng(7), smooth=0.0)),  # noqa: E731
                                                                      steer=c_steer(steer)),
                                   "cmgrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_delta=6 + n, x_q=6 + 2 * n,
                                   v_omega=0, v_ddot=6, u_gg=6)
            d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
            x_of = lambda w: np.concatenate([w, np.zeros(3), np.zeros(n), d0, [1.0, 0.0, 0.0, 0.0]])  # noqa: E731
        for cached in (False, True):
            L = mk()
            K = (C.c_char * nbytes)()
            call = ((lambda t, x, u: lib.fx_loop_law_cached(ref(L), C.cast(K, C.c_void_p), t, ptr(x), ptr(u)))
                    if cached else (lambda t, x, u: lib.fx_loop_law(ref(L), t, ptr(x), ptr(u))))
            w0 = rng.normal(size=3) * 1e-3
            x0 = x_of(w0)
            u = np.zeros(6 + n)
            assert call(1.0, x0, u) == 0
            om0 = np.array(L.st.omega[:])
            # an ordinary step: the quotient to one rounding
            dt = 0.0025
            x1 = x_of(w0 + rng.normal(size=3) * 1e-4)
            assert call(1.0 + dt, x1, u) == 0, (which, cached, L.rc)
            om1 = np.array(L.st.omega[:])
            ref_od = (om1 - om0) / ((1.0 + dt) - 1.0)
            assert np.allclose(np.array(L.st.omega_dot[:]), ref_od, rtol=5e-16, atol=0.0), (which, cached)
            assert np.any(ref_od != 0.0)
            # steps too short for 1/dt: an unchanged omega gives omega_dot = 0 and the law runs
            for t in (0.0, 5e-324, 1e-310):         # t_prev = 0, then dt = 5e-324 and ~1e-310
                rc = call(t, x1, u)
                assert rc == 0, (which, cached, t, rc)
                if t != 0.0:
                    assert np.all(np.array(L.st.omega_dot[:]) == 0.0), (which, cached, t, L.st.omega_dot[:])
