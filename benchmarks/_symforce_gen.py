"""SymForce's C++ of flexmex's prepared rhs program, for benchmarks/bench_rhs.py --symforce-python.

Run by ANOTHER interpreter (a virtualenv with symforce): symforce's wheel carries its own
fork of the ``symengine`` package and installs it over the ``symengine`` that flexmex pins,
so it cannot live in the project's environment.  This script imports nothing of flexmex.

    PY _symforce_gen.py program.json OUTDIR

program.json: {"nx", "nu", "npd", "stmts": [[lhs, expr], ...]} with the expressions as text in
the symbols x_i, u_i, pd_i and the earlier statements' lhs (temporaries), outputs named
``xdot_i``.  Writes OUTDIR/sf_rhs.h: ``template <typename Scalar> Eigen::Matrix<Scalar, nx, 1>
sym::SfRhs(x, u, pd)`` (SymForce's own CSE and printer, CppConfig defaults).
"""
import json
import sys
from pathlib import Path

import symforce

symforce.set_symbolic_api("symengine")
import symforce.symbolic as sf                      # noqa: E402
from symforce import codegen                       # noqa: E402
from symforce.values import Values                 # noqa: E402


def main(prog_path, outdir):
    prog = json.loads(Path(prog_path).read_text())
    nx, nu, npd = prog["nx"], prog["nu"], prog["npd"]
    xs = [sf.Symbol(f"x_{i}") for i in range(nx)]
    us = [sf.Symbol(f"u_{i}") for i in range(nu)]
    pds = [sf.Symbol(f"pd_{i}") for i in range(npd)]
    env = {}
    out = [None] * nx
    for lhs, text in prog["stmts"]:
        e = sf.sympify(text)
        sub = {s: env[str(s)] for s in e.free_symbols if str(s) in env}
        if sub:
            e = e.xreplace(sub) if hasattr(e, "xreplace") else e.subs(sub)
        if lhs.startswith("xdot_"):
            out[int(lhs[5:])] = e
        else:
            env[lhs] = e
    inputs = Values(x=sf.Matrix(xs), u=sf.Matrix(us), pd=sf.Matrix(pds))
    outputs = Values(xdot=sf.Matrix(out))
    cg = codegen.Codegen(inputs=inputs, outputs=outputs, config=codegen.CppConfig(), name="sf_rhs",
                         return_key="xdot")
    data = cg.generate_function(output_dir=Path(outdir), skip_directory_nesting=True)
    hdrs = [p for p in map(Path, data.generated_files) if p.suffix == ".h"]
    print(hdrs[0])


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
