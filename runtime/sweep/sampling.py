"""The random draws of one sample: a pure function of (study, nominal values, sample index).

Replicate ``r`` of a study (sample ``i = r * G + g`` of G grid points) draws from
``numpy.random.default_rng(numpy.random.SeedSequence((seed, r)))``, the dispersions in file
order, so a sample's numbers never depend on which worker ran it, in what order, or with how
many others (runtime/sweep/study.py).

Offsets: ``normal`` N(0, sigma); ``uniform`` U(low, high); ``truncnormal`` N(0, sigma)
restricted to [low, high] (inverse-CDF of one uniform: one draw per value whatever the
bounds); a value is ``nominal + offset`` or, ``relative``, ``nominal * (1 + offset)``.
``multivariate_normal`` offsets share a covariance (Cholesky-free: eigen-decomposition, so a
semi-definite covariance works).  ``hub_inertia_rotation``: J -> R J R^T with R = exp([theta]x)
(Rodrigues), theta ~ N(0, sigma_deg) per axis -- the eigenvalues of J (the principal moments,
hence positive definiteness and the triangle inequality of flexmex.derive.rules) are unchanged, only
the principal axes tilt.  ``device_axes_rotation``: the spin and gimbal axes of one device
turned by the same R, so they stay unit and orthogonal (a misalignment).
"""
from __future__ import annotations

import math

import numpy as np

from .study import Dispersion, Study


def rng_for(seed: int, replicate: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence((int(seed), int(replicate))))


def sample_coords(study: Study, i: int) -> tuple[int, int]:
    """(replicate, grid point) of sample i."""
    G = study.grid_points
    return i // G, i % G


def rotation(theta: np.ndarray) -> np.ndarray:
    """exp([theta]x): the rotation by |theta| about theta/|theta| (Rodrigues' formula)."""
    a = float(np.linalg.norm(theta))
    K = np.array([[0.0, -theta[2], theta[1]], [theta[2], 0.0, -theta[0]], [-theta[1], theta[0], 0.0]])
    if a == 0.0:
        return np.eye(3)
    return np.eye(3) + (math.sin(a) / a) * K + ((1.0 - math.cos(a)) / (a * a)) * (K @ K)


def _offset(d: Dispersion, rng: np.random.Generator) -> float:
    if d.dist == "normal":
        return float(d.sigma * rng.standard_normal())
    if d.dist == "uniform":
        return float(d.low + (d.high - d.low) * rng.random())
    from scipy.special import ndtr, ndtri

    a, b = ndtr(d.low / d.sigma), ndtr(d.high / d.sigma)
    u = rng.random()
    z = float(ndtri(a + u * (b - a)))
    return float(min(max(d.sigma * z, d.low), d.high))


def _apply(nom: float, off: float, relative: bool) -> float:
    return nom * (1.0 + off) if relative else nom + off


def draw(study: Study, nominal: dict, replicate: int) -> tuple[dict, dict]:
    """(values, extra): the dispersed values by name (model parameters, initial conditions,
    law parameters) and the draws that are not values (rotation vectors, rad)."""
    rng = rng_for(study.seed, replicate)
    values: dict = {}
    extra: dict = {}
    for d in study.dispersions:
        if d.group is None:
            values[d.name] = _apply(nominal[d.name], _offset(d, rng), d.relative)
        elif d.group == "multivariate_normal":
            C = np.array(d.cov, float)
            lam, V = np.linalg.eigh(C)
            z = rng.standard_normal(len(d.names))
            off = V @ (np.sqrt(np.clip(lam, 0.0, None)) * z)
            for n, o in zip(d.names, off):
                values[n] = _apply(nominal[n], float(o), d.relative)
        else:
            theta = np.radians(d.sigma_deg) * rng.standard_normal(3)
            R = rotation(theta)
            for a, v in zip("xyz", theta):
                extra[f"{d.label}_{a}"] = float(v)
            if d.group == "hub_inertia_rotation":
                ax = "xyz"
                J = np.array([[nominal[f"I_{ax[min(i, j)]}{ax[max(i, j)]}"] for j in range(3)] for i in range(3)])
                Jr = R @ J @ R.T
                Jr = 0.5 * (Jr + Jr.T)
                for i in range(3):
                    for j in range(i, 3):
                        values[f"I_{ax[i]}{ax[j]}"] = float(Jr[i, j])
            else:
                j = d.device
                for vec in (f"a_s0_{j}", f"a_g_{j}"):
                    a = R @ np.array([nominal[f"{vec}_{c}"] for c in "xyz"])
                    for c, v in zip("xyz", a):
                        values[f"{vec}_{c}"] = float(v)
    return values, extra
