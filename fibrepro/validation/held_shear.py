"""The seeded chain held on the compressional axis of simple shear: its bending growth rate.

Simple shear ``v1 = gamma_dot x3`` (:data:`~fibrepro.rodchain.parameters.SIMPLE_SHEAR`) is
its strain ``D`` plus a rigid rotation at the vorticity. In a frame turning with the
vorticity the fluid moves by ``D`` alone, and the drag on a chain, which depends only on
the fluid's velocity relative to it, is the same in that frame (inertia adds Coriolis and
centrifugal terms of relative order ``Re``, negligible at the small ``Re`` used here).
A fibre *held at 45 degrees* to the flow, on shear's compressional axis, is therefore a
straight chain along ``(1, 0, -1) / sqrt 2`` in the flow ``kappa = D`` (:func:`strain_part`),
where it is at rest: the frozen-orientation problem, compressed at ``gamma_dot / 2``, whose
continuum rates are the planar-extension ones at ``eps_dot = gamma_dot / 2`` and
``mu = 96 ar^4 / E`` (:mod:`fibrepro.validation.mapping`).

The run (:func:`held_rate`): the corrected chain (``Nr`` rods of ``N = ar / Nr`` beads) on
that axis, bent in the shear plane by ``amplitude * phi(s)`` (``phi``: the continuum's
fastest even mode at ``mu``; :func:`fibrepro.validation.onset.shear_start`), integrated
from rest by Radau IIA; the rod directions are turned back to the frame of
:mod:`fibrepro.validation.growth` (axis x1, bending along x2, :func:`as_frame`) and the
seeded shape's amplitude is fitted there (:func:`fibrepro.validation.growth.fit_rate`),
with its standard error.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from fibrepro.elastica.problem import ElasticaProblem
from fibrepro.rodchain.parameters import SIMPLE_SHEAR, RodChainParameters
from fibrepro.validation import growth, mapping, onset

#: shear's compressional axis, from x1 towards x3 (radians)
COMPRESSIONAL_ANGLE: float = -0.25 * math.pi


def strain_part(kappa: tuple[tuple[float, ...], ...] = SIMPLE_SHEAR
                ) -> tuple[tuple[float, ...], ...]:
    """``D = (kappa + kappa^T) / 2``, the velocity gradient without its rotation."""
    k = np.asarray(kappa, dtype=float)
    return tuple(tuple(float(x) for x in row) for row in 0.5 * (k + k.T))


def held_params(Nr: int, ar: int, mu: float, Re: float, t_end: float
                ) -> RodChainParameters:
    """The corrected chain of ``Nr`` rods and aspect ratio ``ar`` at ``mu`` in the flow ``D``
    of simple shear (``E = 96 ar^4 / mu``) until ``t_end``."""
    if isinstance(ar, bool) or not isinstance(ar, int) or ar < Nr or ar % Nr:
        raise ValueError(f"aspect ratio {ar!r} must be a positive multiple of Nr = {Nr}")
    N = ar // Nr
    return RodChainParameters(
        Nr=Nr, N=N, Re=Re, stiffness=mapping.stiffness_for_mu(
            mu, Nr, N=N, strain_rate=onset.PEAK_STRAIN_RATE),
        kappa=strain_part(), dt=t_end, t_end=t_end, save_every=1, variant="corrected")


def continuum_rate(mu: float) -> float:
    """The continuum's fastest even bending rate at ``mu``, in units of ``gamma_dot``:
    the planar-extension rate (units of ``eps_dot``) times ``eps_dot / gamma_dot = 1/2``."""
    rate = growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))[0].real
    return onset.PEAK_STRAIN_RATE * rate


def as_frame(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rod directions ``(..., Nr, 3)`` on the held axis turned to the growth frame."""
    return np.asarray(p) @ onset.shear_frame(COMPRESSIONAL_ANGLE)


def held_rate(Nr: int, ar: int, mu: float, Re: float, amplitude: float, t_end: float,
              frames: int, rtol: float, atol: float) -> tuple[float, float]:
    """Fitted bending rate (units of ``gamma_dot``) and its standard error of the seeded
    corrected chain held on shear's compressional axis (module docstring), Radau IIA at
    ``rtol``, ``atol``, ``frames`` frames over ``t_end``."""
    _, phi = growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))
    d, _ = onset.shear_start(Nr, phi, amplitude, COMPRESSIONAL_ANGLE)
    t = np.linspace(0.0, t_end, frames)
    p = growth.run_corrected(held_params(Nr, ar, mu, Re, t_end), d, t, rtol, atol)
    return growth.fit_rate(t, growth.bending_amplitude(as_frame(p), as_frame(d)))
