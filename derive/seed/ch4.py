"""Chapter 4 of the seed (Ford 1997), *as printed*: Euler-Bernoulli appendages, hybrid and
assumed-modes equations, and the full system with GMWs (seed lines ~890-1245).

As in :mod:`flexmex.derive.seed.ch3`, each function evaluates what the page says (apparent typos
included) in numpy and the seed's notation; reading decisions for symbols lost in the scan are
stated in the docstrings.  Read only by flexmex.derive.check.equations_ch34.

Conventions:

* one appendage: attach point ``b``, undeformed direction ``r0`` (|r0| = l), flexure-plane
  normal ``n`` (n^T r0 = 0), mass per length ``rho``, length ``l``, stiffness ``EI``;
* hybrid (field) forms take callables of x in [0, l] (numpy-vectorised): ``v(x)``, ``vdot(x)``
  for the deflection and its rate, ``vdd(x)`` for v'' -- the check feeds assumed-mode fields;
  the integrals over the beam are evaluated by Gauss-Legendre quadrature (dm = rho dx, eq. 128);
* assumed-modes forms take the seed's *dimensional* m1, m2 (m-vectors), M3, K (m x m) of
  eqs. 170-173 and the modal vectors nu, mu = nu_dot;
* several appendages are passed as a list of dicts with those keys ("each additional appendage
  will add ... terms", p. 47): the per-appendage terms are summed, and every appendage gets its
  own h_nu, nu rows.
"""
from __future__ import annotations

import numpy as np

from .ch3 import skew  # notation, eq. 340

PRINTED: dict[str, str] = {
    "eq109": r"L = T - V",
    "eq110": r"\frac{d}{dt} \left( \frac{\partial L}{\partial \dot{q}_i} \right) - \frac{\partial L}{\partial q_i} = Q_i, \quad i = 1, 2, \dots, N",
    "eq111": r"L = L_D + \int_{\Omega} \hat{L} d\Omega + L_B",
    "eq112": r"\frac{d}{dt} \left( \frac{\partial L}{\partial \dot{\mathbf{q}}} \right) - \frac{\partial L}{\partial \mathbf{q}} = \mathbf{Q}",
    "eq113": r"\frac{d}{dt} \left( \frac{\partial \hat{L}}{\partial \dot{\mathbf{w}}} \right) - \frac{\partial \hat{L}}{\partial \mathbf{w}} + \frac{\partial}{\partial x} \left( \frac{\partial \hat{L}}{\partial \mathbf{w}'} \right) - \frac{\partial^2}{\partial x^2} \left( \frac{\partial \hat{L}}{\partial \mathbf{w}''} \right) = \hat{\mathbf{f}}",
    "eq114": r"\left\{ \frac{\partial \hat{L}}{\partial \mathbf{w}'} - \frac{\partial}{\partial x} \left( \frac{\partial \hat{L}}{\partial \mathbf{w}''} \right) \right\}^T \delta \mathbf{w} \Big|_0^l + \left\{ \frac{\partial L_B}{\partial \mathbf{w}(l)} - \frac{d}{dt} \left( \frac{\partial L_B}{\partial \dot{\mathbf{w}}(l)} \right) \right\}^T \delta \mathbf{w}(l) + \mathbf{f}_1^T \delta \mathbf{w}(l) = 0",
    "eq115": r"\left\{ \frac{\partial \hat{L}}{\partial \mathbf{w}''} \right\}^T \delta \mathbf{w}' \Big|_0^l + \left\{ \frac{\partial L_B}{\partial \mathbf{w}'(l)} - \frac{d}{dt} \left( \frac{\partial L_B}{\partial \dot{\mathbf{w}}'(l)} \right) \right\}^T \delta \mathbf{w}'(l) + \mathbf{f}_2^T \delta \mathbf{w}'(l) = 0",
    "eq116": r"T_B = \frac{1}{2} m_B \mathbf{v}^T \mathbf{v} + \frac{1}{2} \boldsymbol{\omega}^T \mathbf{I}_B \boldsymbol{\omega} + \mathbf{v}^T \boldsymbol{\omega} \times \mathbf{c}_B",
    "eq117": r"V = \frac{1}{2} \int_0^l EI(v'')^2 dx",
    "eq118": r"\mathbf{r} = \mathbf{b} + \left(\frac{x}{l}\right) \mathbf{r}_0 + v \hat{\mathbf{n}} \times \left(\frac{\mathbf{r}_0}{l}\right)",
    "eq119": r"\mathbf{v}_b(x) = \mathbf{v} + \boldsymbol{\omega} \times \mathbf{r} + \dot{v} \hat{\mathbf{n}} \times \left(\frac{\mathbf{r}_0}{l}\right)",
    "eq120": r"T_{beam} = \frac{1}{2} \int_0^l \left(\mathbf{v} + \boldsymbol{\omega} \times \mathbf{r} + \frac{\dot{v}}{l} \hat{\mathbf{n}} \times \mathbf{r}_0 \right)^T \left(\mathbf{v} + \boldsymbol{\omega} \times \mathbf{r} + \frac{\dot{v}}{l} \hat{\mathbf{n}} \times \mathbf{r}_0 \right) dm",
    "eq121": (r"T_{beam} = \frac{1}{2} m_{beam} \mathbf{v}^T \mathbf{v} + \frac{1}{2} \int_0^l (\boldsymbol{\omega} \times \mathbf{r})^T (\boldsymbol{\omega} \times \mathbf{r}) dm + \frac{1}{2} \int_0^l \dot{v}(x)^2 dm"
              r" + \int_0^l \mathbf{v}^T \boldsymbol{\omega} \times \mathbf{r} dm + \int_0^l \frac{\dot{v}(x)}{l} \mathbf{v}^T \mathbf{r}_0 dm - \int_0^l \frac{\dot{v}(x)}{l} \mathbf{r}_0^T \hat{\mathbf{n}} \boldsymbol{\omega} \times \mathbf{r} dm"),
    "eq122": r"\frac{1}{2} \int_0^l \left(\boldsymbol{\omega}^\times \left(\mathbf{b} + \left(\frac{x}{l} \right) \mathbf{r}_0 \right) \right)^\top \left(\boldsymbol{\omega}^\times \left(\mathbf{b} + \left(\frac{x}{l} \right) \mathbf{r}_0 \right) \right) dm = \frac{1}{2} \boldsymbol{\omega}^\top \mathbf{I}_{b0} \boldsymbol{\omega}",
    "eq123": (r"\frac{1}{2} \int_0^l (\boldsymbol{\omega}^\times \mathbf{r})^\top (\boldsymbol{\omega}^\times \mathbf{r}) dm = \frac{1}{2} \boldsymbol{\omega}^\top \mathbf{I}_{b0} \boldsymbol{\omega}"
              r" + \mathbf{r}_0^\top \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \boldsymbol{\omega}^\times \left\{ \mathbf{b} \int_0^l \frac{v}{l} dm + \mathbf{r}_0 \int_0^l \frac{vx}{l^2} dm + \hat{\mathbf{n}}^\times \mathbf{r}_0 \int_0^l \frac{v^2}{2l^2} dm \right\}"),
    "eq124": r"\int_0^l \mathbf{v}^\top \boldsymbol{\omega}^\times \mathbf{r} dm = m_{beam} \mathbf{v}^\top \boldsymbol{\omega}^\times \mathbf{c}_{b0} + \mathbf{v}^\top \boldsymbol{\omega}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0 \int_0^l \frac{v}{l} dm",
    "eq125": r"- \int_0^l \frac{\dot{v}(x)}{l} \mathbf{r}_0^\top \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \mathbf{r} dm = - \mathbf{r}_0^\top \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \left\{ \mathbf{b} \int_0^l \frac{\dot{v}}{l} dm + \mathbf{r}_0 \int_0^l \frac{x \dot{v}}{l^2} dm \right\}",
    "eq126": r"T_{beam} = \frac{1}{2} m_{beam} \mathbf{v}^\top \mathbf{v} + \frac{1}{2} \boldsymbol{\omega}^\top \mathbf{I}_{b0} \boldsymbol{\omega} + \mathbf{v}^\top \boldsymbol{\omega}^\times \mathbf{c}_{b0} + T_{flex}",
    "eq127": (r"T_{flex} = \rho \left\{ a_1 \int_0^l \frac{v}{l} dx + a_2 \int_0^l \frac{vx}{l^2} dx + a_3 \int_0^l \frac{v^2}{l^2} dx"
              r" + a_4 \int_0^l \frac{\dot{v}}{l} dx + a_5 \int_0^l \frac{\dot{v}x}{l^2} dx + \frac{1}{2} \int_0^l \dot{v}^2 dx \right\}"),
    "eq128": r"dm = \rho dx",
    "eq129": r"a_1 = \mathbf{r}_0^T \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \boldsymbol{\omega}^\times \mathbf{b} + \mathbf{v}^T \boldsymbol{\omega}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0",
    "eq130": r"a_2 = \mathbf{r}_0^T \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \boldsymbol{\omega}^\times \mathbf{r}_0",
    "eq131": r"a_3 = (1/2) \mathbf{r}_0^T \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \boldsymbol{\omega}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0",
    "eq132": r"a_4 = \mathbf{v}^T \hat{\mathbf{n}}^\times \mathbf{r}_0 - \mathbf{r}_0^T \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \mathbf{b}",
    "eq133": r"a_5 = -\mathbf{r}_0^T \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \mathbf{r}_0",
    "eq134": r"a_1 = \boldsymbol{\omega}^T \mathbf{r}_0^\times \hat{\mathbf{n}} \mathbf{b}^T \boldsymbol{\omega} - \boldsymbol{\omega}^T \boldsymbol{\omega} \mathbf{r}_0^T \hat{\mathbf{n}}^\times \mathbf{b} + \boldsymbol{\omega}^T (\mathbf{r}_0 \hat{\mathbf{n}}^T - \hat{\mathbf{n}} \mathbf{r}_0^T) \mathbf{v}",
    "eq135": r"a_2 = \boldsymbol{\omega}^T \mathbf{r}_0^\times \hat{\mathbf{n}} \mathbf{r}_0^T \boldsymbol{\omega}",
    "eq136": r"a_3 = (1/2) \boldsymbol{\omega}^T (\mathbf{r}_0 \mathbf{r}_0^T + \hat{\mathbf{n}} \mathbf{r}_0^T \mathbf{r}_0 \hat{\mathbf{n}}^T) \boldsymbol{\omega}",
    "eq137": r"a_4 = \mathbf{v}^T \hat{\mathbf{n}}^\times \mathbf{r}_0 + \boldsymbol{\omega}^T \mathbf{b}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0",
    "eq138": r"a_5 = \boldsymbol{\omega}^T \hat{\mathbf{n}} \mathbf{r}_0^T \mathbf{r}_0",
    "eq139": (r"L = \frac{1}{2} m_{sys} \mathbf{v}^T \mathbf{v} + \frac{1}{2} \boldsymbol{\omega}^T \mathbf{I}_{sys} \boldsymbol{\omega} - \mathbf{v}^T \mathbf{c}_{sys}^\times \boldsymbol{\omega}"
              r" + \int_0^l \rho \left\{ a_1(\boldsymbol{\omega}, \mathbf{v}) \frac{v}{l} + a_2(\boldsymbol{\omega}) \frac{vx}{l^2} + a_3(\boldsymbol{\omega}) \frac{v^2}{l^2} + a_4(\boldsymbol{\omega}, \mathbf{v}) \frac{\dot{v}}{l} + a_5(\boldsymbol{\omega}) \frac{\dot{v}x}{l^2} + \frac{1}{2} \dot{v}^2 \right\} dx"
              r" - \frac{1}{2} \int_0^l EI (v'')^2 dx"),
    "eq140": r"L_D = \frac{1}{2}m_{sys}\mathbf{v}^T\mathbf{v} + \frac{1}{2}\boldsymbol{\omega}^T\mathbf{I}_{sys}\boldsymbol{\omega} - \mathbf{v}^T\mathbf{c}_{sys}^\times\boldsymbol{\omega}",
    "eq141": r"\hat{L} = \rho \left\{ a_1 \frac{v}{l} + a_2 \frac{vx}{l^2} + a_3 \frac{v^2}{l^2} + a_4 \frac{\dot{v}}{l} + a_5 \frac{\dot{v}x}{l^2} + \frac{1}{2}\dot{v}^2 \right\} - \frac{1}{2}EIv''^2",
    "eq142": r"L_B = 0",
    "eq143": r"\frac{d}{dt} \left( \frac{\partial L}{\partial \mathbf{v}} \right) + \boldsymbol{\omega}^\times \left( \frac{\partial L}{\partial \mathbf{v}} \right) = \mathbf{f}_e",
    "eq144": r"\frac{d}{dt} \left( \frac{\partial L}{\partial \boldsymbol{\omega}} \right) + \boldsymbol{\omega}^\times \left( \frac{\partial L}{\partial \boldsymbol{\omega}} \right) + \mathbf{v}^\times \left( \frac{\partial L}{\partial \boldsymbol{\omega}} \right) = \mathbf{g}_e",
    "eq145": r"a_{i,\boldsymbol{\omega}} \equiv \frac{\partial a_i}{\partial \boldsymbol{\omega}}",
    "eq146": r"a_{i,\mathbf{v}} \equiv \frac{\partial a_i}{\partial \mathbf{v}}",
    "eq147": r"a_{1,\boldsymbol{\omega}} = (\mathbf{r}_0^\times \hat{\mathbf{n}}\mathbf{b}^T - \mathbf{b}\hat{\mathbf{n}}^T \mathbf{r}_0^\times)\boldsymbol{\omega} - 2\boldsymbol{\omega}\mathbf{r}_0^T \hat{\mathbf{n}}^\times \mathbf{b} + (\mathbf{r}_0\hat{\mathbf{n}}^T - \hat{\mathbf{n}}\mathbf{r}_0^T)\mathbf{v}",
    "eq148": r"a_{2,\boldsymbol{\omega}} = (\mathbf{r}_0^\times \hat{\mathbf{n}}\mathbf{r}_0^T - \mathbf{r}_0\hat{\mathbf{n}}^T \mathbf{r}_0^\times)\boldsymbol{\omega}",
    "eq149": r"a_{3,\boldsymbol{\omega}} = \mathbf{r}_0\mathbf{r}_0^T\boldsymbol{\omega} + \hat{\mathbf{n}}\mathbf{r}_0^T \mathbf{r}_0\hat{\mathbf{n}}^T\boldsymbol{\omega}",
    "eq150": r"a_{4,\omega} = \mathbf{b}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0",
    "eq151": r"a_{5,\omega} = \hat{\mathbf{n}} \mathbf{r}_0^\top \mathbf{r}_0",
    "eq152": r"a_{1,\mathbf{v}} = (\hat{\mathbf{n}} \mathbf{r}_0^\top - \mathbf{r}_0 \hat{\mathbf{n}}^\top) \boldsymbol{\omega}",
    "eq153": r"a_{2,\mathbf{v}} = \mathbf{0}",
    "eq154": r"a_{3,\mathbf{v}} = \mathbf{0}",
    "eq155": r"a_{4,\mathbf{v}} = \hat{\mathbf{n}}^\times \mathbf{r}_0",
    "eq156": r"a_{5,\mathbf{v}} = \mathbf{0}",
    "eq157": (r"\frac{d}{dt} \left( m_{sys} \mathbf{v} - \mathbf{c}_{sys}^\times \boldsymbol{\omega} + \int_0^l \rho \left\{ \frac{a_{1,\mathbf{v}} v}{l} + \frac{a_{4,\mathbf{v}} \dot{v}}{l} \right\} dx \right)"
              r" + \boldsymbol{\omega}^\times \left( m_{sys} \mathbf{v} - \mathbf{c}_{sys}^\times \boldsymbol{\omega} + \int_0^l \rho \left\{ \frac{a_{1,\mathbf{v}} v}{l} + \frac{a_{4,\mathbf{v}} \dot{v}}{l} \right\} dx \right) = \mathbf{f}_e"),
    "eq158": (r"\frac{d}{dt} \left( \mathbf{I}_{sys} \boldsymbol{\omega} + \mathbf{c}_{sys}^\times \mathbf{v} + \int_0^l \rho \left\{ \frac{a_{1,\omega} v}{l} + \frac{a_{2,\omega} v x}{l^2} + \frac{a_{3,\omega} v^2}{l^2} + \frac{a_{4,\omega} \dot{v}}{l} + \frac{a_{5,\omega} \dot{v} x}{l^2} \right\} dx \right)"
              r" + \boldsymbol{\omega}^\times \left( \cdots \right) + \mathbf{v}^\times \left( m_{sys} \mathbf{v} - \mathbf{c}_{sys}^\times \boldsymbol{\omega} + \int_0^l \rho \left\{ \frac{a_{1,\mathbf{v}} v}{l} + \frac{a_{4,\mathbf{v}} \dot{v}}{l} \right\} dx \right) = \mathbf{g}_e"),
    "eq159": r"\frac{d}{dt} \left( \frac{\rho a_4}{l} + \frac{\rho a_5 x}{l^2} + \rho \dot{v} \right) - \left( \frac{\rho a_1}{l} + \frac{\rho a_2 x}{l^2} + \frac{2\rho a_3 v}{l^2} \right) + \frac{\partial^2}{\partial x^2} (EI v'') = 0",
    "eq160": r"\frac{\partial}{\partial x} (EI v''(l)) = 0",
    "eq161": r"EI v''(l) = 0",
    "eq162": r"\frac{d}{dt}(\rho\dot{v}) + \frac{\partial^2}{\partial x^2}(EIv'') = 0",
    "eq163": r"v(x, t) = \sum_{i=1}^{\infty} \psi_i(x)\nu_i(t)",
    "eq164": r"v(x, t) = \boldsymbol{\psi}^T \boldsymbol{\nu}",
    "eq165": r"\psi_i(0) = \psi_i'(0) = \psi_i''(l) = \psi_i'''(l) = 0",
    "eq166": r"v_i(x, t) \equiv \psi_i(x)\nu_i(t)",
    "eq167": r"\dot{v}_i = \psi_i(x)\dot{\nu}_i(t)",
    "eq168": r"v_i'' = \psi_i''(x)\nu_i(t)",
    "eq169": r"T_{flex} = a_1 \mathbf{m}_1^T \boldsymbol{\nu} + a_2 \mathbf{m}_2^T \boldsymbol{\nu} + a_3 \boldsymbol{\nu}^T \mathbf{M}_3 \boldsymbol{\nu} + a_4 \mathbf{m}_1^T \dot{\boldsymbol{\nu}} + a_5 \mathbf{m}_2^T \dot{\boldsymbol{\nu}} + \frac{1}{2} \dot{\boldsymbol{\nu}}^T \mathbf{M}_3 \dot{\boldsymbol{\nu}}",
    "eq170": r"\mathbf{m}_1 = \frac{1}{l} \int_0^l \rho \psi(x) dx",
    "eq171": r"\mathbf{m}_2 = \frac{1}{l^2} \int_0^l \rho x \psi(x) dx",
    "eq172": r"\mathbf{M}_3 = \frac{1}{l^2} \int_0^l \rho \psi(x) \psi(x)^T dx",
    "eq173": r"\mathbf{K} = \int_0^l EI \psi''(x) \psi''(x)^T dx",
    "eq174": r"V_{flex} = \frac{1}{2} \boldsymbol{\nu}^T \mathbf{K} \boldsymbol{\nu}",
    "eq175": (r"L_{asm} = \frac{1}{2} m_{sys} \mathbf{v}^T \mathbf{v} + \frac{1}{2} \boldsymbol{\omega}^T \mathbf{I}_{sys} \boldsymbol{\omega} - \mathbf{v}^T \mathbf{c}_{sys}^x \boldsymbol{\omega} + a_1 \mathbf{m}_1^T \boldsymbol{\nu} + a_2 \mathbf{m}_2^T \boldsymbol{\nu}"
              r" + a_3 \boldsymbol{\nu}^T \mathbf{M}_3 \boldsymbol{\nu} + a_4 \mathbf{m}_1^T \dot{\boldsymbol{\nu}} + a_5 \mathbf{m}_2^T \dot{\boldsymbol{\nu}} + \frac{l^2}{2} \dot{\boldsymbol{\nu}}^T \mathbf{M}_3 \dot{\boldsymbol{\nu}} - \frac{1}{2} \boldsymbol{\nu}^T \mathbf{K} \boldsymbol{\nu}"),
    "eq176": r"\frac{\partial L_{asm}}{\partial \boldsymbol{\nu}} = a_1 \mathbf{m}_1 + a_2 \mathbf{m}_2 + 2a_3 \mathbf{M}_3 \boldsymbol{\nu} - \mathbf{K} \boldsymbol{\nu}",
    "eq177": r"\frac{\partial L_{asm}}{\partial \dot{\boldsymbol{\nu}}} = a_4 \mathbf{m}_1 + a_5 \mathbf{m}_2 + l^2 \mathbf{M}_3 \dot{\boldsymbol{\nu}}",
    "eq178": (r"\frac{d}{dt} \left(m_{sys} \mathbf{v} - \mathbf{c}_{sys}^x \boldsymbol{\omega} + a_{1,v} \mathbf{m}_1^T \boldsymbol{\nu} + a_{4,v} \mathbf{m}_1^T \dot{\boldsymbol{\nu}} \right)"
              r" + \boldsymbol{\omega}^\times \left( m_{sys} \mathbf{v} - \mathbf{c}_{sys}^x \boldsymbol{\omega} + a_{1,v} \mathbf{m}_1^T \boldsymbol{\nu} + a_{4,v} \mathbf{m}_1^T \dot{\boldsymbol{\nu}} \right) = \mathbf{f}_e"),
    "eq179": (r"\frac{d}{dt} \left( \mathbf{I}_{sys} \boldsymbol{\omega} + \mathbf{c}_{sys}^x \mathbf{v} + a_{1,\omega} \mathbf{m}_1^T \boldsymbol{\nu} + a_{2,\omega} \mathbf{m}_2^T \boldsymbol{\nu} + a_{3,\omega} \boldsymbol{\nu}^T \mathbf{M}_3 \boldsymbol{\nu} + a_{4,\omega} \mathbf{m}_1^T \dot{\boldsymbol{\nu}} + a_{5,\omega} \mathbf{m}_2^T \dot{\boldsymbol{\nu}} \right)"
              r" + \boldsymbol{\omega}^\times \left( \cdots \right) + \mathbf{v}^\times \left( m_{sys} \mathbf{v} - \mathbf{c}_{sys}^x \boldsymbol{\omega} + a_{1,v} \mathbf{m}_1^T \boldsymbol{\nu} + a_{4,v} \mathbf{m}_1^T \dot{\boldsymbol{\nu}} \right) = \mathbf{g}_e"),
    "eq180": r"\frac{d}{dt} \left( a_4 \mathbf{m}_1 + a_5 \mathbf{m}_2 + l^2 \mathbf{M}_3 \dot{\boldsymbol{\nu}} \right) - (a_1 \mathbf{m}_1 + a_2 \mathbf{m}_2 + 2a_3 \mathbf{M}_3 \boldsymbol{\nu} - \mathbf{K} \boldsymbol{\nu}) = 0",
    "eq181": r"\frac{\partial L}{\partial \boldsymbol{\omega}} = \mathbf{h}",
    "eq182": r"\frac{\partial L}{\partial \mathbf{v}} = \mathbf{p}",
    "eq183": r"\mathbf{h}_\nu \equiv \frac{\partial L}{\partial \dot{\boldsymbol{\nu}}} = a_4 \mathbf{m}_1 + a_5 \mathbf{m}_2 + l^2 \mathbf{M}_3 \dot{\boldsymbol{\nu}}",
    "eq184": r"\bar{\mathbf{p}} = \begin{bmatrix} \mathbf{h} \\ \mathbf{p} \\ \mathbf{h}_\nu \end{bmatrix} = \Phi \bar{\mathbf{v}} = \begin{bmatrix} \Phi_{11} & \Phi_{12} & \Phi_{13} \\ \Phi_{21} & \Phi_{22} & \Phi_{23} \\ \Phi_{31} & \Phi_{32} & \Phi_{33} \end{bmatrix} \begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \boldsymbol{\mu} \end{bmatrix}",
    "eq185": r"\boldsymbol{\mu} = \dot{\boldsymbol{\nu}}",
    "eq186": (r"\Phi_{11} = \mathbf{I}_{sys} + (\mathbf{m}_1^T \boldsymbol{\nu})(\mathbf{r}_0^\times \hat{\mathbf{n}} \mathbf{b}^T - \mathbf{b} \hat{\mathbf{n}}^T \mathbf{r}_0^\times - 2(\mathbf{r}_0^T \hat{\mathbf{n}}^\times \mathbf{b}) \mathbf{1})"
              r" + (\mathbf{m}_2^T \boldsymbol{\nu})(\mathbf{r}_0^\times \hat{\mathbf{n}} \mathbf{r}_0^T - \mathbf{r}_0 \hat{\mathbf{n}}^T \mathbf{r}_0^\times) + (\boldsymbol{\nu} \mathbf{M}_3 \boldsymbol{\nu})(\hat{\mathbf{n}}^\times \mathbf{r}_0 \mathbf{r}_0^T \hat{\mathbf{n}}^\times + (\mathbf{r}_0^T \mathbf{r}_0) \mathbf{1})"),
    "eq187": r"\Phi_{12} = \mathbf{c}_{sys}^\times + (\mathbf{r}_0 \hat{\mathbf{n}}^T - \hat{\mathbf{n}} \mathbf{r}_0^T) \mathbf{m}_1^T \boldsymbol{\nu}",
    "eq188": r"\Phi_{13} = \mathbf{b}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0 \mathbf{m}_1^T + \hat{\mathbf{n}} \mathbf{r}_0^T \mathbf{r}_0 \mathbf{m}_2^T",
    "eq189": r"\Phi_{21} = \Phi_{12}^T",
    "eq190": r"\Phi_{22} = m_{sys} \mathbf{1}",
    "eq191": r"\Phi_{23} = \hat{\mathbf{n}}^\times \mathbf{r}_0 \mathbf{m}_1^T",
    "eq192": r"\Phi_{31} = \Phi_{13}^T",
    "eq193": r"\Phi_{32} = \Phi_{23}^T",
    "eq194": r"\Phi_{33} = l^2 \mathbf{M}_3",
    "eq195": r"\dot{\mathbf{h}} = -\boldsymbol{\omega}^\times \mathbf{h} - \mathbf{v}^\times \mathbf{p}",
    "eq196": r"\dot{\mathbf{p}} = -\boldsymbol{\omega}^\times \mathbf{p}",
    "eq197": r"\dot{\mathbf{h}}_\nu = a_1 \mathbf{m}_1 + a_2 \mathbf{m}_2 + 2a_3 \mathbf{M}_3 \boldsymbol{\nu} - \mathbf{K} \boldsymbol{\nu}",
    "eq198": r"\dot{\boldsymbol{\nu}} = \boldsymbol{\mu}",
    "eq199": r"T = \frac{1}{2} \bar{\mathbf{v}}^T \Phi \bar{\mathbf{v}}",
    "eq200": r"T = \frac{1}{2} \bar{\mathbf{v}}^T \bar{\mathbf{p}}",
    "eq201": r"\dot{\mathbf{h}} = -\boldsymbol{\omega}^\times \mathbf{h} - \mathbf{v}^\times \mathbf{p} + \mathbf{g}_e",
    "eq202": r"\dot{\mathbf{p}} = -\boldsymbol{\omega}^\times \mathbf{p} + \mathbf{f}_e",
    "eq203": r"\dot{\mathbf{h}}_{swa} = \mathbf{g}_w",
    "eq204": r"\dot{\mathbf{h}}_{ga} = ((\mathbf{I}_t - \mathbf{I}_{sg})\mathbf{A}_s^\top \boldsymbol{\omega} - \mathbf{h}_{swa}) \star (\mathbf{A}_t^\top \boldsymbol{\omega}) + \mathbf{g}_g",
    "eq205": r"\dot{\boldsymbol{\delta}} = \mathbf{I}_g^{-1} \mathbf{h}_{ga} - \mathbf{A}_g^\top \boldsymbol{\omega}",
    "eq206": r"\dot{\mathbf{h}}_\nu = a_1 \mathbf{m}_1 + a_2 \mathbf{m}_2 + 2a_3 \mathbf{M}_3 \boldsymbol{\nu} - \mathbf{K} \boldsymbol{\nu}",
    "eq207": r"\dot{\boldsymbol{\nu}} = \boldsymbol{\mu}",
    "eq208": r"\dot{\mathbf{q}} = \frac{1}{2} \mathbf{G}(\mathbf{q}) \boldsymbol{\omega}",
    "eq209": r"\begin{bmatrix} \mathbf{h} \\ \mathbf{p} \\ \mathbf{h}_{ga} \\ \mathbf{h}_{swa} \\ \mathbf{h}_\nu \end{bmatrix} = \boldsymbol{\Phi}_{sys} \begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \dot{\boldsymbol{\delta}} \\ \boldsymbol{\omega}_{swr} \\ \boldsymbol{\mu} \end{bmatrix}",
}

# --------------------------------------------------------------------------------------------
# quadrature over the beam (dm = rho dx, eq. 128)
# --------------------------------------------------------------------------------------------
_GL_N = 96
_GL_X, _GL_W = np.polynomial.legendre.leggauss(_GL_N)


def _nodes(l):
    """Gauss-Legendre nodes and weights on [0, l]."""
    return 0.5 * l * (_GL_X + 1.0), 0.5 * l * _GL_W


def integrate(f, l):
    """int_0^l f(x) dx for a vectorised f (values may be (..., n_nodes))."""
    x, w = _nodes(l)
    return np.asarray(f(x), float) @ w


def _v3(x):
    return np.asarray(x, float).reshape(3)


# --------------------------------------------------------------------------------------------
# 4.2 energies of hub and beam (eqs. 116-128)
# --------------------------------------------------------------------------------------------
def eq_116(m_B, v, omega, I_B, c_B):
    """Eq. 116: T_B = 1/2 m_B v^T v + 1/2 omega^T I_B omega + v^T omega x c_B."""
    v, omega, c_B = _v3(v), _v3(omega), _v3(c_B)
    return float(0.5 * m_B * v @ v + 0.5 * omega @ np.asarray(I_B, float) @ omega + v @ np.cross(omega, c_B))


def eq_117(EI, l, vdd):
    """Eq. 117: V = 1/2 int_0^l EI (v'')^2 dx (EI constant along the beam)."""
    return float(0.5 * EI * integrate(lambda x: np.asarray(vdd(x)) ** 2, l))


def eq_118(b, r0, n, l, x, v):
    """Eq. 118: r = b + (x/l) r0 + v n x (r0/l).  x, v arrays of the same shape -> (3, len)."""
    b, r0, n = _v3(b), _v3(r0), _v3(n)
    x, v = np.atleast_1d(x), np.atleast_1d(v)
    return b[:, None] + np.outer(r0, x / l) + np.outer(np.cross(n, r0 / l), v)


def eq_119(vel, omega, r, vdot, n, r0, l):
    """Eq. 119: v_b(x) = v + omega x r + v_dot n x (r0/l).  r (3, k), vdot (k,) -> (3, k)."""
    vel, omega, n, r0 = _v3(vel), _v3(omega), _v3(n), _v3(r0)
    r = np.asarray(r, float).reshape(3, -1)
    return vel[:, None] + np.cross(omega, r.T).T + np.outer(np.cross(n, r0 / l), np.atleast_1d(vdot))


def eq_120(vel, omega, b, r0, n, rho, l, v, vdot):
    """Eq. 120: T_beam = 1/2 int (v + omega x r + (v_dot/l) n x r0)^T (same) dm, r from eq. 118."""
    def f(x):
        r = eq_118(b, r0, n, l, x, v(x))
        u = eq_119(vel, omega, r, vdot(x), n, r0, l)
        return rho * np.sum(u * u, axis=0)
    return float(0.5 * integrate(f, l))


def beam_rigid_moments(b, r0, rho, l):
    """Mass, first moment c_b0 = int r dm and inertia I_b0 = int (r^2 1 - r r^T) dm of the *undeformed*
    beam about the origin (the text's definitions below eqs. 122 and 123, with eqs. 372-373),
    r = b + (x/l) r0, dm = rho dx.  Exact for a uniform beam (polynomial integrand, quadrature)."""
    b, r0 = _v3(b), _v3(r0)
    x, w = _nodes(l)
    R = b[:, None] + np.outer(r0, x / l)
    m_beam = rho * l
    c_b0 = rho * R @ w
    S = rho * (R * w) @ R.T
    I_b0 = np.trace(S) * np.eye(3) - S
    return m_beam, c_b0, I_b0


def eq_121(vel, omega, b, r0, n, rho, l, v, vdot):
    """Eq. 121, as printed:
    T_beam = 1/2 m_beam v^T v + 1/2 int (omega x r)^T (omega x r) dm + 1/2 int v_dot^2 dm
             + int v^T omega x r dm + int (v_dot/l) v^T r0 dm - int (v_dot/l) r0^T n omega x r dm.

    Reading: in the last term "r0^T n omega x r" is read as r0^T n^x omega^x r (taken literally,
    r0^T n is the scalar n^T r0 = 0 and the term would vanish; the x superscript is taken as
    lost).  The fifth term is kept *as printed*, v^T r0 (no n^x).
    """
    vel, omega, r0_, n_ = _v3(vel), _v3(omega), _v3(r0), _v3(n)

    def f(x):
        r = eq_118(b, r0, n, l, x, v(x))
        wr = np.cross(omega, r.T).T
        vd = vdot(x)
        t2 = 0.5 * np.sum(wr * wr, axis=0)
        t3 = 0.5 * vd**2
        t4 = vel @ wr
        t5 = (vd / l) * (vel @ r0_)
        t6 = -(vd / l) * (r0_ @ skew(n_) @ wr)
        return rho * (t2 + t3 + t4 + t5 + t6)
    return float(0.5 * rho * l * vel @ vel + integrate(f, l))


def eq_122(omega, b, r0, rho, l):
    """Eq. 122: 1/2 int (omega^x (b + (x/l) r0))^T (omega^x (b + (x/l) r0)) dm = 1/2 omega^T I_b0 omega.

    Returns (left side by quadrature, right side with I_b0 of :func:`beam_rigid_moments`).
    """
    omega = _v3(omega)

    def f(x):
        R = _v3(b)[:, None] + np.outer(_v3(r0), x / l)
        wr = np.cross(omega, R.T).T
        return 0.5 * rho * np.sum(wr * wr, axis=0)
    _, _, I_b0 = beam_rigid_moments(b, r0, rho, l)
    return float(integrate(f, l)), float(0.5 * omega @ I_b0 @ omega)


def eq_123(omega, b, r0, n, rho, l, v):
    """Eq. 123: 1/2 int (omega^x r)^T (omega^x r) dm = 1/2 omega^T I_b0 omega
    + r0^T n^x omega^x omega^x {b int v/l dm + r0 int v x/l^2 dm + n^x r0 int v^2/(2 l^2) dm}.

    Returns (left side by quadrature with r of eq. 118, printed right side).
    """
    omega, b_, r0_, n_ = _v3(omega), _v3(b), _v3(r0), _v3(n)

    def f(x):
        r = eq_118(b, r0, n, l, x, v(x))
        wr = np.cross(omega, r.T).T
        return 0.5 * rho * np.sum(wr * wr, axis=0)
    _, _, I_b0 = beam_rigid_moments(b, r0, rho, l)
    W = skew(omega)
    i1 = integrate(lambda x: rho * v(x) / l, l)
    i2 = integrate(lambda x: rho * v(x) * x / l**2, l)
    i3 = integrate(lambda x: rho * v(x) ** 2 / (2 * l**2), l)
    rhs = 0.5 * omega @ I_b0 @ omega + r0_ @ skew(n_) @ W @ W @ (b_ * i1 + r0_ * i2 + skew(n_) @ r0_ * i3)
    return float(integrate(f, l)), float(rhs)


def eq_124(vel, omega, b, r0, n, rho, l, v):
    """Eq. 124: int v^T omega^x r dm = m_beam v^T omega^x c_b0 + v^T omega^x n^x r0 int v/l dm  (as printed).

    c_b0 is "the first moment of inertia of the undeformed beam about the origin" (text), i.e.
    int (b + (x/l) r0) dm.  Returns (left side by quadrature, printed right side).
    """
    vel, omega, r0_, n_ = _v3(vel), _v3(omega), _v3(r0), _v3(n)
    W = skew(omega)

    def f(x):
        r = eq_118(b, r0, n, l, x, v(x))
        return rho * (vel @ W @ r)
    m_beam, c_b0, _ = beam_rigid_moments(b, r0, rho, l)
    rhs = m_beam * vel @ W @ c_b0 + vel @ W @ skew(n_) @ r0_ * integrate(lambda x: rho * v(x) / l, l)
    return float(integrate(f, l)), float(rhs)


def eq_125(omega, b, r0, n, rho, l, v, vdot):
    """Eq. 125: -int (v_dot/l) r0^T n^x omega^x r dm = -r0^T n^x omega^x {b int v_dot/l dm + r0 int x v_dot/l^2 dm}.

    Returns (left side by quadrature with r of eq. 118, printed right side).
    """
    omega, b_, r0_, n_ = _v3(omega), _v3(b), _v3(r0), _v3(n)
    W = skew(omega)
    row = r0_ @ skew(n_) @ W

    def f(x):
        r = eq_118(b, r0, n, l, x, v(x))
        return -rho * (vdot(x) / l) * (row @ r)
    rhs = -row @ (b_ * integrate(lambda x: rho * vdot(x) / l, l) + r0_ * integrate(lambda x: rho * x * vdot(x) / l**2, l))
    return float(integrate(f, l)), float(rhs)


def eq_126(m_beam, vel, omega, I_b0, c_b0, T_flex):
    """Eq. 126: T_beam = 1/2 m_beam v^T v + 1/2 omega^T I_b0 omega + v^T omega^x c_b0 + T_flex."""
    vel, omega = _v3(vel), _v3(omega)
    return float(0.5 * m_beam * vel @ vel + 0.5 * omega @ np.asarray(I_b0) @ omega
                 + vel @ skew(omega) @ _v3(c_b0) + T_flex)


def eq_127(a, rho, l, v, vdot):
    """Eq. 127: T_flex = rho {a1 int v/l + a2 int v x/l^2 + a3 int v^2/l^2 + a4 int v_dot/l
    + a5 int v_dot x/l^2 + 1/2 int v_dot^2} dx;  a = (a1, ..., a5)."""
    a1, a2, a3, a4, a5 = a
    i = [integrate(lambda x: v(x) / l, l), integrate(lambda x: v(x) * x / l**2, l),
         integrate(lambda x: v(x) ** 2 / l**2, l), integrate(lambda x: vdot(x) / l, l),
         integrate(lambda x: vdot(x) * x / l**2, l), integrate(lambda x: vdot(x) ** 2, l)]
    return float(rho * (a1 * i[0] + a2 * i[1] + a3 * i[2] + a4 * i[3] + a5 * i[4] + 0.5 * i[5]))


# --------------------------------------------------------------------------------------------
# a-coefficients (eqs. 129-138) and their gradients (eqs. 145-156)
# --------------------------------------------------------------------------------------------
def eq_129_133(omega, vel, b, r0, n):
    """Eqs. 129-133: a1 = r0^T n^x w^x w^x b + v^T w^x n^x r0;  a2 = r0^T n^x w^x w^x r0;
    a3 = 1/2 r0^T n^x w^x w^x n^x r0;  a4 = v^T n^x r0 - r0^T n^x w^x b;  a5 = -r0^T n^x w^x r0."""
    w, vel, b, r0, n = (_v3(x) for x in (omega, vel, b, r0, n))
    W, Nx = skew(w), skew(n)
    a1 = r0 @ Nx @ W @ W @ b + vel @ W @ Nx @ r0
    a2 = r0 @ Nx @ W @ W @ r0
    a3 = 0.5 * r0 @ Nx @ W @ W @ Nx @ r0
    a4 = vel @ Nx @ r0 - r0 @ Nx @ W @ b
    a5 = -r0 @ Nx @ W @ r0
    return tuple(float(a) for a in (a1, a2, a3, a4, a5))


def eq_134_138(omega, vel, b, r0, n):
    """Eqs. 134-138: a1 = w^T r0^x n b^T w - w^T w r0^T n^x b + w^T (r0 n^T - n r0^T) v;
    a2 = w^T r0^x n r0^T w;  a3 = 1/2 w^T (r0 r0^T + n r0^T r0 n^T) w;
    a4 = v^T n^x r0 + w^T b^x n^x r0;  a5 = w^T n r0^T r0."""
    w, vel, b, r0, n = (_v3(x) for x in (omega, vel, b, r0, n))
    R0x, Nx, Bx = skew(r0), skew(n), skew(b)
    a1 = (w @ R0x @ n) * (b @ w) - (w @ w) * (r0 @ Nx @ b) + w @ (np.outer(r0, n) - np.outer(n, r0)) @ vel
    a2 = (w @ R0x @ n) * (r0 @ w)
    a3 = 0.5 * w @ (np.outer(r0, r0) + (r0 @ r0) * np.outer(n, n)) @ w
    a4 = vel @ Nx @ r0 + w @ Bx @ Nx @ r0
    a5 = (w @ n) * (r0 @ r0)
    return tuple(float(a) for a in (a1, a2, a3, a4, a5))


def eq_145_156(omega, vel, b, r0, n):
    """Eqs. 145-156: the gradients a_{i,omega} = d a_i / d omega, a_{i,v} = d a_i / d v as printed.

    147 a1w = (r0^x n b^T - b n^T r0^x) w - 2 w r0^T n^x b + (r0 n^T - n r0^T) v
    148 a2w = (r0^x n r0^T - r0 n^T r0^x) w        149 a3w = r0 r0^T w + n r0^T r0 n^T w
    150 a4w = b^x n^x r0                            151 a5w = n r0^T r0
    152 a1v = (n r0^T - r0 n^T) w   153-154 a2v = a3v = 0   155 a4v = n^x r0   156 a5v = 0
    Returns a dict with keys a1w ... a5w, a1v ... a5v (3-vectors).
    """
    w, vel, b, r0, n = (_v3(x) for x in (omega, vel, b, r0, n))
    R0x, Nx, Bx = skew(r0), skew(n), skew(b)
    z = np.zeros(3)
    return {
        "a1w": (np.outer(R0x @ n, b) - np.outer(b, n @ R0x)) @ w - 2 * w * (r0 @ Nx @ b) + (np.outer(r0, n) - np.outer(n, r0)) @ vel,
        "a2w": (np.outer(R0x @ n, r0) - np.outer(r0, n @ R0x)) @ w,
        "a3w": np.outer(r0, r0) @ w + (r0 @ r0) * np.outer(n, n) @ w,
        "a4w": Bx @ Nx @ r0,
        "a5w": n * (r0 @ r0),
        "a1v": (np.outer(n, r0) - np.outer(r0, n)) @ w,
        "a2v": z.copy(),
        "a3v": z.copy(),
        "a4v": Nx @ r0,
        "a5v": z.copy(),
    }


# --------------------------------------------------------------------------------------------
# Lagrangian (eqs. 139-142), quasi-coordinate equations (143-144), hybrid equations (157-162)
# --------------------------------------------------------------------------------------------
def eq_140(m_sys, I_sys, c_sys, vel, omega):
    """Eq. 140: L_D = 1/2 m_sys v^T v + 1/2 omega^T I_sys omega - v^T c_sys^x omega."""
    vel, omega = _v3(vel), _v3(omega)
    return float(0.5 * m_sys * vel @ vel + 0.5 * omega @ np.asarray(I_sys) @ omega - vel @ skew(c_sys) @ omega)


def eq_141(x, a, rho, l, EI, v, vdot, vdd):
    """Eq. 141: L_hat = rho {a1 v/l + a2 v x/l^2 + a3 v^2/l^2 + a4 v_dot/l + a5 v_dot x/l^2 + 1/2 v_dot^2} - 1/2 EI v''^2
    at the points x (v, vdot, vdd callables)."""
    a1, a2, a3, a4, a5 = a
    vv, vd, vpp = v(x), vdot(x), vdd(x)
    return (rho * (a1 * vv / l + a2 * vv * x / l**2 + a3 * vv**2 / l**2 + a4 * vd / l + a5 * vd * x / l**2 + 0.5 * vd**2)
            - 0.5 * EI * vpp**2)


def eq_139(m_sys, I_sys, c_sys, vel, omega, beams):
    """Eq. 139 (with 140-142): L = L_D + sum over appendages of int_0^l L_hat dx (L_B = 0, eq. 142).

    beams: list of dicts with b, r0, n, rho, l, EI and callables v, vdot, vdd.  The a_i are those of
    eqs. 129-133.  (Eq. 139 is printed for one appendage; one integral per appendage is added.)
    """
    L = eq_140(m_sys, I_sys, c_sys, vel, omega)
    for bm in beams:
        a = eq_129_133(omega, vel, bm["b"], bm["r0"], bm["n"])
        L += integrate(lambda x: eq_141(x, a, bm["rho"], bm["l"], bm["EI"], bm["v"], bm["vdot"], bm["vdd"]), bm["l"])
    return float(L)


def eq_142():
    """Eq. 142: L_B = 0 (no tip body)."""
    return 0.0


def eq_143_144(dL_dv, dL_dw, omega, vel, f_e, g_e):
    """Eqs. 143-144, solved for the rates of the momenta, *as printed*:
    d/dt(dL/dv) = f_e - omega^x (dL/dv);   d/dt(dL/dw) = g_e - omega^x (dL/dw) - v^x (dL/dw).

    Returns (d/dt dL/dv, d/dt dL/domega).
    """
    W, Vx = skew(omega), skew(vel)
    return _v3(f_e) - W @ _v3(dL_dv), _v3(g_e) - W @ _v3(dL_dw) - Vx @ _v3(dL_dw)


def eq_157_158(m_sys, c_sys, I_sys, omega, vel, beams):
    """The momenta inside eqs. 157-158 (hybrid form, integrals over each beam):
    p = m_sys v - c_sys^x omega + sum int rho {a1v v/l + a4v v_dot/l} dx
    h = I_sys omega + c_sys^x v + sum int rho {a1w v/l + a2w v x/l^2 + a3w v^2/l^2 + a4w v_dot/l + a5w v_dot x/l^2} dx
    (gradients of eqs. 147-156).  Returns (p, h)."""
    omega, vel = _v3(omega), _v3(vel)
    C = skew(c_sys)
    p = m_sys * vel - C @ omega
    h = np.asarray(I_sys, float) @ omega + C @ vel
    for bm in beams:
        g = eq_145_156(omega, vel, bm["b"], bm["r0"], bm["n"])
        rho, l, v, vd = bm["rho"], bm["l"], bm["v"], bm["vdot"]
        Iv = integrate(lambda x: rho * v(x) / l, l)
        Ivx = integrate(lambda x: rho * v(x) * x / l**2, l)
        Iv2 = integrate(lambda x: rho * v(x) ** 2 / l**2, l)
        Id = integrate(lambda x: rho * vd(x) / l, l)
        Idx = integrate(lambda x: rho * vd(x) * x / l**2, l)
        p = p + g["a1v"] * Iv + g["a4v"] * Id
        h = h + g["a1w"] * Iv + g["a2w"] * Ivx + g["a3w"] * Iv2 + g["a4w"] * Id + g["a5w"] * Idx
    return p, h


def eq_157_158_rates(p, h, omega, vel, f_e, g_e):
    """Eqs. 157-158 solved for the rates of their bracketed momenta:
    d/dt p = f_e - omega^x p;  d/dt h = g_e - omega^x h - v^x p."""
    W = skew(omega)
    return _v3(f_e) - W @ _v3(p), _v3(g_e) - W @ _v3(h) - skew(vel) @ _v3(p)


def eq_159(x, a, rho, l, v, vdot, stiff4):
    """Eq. 159 at the points x: returns (P, F) with the printed
    P(x) = rho a4/l + rho a5 x/l^2 + rho v_dot  (the quantity differentiated in time) and
    F(x) = rho a1/l + rho a2 x/l^2 + 2 rho a3 v/l^2 - d^2/dx^2 (EI v''), so that eq. 159 reads dP/dt = F.
    stiff4(x) must return d^2/dx^2 (EI v'')."""
    a1, a2, a3, a4, a5 = a
    P = rho * a4 / l + rho * a5 * x / l**2 + rho * vdot(x)
    F = rho * a1 / l + rho * a2 * x / l**2 + 2 * rho * a3 * v(x) / l**2 - stiff4(x)
    return P, F


def eq_160_161(EI, vdd_l, vddd_l):
    """Eqs. 160-161: d/dx (EI v'')(l) = 0 and EI v''(l) = 0 (EI constant).  Returns the two left sides.

    Reading: "d/dx (EI v''(l))" read as the x-derivative of EI v'' evaluated at x = l."""
    return EI * vddd_l, EI * vdd_l


def eq_162(rho, vddot, stiff4):
    """Eq. 162 (omega = v = 0): d/dt(rho v_dot) + d^2/dx^2(EI v'') = 0.  Returns the left side."""
    return rho * vddot + stiff4


# --------------------------------------------------------------------------------------------
# 4.3 assumed modes (eqs. 163-183)
# --------------------------------------------------------------------------------------------
def eq_164(psi_vals, nu):
    """Eqs. 163-164, 166-168: v = psi^T nu (and likewise v_dot = psi^T nu_dot, v'' = psi''^T nu).
    psi_vals: (m, k) values of the shapes at k points."""
    return np.asarray(nu, float) @ np.asarray(psi_vals, float)


def eq_165(psi0, dpsi0, ddpsi_l, dddpsi_l):
    """Eq. 165: psi(0) = psi'(0) = psi''(l) = psi'''(l) = 0.  Returns the four values (should vanish)."""
    return np.array([psi0, dpsi0, ddpsi_l, dddpsi_l], float)


def eq_169(a, m1, m2, M3, nu, mu):
    """Eq. 169, as printed: T_flex = a1 m1^T nu + a2 m2^T nu + a3 nu^T M3 nu + a4 m1^T mu + a5 m2^T mu + 1/2 mu^T M3 mu."""
    a1, a2, a3, a4, a5 = a
    m1, m2, M3, nu, mu = (np.asarray(x, float) for x in (m1, m2, M3, nu, mu))
    return float(a1 * m1 @ nu + a2 * m2 @ nu + a3 * nu @ M3 @ nu + a4 * m1 @ mu + a5 * m2 @ mu + 0.5 * mu @ M3 @ mu)


def eq_170_173(psi, psi_dd, rho, EI, l):
    """Eqs. 170-173 by quadrature: m1 = (1/l) int rho psi, m2 = (1/l^2) int rho x psi,
    M3 = (1/l^2) int rho psi psi^T, K = int EI psi'' psi''^T.  psi(x), psi_dd(x) return (m, k) arrays
    (psi_dd = d^2 psi/dx^2)."""
    x, w = _nodes(l)
    P, Pdd = np.asarray(psi(x), float), np.asarray(psi_dd(x), float)
    m1 = rho * P @ w / l
    m2 = rho * P @ (x * w) / l**2
    M3 = rho * (P * w) @ P.T / l**2
    K = EI * (Pdd * w) @ Pdd.T
    return m1, m2, M3, K


def eq_174(K, nu):
    """Eq. 174: V_flex = 1/2 nu^T K nu."""
    nu = np.asarray(nu, float)
    return float(0.5 * nu @ np.asarray(K, float) @ nu)


def eq_175(m_sys, I_sys, c_sys, vel, omega, apps):
    """Eq. 175: L_asm = 1/2 m_sys v^T v + 1/2 w^T I_sys w - v^T c_sys^x w + a1 m1^T nu + a2 m2^T nu + a3 nu^T M3 nu
    + a4 m1^T nu_dot + a5 m2^T nu_dot + (l^2/2) nu_dot^T M3 nu_dot - 1/2 nu^T K nu.

    apps: dicts with b, r0, n, l, m1, m2, M3, K, nu, mu; one set of flexure terms per appendage
    (printed for one); a_i from eqs. 129-133."""
    L = eq_140(m_sys, I_sys, c_sys, vel, omega)
    for ap in apps:
        a1, a2, a3, a4, a5 = eq_129_133(omega, vel, ap["b"], ap["r0"], ap["n"])
        m1, m2, M3, K, nu, mu = (np.asarray(ap[k], float) for k in ("m1", "m2", "M3", "K", "nu", "mu"))
        L += (a1 * m1 @ nu + a2 * m2 @ nu + a3 * nu @ M3 @ nu + a4 * m1 @ mu + a5 * m2 @ mu
              + 0.5 * ap["l"] ** 2 * mu @ M3 @ mu - 0.5 * nu @ K @ nu)
    return float(L)


def eq_176(a, m1, m2, M3, K, nu):
    """Eq. 176 (= right side of 197, 206): dL_asm/dnu = a1 m1 + a2 m2 + 2 a3 M3 nu - K nu."""
    a1, a2, a3, _, _ = a
    m1, m2, M3, K, nu = (np.asarray(x, float) for x in (m1, m2, M3, K, nu))
    return a1 * m1 + a2 * m2 + 2 * a3 * M3 @ nu - K @ nu


def eq_177(a, m1, m2, M3, l, mu):
    """Eq. 177 (= 183): dL_asm/dnu_dot = a4 m1 + a5 m2 + l^2 M3 nu_dot."""
    _, _, _, a4, a5 = a
    m1, m2, M3, mu = (np.asarray(x, float) for x in (m1, m2, M3, mu))
    return a4 * m1 + a5 * m2 + l**2 * M3 @ mu


eq_183 = eq_177


def eq_178_180(m_sys, c_sys, I_sys, omega, vel, apps):
    """The bracketed momenta of eqs. 178-180 and the force of eq. 180:
    p = m_sys v - c_sys^x w + sum (a1v m1^T nu + a4v m1^T mu)                           (178)
    h = I_sys w + c_sys^x v + sum (a1w m1^T nu + a2w m2^T nu + a3w nu^T M3 nu + a4w m1^T mu + a5w m2^T mu)   (179)
    h_nu = a4 m1 + a5 m2 + l^2 M3 mu,  h_nu_dot = a1 m1 + a2 m2 + 2 a3 M3 nu - K nu      (180)
    Returns (p, h, [h_nu per appendage], [h_nu_dot per appendage])."""
    omega, vel = _v3(omega), _v3(vel)
    C = skew(c_sys)
    p = m_sys * vel - C @ omega
    h = np.asarray(I_sys, float) @ omega + C @ vel
    hn, hnd = [], []
    for ap in apps:
        g = eq_145_156(omega, vel, ap["b"], ap["r0"], ap["n"])
        a = eq_129_133(omega, vel, ap["b"], ap["r0"], ap["n"])
        m1, m2, M3, K, nu, mu = (np.asarray(ap[k], float) for k in ("m1", "m2", "M3", "K", "nu", "mu"))
        p = p + g["a1v"] * (m1 @ nu) + g["a4v"] * (m1 @ mu)
        h = h + g["a1w"] * (m1 @ nu) + g["a2w"] * (m2 @ nu) + g["a3w"] * (nu @ M3 @ nu) + g["a4w"] * (m1 @ mu) + g["a5w"] * (m2 @ mu)
        hn.append(eq_177(a, m1, m2, M3, ap["l"], mu))
        hnd.append(eq_176(a, m1, m2, M3, K, nu))
    return p, h, hn, hnd


def eq_184_194_phi(I_sys, c_sys, m_sys, apps):
    """Eqs. 184-194: Phi for hub + appendages on (omega, v, mu_1, ..., mu_p).

    186 Phi11 = I_sys + (m1^T nu)(r0^x n b^T - b n^T r0^x - 2 (r0^T n^x b) 1) + (m2^T nu)(r0^x n r0^T - r0 n^T r0^x)
                + (nu M3 nu)(n^x r0 r0^T n^x + (r0^T r0) 1)
    187 Phi12 = c_sys^x + (r0 n^T - n r0^T) m1^T nu      188 Phi13 = b^x n^x r0 m1^T + n r0^T r0 m2^T
    189 Phi21 = Phi12^T   190 Phi22 = m_sys 1   191 Phi23 = n^x r0 m1^T   192-193 transposes   194 Phi33 = l^2 M3

    Readings: "(nu M3 nu)" read as nu^T M3 nu (transpose lost).  Several appendages: the flexure
    terms of 186-187 are summed, and each appendage adds its own row/column blocks 188, 191, 194
    (text p. 47: "An additional row and column must also be added to Phi").
    """
    Phi11 = np.array(I_sys, float)
    Phi12 = skew(c_sys)
    cols13, cols23, diag33 = [], [], []
    for ap in apps:
        b, r0, n = _v3(ap["b"]), _v3(ap["r0"]), _v3(ap["n"])
        m1, m2, M3, nu = (np.asarray(ap[k], float) for k in ("m1", "m2", "M3", "nu"))
        R0x, Nx, Bx = skew(r0), skew(n), skew(b)
        Phi11 = Phi11 + (m1 @ nu) * (np.outer(R0x @ n, b) - np.outer(b, n @ R0x) - 2 * (r0 @ Nx @ b) * np.eye(3))
        Phi11 = Phi11 + (m2 @ nu) * (np.outer(R0x @ n, r0) - np.outer(r0, n @ R0x))
        Phi11 = Phi11 + (nu @ M3 @ nu) * (np.outer(Nx @ r0, r0 @ Nx) + (r0 @ r0) * np.eye(3))
        Phi12 = Phi12 + (np.outer(r0, n) - np.outer(n, r0)) * (m1 @ nu)
        cols13.append(np.outer(Bx @ Nx @ r0, m1) + (r0 @ r0) * np.outer(n, m2))
        cols23.append(np.outer(Nx @ r0, m1))
        diag33.append(ap["l"] ** 2 * M3)
    nm = sum(d.shape[0] for d in diag33)
    Phi = np.zeros((6 + nm, 6 + nm))
    Phi[:3, :3] = Phi11
    Phi[:3, 3:6] = Phi12
    Phi[3:6, :3] = Phi12.T
    Phi[3:6, 3:6] = m_sys * np.eye(3)
    k = 6
    for c13, c23, d33 in zip(cols13, cols23, diag33):
        m = d33.shape[0]
        Phi[:3, k:k + m] = c13
        Phi[k:k + m, :3] = c13.T
        Phi[3:6, k:k + m] = c23
        Phi[k:k + m, 3:6] = c23.T
        Phi[k:k + m, k:k + m] = d33
        k += m
    return Phi


def eq_195_198(h, p, omega, vel, apps):
    """Eqs. 195-198 (no external loads, as printed): h_dot = -w^x h - v^x p; p_dot = -w^x p;
    h_nu_dot = a1 m1 + a2 m2 + 2 a3 M3 nu - K nu; nu_dot = mu.
    Returns (h_dot, p_dot, [h_nu_dot], [nu_dot]) (one entry per appendage)."""
    W = skew(omega)
    hnd, nud = [], []
    for ap in apps:
        a = eq_129_133(omega, vel, ap["b"], ap["r0"], ap["n"])
        hnd.append(eq_176(a, ap["m1"], ap["m2"], ap["M3"], ap["K"], ap["nu"]))
        nud.append(np.asarray(ap["mu"], float).copy())
    return -W @ _v3(h) - skew(vel) @ _v3(p), -W @ _v3(p), hnd, nud


def eq_199(vbar, Phi):
    """Eq. 199: T = 1/2 vbar^T Phi vbar."""
    vbar = np.asarray(vbar, float)
    return float(0.5 * vbar @ np.asarray(Phi, float) @ vbar)


def eq_200(vbar, pbar):
    """Eq. 200: T = 1/2 vbar^T pbar."""
    return float(0.5 * np.asarray(vbar, float) @ np.asarray(pbar, float))


# --------------------------------------------------------------------------------------------
# 4.4 spacecraft with GMWs and appendages (eqs. 201-209)
# --------------------------------------------------------------------------------------------
def eq_201_208(h, p, h_swa, h_ga, q, omega, vel, A_s, A_t, A_g, I_t, I_sg, I_g, g_e, f_e, g_w, g_g, apps):
    """Eqs. 201-208: rates (h_dot, p_dot, h_swa_dot, h_ga_dot, delta_dot, [h_nu_dot], [nu_dot], q_dot).

    201 h_dot = -w^x h - v^x p + g_e   202 p_dot = -w^x p + f_e   203 h_swa_dot = g_w
    204 h_ga_dot = ((I_t - I_sg) A_s^T w - h_swa) * (A_t^T w) + g_g   205 delta_dot = I_g^{-1} h_ga - A_g^T w
    206 h_nu_dot = a1 m1 + a2 m2 + 2 a3 M3 nu - K nu   207 nu_dot = mu   208 q_dot = 1/2 G(q) w
    """
    from .ch3 import eq_59, eq_61_62

    W = skew(omega)
    h_dot = -W @ _v3(h) - skew(vel) @ _v3(p) + _v3(g_e)
    p_dot = -W @ _v3(p) + _v3(f_e)
    h_swa_dot = np.atleast_1d(np.asarray(g_w, float)).copy()
    A_g = np.asarray(A_g, float).reshape(3, -1)
    h_ga_dot = eq_59(I_t, I_sg, A_s, A_t, omega, h_swa, g_g) if A_g.shape[1] else np.zeros(0)
    delta_dot = (np.atleast_1d(np.asarray(h_ga, float)) / np.atleast_1d(np.asarray(I_g, float)) - A_g.T @ _v3(omega)
                 if A_g.shape[1] else np.zeros(0))
    hnd, nud = [], []
    for ap in apps:
        a = eq_129_133(omega, vel, ap["b"], ap["r0"], ap["n"])
        hnd.append(eq_176(a, ap["m1"], ap["m2"], ap["M3"], ap["K"], ap["nu"]))
        nud.append(np.asarray(ap["mu"], float).copy())
    return h_dot, p_dot, h_swa_dot, h_ga_dot, delta_dot, hnd, nud, eq_61_62(q, omega)


def eq_209_phi_sys(I_sys, c_sys, m_sys, devices, apps):
    """Eq. 209: [h; p; h_ga; h_swa; h_nu] = Phi_sys [w; v; delta_dot; omega_swr; mu] (+ offset for CMGs).

    Phi_sys is not printed; the text builds it from Phi_gmw (eq. 71, with J of eq. 72) and the
    appendage blocks (eqs. 184-194): "the elements of Phi must include the additional terms due to
    the new appendage" and Chapter 3's device rows "are not affected by the presence of external
    Euler-Bernoulli beams".  Assembled accordingly: Phi11 = eq. 186 with I_sys + the device terms
    A_t I_t A_t^T + A_s I_s A_s^T + A_g I_g A_g^T of eq. 72; the gimbal and spin rows/columns of
    eq. 71; no device-appendage coupling.  Device kinds (reading of Secs. 3.2.7-3.2.8): an MW has
    no delta_dot row/column (eq. 81), a CMG no omega_swr row/column and contributes the offset
    A_s h_swr to h (eq. 90).

    devices: dicts with kind ('gmw' | 'mw' | 'cmg'), a_s, a_g, a_t (current axes), I_s, I_t, I_g,
    I_sw, and h_swr for a CMG.  Returns (Phi_sys, offset).
    """
    base = eq_184_194_phi(I_sys, c_sys, m_sys, apps)
    gim = [d for d in devices if d["kind"] in ("gmw", "cmg")]
    spin = [d for d in devices if d["kind"] in ("gmw", "mw")]
    ng, ns = len(gim), len(spin)
    nm = base.shape[0] - 6
    n = 6 + ng + ns + nm
    Phi = np.zeros((n, n))
    off = np.zeros(n)
    Phi[:6, :6] = base[:6, :6]
    Phi[:6, 6 + ng + ns:] = base[:6, 6:]
    Phi[6 + ng + ns:, :6] = base[6:, :6]
    Phi[6 + ng + ns:, 6 + ng + ns:] = base[6:, 6:]
    for d in devices:
        s, t, g = _v3(d["a_s"]), _v3(d["a_t"]), _v3(d["a_g"])
        Phi[:3, :3] += d["I_t"] * np.outer(t, t) + d["I_s"] * np.outer(s, s) + d["I_g"] * np.outer(g, g)
        if d["kind"] == "cmg":
            off[:3] += s * d["h_swr"]
    for k, d in enumerate(gim):
        g = _v3(d["a_g"])
        Phi[:3, 6 + k] = g * d["I_g"]
        Phi[6 + k, :3] = g * d["I_g"]
        Phi[6 + k, 6 + k] = d["I_g"]
    for k, d in enumerate(spin):
        s = _v3(d["a_s"])
        Phi[:3, 6 + ng + k] = s * d["I_sw"]
        Phi[6 + ng + k, :3] = s * d["I_sw"]
        Phi[6 + ng + k, 6 + ng + k] = d["I_sw"]
    return Phi, off
