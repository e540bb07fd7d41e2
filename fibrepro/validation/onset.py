"""Onset of buckling in simple shear: a seeded straight chain through the compressional quarter.

Simple shear ``v1 = gamma_dot x3`` (thesis Sec. 3.2,
:data:`~fibrepro.rodchain.parameters.SIMPLE_SHEAR`) turns a fibre in the x1-x3 plane at
angle ``theta`` from x1 towards x3 at ``theta' = -(1 - lambda cos 2 theta) / 2`` (Jeffery,
Eq. 2.10 in the plane) and stretches it along its axis at ``p . D p = sin(2 theta) / 2``:
for ``-90 deg < theta < 0`` (the compressional quarter) it is compressed at
``eps_dot(theta) = -sin(2 theta) / 2``, at most ``1/2`` at ``-45 deg``. Under the mapping
of :mod:`fibrepro.validation.mapping` its instantaneous ``mu`` is
``192 eps_dot(theta) ar^4 / E``, peaking at ``m0 = 96 ar^4 / E``.

The run (:func:`growth_factor`): a straight chain at ``theta0`` in the compressional
quarter, its joints displaced in the shear plane normal to the axis by ``amplitude *
phi(s)`` (``phi``: the continuum's first C-shaped mode at its threshold), integrated until
rigid Jeffery rotation (the chain's ``lambda = 1 - 1/Nr^2``, :func:`rigid_shape_factor`)
would reach ``theta1``; and the
same chain started straight. The straight chain does not stay straight: the rods' missing
strain torque (:mod:`~fibrepro.validation.mapping`) bends it a little whenever it is oblique
to the flow. The seeded run less the straight one is the perturbation
(:func:`perturbation_amplitude`): the joints' difference normal to the straight chain's
principal axis, less its least-squares line in arc length (the rigid rotation and
translation of the perturbation), root mean square over the joints, in units of ``L``.
Its *growth factor* (:func:`largest_rise`) is its largest rise over the run,
``max_t A(t) / min_{t' <= t} A(t')``, the minimum held at a floor (a fraction of the seed)
below which round-off would be counted: a decay of the seed before the compression grows it
does not count, as a real fibre is perturbed at all times. The rule of onset: the growth
factor exceeds a chosen factor ``G``.

The continuum's prediction (:func:`quasi_static_log_growth`): the fastest bending mode of
the compressed elastica grows at ``eps_dot sigma_hat(mu)`` (:func:`continuum_rate`,
``sigma_hat`` in units of ``eps_dot``) if the compression changes slowly against it; along
the rigid orbit of the continuum (``lambda = 1``, ``theta' = -sin^2 theta``, ``u = -theta``)
the logarithm of the growth factor is then ``int cot(u) sigma_hat(m0 sin 2u) du`` over the
window where ``m0 sin 2u > mu1`` (the rate is positive there only) and ``u > -theta0``.
It depends on ``m0`` alone; its onset ``m0*`` (:func:`quasi_static_onset`) gives
``E = 96 ar^4 / m0*``. Because the compression is transient, ``m0*`` exceeds the steady
threshold ``mu1``: a fibre must be softer to buckle in shear than at the same compression
held steady.

Drag laws (:func:`chain_models`): the corrected variant runs with any drag law of
:mod:`fibrepro.rodchain.drag`, each a model of its own (the thesis variant keeps the
beads). Under slender-body drag the chain's drag ratio is ``r(ar)`` and
``mu = 4 zeta_perp eps_dot L^4 / E`` (:mod:`fibrepro.validation.mapping`), so its
continuum references (:func:`references`) are those of the elastica at ``r(ar)``, with
``E = 4 zeta_perp(ar) (2 ar)^4 / (2 m)`` for a peak ``mu = m``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from fibrepro.elastica import chebyshev, thresholds
from fibrepro.elastica.problem import PARITIES, RIGID_RATES, ElasticaProblem
from fibrepro.rodchain import rigid_limit
from fibrepro.rodchain.drag import check_drag_law
from fibrepro.rodchain.parameters import SIMPLE_SHEAR, RodChainParameters
from fibrepro.rodchain.simulate import RodChainUnstable
from fibrepro.validation import growth, mapping

#: the compression rate of simple shear's compressional axis, in units of gamma_dot
PEAK_STRAIN_RATE: float = 0.5
#: the discretised rigid rate must lie this close (relative) to 1 (even) or 2 (odd): where a
#: bending rate crosses it the pair is nearly defective and both move by ~1e-6 (measured:
#: 1.4e-6 at drag ratio 0.62, mu = 205), so a tighter test would refuse a correct spectrum
RIGID_RATE_TOLERANCE: float = 1e-4


def shear_frame(theta: float) -> NDArray[np.float64]:
    """Columns: the axis ``(cos theta, 0, sin theta)``, its normal in the shear plane, and
    their cross product ``-e2`` (a rotation matrix taking the frame of
    :mod:`fibrepro.validation.growth`, bending in x1-x2, to the shear plane x1-x3)."""
    p = np.array([math.cos(theta), 0.0, math.sin(theta)])
    n = np.array([-math.sin(theta), 0.0, math.cos(theta)])
    return np.stack([p, n, np.cross(p, n)], axis=1)


def shear_start(Nr: int, phi: Callable, amplitude: float, theta: float
                ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rod directions ``(Nr, 3)`` of a chain at ``theta`` bent by ``amplitude * phi(s)`` in the
    shear plane (:func:`~fibrepro.validation.growth.seeded_directions`), and the body vector
    normal to that plane."""
    R = shear_frame(theta)
    return growth.seeded_directions(Nr, phi, amplitude) @ R.T, R[:, 2].copy()


def joint_positions(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Joints ``(..., Nr + 1, 3)`` of the rod directions ``p`` ``(..., Nr, 3)``, in units of
    ``L``, about their mean."""
    p = np.asarray(p, dtype=float)
    Nr = p.shape[-2]
    zero = np.zeros((*p.shape[:-2], 1, 3))
    X = np.concatenate([zero, np.cumsum(p, axis=-2)], axis=-2) / Nr
    return X - X.mean(axis=-2, keepdims=True)


def perturbation_amplitude(p_seeded: NDArray[np.float64], p_base: NDArray[np.float64]
                           ) -> NDArray[np.float64]:
    """RMS bending of the seeded run relative to the straight-started one, per frame
    (module docstring); ``p_*`` of shape ``(time, Nr, 3)``."""
    Xs, Xb = joint_positions(p_seeded), joint_positions(p_base)
    out = np.empty(Xb.shape[0])
    for k in range(Xb.shape[0]):
        axis = np.linalg.svd(Xb[k])[2][0]
        s = Xb[k] @ axis
        d = Xs[k] - Xb[k]
        d = d - np.outer(d @ axis, axis)
        M = np.stack([np.ones_like(s), s], axis=1)
        coef, *_ = np.linalg.lstsq(M, d, rcond=None)
        r = d - M @ coef
        out[k] = math.sqrt(float(np.mean(np.sum(r * r, axis=1))))
    return out


def largest_rise(amplitude: NDArray[np.float64], floor: float) -> float:
    """``max_t A(t) / max(floor A(0), min_{t' <= t} A(t'))``: the largest growth of the
    amplitude from its running minimum, the minimum held at ``floor`` times the seed so that
    round-off left by a decayed seed does not count; at least 1. NaN if any amplitude is not
    finite or the first is not positive."""
    a = np.asarray(amplitude, dtype=float)
    if a.size == 0 or not np.all(np.isfinite(a)) or not a[0] > 0.0:
        return float("nan")
    return float(np.max(a / np.maximum(floor * a[0], np.minimum.accumulate(a))))


def jeffery_time(theta0: float, theta1: float, lam: float) -> float:
    """Time for rigid rotation ``theta' = -(1 - lam cos 2 theta) / 2`` from ``theta0`` down to
    ``theta1 < theta0`` (radians, flow units)."""
    if not theta1 < theta0:
        raise ValueError(f"theta1 must be below theta0, got {theta1!r} >= {theta0!r}")
    from scipy.integrate import quad  # not at the top: the Snakefile imports this

    return float(quad(lambda t: 2.0 / (1.0 - lam * math.cos(2.0 * t)), theta1, theta0)[0])


class ChainModel(NamedTuple):
    """One rod-chain model of the shear figures: its name (the artifacts' ``variant``
    entry), the rod-chain variant and the drag law."""

    name: str
    variant: str
    drag_law: str


def model_name(variant: str, drag_law: str) -> str:
    """``variant`` for the bead drag, ``"<variant>, <drag law>"`` otherwise
    (``"corrected, slender-body"``)."""
    return variant if drag_law == "beads" else f"{variant}, {drag_law.replace('_', '-')}"


def chain_models(variants: Sequence[str], drag_laws: Sequence[str]) -> list[ChainModel]:
    """The models of the variants in order: the thesis variant with the beads, the corrected
    variant once per drag law of ``drag_laws`` (each checked, at least one)."""
    laws = [check_drag_law(law) for law in drag_laws]
    if not laws:
        raise ValueError("drag_laws must name at least one drag law")
    out: list[ChainModel] = []
    for variant in variants:
        for law in (laws if variant == "corrected" else ["beads"]):
            out.append(ChainModel(model_name(variant, law), variant, law))
    return out


class ShearRun(NamedTuple):
    """How a seeded shear run is made (module docstring): angles in radians."""

    Nr: int
    theta0: float
    theta1: float
    amplitude: float
    Re: float
    thesis_dt: float
    frames: int
    rtol: float
    atol: float
    floor: float = 1e-3
    max_halvings: int = 4


def shear_run(section: Mapping[str, Any], rod_chain: Mapping[str, Any]) -> ShearRun:
    """The :class:`ShearRun` of a figure's section (angles in degrees there) at the
    ``rod_chain`` section's ``Re`` and ``dt``."""
    return ShearRun(Nr=int(section["Nr"]), theta0=math.radians(float(section["start_angle_deg"])),
                    theta1=math.radians(float(section["end_angle_deg"])),
                    amplitude=float(section["amplitude"]), Re=float(rod_chain["Re"]),
                    thesis_dt=float(rod_chain["dt"]), frames=int(section["frames"]),
                    rtol=float(section["rtol"]), atol=float(section["atol"]),
                    floor=float(section.get("noise_floor", 1e-3)))


def rigid_shape_factor(Nr: int, ar: int, drag_law: str) -> float:
    """Jeffery factor of the rigid straight chain: ``1 - 1/Nr^2`` with the beads
    (:func:`~fibrepro.rodchain.rigid_limit.chain_shape_factor`), that of
    :func:`~fibrepro.rodchain.rigid_limit.slender_chain_shape_factor` at ``ar`` with
    slender-body drag."""
    if check_drag_law(drag_law) == "beads":
        return float(rigid_limit.chain_shape_factor(Nr))
    return float(rigid_limit.slender_chain_shape_factor(float(ar)))


def _params(run: ShearRun, ar: int, stiffness: float, variant: str, dt: float,
            drag_law: str = "beads") -> RodChainParameters:
    t_end = jeffery_time(run.theta0, run.theta1, rigid_shape_factor(run.Nr, ar, drag_law))
    save_every = max(1, round(t_end / (run.frames - 1) / dt))
    return RodChainParameters(Nr=run.Nr, N=ar // run.Nr, Re=run.Re, stiffness=stiffness,
                              kappa=SIMPLE_SHEAR, dt=dt, t_end=save_every * (run.frames - 1) * dt,
                              save_every=save_every, variant=variant, drag_law=drag_law)


def seed_mode() -> Callable:
    """The continuum's first C-shaped mode at its threshold (drag ratio 1), ``phi(s)``."""
    mu1 = thresholds.threshold(mapping.DRAG_RATIO, "even", 1)
    return growth.seed_shape(ElasticaProblem(mu1, mapping.DRAG_RATIO))[1]


def simulate(run: ShearRun, ar: int, stiffness: float, variant: str,
             directions: NDArray[np.float64], body: NDArray[np.float64],
             drag_law: str = "beads") -> tuple[NDArray[np.float64], float]:
    """Rod directions ``(frame, Nr, 3)`` of a chain of aspect ratio ``ar`` (``N = ar / Nr``
    beads per rod) and stiffness ``E / (eta gamma_dot)`` started at rest from
    ``directions`` (body vector ``body``) until the rigid chain would reach ``theta1``, and
    the step used (NaN for Radau). The corrected variant runs Radau IIA at ``rtol``,
    ``atol`` with ``drag_law``; the thesis variant (beads only) its explicit scheme at
    ``thesis_dt``, halved up to ``max_halvings`` times on instability (then
    :class:`RodChainUnstable` is raised)."""
    if ar % run.Nr:
        raise ValueError(f"aspect ratio {ar} must be a multiple of Nr = {run.Nr}")
    if variant == "corrected":
        params = _params(run, ar, stiffness, variant, 1.0, drag_law)
        t = np.linspace(0.0, params.t_end, run.frames)
        return growth.run_corrected(params, directions, t, run.rtol, run.atol), float("nan")
    dt = run.thesis_dt
    for k in range(run.max_halvings + 1):
        params = _params(run, ar, stiffness, variant, dt)
        try:
            return growth.run_thesis(params, directions, body_vector=body)[1], dt
        except RodChainUnstable:
            if k == run.max_halvings:
                raise
            dt /= 2.0
    raise AssertionError("unreachable")


def growth_factor(run: ShearRun, ar: int, stiffness: float, variant: str, phi: Callable,
                  drag_law: str = "beads") -> tuple[float, float]:
    """Growth factor of the seeded perturbation (:func:`largest_rise`) of a chain of aspect
    ratio ``ar`` and stiffness ``E / (eta gamma_dot)`` (:func:`simulate`, ``drag_law``),
    and the step used (NaN for Radau; NaN, NaN if every halving of the thesis variant's
    step was unstable). The straight-started run takes the seeded run's step."""
    d, body = shear_start(run.Nr, phi, run.amplitude, run.theta0)
    try:
        seeded, dt = simulate(run, ar, stiffness, variant, d, body, drag_law)
    except RodChainUnstable:
        return float("nan"), float("nan")
    straight = run if variant == "corrected" else run._replace(thesis_dt=dt, max_halvings=0)
    d0, _ = shear_start(run.Nr, phi, 0.0, run.theta0)
    try:
        base, _ = simulate(straight, ar, stiffness, variant, d0, body, drag_law)
    except RodChainUnstable:
        return float("nan"), float("nan")
    return largest_rise(perturbation_amplitude(seeded, base), run.floor), dt


class Bracket(NamedTuple):
    """The onset bracket in stiffness: ``low`` buckles (factor above ``G``), ``high`` does not;
    NaN where the starting bracket did not straddle the onset. ``evaluated``: every
    ``(stiffness, factor)`` computed, in order."""

    low: float
    high: float
    evaluated: list[tuple[float, float]]


def bisect_onset(factor: Callable[[float], float], low: float, high: float, G: float,
                 bisections: int) -> Bracket:
    """Bisection in ``log E`` of the onset ``factor(E) = G`` on ``[low, high]``.

    The growth factor falls with the stiffness; ``low`` must exceed ``G`` and ``high`` not,
    else the bracket is NaN (both ends still reported in ``evaluated``).
    """
    f_lo, f_hi = factor(low), factor(high)
    evaluated = [(low, f_lo), (high, f_hi)]
    if not (f_lo > G and f_hi <= G):
        return Bracket(float("nan"), float("nan"), evaluated)
    for _ in range(bisections):
        mid = math.sqrt(low * high)
        f = factor(mid)
        evaluated.append((mid, f))
        if f > G:
            low = mid
        elif f <= G:
            high = mid
        else:  # NaN: the run failed, the bracket cannot be narrowed
            return Bracket(float("nan"), float("nan"), evaluated)
    return Bracket(low, high, evaluated)


def continuum_rate(mu: float, drag_ratio: float = mapping.DRAG_RATIO) -> float:
    """Rate of the compressed elastica's fastest bending mode (either parity, ``drag_ratio``
    ``zeta_par / zeta_perp``, 1 by default), in units of the compression rate: the largest
    real part of each parity class's rates (:func:`fibrepro.elastica.chebyshev.eigenvalues`)
    once the class's rigid rate (1 even, 2 odd) is taken out (ValueError if no rate lies
    within :data:`RIGID_RATE_TOLERANCE` of it)."""
    problem = ElasticaProblem(mu, drag_ratio)
    best = -math.inf
    for parity, rigid in zip(PARITIES, RIGID_RATES, strict=True):
        rates = chebyshev.eigenvalues(problem, parity=parity)
        k = int(np.argmin(np.abs(rates - rigid)))
        if abs(rates[k] - rigid) > RIGID_RATE_TOLERANCE * rigid:
            raise ValueError(f"no rigid rate {rigid} among the {parity} rates at mu = {mu:g}")
        best = max(best, float(np.max(np.delete(rates, k).real)))
    return best


def rate_table(low: float, high: float, num: int = 161,
               drag_ratio: float = mapping.DRAG_RATIO
               ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`continuum_rate` on ``num`` log-spaced ``mu`` from ``low`` to ``high``."""
    mu = np.geomspace(low, high, num)
    return mu, np.array([continuum_rate(float(m), drag_ratio) for m in mu])


def quasi_static_log_growth(m0: float, theta0: float, mu1: float,
                            table: tuple[NDArray[np.float64], NDArray[np.float64]]) -> float:
    """Logarithm of the quasi-static elastica's growth factor at peak ``mu = m0``.

    ``int cot(u) sigma_hat(m0 sin 2u) du`` over the growth window ``m0 sin 2u > mu1``,
    ``u >= -theta0`` (module docstring); 0 when ``m0 <= mu1``. ``sigma_hat`` is interpolated
    in ``log mu`` from ``table``, which must cover ``mu1`` to ``m0`` (ValueError otherwise).
    """
    if m0 <= mu1:
        return 0.0
    mu, rate = table
    if mu[0] > mu1 or m0 > mu[-1]:
        raise ValueError(f"the rate table's mu [{mu[0]:g}, {mu[-1]:g}] must cover "
                         f"[{mu1:g}, {m0:g}]")
    half = 0.5 * math.asin(mu1 / m0)
    start, end = max(-theta0, half), 0.5 * math.pi - half
    if end <= start:
        return 0.0

    def integrand(u: float) -> float:
        m = max(m0 * math.sin(2.0 * u), mu[0])
        return float(np.interp(math.log(m), np.log(mu), rate)) / math.tan(u)

    from scipy.integrate import quad  # not at the top: the Snakefile imports this

    return float(quad(integrand, start, end, limit=200)[0])


def quasi_static_onset(G: float, theta0: float, mu1: float,
                       table: tuple[NDArray[np.float64], NDArray[np.float64]]) -> float:
    """The peak ``m0*`` at which :func:`quasi_static_log_growth` reaches ``log G``, searched
    from ``mu1`` to the table's largest ``mu``."""
    from scipy.optimize import brentq  # not at the top: the Snakefile imports this

    return float(brentq(lambda m: quasi_static_log_growth(m, theta0, mu1, table) - math.log(G),
                        mu1 * (1.0 + 1e-9), table[0][-1], xtol=1e-6, rtol=1e-10))


def stiffness_at_peak_mu(m0: float, ar: float, drag_law: str = "beads") -> float:
    """``E / (eta gamma_dot) = 4 zeta_perp (2 ar)^4 / (2 m0)``: the stiffness whose peak
    ``mu`` in shear is ``m0`` (:func:`fibrepro.validation.mapping.stiffness_for_mu` at
    ``eps_dot = 1/2``), ``96 ar^4 / m0`` for the beads' ``zeta_perp = 3``."""
    _, perp = mapping.drag_per_length(float(ar), drag_law)
    return 4.0 * perp * PEAK_STRAIN_RATE * (2.0 * ar) ** 4 / m0


class References(NamedTuple):
    """The continuum's references for one drag law and aspect ratio: the drag ratio, the
    first threshold ``mu1``, the quasi-static onset ``m0*`` and their stiffnesses."""

    drag_ratio: float
    mu1: float
    m0_star: float
    steady: float
    quasi_static: float


def references(ar: float, drag_law: str, G: float, theta0: float) -> References:
    """:class:`References` of a chain of aspect ratio ``ar`` under ``drag_law``: the
    elastica at the chain's drag ratio (:func:`fibrepro.validation.mapping.drag_ratio`),
    its first (C-shaped) threshold held at shear's peak compression and its quasi-static
    onset for the growth factor ``G`` from ``theta0`` (:func:`quasi_static_onset`)."""
    r = mapping.drag_ratio(float(ar), drag_law)
    mu1 = thresholds.threshold(r, "even", 1)
    m0 = quasi_static_onset(G, theta0, mu1, rate_table(mu1, 40.0 * mu1, drag_ratio=r))
    return References(r, mu1, m0, stiffness_at_peak_mu(mu1, ar, drag_law),
                      stiffness_at_peak_mu(m0, ar, drag_law))
