"""Dependencies for ``<ModelStructure>``: the structural sparsity of the model's Jacobians.

From the stored CasADi functions of the generated model (``<name>.casadi``: rhs, outputs,
velocities, energy -- the same expressions the C is generated from): the pattern of
d xdot / d(x, u, p), d y / d(x, p), d vbar / d(x, p), d(T, V) / d(x, p).  An entry absent from
a pattern is zero for every state, input and parameter (the expression graph has no path), so
the FMU lists only dependencies that can be non-zero.
"""
from __future__ import annotations


def _cols_by_row(sp) -> list[list[int]]:
    rows, cols = sp.get_triplet()
    out: list[list[int]] = [[] for _ in range(sp.size1())]
    for r, c in zip(rows, cols):
        out[r].append(int(c))
    return [sorted(set(c)) for c in out]


def dependencies(fns: dict) -> dict:
    """The dependency lists modeldesc.model_description takes (0-based indices)."""
    rhs = fns["rhs"]
    dxx, dxu, dxp = (_cols_by_row(rhs.jac_sparsity(0, k)) for k in range(3))
    outs_x: list[list[int]] = []
    outs_p: list[list[int]] = []
    for fname in ("outputs", "velocities", "energy"):
        f = fns[fname]
        for o in range(f.n_out()):                   # energy: two outputs T, V
            outs_x += _cols_by_row(f.jac_sparsity(o, 0))
            outs_p += _cols_by_row(f.jac_sparsity(o, 1))
    return {
        "outputs": outs_x,
        "derivatives": list(zip(dxx, dxu)),
        "initial_outputs": list(zip(outs_x, outs_p)),
        "initial_derivatives": list(zip(dxx, dxu, dxp)),
        "rhs_x": dxx, "rhs_u": dxu,
    }


def use_c_patterns(deps: dict, pat: dict) -> None:
    """Replace the CasADi patterns of d xdot/d(x, u) and d y/dx by the C API's Jacobian patterns
    (``flexmex.runtime.fmu.build.c_patterns``): the ones the FMU's derivatives are computed from."""
    ny = len(pat["JY"])
    deps["outputs"] = [list(r) for r in pat["JY"]] + deps["outputs"][ny:]
    deps["derivatives"] = [(list(a), list(b)) for a, b in zip(pat["JX"], pat["JU"])]
    deps["initial_outputs"] = [(list(pat["JY"][i]), ps) if i < ny else (xs, ps)
                               for i, (xs, ps) in enumerate(deps["initial_outputs"])]
    deps["initial_derivatives"] = [(list(pat["JX"][i]), list(pat["JU"][i]), ps)
                                   for i, (_, _, ps) in enumerate(deps["initial_derivatives"])]
