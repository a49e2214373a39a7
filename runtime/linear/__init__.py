"""Linear models and modal analysis of a generated spacecraft (``flexmex linearize``, ``flexmex modes``).

Everything here reads a generated model through its manifest and its ``<name>.casadi``
functions only (no C compilation, no sympy): the stored Jacobians ``rhs_jac_x`` (A) and
``rhs_jac_u`` (B), CasADi AD of ``outputs`` (C; D = 0, the outputs take no input), of
``velocities`` and of ``energy`` (the appendages' stiffness), and ``phi`` (their mass).
Nothing assumes an appendage kind: an appendage's coordinates are the ones its manifest
entry lists (``structure.appendages[i].states / momenta / velocities``).

Modules: :mod:`.access` (the model files), :mod:`.equilibrium` (the state to linearize at),
:mod:`.linearization` (A, B, C, D; the reduced model without the conserved rigid-body
coordinates), :mod:`.modal` (frequencies, shares per appendage, clamped-hub frequencies),
:mod:`.writers` (.npz / .mat / .json, the modes table and the mode-shape plot).
"""
