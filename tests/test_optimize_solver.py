"""The NLP solver of flexmex optimize (runtime/optimize/solve.py, issue 11): how IPOPT is set up.

Kept small (coarse grids on the small satellites, no replay).  No timed assertion: the speed is
in benchmarks/bench_optimize.py; here the iteration counts and the optimum's physics."""
from __future__ import annotations

import numpy as np


def _setup(name, deg, T):
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import default_k0
    from flexmex.runtime.optimize import problem as pb

    m = load(name)
    red = pb.build_reduced(m)
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    x0 = m.initial_state(q=q0)
    man = pb.Maneuver(q0, pb.axis_angle_quat([0, 0, 1], deg), T, False, x0,
                      pb.reduce_state(red, x0, np.zeros(red.nw)), f"z:{deg}")
    return m, red, man, {"k0": default_k0(m, T)}


def test_cmg_solves_in_few_iterations():
    """smallsat_cmg 30 deg / 60 s at 60 intervals, minimum effort, modes at rest at T: IPOPT
    converges without regularizing the Hessian (observed 5 iterations; with MUMPS' default pivot
    tolerance 1e-6 the factorization misreports the KKT inertia, IPOPT regularizes by up to 1e8
    each iteration and had not converged after 15).  The optimum is the known one (observed
    effort term 0.0776 at 60 intervals, 0.0774 at 150)."""
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize.solve import solve

    m, red, man, sp = _setup("smallsat_cmg", 30.0, 60.0)
    sol = solve(red, man, {"effort": 1.0}, pb.Limits(), N=60, d=3, seed_params=sp, modes_at_rest=True,
                max_iter=15)
    assert sol.status == "Solve_Succeeded", sol.status
    assert sol.iterations <= 15
    assert abs(sol.terms["effort"] - 0.0776) < 0.005
    # the final state is at rest: gimbal rates 0 and the target attitude
    assert np.abs(sol.s_nodes[red.nz:, -1]).max() < 1e-8


def test_residual_objective_with_free_modes_converges():
    """--minimize residual --free-modes (the vibration energy left at T as the objective, no
    modes-at-rest constraint) on smallsat_mw, 10 deg in 20 s, 50 intervals: IPOPT converges and
    the predicted residual energy is far below the seed's Lyapunov maneuver's (the warm start,
    whose residual, 8.6e-5 J at T, is the reference value of the term): the vibration left at T is ~0."""
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize.solve import solve

    m, red, man, sp = _setup("smallsat_mw", 10.0, 20.0)
    sol = solve(red, man, {"residual": 1.0}, pb.Limits(), N=50, d=3, seed_params=sp, modes_at_rest=False,
                max_iter=100)
    assert sol.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"), sol.status
    # observed 1.4e-15 J; the seed's laws leave 8.6e-5 J on this slew (README, flexmex optimize)
    assert sol.terms["residual"] < 1e-10
    E = float(red.fn["E_res"](sol.s_nodes[:, -1]))
    assert abs(E - sol.terms["residual"]) <= 1e-15 + 1e-9 * abs(E)
    # the small effort regularization is there (objectives.regularized) and the minimum is smooth
    assert sol.terms["effort"] > 0
    # it is a real slew: the final attitude is the target (observed error ~1e-9 deg)
    from flexmex.runtime.optimize.problem import quat_conj, quat_mul

    x = np.asarray(red.fn["full"](sol.s_nodes[:, -1])).ravel()
    qe = quat_mul(quat_conj(man.qf), x[[m.state_index(f"q_{i}") for i in range(4)]])
    assert np.degrees(2 * np.arctan2(np.linalg.norm(qe[1:]), abs(qe[0]))) < 1e-6


def test_regularized_weights():
    """residual (or time) alone gets the small effort term; anything with effort or strain is
    left as given."""
    from flexmex.runtime.optimize.objectives import EFFORT_REGULARIZATION, regularized

    assert regularized({"residual": 1.0}) == {"residual": 1.0, "effort": EFFORT_REGULARIZATION}
    assert regularized({"time": 1.0, "residual": 2.0})["effort"] == EFFORT_REGULARIZATION
    assert regularized({"residual": 1.0, "effort": 0.5}) == {"residual": 1.0, "effort": 0.5}
    assert regularized({"strain": 1.0}) == {"strain": 1.0}
