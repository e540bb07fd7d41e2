"""Drag laws of the rod chain: the thesis's bead drag and a slender-body drag.

Units of :mod:`fibrepro.rodchain.parameters`: lengths ``a`` (fibre radius), times
``1 / gamma_dot``, forces ``pi eta a^2 gamma_dot``, torques ``pi eta a^3 gamma_dot``, so a
drag per length is in ``pi eta`` and a rotational drag per length in ``pi eta a^2``. A rod
has length ``l = 2 N``; the fibre has aspect ratio ``ar = N Nr`` (length over diameter).

``"beads"`` (the thesis, Eqs. 2.73-2.74): ``N`` Stokes beads per rod, no hydrodynamic
interaction: force ``6 N (kappa . r_i - v_i)``, isotropic (``3 pi eta`` per length along
and across), torque ``-2 N^3 (omega_i - omega_inf)``, no torque from the rate of strain.

``"slender_body"`` (variant ``"corrected"`` only): each rod is a piece of a slender
cylinder with the local resistive-force coefficients of slender-body theory,

    zeta_perp = 4 pi eta / (ln(2 ar) + 1/2),    zeta_par = 2 pi eta / (ln(2 ar) - 1/2),

the local operator of Keller & Rubinow (1976, J. Fluid Mech. 75, 705), ``8 pi eta u =
[-c (I + t t) + 2 (I - t t)] f`` with ``c = ln(eps^2 e)``, ``eps = a / L`` (as written by
Tornberg & Shelley 2004, J. Comput. Phys. 196, 8); to leading order in ``1 / ln(2 ar)``
they are the coefficients of Batchelor (1970, J. Fluid Mech. 44, 419) and Cox (1970,
J. Fluid Mech. 44, 791), ``zeta_par / zeta_perp -> 1/2``. On rod ``i``, with ``E`` and
``Omega`` the rate of strain and the angular velocity of the flow:

* force ``F_i = l [zeta_par p p + zeta_perp (I - p p)] (kappa . r_i - v_i)``, the line
  drag integrated over the rod (the rod's rotation adds no net force);
* torque ``T_i = -(zeta_perp l^3 / 12) [(I - p p)(omega_i - Omega) - p x (E p)]
  - c_t l (I - p p)(omega_i - Omega) - c_s l p p (omega_i - Omega)``.

The first term is the moment of the same line drag over the rod: its rotation relative to
the fluid *and* the straining flow across it (the term the bead drag lacks). ``c_s = 4``
(:data:`SPIN_DRAG`) is the exact spin resistance of a circular cylinder, ``4 pi eta a^2``
per length. A line of drag alone turns a straight fibre with Jeffery factor exactly 1
(infinite period): rotation and strain load it with the same profile. What makes a
cylinder of finite aspect ratio turn is resistance to rotation at the scale of its
thickness that the strain does not drive, ``c_t`` (:data:`THICKNESS_ROTATION`) per
length. Cox (1971, J. Fluid Mech. 45, 625) derived the equivalent aspect ratio of a
blunt-ended cylinder as ``ae ~ ar / sqrt(ln ar)``, with a constant fitted to experiments
(thesis Eq. 2.8: 1.24); the rigid chain's ``ae^2 = 1 + (8 / (3 c_t)) ar^2 / (ln(2 ar) +
1/2)`` (:mod:`fibrepro.rodchain.rigid_limit`) has that form, and ``c_t = 8 / (3 * 1.24^2)
= 1.734`` makes its leading logarithmic term Eq. 2.8's. It is the one constant of the law
chosen to match Eq. 2.8 (for comparison, a row of touching spheres resists rotation with
``4 pi eta a^2`` per length).
"""

from __future__ import annotations

import math
import numbers

#: the drag laws: the thesis's Stokes beads (Eqs. 2.73-2.74), or slender-body drag
DRAG_LAWS: tuple[str, ...] = ("beads", "slender_body")
#: the constant of thesis Eq. 2.8, ``ae = 1.24 ar / sqrt(ln ar)`` (Cox 1971)
COX_CONSTANT: float = 1.24
#: spin resistance per length of a circular cylinder about its axis, in ``pi eta a^2``
SPIN_DRAG: float = 4.0
#: rotational resistance per length not driven by the strain, in ``pi eta a^2``: the value
#: that gives the rigid chain Eq. 2.8's leading term (module docstring)
THICKNESS_ROTATION: float = 8.0 / (3.0 * COX_CONSTANT**2)


def check_drag_law(drag_law: object) -> str:
    """``drag_law`` if it names one of :data:`DRAG_LAWS`; ValueError otherwise."""
    if drag_law not in DRAG_LAWS:
        raise ValueError(f"drag_law must be one of {DRAG_LAWS}, got {drag_law!r}")
    return str(drag_law)


def drag_law_for(variant: str, configured: object = "beads") -> str:
    """The drag law a run of ``variant`` uses when ``configured`` is asked for.

    The corrected variant takes ``configured`` (checked); the thesis variant always has
    the bead drag of Eqs. 2.73-2.74, so that it stays Appendix A.
    """
    chosen = check_drag_law(configured)
    return chosen if variant == "corrected" else "beads"


def _aspect_ratio(aspect_ratio: object) -> float:
    if isinstance(aspect_ratio, bool) or not isinstance(aspect_ratio, numbers.Real):
        raise ValueError(f"aspect_ratio must be a real number >= 1, got {aspect_ratio!r}")
    ar = float(aspect_ratio)
    if not (math.isfinite(ar) and ar >= 1.0):
        raise ValueError(f"aspect_ratio must be a finite real number >= 1, got {aspect_ratio!r}")
    return ar


def slender_body_coefficients(aspect_ratio: float) -> tuple[float, float]:
    """``(zeta_par, zeta_perp)`` in ``pi eta``: ``2 / (ln 2ar - 1/2)``, ``4 / (ln 2ar + 1/2)``.

    Keller & Rubinow (1976) local slender-body coefficients (module docstring) at the
    fibre's aspect ratio ``ar`` (length over diameter, >= 1).
    """
    log = math.log(2.0 * _aspect_ratio(aspect_ratio))
    return 2.0 / (log - 0.5), 4.0 / (log + 0.5)


def slender_body_drag_ratio(aspect_ratio: float) -> float:
    """``zeta_par / zeta_perp = (ln 2ar + 1/2) / (2 (ln 2ar - 1/2))`` (-> 1/2 as ``ar -> inf``)."""
    par, perp = slender_body_coefficients(aspect_ratio)
    return par / perp


def rod_coefficients(N: int, aspect_ratio: float) -> tuple[float, float, float, float, float]:
    """A rod's slender-body resistances ``(F_par, F_perp, R_line, R_thick, R_spin)``.

    For a rod of length ``l = 2 N`` in a fibre of aspect ratio ``ar``: ``F = l zeta``
    along and across (force per velocity), ``R_line = zeta_perp l^3 / 12`` (the line
    drag's moment, coupled to the strain), ``R_thick = c_t l`` and ``R_spin = c_s l``
    (torque per angular velocity), all in the units of the module docstring.
    """
    if isinstance(N, bool) or not isinstance(N, numbers.Integral) or N < 1:
        raise ValueError(f"N must be an integer >= 1, got {N!r}")
    par, perp = slender_body_coefficients(aspect_ratio)
    length = 2.0 * float(N)
    return (length * par, length * perp, perp * length**3 / 12.0,
            THICKNESS_ROTATION * length, SPIN_DRAG * length)
