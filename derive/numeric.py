"""A numpy evaluation of the symbolic model, for tests and the check (not for flight: see generated/).

Every function takes the manifest-ordered vectors x, u, p and solves Phi vbar = pbar - p0
numerically (numpy.linalg.solve) -- Phi is never inverted symbolically.
"""
from __future__ import annotations

import numpy as np
import sympy as sp


def _arr(a) -> np.ndarray:
    """a as a float array, or a complex one: the check differentiates these functions by the
    complex step (f(x + i h dx) has imaginary part h f'(x) dx to rounding), so complex inputs
    must pass through (every model expression is analytic: polynomials, sin, cos, solve)."""
    a = np.asarray(a)
    return a.astype(complex if np.iscomplexobj(a) else float, copy=False)


class NumericModel:
    def __init__(self, model):
        self.model = model
        xs, us, ps, vs = (list(model.x), list(model.u), list(model.p_sym), list(model.vbar))
        self.nx, self.nu, self.np, self.nv = len(xs), len(us), len(ps), len(vs)
        args = xs + us + ps + vs
        self._args = args

        def lam(expr):
            return sp.lambdify(args, expr, modules="numpy", cse=True)

        self._phi = lam(model.Phi)
        self._p0 = lam(model.p0)
        self._pbar = lam(model.pbar)
        self._xdot = lam(model.xdot)
        self._TV = lam(sp.Matrix([model.T, model.V]))
        self._power = lam(model.power)
        self._outputs = lam(sp.Matrix([o[1] for o in model.outputs]))
        self._Qdelta = lam(model.Q_delta) if len(model.Q_delta) else None
        self._Qnu = lam(model.Q_nu) if len(model.Q_nu) else None
        self.output_names = [o[0] for o in model.outputs]

    # ---- plumbing ----------------------------------------------------------------------
    def _call(self, f, x, u=None, p=None, vbar=None):
        x = _arr(x)
        u = np.zeros(self.nu) if u is None else _arr(u)
        p = self.default_params() if p is None else _arr(p)
        vbar = np.zeros(self.nv) if vbar is None else _arr(vbar)
        out = f(*x, *u, *p, *vbar)
        cplx = any(np.iscomplexobj(a) for a in (x, u, p, vbar))
        if np.isscalar(out):
            return complex(out) if cplx else float(out)
        return np.array(out, dtype=complex if cplx else float).reshape(-1)

    def default_params(self) -> np.ndarray:
        return self.model.default_params()

    def index(self, name: str, group: str | None = None) -> int:
        return self.model.index(name, group)

    # ---- the model's functions -----------------------------------------------------------
    def phi(self, x, p=None) -> np.ndarray:
        return self._call(self._phi, x, p=p).reshape(self.nv, self.nv)

    def p0(self, x, p=None) -> np.ndarray:
        return self._call(self._p0, x, p=p)

    def velocities(self, x, p=None) -> np.ndarray:
        pbar = self._call(self._pbar, x, p=p)
        return np.linalg.solve(self.phi(x, p), pbar - self.p0(x, p))

    def momenta_from_velocities(self, x, vbar, p=None) -> np.ndarray:
        """pbar = Phi vbar + p0 (the momentum part of x is ignored)."""
        return self.phi(x, p) @ _arr(vbar) + self.p0(x, p)

    def rhs(self, x, u=None, p=None) -> np.ndarray:
        vbar = self.velocities(x, p)
        return self._call(self._xdot, x, u, p, vbar)

    def energy(self, x, p=None) -> tuple[float, float]:
        vbar = self.velocities(x, p)
        T, V = self._call(self._TV, x, p=p, vbar=vbar)
        if np.iscomplexobj(T):                # the check's complex-step derivatives pass through
            return complex(T), complex(V)
        return float(T), float(V)

    def kinetic_from_velocities(self, x, vbar, p=None) -> float:
        return float(self._call(self._TV, x, p=p, vbar=vbar)[0])

    def power(self, x, u=None, p=None) -> float:
        vbar = self.velocities(x, p)
        return float(self._call(self._power, x, u, p, vbar))

    def outputs(self, x, p=None) -> np.ndarray:
        vbar = self.velocities(x, p)
        return self._call(self._outputs, x, p=p, vbar=vbar)

    def output(self, name: str, x, p=None) -> float:
        return float(self.outputs(x, p)[self.output_names.index(name)])

    def Q_delta(self, x, vbar, p=None) -> np.ndarray:
        """dL/ddelta at fixed velocities (gimballed devices)."""
        return self._call(self._Qdelta, x, p=p, vbar=vbar) if self._Qdelta else np.zeros(0)

    def Q_nu(self, x, vbar, p=None) -> np.ndarray:
        return self._call(self._Qnu, x, p=p, vbar=vbar) if self._Qnu else np.zeros(0)

    # ---- building a state from physical quantities ------------------------------------------
    def state_from(self, p=None, q=(1.0, 0.0, 0.0, 0.0), omega=(0, 0, 0), v=(0, 0, 0), delta=None,
                   delta_dot=None, omega_swr=None, nu=None, mu=None) -> np.ndarray:
        """x from (q, omega, v, delta, delta_dot, wheel rates, nu, mu): momenta through Phi (eq. 209)."""
        m = self.model
        p = self.default_params() if p is None else np.asarray(p, float)
        x = np.zeros(self.nx)
        gim = [d for d in m.devices if d.gimballed]
        spin = [d for d in m.devices if d.free_spin]
        sc = m.spacecraft
        dev_by_index = {i + 1: d for i, d in enumerate(sc.devices)}
        if delta is None:
            delta = [dev_by_index[d.index].delta0 for d in gim]
        if delta_dot is None:
            delta_dot = [0.0] * len(gim)
        if omega_swr is None:
            omega_swr = [dev_by_index[d.index].omega_swr for d in spin]
        n_modes = sum(len(a.nu) for a in m.appendages)
        nu = np.zeros(n_modes) if nu is None else np.asarray(nu, float)
        mu = np.zeros(n_modes) if mu is None else np.asarray(mu, float)
        for d, val in zip(gim, delta):
            x[self.index(d.delta.name, "states")] = val
        k = 0
        for a in m.appendages:
            for s in a.nu:
                x[self.index(s.name, "states")] = nu[k]
                k += 1
        qn = np.asarray(q, float)
        qn = qn / np.linalg.norm(qn)
        for i in range(4):
            x[self.index(f"q_{i}", "states")] = qn[i]
        vbar = np.concatenate([np.asarray(omega, float), np.asarray(v, float), np.asarray(delta_dot, float),
                               np.asarray(omega_swr, float), mu])
        pbar = self.momenta_from_velocities(x, vbar, p)
        for var, val in zip(m.pbar, pbar):
            x[self.index(var.name, "states")] = val
        return x
