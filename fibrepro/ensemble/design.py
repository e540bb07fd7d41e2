"""Layout of the ensembles: the initial sample, which fibres each variant runs, the shards.

An ensemble (thesis Secs. 3.3 and 4.3) is ``n`` initially straight fibres whose directions
are an isotropic sample (Eq. 3.3 averages over them), all of one stiffness. fibrepro runs
one ensemble per stiffness of ``ensembles.cases`` and per rod-chain variant, from the
*same* sample, so that the variants and Jeffery's equation are compared fibre by fibre
(common random numbers: their differences carry much less noise than each curve).

The sample. With ``mirror_pairs`` (the default) ``n/2`` directions are drawn and the
second half of the sample is their x2-mirror images (:func:`fibrepro.sampling.mirror_pairs`):
fibre ``k + n/2`` mirrors fibre ``k``. It is an isotropic sample all the same (the mirror
of an isotropic direction is isotropic), whose independent units are the ``n/2`` pairs.

Which fibres are simulated. The corrected variant is mirror symmetric (bit for bit,
``tests/rodchain/test_symmetry.py``), so it runs fibres ``0 .. n/2 - 1`` only and the
merge step appends their exact images. The thesis variant is not mirror symmetric, so it
runs every fibre; where a case sets ``thesis_fibres = m`` it runs the first ``m/2`` pairs,
fibres ``0 .. m/2 - 1`` and their mirrors ``n/2 .. n/2 + m/2 - 1``. Without mirror pairs
both variants run all ``n`` (or the first ``m``).

Shards. The simulated fibres of one (variant, stiffness) are cut, in order, into shards of
``shard_size``: one Snakemake job and one artifact each, independent of the others and of
the number of cores, so any subset can be (re)computed anywhere and the merged ensemble is
the same.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fibrepro.jeffery import unit_vector
from fibrepro.sampling import (
    accept_reject_orientations,
    choose_fibres,
    isotropic_orientations,
    mirror_pairs,
)

__all__ = ["EnsembleCase", "case_for", "case_id", "cases", "ensemble_sections",
           "initial_directions", "shard_count", "shard_fibres", "simulated_fibres"]

#: the thesis's accept-reject grid (App. B 2.2 runs ARGA_3D on 2000 x 2000 nodes)
ACCEPT_REJECT_GRID = (2000, 2000)
#: the rod-chain constants an ensemble depends on (its Nr and stiffness are its own)
ROD_CHAIN_KEYS = ("N", "Re", "nu", "dt")


@dataclass(frozen=True)
class EnsembleCase:
    """One ensemble stiffness of ``ensembles.cases``."""

    stiffness: float
    thesis_dt: float
    thesis_fibres: int | None = None

    @property
    def name(self) -> str:
        return case_id(self.stiffness)


def case_id(stiffness: float) -> str:
    """File-name label of a stiffness: ``2e3`` for 2000, ``2.5e4`` for 25000."""
    mantissa, exponent = f"{float(stiffness):.6e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}e{int(exponent)}"


def cases(config: Mapping[str, Any]) -> list[EnsembleCase]:
    """The configured ensemble cases, in order."""
    return [EnsembleCase(float(c["stiffness"]), float(c["thesis_dt"]),
                         None if c.get("thesis_fibres") is None else int(c["thesis_fibres"]))
            for c in config["ensembles"]["cases"]]


def case_for(config: Mapping[str, Any], name_or_stiffness: str | float) -> EnsembleCase:
    """The case with this label or stiffness; ValueError naming the known ones otherwise."""
    for case in cases(config):
        if name_or_stiffness in (case.name, case.stiffness):
            return case
    known = ", ".join(c.name for c in cases(config))
    raise ValueError(f"no ensemble case {name_or_stiffness!r} in ensembles.cases "
                     f"(known: {known})")


def ensemble_sections(config: Mapping[str, Any], case: str) -> dict[str, Any]:
    """The configuration one ensemble depends on: the rod-chain constants
    (:data:`ROD_CHAIN_KEYS`), the common ``ensembles`` settings and case ``case`` alone
    (by label), so that editing one case changes no other ensemble's sections."""
    rod_chain = {k: config["rod_chain"][k] for k in ROD_CHAIN_KEYS}
    ensembles = {k: v for k, v in config["ensembles"].items() if k not in ("source", "cases")}
    ensembles["cases"] = [c for c in config["ensembles"]["cases"]
                          if case_id(c["stiffness"]) == case]
    if not ensembles["cases"]:
        known = ", ".join(case_id(c["stiffness"]) for c in config["ensembles"]["cases"])
        raise ValueError(f"no ensemble case {case!r} in ensembles.cases (known: {known})")
    return {"rod_chain": rod_chain, "ensembles": ensembles}


def initial_directions(config: Mapping[str, Any]) -> NDArray[np.float64]:
    """The ``(n_fibres, 3)`` initial directions of every ensemble (seeded, deterministic)."""
    ens = config["ensembles"]
    n, paired = int(ens["n_fibres"]), bool(ens["mirror_pairs"])
    rng = np.random.default_rng(int(ens["seed"]))
    drawn = n // 2 if paired else n
    if ens["sampler"] == "exact":
        p = isotropic_orientations(drawn, rng)
    else:
        theta, phi = accept_reject_orientations(*ACCEPT_REJECT_GRID, rng)
        theta, phi = choose_fibres(theta, phi, drawn, rng)
        p = unit_vector(theta, phi)
    return mirror_pairs(p) if paired else p


def simulated_fibres(config: Mapping[str, Any], variant: str, case: EnsembleCase
                     ) -> NDArray[np.int64]:
    """Indices (into :func:`initial_directions`) of the fibres ``variant`` simulates."""
    ens = config["ensembles"]
    n, paired = int(ens["n_fibres"]), bool(ens["mirror_pairs"])
    if variant == "corrected" and paired:
        return np.arange(n // 2)
    m = n if variant == "corrected" or case.thesis_fibres is None else case.thesis_fibres
    if paired:
        half = np.arange(m // 2)
        return np.concatenate([half, half + n // 2])
    return np.arange(m)


def shard_count(config: Mapping[str, Any], variant: str, case: EnsembleCase) -> int:
    """Number of shards of one ensemble."""
    size = int(config["ensembles"]["shard_size"])
    return math.ceil(simulated_fibres(config, variant, case).size / size)


def shard_fibres(config: Mapping[str, Any], variant: str, case: EnsembleCase, shard: int
                 ) -> NDArray[np.int64]:
    """Indices of the fibres of one shard (ValueError for a shard that does not exist)."""
    count = shard_count(config, variant, case)
    if not (isinstance(shard, int | np.integer) and 0 <= shard < count):
        raise ValueError(f"shard must be an integer in [0, {count - 1}] for {variant} "
                         f"{case.name}, got {shard!r}")
    size = int(config["ensembles"]["shard_size"])
    return simulated_fibres(config, variant, case)[shard * size:(shard + 1) * size]
