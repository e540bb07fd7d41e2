"""Shared pieces of the figure modules: findings and their verdicts, grids (the plot
style is :mod:`fibrepro.figures.style`).

A figure's ``measure(ds) -> Measured`` takes the numbers its claims rest on from the
artifact, each a :class:`Quantity` with its errors; ``judge(measured) -> list[Finding]``
decides each claim from those numbers alone, by :func:`above` / :func:`below` on the
interval (book page "Claims").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple

import numpy as np

#: the verdict of one finding (the claims page explains each)
Verdict = Literal["holds", "does not hold", "undecided", "reference-dependent"]

TIME = {"long_name": "time", "units": "1/gamma_dot (flow-time units)"}
XYZ = {"long_name": "Cartesian component (x1 flow, x2 vorticity, x3 gradient)", "units": "1"}
VARIANT = {"long_name": "rod-chain model variant", "units": "1"}
#: whether the numbers of a finding are converged in the step / tolerance (n/a: no
#: integration behind them)
Converged = Literal["yes", "no", "n/a"]
#: interval half-width in combined standard errors: estimate +- Z sqrt(se^2 + num^2); Z
#: = 2 is a 95 % interval for a normal estimate
Z = 2.0


class Quantity(NamedTuple):
    """A measured number with its Monte Carlo standard error ``se`` and an estimate of
    its numerical error ``num``.

    ``num`` comes from the same quantity measured again at a refined step or tolerance
    (:func:`refined`): for an error proportional to ``h**p`` and a refinement by ``r``,
    Richardson's argument puts the error of ``q(h)`` at
    ``|q(h) - q(h / r)| / (1 - r**-p)`` (``2 |q(dt) - q(dt/2)|`` for the first-order
    explicit scheme halved, ``10/9 |q(tol) - q(tol/10)|`` for Radau, whose error is
    proportional to its tolerance). Where no refined run exists ``num`` is 0 and the
    *converged* column carries what is known; ``se`` is 0 for a quantity without
    sampling error. ``num_from`` says where ``num`` comes from, or why it is not
    estimated ("" : no statement; the ensemble figures always make one,
    :mod:`fibrepro.figures.step_error`).
    """

    value: float
    se: float = 0.0
    num: float = 0.0
    num_from: str = ""

    @property
    def interval(self) -> tuple[float, float]:
        """``value +- Z sqrt(se^2 + num^2)``: the two errors are independent, so their
        variances add; Z = 2 is a 95 % interval for a normal estimate."""
        half = Z * float(np.hypot(self.se, self.num))
        return (self.value - half, self.value + half)


#: ``measure(ds)``'s result: the named numbers the findings rest on
Measured = dict[str, Quantity]

#: a numerical error at most this fraction of the value (or of the Monte Carlo error,
#: where there is one) counts as converged: the 1 % a period must move by to count as a
#: departure in the period figure, so that a converged number cannot carry that verdict
CONVERGED_FRACTION = 0.01
#: the trajectory error particle inertia (Re = 0.1) causes in a rigid chain, in units of
#: the unit end-to-end vector (``tests/rodchain/test_rigid_limit.py``): the resolution
#: of the single-fibre criteria that compare a rigid chain's path (closure, distance
#: from Jeffery), whose thresholds are several times it
INERTIA_ERROR = 1.0e-2


def refined(value: float, finer: float, ratio: float, order: float = 1.0,
            se: float = 0.0) -> Quantity:
    """``value`` measured at step (or tolerance) ``h``, with its Richardson error estimate
    from ``finer``, the same quantity at ``h / ratio``: ``num = |value - finer| /
    (1 - ratio**-order)`` (:class:`Quantity`). ``finer`` NaN (the refined run failed or
    has no such number) makes ``num`` NaN: the interval is then unknown and a criterion
    on it undecided. ``ratio`` must exceed 1."""
    if not ratio > 1.0:
        raise ValueError(f"refinement ratio must be > 1, got {ratio}")
    num = abs(float(value) - float(finer)) / (1.0 - float(ratio) ** -float(order))
    return Quantity(float(value), float(se), num)


def converged_from(q: Quantity, resolution: float = 0.0) -> Converged:
    """``yes`` when the numerical error ``q.num`` is at most :data:`CONVERGED_FRACTION`
    of ``|q.value|``, at most ``q.se`` (the step moves the number less than sampling
    does) or at most ``resolution``, the size below which the finding's criterion
    reads no difference (for a number near zero); ``no`` otherwise, and where ``num``
    is unknown (NaN) for a measured number; ``n/a`` where the number itself could not be
    measured (NaN: nothing to converge)."""
    if not np.isfinite(q.value):
        return "n/a"
    if not np.isfinite(q.num):
        return "no"
    return "yes" if q.num <= max(CONVERGED_FRACTION * abs(q.value), q.se,
                                 resolution) else "no"


def least_converged(*states: Converged) -> Converged:
    """The convergence of a finding resting on several numbers: ``no`` if any is not,
    ``n/a`` if none involves an integration, else ``yes``."""
    if "no" in states:
        return "no"
    return "n/a" if all(s == "n/a" for s in states) else "yes"


@dataclass(frozen=True)
class Finding:
    """One claim of the thesis about a figure, for one rod-chain variant, and its verdict.

    ``claim`` paraphrases the thesis (with its section); ``variant`` is the rod-chain
    variant measured (``"-"`` where the claim involves none); ``estimate`` is the effect
    measured with its interval (:attr:`Quantity.interval`), in the units of ``criterion``,
    which states the threshold; ``measured`` adds the numbers behind it in words;
    ``converged`` says whether the estimate is converged in the step or tolerance
    (``"no"`` makes the verdict read "... at the thesis's dt, not converged", "... at its
    tolerance, not converged" for the corrected variant); ``reference`` names the Jeffery
    reference a comparison uses, and for a ``reference-dependent`` verdict the verdict
    under each.
    """

    claim: str
    variant: str
    verdict: Verdict
    estimate: Quantity
    criterion: str
    measured: str = ""
    converged: Converged = "n/a"
    reference: str = ""

    @property
    def reading(self) -> str:
        """The verdict as the pages print it: a non-converged result says so (at the
        thesis's dt for the thesis variant, at its tolerance for another)."""
        if self.converged == "no" and self.verdict in ("holds", "does not hold"):
            where = "the thesis's dt" if self.variant == "thesis" else "its tolerance"
            return f"{self.verdict} at {where}, not converged"
        return self.verdict

    @property
    def effect(self) -> str:
        """``estimate [low, high]`` (just the estimate when the interval is a point)."""
        q = self.estimate
        lo, hi = q.interval
        if not np.isfinite(q.value):
            return "n/a"
        if lo == hi:
            return f"{q.value:.4g}"
        return f"{q.value:.4g} [{lo:.4g}, {hi:.4g}]"


def smallest(values: Any) -> Quantity:
    """The smallest of ``values`` (deterministic); NaN if there are none or any is NaN,
    so that a criterion on it stays undecided. Given :class:`Quantity` values, the one
    chosen is returned whole (its errors and their source with it)."""
    return _extreme(list(values), np.argmin)


def largest(values: Any) -> Quantity:
    """The largest of ``values``, as :func:`smallest`."""
    return _extreme(list(values), np.argmax)


def _extreme(items: list[Any], pick: Any) -> Quantity:
    x = np.asarray([q.value if isinstance(q, Quantity) else q for q in items], dtype=float)
    if not x.size or np.isnan(x).any():
        return Quantity(float("nan"))
    k = int(pick(x))
    return items[k] if isinstance(items[k], Quantity) else Quantity(float(x[k]))


def above(q: Quantity, threshold: float) -> Verdict:
    """``holds`` when the whole interval of ``q`` lies above ``threshold``, ``does not
    hold`` when it lies below, ``undecided`` when it straddles it or ``q`` is NaN."""
    lo, hi = q.interval
    if lo > threshold:
        return "holds"
    if hi < threshold:
        return "does not hold"
    return "undecided"


def below(q: Quantity, threshold: float) -> Verdict:
    """The mirror of :func:`above`: ``holds`` when the interval lies below ``threshold``."""
    return above(Quantity(-q.value, q.se, q.num), -threshold)


def all_of(*verdicts: Verdict) -> Verdict:
    """Several criteria that must all hold: ``holds`` if each does, ``does not hold`` if
    any does not, else ``undecided``."""
    if "does not hold" in verdicts:
        return "does not hold"
    if all(v == "holds" for v in verdicts):
        return "holds"
    return "undecided"


def two_part(condition: Verdict, estimate: Quantity, threshold: float, *, claim: str,
             criterion: str, measured: str = "", variant: str = "-",
             converged: Converged = "n/a") -> Finding:
    """The finding on a criterion of two parts: ``condition`` (a verdict, e.g. a change of
    one sign between every two grid points) and ``estimate`` above ``threshold``; the
    verdict is :func:`all_of` the two, and ``estimate`` is the finding's estimate."""
    return Finding(claim=claim, variant=variant,
                   verdict=all_of(condition, above(estimate, threshold)), estimate=estimate,
                   criterion=criterion, measured=measured, converged=converged)


def by_reference(verdicts: Mapping[str, Verdict]) -> tuple[Verdict, str]:
    """One verdict from the same criterion against each Jeffery reference: the common
    verdict if they agree, ``undecided`` if any is, else ``reference-dependent`` (holds
    against one, does not against the other); and the ``reference`` text."""
    text = "; ".join(f"{REFERENCES[k]}: {v}" for k, v in verdicts.items())
    values = set(verdicts.values())
    if len(values) == 1:
        return values.pop(), text
    return ("undecided" if "undecided" in values else "reference-dependent"), text


def close_to_jeffery(q: Mapping[str, Quantity], prefix: str, tol: float
                     ) -> tuple[Verdict, str]:
    """:func:`by_reference` of ``q[prefix + reference] < tol``: a distance or gap to each
    Jeffery reference below ``tol``."""
    return by_reference({r: below(q[f"{prefix}{r}"], tol) for r in REFERENCES})


#: the two Jeffery references (Eq. 2.10 with each shape factor)
REFERENCES = {"eq_2_8": "Eq. 2.8's cylinder", "chain": "chain's lambda = 1 - 1/Nr^2"}


#: the stiffest fibre of the step checks: the thesis variant at dt = 1e-3 converges at
#: first order there (``benchmarks/results/work_precision_figures.md``, Fig. 4.3 at 2e5)
CONVERGED_STIFFNESS = 2.0e5


def bends(stiffness: float, aspect_ratio: float) -> float:
    """1.0 where a fibre may fold, so that the thesis variant's result is not converged
    in dt: above Eq. 3.1's critical aspect ratio (its smallest, e^2/2, below the stiffness
    where Eq. 3.1 has a solution) and softer than
    :data:`CONVERGED_STIFFNESS`; else 0.0 (a number, so that ``measure`` can carry it)."""
    from fibrepro.buckling import MIN_STIFFNESS_RATIO, PEAK_ASPECT_RATIO, critical_aspect_ratio

    # below Eq. 3.1's smallest stiffness every fibre longer than its peak buckles
    rc = (float(critical_aspect_ratio(stiffness)) if stiffness >= MIN_STIFFNESS_RATIO
          else PEAK_ASPECT_RATIO)
    return float(aspect_ratio > rc and stiffness < CONVERGED_STIFFNESS)


def converged(variant: str, bent: float | bool) -> Converged:
    """Whether a rod-chain result is converged in the step (``bent``: :func:`bends`).

    The corrected variant runs Radau at a tolerance whose error is far below every
    criterion (``benchmarks/results/work_precision_figures.md``): ``yes``. The thesis
    variant at dt = 1e-3 converges while its fibre stays straight, but not once it folds
    (at 1e4 and 5e3 halving dt moves R/L by order 1, and the dt check moves the ensemble
    curves by many standard errors, ``dt_check.md``): ``no`` where the fibre bends.
    """
    if variant == "corrected" or not bent:
        return "yes"
    return "no"


def converged_numbers(variant: str, bent: float | bool, *numbers: Quantity,
                      resolution: float = 0.0) -> Converged:
    """A finding is converged when its ``numbers`` are under refinement
    (:func:`converged_from`, ``resolution`` the criterion's) and the fibre is not one whose
    folds the thesis variant does not converge on (:func:`converged`): a folded fibre's
    number can agree at two steps by chance."""
    return least_converged(converged(variant, bent), *(
        converged_from(q, resolution) for q in numbers))


def jeffery_finding(q: Mapping[str, Quantity], prefix: str, tol: float, *, claim: str,
                    variant: str, bent: float | bool, criterion: str, measured: str
                    ) -> Finding:
    """The finding that a rigid rod chain follows Jeffery's equation: the distances (or
    gaps) ``q[prefix + reference]`` to both references below ``tol``
    (:func:`close_to_jeffery`), estimated by Eq. 2.8's, converged as
    :func:`converged_numbers` at the inertia error :data:`INERTIA_ERROR`."""
    verdict, reference = close_to_jeffery(q, prefix, tol)
    return Finding(claim=claim, variant=variant, verdict=verdict,
                   estimate=q[f"{prefix}eq_2_8"], criterion=criterion, measured=measured,
                   converged=converged_numbers(variant, bent, *(
                       q[f"{prefix}{r}"] for r in REFERENCES), resolution=INERTIA_ERROR),
                   reference=reference)


def relative_range(values: Any) -> float:
    """``(max - min) / min |x|`` of ``values``: their variation relative to their size."""
    x = np.asarray(values, dtype=float)
    return float((x.max() - x.min()) / abs(x).min())


def hardly_changes(m: Measured, key: str, tol: float, *, claim: str, measured: str = ""
                   ) -> Finding:
    """A micromechanics figure's finding that a constant "hardly changes": ``m[key]``, its
    :func:`relative_range` over the plotted range divided by that of E11
    (``m["E11_range"]``), below ``tol``."""
    return Finding(claim=claim, variant="-", verdict=below(m[key], tol), estimate=m[key],
                   criterion=(f"relative variation over the plotted range, over that of E11 "
                              f"({m['E11_range'].value:.0%}), below {tol:g}: the contrast "
                              "the thesis draws"), measured=measured)


def variant_names(ds: Any) -> list[str]:
    """The rod-chain variants of an artifact, as strings."""
    return [str(v) for v in ds["variant"].values]


def by_variant(measured: Measured) -> dict[str, dict[str, Quantity]]:
    """``{variant: {name: Quantity}}`` from the ``"variant/name"`` keys of ``measured``
    (keys without a variant are left out)."""
    out: dict[str, dict[str, Quantity]] = {}
    for key, q in measured.items():
        if "/" in key:
            variant, name = key.split("/", 1)
            out.setdefault(variant, {})[name] = q
    return out


def findings(module: Any, ds: Any) -> list[Finding]:
    """A figure module's findings on its artifact: ``judge(measure(ds))``, with an
    ensemble figure's numerical errors from the dt check attached to ``ds``
    (:func:`fibrepro.figures.step_error.apply` and ``settle``)."""
    from fibrepro.figures import step_error

    return step_error.settle(module.judge(step_error.apply(module.measure(ds), ds)), ds)


def variants(config: Mapping[str, Any]) -> list[str]:
    """The rod-chain variants the configuration asks for, in order."""
    return [str(v) for v in config["rod_chain"]["variants"]]


def materials(config: Mapping[str, Any]) -> dict[str, float]:
    """Phase properties of the ``materials`` section, as keyword arguments of the models."""
    m = config["materials"]
    return {
        "Em": float(m["Em"]),
        "Ef": float(m["Ef_over_Em"]) * float(m["Em"]),
        "nu_f": float(m["nu_f"]),
        "nu_m": float(m["nu_m"]),
        "Vf": float(m["Vf"]),
    }


def log_grid(spec: Mapping[str, Any]) -> np.ndarray:
    """``num`` points from ``start`` to ``stop``, evenly spaced in log10."""
    return np.geomspace(float(spec["start"]), float(spec["stop"]), int(spec["num"]))


def linear_grid(spec: Mapping[str, Any]) -> np.ndarray:
    """``num`` points from ``start`` to ``stop``, evenly spaced."""
    return np.linspace(float(spec["start"]), float(spec["stop"]), int(spec["num"]))
