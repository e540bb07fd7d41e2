"""Parameters of one rod-chain simulation and the dimensionless constants they imply.

Thesis Section 2.3.4 (Eqs. 2.69-2.85) and Appendix A, main code. Quantities are made
dimensionless with the shear rate, the fibre radius ``a`` and the viscosity ``eta``
(Eqs. 2.69-2.72): times in ``1/gamma_dot``, lengths in ``a``, forces in
``pi eta a^2 gamma_dot``, torques in ``pi eta a^3 gamma_dot``.

The fibre is a chain of ``Nr`` rigid rods of ``N`` beads each; a rod has half-length
``N`` (in units of ``a``), so the fibre's aspect ratio is ``N * Nr``.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from .drag import DRAG_LAWS, rod_coefficients

Variant = Literal["thesis", "corrected"]
DragLaw = Literal["beads", "slender_body"]

#: the variants: ``"thesis"`` is Appendix A as printed, ``"corrected"`` has every fix below
VARIANTS: tuple[str, ...] = ("thesis", "corrected")

#: the corrections of variant ``"corrected"``, each of which can also be applied alone
#: (``fixes=`` of :func:`fibrepro.rodchain.simulate`):
#:
#: * ``"twist"``: signed twist of rod ``i`` relative to the parallel-transported body vector
#:   of rod ``i - 1``, body vectors kept normal to their rods (Eq. 2.76);
#: * ``"centre"``: the centre of mass advanced by the total hydrodynamic force, rods placed
#:   around it (Eqs. 2.77, 2.81, 2.83-2.84);
#: * ``"angles"``: angles by ``atan2``, no ``10 eps`` guards (Eqs. 2.75-2.76);
#: * ``"u0"``: the default body vector chosen mirror-symmetrically in ``x2``.
FIXES: tuple[str, ...] = ("twist", "centre", "angles", "u0")

#: the fixes each variant applies
VARIANT_FIXES: dict[str, frozenset[str]] = {
    "thesis": frozenset(),
    "corrected": frozenset(FIXES),
}


def check_fixes(fixes: object) -> frozenset[str]:
    """``fixes`` as a frozenset of names from :data:`FIXES`; ValueError for anything else."""
    if isinstance(fixes, str):
        fixes = (fixes,)
    try:
        out = frozenset(fixes)  # type: ignore[arg-type]
    except TypeError:
        raise ValueError(f"fixes must be a collection of names from {FIXES}, got {fixes!r}"
                         ) from None
    unknown = sorted(str(x) for x in out - set(FIXES))
    if unknown:
        raise ValueError(f"unknown fixes {unknown}: the fixes are {FIXES}")
    return out

#: simple shear ``v1 = gamma_dot x3`` (thesis Appendix A, main code), rows ``d v_i / d x_j``
SIMPLE_SHEAR: tuple[tuple[float, ...], ...] = ((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


#: bound on ``t_end / dt``: the kernels count steps in an int64
MAX_STEPS: float = 2.0**63


def _check_integer(name: str, value: object, minimum: int) -> None:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if int(value) < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")


def _check_positive(name: str, value: object) -> None:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a finite real number > 0, got {value!r}")
    if not (math.isfinite(float(value)) and float(value) > 0.0):
        raise ValueError(f"{name} must be a finite real number > 0, got {value!r}")


@dataclass(frozen=True)
class RodChainParameters:
    """Parameters of a rod-chain fibre in a homogeneous linear flow.

    Parameters
    ----------
    Nr : int
        Number of rigid rods in the fibre (>= 1).
    N : int
        Number of beads per rod (>= 1); a rod's half-length is ``N`` fibre radii.
    Re : float
        Particle Reynolds number ``pi a^2 rho gamma_dot / eta`` (Sec. 2.3.4, after
        Eq. 2.77); finite, > 0.
    stiffness : float
        Dimensionless fibre stiffness ``E / (eta gamma_dot)``; finite, > 0. The thesis's
        "rigid" fibre has 2e5, its flexible ones 1e4 to 2e3.
    nu : float
        Poisson ratio of the fibre, in (-1, 0.5]; sets the shear modulus of the torsion
        constant. Appendix A uses 0.3.
    shear_rate : float
        The shear rate ``gamma_dot`` (1/s) that scales time (Eq. 2.69); finite, > 0. It
        converts flow-time units back to seconds only: the dimensionless motion does not
        depend on it.
    kappa : 3x3 nested sequence
        Velocity gradient ``kappa[i][j] = d v_i / d x_j`` in 1/s; the dimensionless
        gradient is ``kappa / shear_rate``. Default simple shear ``v1 = x3``
        (vorticity along x2). Appendix A divides its ``kappa`` by
        ``sqrt(2 tr(D^2))``, which is 1 for the default.
    dt : float
        Time step in flow-time units; finite, > 0. The thesis's explicit scheme is stable
        up to about 1e-3 at ``stiffness = 2e5`` (Sec. 3.1).
    t_end : float
        Length of the simulation in flow-time units; finite, > 0 and >= ``dt``, with
        ``t_end / dt`` (the number of steps) below ``2**63`` (the kernels' step counter).
    save_every : int
        Steps between saved frames (>= 1); Appendix A uses 100.
    variant : {"thesis", "corrected"}
        Which form of the equations: ``"thesis"`` is Appendix A as printed, constants and
        update order included; ``"corrected"`` applies every fix of :data:`FIXES` (see
        :attr:`fixes` and the errata page of the book): a signed twist angle from parallel
        transport, a centre of mass driven by the hydrodynamic force, ``atan2`` angles and
        a mirror-symmetric default body vector. Both use the listing's constants.
    drag_law : {"beads", "slender_body"}
        The hydrodynamic loads (:mod:`fibrepro.rodchain.drag`): ``"beads"`` is Eqs.
        2.73-2.74 (isotropic Stokes beads, the thesis's); ``"slender_body"`` is
        anisotropic slender-body drag with the strain torque on each rod, for variant
        ``"corrected"`` only.
    """

    Nr: int = 30
    N: int = 1
    Re: float = 0.1
    stiffness: float = 2.0e5
    nu: float = 0.3
    shear_rate: float = 1.0
    kappa: tuple[tuple[float, ...], ...] = field(default=SIMPLE_SHEAR)
    dt: float = 1.0e-3
    t_end: float = 10.0
    save_every: int = 100
    variant: Variant = "thesis"
    drag_law: DragLaw = "beads"

    def __post_init__(self) -> None:
        _check_integer("Nr", self.Nr, 1)
        _check_integer("N", self.N, 1)
        _check_integer("save_every", self.save_every, 1)
        for name in ("Re", "stiffness", "shear_rate", "dt", "t_end"):
            _check_positive(name, getattr(self, name))
        if isinstance(self.nu, bool) or not isinstance(self.nu, numbers.Real) or not (
            -1.0 < float(self.nu) <= 0.5
        ):
            raise ValueError(f"nu must be a real number in (-1, 0.5], got {self.nu!r}")
        if self.t_end < self.dt:
            raise ValueError(f"t_end must be >= dt (one step at least), got t_end={self.t_end}"
                             f" and dt={self.dt}")
        if not float(self.t_end) / float(self.dt) < MAX_STEPS:
            raise ValueError(f"t_end / dt (the number of steps) must be below 2**63, got "
                             f"t_end={self.t_end} and dt={self.dt}")
        if self.variant not in VARIANTS:
            raise ValueError(f"variant must be one of {VARIANTS}, got {self.variant!r}")
        if self.drag_law not in DRAG_LAWS:
            raise ValueError(f"drag_law must be one of {DRAG_LAWS}, got {self.drag_law!r}")
        if self.drag_law != "beads" and self.variant != "corrected":
            raise ValueError(f"drag_law {self.drag_law!r} needs variant 'corrected' (the "
                             f"thesis variant has the bead drag only), got {self.variant!r}")
        try:
            kappa = np.array(self.kappa, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise ValueError(f"kappa must be a 3x3 array of finite numbers: {error}") from None
        if kappa.shape != (3, 3) or not np.all(np.isfinite(kappa)):
            raise ValueError(f"kappa must be a 3x3 array of finite numbers, got {self.kappa!r}")
        # normalise the field types so that equal parameters compare and hash equal
        object.__setattr__(self, "Nr", int(self.Nr))
        object.__setattr__(self, "N", int(self.N))
        object.__setattr__(self, "save_every", int(self.save_every))
        for name in ("Re", "stiffness", "nu", "shear_rate", "dt", "t_end"):
            object.__setattr__(self, name, float(getattr(self, name)))
        object.__setattr__(self, "kappa", tuple(tuple(float(x) for x in row) for row in kappa))

    @property
    def fixes(self) -> frozenset[str]:
        """The corrections this variant applies (a subset of :data:`FIXES`)."""
        return VARIANT_FIXES[self.variant]

    @property
    def slender_body_resistances(self) -> tuple[float, float, float, float, float]:
        """A rod's ``(F_par, F_perp, R_line, R_thick, R_spin)`` under slender-body drag.

        :func:`fibrepro.rodchain.drag.rod_coefficients` at ``N`` and the fibre's aspect
        ratio ``N Nr``, whatever :attr:`drag_law` is.
        """
        return rod_coefficients(self.N, self.aspect_ratio)

    # ------------------------------------------------------------------ flow
    @property
    def kappa_hat(self) -> NDArray[np.float64]:
        """Dimensionless velocity gradient ``kappa / gamma_dot`` (3x3 array, a copy)."""
        return np.array(self.kappa, dtype=np.float64) / self.shear_rate

    @property
    def omega_inf(self) -> NDArray[np.float64]:
        """Dimensionless angular velocity of the flow, half its vorticity.

        ``omega_inf = (k32 - k23, k13 - k31, k21 - k12) / 2`` from ``kappa_hat``, as in
        Appendix A, main code; ``(0, 1/2, 0)`` for the default simple shear.
        """
        k = self.kappa_hat
        return 0.5 * np.array([k[2, 1] - k[1, 2], k[0, 2] - k[2, 0], k[1, 0] - k[0, 1]])

    # ------------------------------------------------------------- stiffness
    @property
    def bending_constant(self) -> float:
        """Dimensionless bending constant ``k_b / (pi eta a^3 gamma_dot) = stiffness / (8 N)``.

        Sec. 2.3.4 after Eq. 2.75: ``k_b = E I_b / (2 N a)`` with ``I_b = pi a^4 / 4``, so
        ``k_b = pi E a^3 / (8 N)``; dividing by ``pi eta a^3 gamma_dot`` leaves
        ``E / (eta gamma_dot) / (8 N)``. (Appendix A evaluates the same through a
        dimensional radius and gets it to within an ulp.)
        """
        return self.stiffness / (8.0 * self.N)

    @property
    def shear_modulus(self) -> float:
        """Dimensionless shear modulus ``G / (eta gamma_dot) = stiffness / (2 (1 + nu))``."""
        return self.stiffness / (2.0 * (1.0 + self.nu))

    @property
    def torsion_constant(self) -> float:
        """Dimensionless torsion constant ``k_t / (pi eta a^3 gamma_dot) = G / (4 eta gamma_dot)``.

        Sec. 2.3.4 after Eq. 2.76: ``k_t = G I_t / (2 a)`` with ``I_t = pi a^4 / 2``, so
        ``k_t = pi G a^3 / 4``; dividing by ``pi eta a^3 gamma_dot`` leaves
        ``G / (eta gamma_dot) / 4`` with ``G = E / (2 (1 + nu))``. It does not depend on
        ``N``.
        """
        return self.shear_modulus / 4.0

    @property
    def aspect_ratio(self) -> int:
        """Fibre aspect ratio, length over diameter: ``2 N Nr a / (2 a) = N Nr``."""
        return self.N * self.Nr

    # ------------------------------------------------- Appendix A constants
    @property
    def angular_prefactor(self) -> float:
        """Prefactor of the angular momentum balance, ``3 pi / (8 Re N^3)`` (Appendix A).

        Appendix A, main code, multiplies the torque sum of Eq. 2.78 by this; the printed
        Eq. 2.78 has ``1 / (2 N^3 Re)``.
        """
        return 3.0 * math.pi / (self.Re * 8.0 * self.N**3)

    @property
    def constraint_coefficients(self) -> tuple[float, float, float]:
        """Coefficients ``(0.75, 0.75 / N, 2 Re N^2 / pi)`` of Appendix A, get_X.

        They multiply, in Eq. 2.80, the ``p x X x p`` terms, the torque terms and the
        centripetal ``omega x (omega x p)`` terms. They follow from the listing's angular
        prefactor ``3 pi / (8 Re N^3)`` with a translational prefactor ``pi / (2 N Re)``
        (a cylinder's mass, ``Re = pi a^2 rho gamma_dot / eta``); the printed Eq. 2.80 has
        ``3``, ``1 / N`` and ``2 Re N^2``.
        """
        return 0.75, 0.75 / self.N, 2.0 * self.Re * self.N**2 / math.pi

    @property
    def translational_prefactor(self) -> float:
        """Prefactor of the momentum balance, ``pi / (2 N Re)`` (Eq. 2.77 as the listing implies).

        A rod is a cylinder of length ``2 N a`` and radius ``a``, mass
        ``m = 2 pi N a^3 rho``; in the scales of Eqs. 2.69-2.72, ``m dv/dt = F`` becomes
        ``dv/dt = pi eta / (2 N a^2 rho gamma_dot) F = pi / (2 N Re) F`` with
        ``Re = pi a^2 rho gamma_dot / eta``. It is also the one value for which the
        listing's get_X coefficients satisfy the joint condition Eq. 2.79: the centripetal
        coefficient ``2 Re N^2 / pi`` is ``N`` over it. The printed Eq. 2.77 has
        ``1 / (2 N Re)``. The listing never integrates Eq. 2.77; the corrected variant
        uses this value for its centre of mass.
        """
        return math.pi / (2.0 * self.N * self.Re)

    # ------------------------------------------------------------ stepping
    @property
    def n_steps(self) -> int:
        """Number of time steps, ``floor(t_end / dt)`` with a 1e-9 tolerance.

        Appendix A's time array ``0:dt:t_end`` has ``n_steps + 1`` entries; the tolerance
        makes ``t_end = 10, dt = 1e-3`` give 10000 steps, as Octave's range does.
        """
        return math.floor(self.t_end / self.dt + 1e-9)
