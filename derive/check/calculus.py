"""Exact derivatives for the check: the complex step.

For a function f analytic near x with real values on reals, f(x + i h dx) = f(x) + i h f'(x) dx
+ O(h^2) with no subtraction, so Im f(x + i h dx) / h is the directional derivative to the last
bit for h = 1e-100 (central differences lose ~eps/h to rounding and ~h^2 to truncation, and
their noise moves with the machine's libm).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

CS_H = 1e-100           # complex step


def complex_step(fun: Callable, x, dx):
    """Directional derivative (dfun/dx) dx by the complex step, exact to rounding for the
    analytic functions used here.  A function that casts its argument to float (and so would
    drop the imaginary part) raises (ComplexWarning as an error) instead of returning a silent
    zero; a real result means fun does not depend on x (e.g. the locked-wheel J), derivative 0."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", np.exceptions.ComplexWarning)
        y = np.asarray(fun(np.asarray(x, float) + 1j * CS_H * np.asarray(dx, float)))
    return y.imag / CS_H if np.iscomplexobj(y) else np.zeros(y.shape)
