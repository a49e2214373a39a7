"""flexmex optimize on hubble (issue 11): the modal end conditions reduced to the directions the
controls can move (runtime/optimize/solve.py ``controllable_modal_rows``, the PBH test).

hubble's arrays are mirror images (arrays 1-4, 5-6): antisymmetric mode combinations that no hub
motion excites.  Constraining them at T as well made the NLP's constraint Jacobian rank deficient.
Cheap: the reduced model's linearization at the start, no NLP is solved."""
from __future__ import annotations

import math

import numpy as np


def _setup(name, overrides, deg, T):
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import objectives as obj
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize import start_state

    m = load(name)
    x0 = start_state(m, [1.0, 0.0, 0.0, 0.0], overrides)
    red = pb.build_reduced(m)
    s0 = pb.reduce_state(red, x0, np.zeros(red.nw))
    man = pb.Maneuver(np.array([1.0, 0, 0, 0]), pb.axis_angle_quat([0, 0, 1], deg), T, False, x0, s0, name)
    s_sc, _ = pb.scales(red, man, pb.Limits())
    inu = [red.z_idx.index(m.state_index(n)) for n in m.states if n.startswith("nu_")]
    imu = obj.modal_indices(m)
    return m, red, man, s_sc, inu, imu


def test_hubble_symmetric_modes_are_not_constrained_twice():
    """hubble from the Figs. 19-20 gimbal angles: of the 24 modal end conditions (12 modes: nu and
    mu) 16 are imposed, C has orthonormal rows; the 8 left out are exactly the directions the
    linearized reduced model cannot move: for W, the orthonormal complement of C's rows in R^24,
    W G A^k B = 0 for k = 0..ns (relative to |G A^k B|: observed 1.6e-11; bound 1e-8), while every
    imposed row C_i is moved: max_k |C_i G A^k B| / |G A^k B| > 1e-6 for each i."""
    import casadi as ca

    from flexmex.runtime.optimize.solve import controllable_modal_rows

    m, red, man, s_sc, inu, imu = _setup("hubble", {f"delta0_{i}": math.radians(60.0) for i in range(1, 5)},
                                         20.0, 300.0)
    nu_sc = float(np.min(s_sc[inu]))
    C, info = controllable_modal_rows(red, man, s_sc, inu, imu, nu_sc)
    assert info["equations"] == 24 and info["imposed"] == 16 and C.shape == (16, 24)
    assert np.allclose(C @ C.T, np.eye(16), atol=1e-10)
    W = np.linalg.svd(np.eye(24) - C.T @ C)[0][:, :8].T           # the 8 directions left out
    # the reachable directions of the linearization (same scaling as the NLP), by Krylov powers
    f, vbar = red.fn["f"], red.fn["vbar"]
    sh = ca.SX.sym("s", red.ns)
    c = ca.SX.sym("c", red.ncontrols)
    D = ca.DM(s_sc)
    fs = f(sh * D, c) / D
    r = ca.vertcat(sh[inu], vbar(sh * D)[imu] * (man.T / nu_sc))
    A, B, G = (np.array(v) for v in ca.Function("lin", [sh, c], [ca.jacobian(fs, sh), ca.jacobian(fs, c),
                                                                 ca.jacobian(r, sh)])(man.s0 / s_sc, 0))
    K, worst = B / np.linalg.norm(B), 0.0
    blocks = []
    for _ in range(red.ns + 1):
        GK = G @ K
        worst = max(worst, np.abs(W @ GK).max() / max(np.abs(GK).max(), 1e-300))
        blocks.append(C @ GK / max(np.abs(GK).max(), 1e-300))
        K = A @ K
        K = K / np.linalg.norm(K)
    print("HUBBLE left-out directions: max relative |W G A^k B| =", worst)
    assert worst < 1e-8
    moved = np.abs(np.hstack(blocks)).max(axis=1)         # how much the controls move each imposed row
    print("HUBBLE imposed rows: min over rows of max relative |C_i G A^k B| =", moved.min())
    assert moved.min() > 1e-6


def test_smallsat_cmg_modal_end_conditions_unchanged():
    """smallsat_cmg (no mirror-image appendages): every modal end condition is controllable, the
    constraints are imposed as they are (C is None, 12 of 12)."""
    from flexmex.runtime.optimize.solve import controllable_modal_rows

    m, red, man, s_sc, inu, imu = _setup("smallsat_cmg", {}, 30.0, 60.0)
    C, info = controllable_modal_rows(red, man, s_sc, inu, imu, float(np.min(s_sc[inu])))
    assert C is None and info["imposed"] == info["equations"] == 12
