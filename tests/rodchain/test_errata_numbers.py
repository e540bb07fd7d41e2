"""The rod-chain errata page's diagnostic numbers, computed again.

``book/errata_rodchain.md`` (and one number of ``book/rodchain.md``) quotes what the
listing's equations, or one fix of them, do in the setting of Fig. 3.2b (Nr = 30, N = 1,
Re = 0.1, E/(eta gamma_dot) = 2e3, dt = 1e-3, p0 = e1, 40 flow units) and in the
printed-constant experiments of ``test_equations.py``. Each row here reruns that case
with the helpers of the behaviour tests (``test_symmetry.py``, ``test_corrected.py``,
``test_equations.py``) and checks the page's digits; ``book/_prose_numbers.yaml`` points
here for each. Differences are the largest absolute component, as in those tests.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.rodchain import initial_vectors, simulate
from tests.conftest import ROOT
from tests.rodchain.test_corrected import flexible_in_plane
from tests.rodchain.test_equations import free_rod_gap, worst_joint_mismatch
from tests.rodchain.test_symmetry import IN_PLANE, OFF_PLANE, M, mirror_error, out_of_plane, params
from tests.test_prose_numbers import matches, numbers

PAGES = [ROOT / "book" / "errata_rodchain.md", ROOT / "book" / "rodchain.md"]
#: the tilted start whose mirror asymmetry grows through its flip near t = 90
TILTED = np.array([0.5, 0.5, 2**-0.5])


def at(ds, t: float, values: np.ndarray) -> np.ndarray:
    return values[int(np.argmin(np.abs(ds.time.values - t)))]


def runs() -> dict:
    """Every run the rows read, once (module cache)."""
    if not _RUNS:
        _RUNS["thesis"], _RUNS["corrected"] = (flexible_in_plane(v) for v in
                                               ("thesis", "corrected"))
        for fix in ("centre", "angles"):
            _RUNS[fix] = simulate(params("thesis"), IN_PLANE, fixes={fix})
    return _RUNS


_RUNS: dict = {}


def in_plane_drift(t: float) -> float:
    ds = runs()["thesis"]
    return float(at(ds, t, np.abs(ds.p.values[..., 1]).max(axis=1)))


def direction_gap(t: float) -> float:
    """Thesis against corrected end-to-end direction at ``t``."""
    a, b = runs()["thesis"], runs()["corrected"]
    return float(at(a, t, np.abs(a.p_end_to_end.values - b.p_end_to_end.values).max(axis=1)))


def listing_centre_drift(dt: float) -> float:
    ds = flexible_in_plane("thesis", dt=dt, t_end=20.0, save_every=round(0.1 / dt))
    return float(np.linalg.norm(ds.rm.values[-1]))


def tilted_mirror_error(t_end: float) -> tuple[float, float]:
    """Thesis variant from TILTED and its mirror start (M u0 explicit): the largest rod
    direction and end-to-end differences up to ``t_end``."""
    prm = params("thesis", t_end)
    _, u0 = initial_vectors(TILTED, symmetric_u0=False)
    a, b = simulate(prm, TILTED, u0), simulate(prm, M @ TILTED, M @ u0)
    return (float(np.abs(b.p.values - a.p.values @ M).max()),
            float(np.abs(b.p_end_to_end.values - a.p_end_to_end.values @ M).max()))


ROWS = [
    ("12", lambda: runs()["corrected"].end_to_end_length.values.min()),
    ("1.1", lambda: worst_joint_mismatch("printed")),
    ("2.2", lambda: worst_joint_mismatch("listing get_X, printed 2.77-2.78")),
    ("0.49", lambda: free_rod_gap("printed", 1e-3)),
    ("3.84", lambda: listing_centre_drift(1e-3)), ("7.67", lambda: listing_centre_drift(5e-4)),
    ("0.021", lambda: 2 * params("thesis").Re / (3 * math.pi)),
    ("0.28", lambda: in_plane_drift(32.0)), ("0.99996", lambda: in_plane_drift(40.0)),
    ("0.996", lambda: out_of_plane(runs()["centre"])),
    ("0.999", lambda: out_of_plane(runs()["angles"])),
    ("1.9", lambda: mirror_error("thesis", OFF_PLANE)[0]["p"]),
    ("0.11", lambda: mirror_error("thesis", OFF_PLANE)[0]["p_end_to_end"]),
    ("0.76", lambda: tilted_mirror_error(90.0)[0]),
    ("0.03", lambda: tilted_mirror_error(90.0)[1]),
    ("28.5", lambda: at(runs()["thesis"], 40.0, runs()["thesis"].end_to_end_length.values)),
    ("39.8", lambda: at(runs()["corrected"], 40.0,
                        runs()["corrected"].end_to_end_length.values)),
    ("0.19", lambda: direction_gap(36.0)),
]


@pytest.mark.parametrize(("printed", "value"), ROWS, ids=[r[0] for r in ROWS])
def test_the_errata_page_prints_what_the_runs_give(printed, value):
    assert any(printed in numbers(p.read_text(encoding="utf-8")) for p in PAGES), printed
    assert matches(printed, float(value())), (printed, float(value()))
