"""flexmex: a symbolic-to-numeric model generator for flexible spacecraft with momentum exchange
devices (after K. A. Ford, AFIT 1997).

One import name, two parts, as the design card lays them out:

* ``flexmex.derive``  — the symbolic side (spec, assumed modes, energies, equations, the check,
  emitters); the folder ``derive/``;
* ``flexmex.runtime`` — the numeric side (loading generated code, integration, control laws, CLI);
  the folder ``runtime/``.

An installed wheel holds them (and ``templates/``, ``generated/``, ``configs/``) inside this package
folder. In a source checkout they stay at the top of the repository, beside this folder; the
package then looks for its parts there too, so ``python -m flexmex.runtime.cli`` works from a
clone without an install.
"""
from __future__ import annotations

import os as _os

_HERE = _os.path.dirname(_os.path.abspath(__file__))
if not _os.path.isdir(_os.path.join(_HERE, "derive")):        # a source checkout, not a wheel
    __path__.append(_os.path.dirname(_HERE))                  # noqa: F821 (the package's own __path__)
