"""The numba "thesis" variant reproduces Appendix A's own output (run in GNU Octave).

The reference data in ``tests/data/rodchain_listing/`` (see its README) are the listing's
saved rows. Agreement is to round-off, but "round-off" here has a size that depends on
the case, for reasons that lie in the listing's formulas and in the dynamics, not in this
code:

* The bending and twisting angles are ``acos`` of a dot product close to 1; for an angle
  ``theta`` a one-ulp change of the dot product changes ``theta`` by ``eps / theta``, a
  relative ``eps / theta^2``. In the stiff fibre (``E/(eta gamma_dot) = 2e5``) the joint
  angles are ~1e-5 rad, so the torques carry relative round-off ~1e-6. The inputs of the
  two programs differ at the ulp level only: the constraint solve (block Thomas here,
  LAPACK's LU in Octave: ~1e-15 relative per call), ``k_b`` and ``k_t`` (the listing
  computes them through the radius ``a``, one ulp off ``E / (8 N)``), and ``p0``, ``u0``
  (normalised with numpy's norm here, Octave's in the listing, one ulp apart in some
  cases). Once such a difference reaches ``p``, the torques differ at ~1e-7 relative and
  excite the fibre's (weakly damped) bending oscillations at ~1e-8 in ``p``. The
  difference then stays at that level: it does not grow, and it cancels in the
  end-to-end vector. Before it happens (the first few hundred steps) the two agree to
  ~1e-15. Flexible fibres bend more and agree better.
* Which ulp seeds the difference hardly matters: the listing itself, run once with
  reference LAPACK and once with OpenBLAS (which changes only the LU of ``A\\R``), or
  started one ulp of ``theta`` away, differs from itself by the same amounts as this code
  differs from it; given the listing's own ``k_b``, ``k_t``, ``p0`` and ``u0`` this code
  differs from it as the two LAPACKs do (README, "How close"). The size is the case's
  amplification of round-off, a property of the listing's arithmetic. Where ``u0`` is one
  ulp off (case ``f``) that seed dominates: the twist angle of a straight fibre sits at
  the ``10 eps`` guard, and one ulp switches its torque on or off.
* A fibre in the compressional quadrant amplifies any difference, exponentially while it
  is strongly bent: in ``b3`` (the flip at t ~ 85-90) from ~1e-9 to ~4e-5 over three flow
  units; in ``b2`` (compressed from the start) to ~4e-7 before it decays again. A
  straight fibre started in the compressional quadrant (``i_buckle_nr21``) is an unstable
  equilibrium that round-off breaks: the listing differs from itself (two LAPACKs, one
  ulp of ``theta``) by ~2e-5 in ``p`` while the fibre is still within 0.1 % of straight,
  and by ~1e-3 when it has buckled; this code follows it as closely as it follows itself.
* ``u`` spins about ``p`` at a rate set by differences of nearly equal twisting torques
  (the same ``acos``), and the fibre centre ``rm`` is advanced by the mean of
  finite-difference velocities, a discrete double integral of the shape changes
  (Appendix A, main code): both integrate the torque round-off in time and drift apart
  linearly. Neither feeds back into ``p`` (``rm`` does not at all; ``u`` only through the
  small twist), so they get looser bounds; the centres relative to ``rm`` get ``p``'s.

With one rod there is no constraint solve and no angle: the two programs agree bit for bit.

The comparison window of a case ends at its first saved row where the listing's
end-to-end length is below ``BUCKLED`` times the straight length ``2 N Nr``: the fibre
has buckled, and from there the difference grows by the amplification above, in the
listing against itself as much as against this code.

Tolerances. The cases made with two LAPACKs and a one-ulp start (``e``-``i``, whose files
hold ``lapack_spread_*`` and ``ulp_spread_*``) are held, inside the window, to
``SPREAD_FACTOR`` times the listing's own spread there (the larger of the two; floor
``SPREAD_FLOOR``): this code's deviation is 0.09 to 1.4 times that spread, and from the
listing's own inputs 0.17 to 12 times the inter-LAPACK spread alone (README). A change
beyond round-off breaks it: a relative 1e-8 change of ``E/(eta gamma_dot)`` in case ``e``
(:func:`test_a_change_beyond_round_off_fails_the_spread_tolerance`); the stiffer and
longer fibres amplify round-off more and tell only larger changes from it. The older
cases have the fixed bounds of ``CASES``, each a small factor above its measured
deviation.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pytest

from fibrepro.rodchain import RodChainParameters, kernels, simulate
from fibrepro.rodchain.simulate import FibreArrays, kernel_constants, save_steps

DATA = Path(__file__).resolve().parent.parent / "data" / "rodchain_listing"
BOOK = Path(__file__).resolve().parents[2] / "book"

#: a fibre is buckled when its end-to-end length is below this fraction of 2 N Nr
BUCKLED = 0.9
#: tolerance of a two-LAPACK case, in units of the listing's own inter-LAPACK spread
SPREAD_FACTOR = 30.0
#: floor of that tolerance (p, u, rm), where the spread is near zero
SPREAD_FLOOR = 1e-14


class Bounds(NamedTuple):
    """Fixed bounds of a case on ``max |x - x_listing|`` over rows and components."""

    p: float  #: rod directions, all rows
    end_to_end: float  #: end-to-end unit vector, all rows
    u: float  #: body vectors, all rows
    rm: float  #: fibre centre (radii), all rows
    tight_rows: int  #: leading rows held to 1e-12 on ``p``


#: the cases with fixed bounds (made with reference LAPACK only)
CASES = {
    # rigid (2e5), Nr = 10, p0 ~ x1: agreement ~1e-17 until t ~ 0.26, then ~3e-8 (see above)
    "a_rigid_nr10": Bounds(1e-7, 1e-10, 1e-4, 1e-4, 4),
    # flexible (2e3), Nr = 30, p0 = (1/2, 1/2, 1/sqrt 2), t = 20
    "b_flexible_nr30": Bounds(2e-8, 1e-10, 1e-6, 1e-5, 1),
    # flexible (2e3), Nr = 30, p0 = (1/2, 1/2, -1/sqrt 2): compressed while it flips over in
    # the first flow unit; the compression amplifies the difference to ~4e-7 at t ~ 0.5,
    # after which it decays to ~1e-9
    "b2_compressive_nr30": Bounds(1e-6, 1e-8, 1e-4, 1e-3, 1),
    # as b to t = 90, through the buckling flip at t ~ 85-90 (end-to-end length 60 -> 27):
    # there the buckled shape amplifies the difference ~100-fold per flow unit, from 1e-9
    # at t = 87 to 4e-5 at t = 90 (chaotic amplification; see the windowed test below)
    "b3_flexible_long_nr30": Bounds(1e-4, 1e-5, 1e-2, 1e-3, 1),
    # odd Nr, N = 2, Re = 0.2, 2e4
    "c_odd_nr7": Bounds(1e-10, 1e-12, 1e-8, 1e-7, 1),
    # even Nr, 5e3
    "c_even_nr6": Bounds(1e-9, 1e-12, 1e-8, 1e-7, 1),
    # one rod, N = 3: bit for bit (1e-14 allowed)
    "d_single_nr1": Bounds(1e-14, 1e-14, 1e-14, 1e-14, 101),
}

#: the cases made with two LAPACKs, held to their inter-LAPACK spread (README, Cases)
SPREAD_CASES = ["e_odd_nr5_n3", "f_odd_nr9_n2", "g_stiff_nr15", "h_nr3_n3", "i_buckle_nr21"]

#: cases whose fibre buckles from rest, seeded by round-off (no round-off window)
BUCKLES_FROM_REST = ("i_buckle_nr21",)

#: what the book pages state (book/errata_rodchain.md, book/rodchain.md): the largest
#: deviation over the windows of all cases but BUCKLES_FROM_REST, rounded up to one
#: significant digit; ``spread_p``: the same for the listing's own inter-LAPACK spread
BOOK_BOUNDS = {"p": 4e-7, "u": 4e-5, "rm": 2e-4, "spread_p": 3e-9}


def load(name: str) -> dict:
    with np.load(DATA / f"{name}.npz") as f:
        return {k: f[k] for k in f.files}


def listing_params(ref: dict, **change: float) -> RodChainParameters:
    params = RodChainParameters(
        Nr=int(ref["Nr"]), N=int(ref["N"]), Re=float(ref["Re"]),
        stiffness=float(ref["stiffness"]), t_end=float(ref["t_end"]), dt=float(ref["dt"]),
        save_every=int(ref["save_every"]))
    return dataclasses.replace(params, **change)


def run_case(ref: dict, **change: float):
    params = listing_params(ref, **change)
    assert params.n_steps == int(ref["n_steps"])
    return simulate(params, ref["p_initial"], listing_save_rows=True)


def run_with_listing_inputs(ref: dict) -> dict:
    """The kernels from the listing's own ``k_b``, ``k_t`` and normalised ``p0``, ``u0``
    (row 0 of the file): then only the constraint solve differs from the listing."""
    params = listing_params(ref)
    arrays = FibreArrays.allocate(params.Nr)
    constants = kernel_constants(params)
    constants[kernels.K_BEND] = ref["listing_k_b"]
    constants[kernels.K_TWIST] = ref["listing_k_t"]
    kernels.initialise(ref["p"][0, 0].copy(), ref["u"][0, 0].copy(), np.zeros(3),
                       arrays.state, params.kappa_hat, params.omega_inf, constants,
                       arrays.work)
    steps = save_steps(params, listing_save_rows=True)
    out = {k: np.empty((steps.size, params.Nr, 3)) for k in ("p", "u", "r")}
    out["rm"] = np.empty((steps.size, 3))
    failed = kernels.run(arrays.state, params.kappa_hat, params.omega_inf, constants, 1,
                         params.n_steps, steps, (out["p"], out["u"], out["r"], out["rm"]),
                         arrays.r_old, arrays.work)
    assert failed < 0
    return out


def deviation(ds, ref: dict, name: str) -> np.ndarray:
    """Per saved row, ``max |x - x_listing|`` over rods and components."""
    d = np.abs(np.asarray(ds[name]) - ref[name])
    return d.reshape(d.shape[0], -1).max(axis=1)


def window(ref: dict) -> np.ndarray:
    """Rows before the listing's fibre first buckles (end-to-end < BUCKLED 2 N Nr)."""
    buckled = ref["end_to_end_length"] < BUCKLED * 2 * int(ref["N"]) * int(ref["Nr"])
    first = int(np.argmax(buckled)) if buckled.any() else buckled.size
    return np.arange(buckled.size) < first


def spread_tolerance(ref: dict, name: str, rows: np.ndarray,
                     sources: tuple[str, ...] = ("lapack", "ulp")) -> float:
    """``SPREAD_FACTOR`` times the listing's largest spread over ``rows`` against itself:
    run with OpenBLAS (``"lapack"``) or with ``theta`` one ulp larger (``"ulp"``)."""
    spread = max(float(ref[f"{s}_spread_{name}"][rows].max()) for s in sources)
    return SPREAD_FACTOR * max(spread, SPREAD_FLOOR)


@pytest.fixture(scope="module")
def runs() -> dict:
    """Every case's data and this code's run of it, computed once."""
    out = {}
    for name in sorted(CASES) + SPREAD_CASES:
        ref = load(name)
        out[name] = ref, run_case(ref)
    return out


@pytest.fixture(scope="module")
def solve_only_runs() -> dict:
    """The spread cases run from the listing's own constants and start, computed once."""
    return {name: run_with_listing_inputs(load(name)) for name in SPREAD_CASES}


@pytest.mark.parametrize("name", sorted(CASES) + SPREAD_CASES)
def test_save_rows_are_the_listings(runs, name):
    ref, ds = runs[name]
    np.testing.assert_array_equal(ds.time.values, ref["time"])


@pytest.mark.parametrize("name", sorted(CASES))
def test_rod_directions(runs, name):
    ref, ds = runs[name]
    bounds = CASES[name]
    dp = deviation(ds, ref, "p")
    assert dp[:bounds.tight_rows].max() <= min(1e-12, bounds.p)
    assert dp.max() <= bounds.p, f"max |dp| = {dp.max():.3g}"


@pytest.mark.parametrize("name", sorted(CASES))
def test_end_to_end_vector(runs, name):
    ref, ds = runs[name]
    bound = CASES[name].end_to_end
    assert np.abs(ds.p_end_to_end.values - ref["p_end_to_end"]).max() <= bound
    np.testing.assert_allclose(ds.end_to_end_length.values, ref["end_to_end_length"],
                               rtol=0, atol=100 * bound)


@pytest.mark.parametrize("name", sorted(CASES))
def test_body_vectors_and_centres(runs, name):
    ref, ds = runs[name]
    bounds = CASES[name]
    assert deviation(ds, ref, "u").max() <= bounds.u
    assert deviation(ds, ref, "rm").max() <= bounds.rm
    # centres relative to the fibre centre carry p's error times the rod half-lengths
    shape = (ds.r.values - ds.rm.values[:, None, :]) - (ref["r"] - ref["rm"][:, None, :])
    assert np.abs(shape).max() <= 2 * int(ref["N"]) * int(ref["Nr"]) * bounds.p


def test_buckling_flip_agrees_tightly_until_the_buckle_amplifies_round_off(runs):
    """Before the strongly buckled phase the flip case agrees as the others do."""
    ref, ds = runs["b3_flexible_long_nr30"]
    before = window(ref)
    assert 80 < ref["time"][before][-1] < 87  # the flip at t ~ 85-90
    dp = deviation(ds, ref, "p")
    de = np.abs(ds.p_end_to_end.values - ref["p_end_to_end"]).max(axis=1)
    assert dp[before].max() <= 1e-8
    assert de[before].max() <= 1e-10
    assert deviation(ds, ref, "u")[before].max() <= 1e-5
    # the listing's fibre does buckle: its ends come within half a length of each other
    assert ref["end_to_end_length"][-1] < 0.5 * 2 * int(ref["N"]) * int(ref["Nr"])


@pytest.mark.parametrize("name", SPREAD_CASES)
@pytest.mark.parametrize("quantity", ["p", "u", "rm"])
def test_within_the_listings_own_lapack_spread(runs, name, quantity):
    """Inside the window this code is as close to the listing as the listing run with
    another LAPACK is to itself (times SPREAD_FACTOR)."""
    ref, ds = runs[name]
    rows = window(ref)
    assert rows.sum() >= 8
    measured = deviation(ds, ref, quantity)[rows].max()
    assert measured <= spread_tolerance(ref, quantity, rows), (
        f"{name}: max |d{quantity}| = {measured:.3g}, spread "
        f"{ref[f'lapack_spread_{quantity}'][rows].max():.3g}")


@pytest.mark.parametrize("name", SPREAD_CASES)
@pytest.mark.parametrize("quantity", ["p", "u", "rm"])
def test_with_the_listings_inputs_only_the_solve_differs(solve_only_runs, name, quantity):
    """Given the listing's k_b, k_t, p0 and u0, the kernels differ from the listing only in
    the constraint solve, and by as much as the listing with another LAPACK (whose only
    difference is the LU of the same solve) differs from itself."""
    ref = load(name)
    rows = window(ref)
    measured = deviation(solve_only_runs[name], ref, quantity)[rows].max()
    assert measured <= spread_tolerance(ref, quantity, rows, ("lapack",)), (
        f"{name}: max |d{quantity}| = {measured:.3g}")


@pytest.mark.parametrize("name", SPREAD_CASES)
def test_end_to_end_and_shape_of_the_spread_cases(runs, name):
    ref, ds = runs[name]
    rows = window(ref)
    tol = spread_tolerance(ref, "p", rows)
    assert np.abs(ds.p_end_to_end.values - ref["p_end_to_end"])[rows].max() <= tol
    shape = (ds.r.values - ds.rm.values[:, None, :]) - (ref["r"] - ref["rm"][:, None, :])
    assert np.abs(shape)[rows].max() <= 2 * int(ref["N"]) * int(ref["Nr"]) * tol


def test_a_fibre_buckling_from_rest_has_no_round_off_window():
    """A straight fibre under compression is an unstable equilibrium that round-off
    breaks: in ``i_buckle_nr21`` the listing run with another LAPACK or a one-ulp
    different start already differs from itself by more than 1e-6 in ``p`` while the
    fibre is still within 1 % of straight, before the window closes."""
    ref = load("i_buckle_nr21")
    rows = window(ref)
    assert 0 < rows.sum() < rows.size
    straight = ref["end_to_end_length"] >= 0.99 * 2 * int(ref["N"]) * int(ref["Nr"])
    for source in ("lapack", "ulp"):
        spread = ref[f"{source}_spread_p"]
        assert spread[rows & straight].max() > 1e-6
        assert spread[rows].max() > 1e3 * spread[1]


def test_a_change_beyond_round_off_fails_the_spread_tolerance():
    """The spread tolerance is not vacuous: in case ``e`` a relative 1e-8 change of the
    stiffness (``k_b`` and ``k_t`` both) takes the rod directions outside it."""
    ref = load("e_odd_nr5_n3")
    rows = window(ref)
    ds = run_case(ref, stiffness=float(ref["stiffness"]) * (1 + 1e-8))
    assert deviation(ds, ref, "p")[rows].max() > spread_tolerance(ref, "p", rows)


def latex(bound: float) -> str:
    """``4e-7`` as the pages write it, ``4\\times10^{-7}``."""
    exponent = math.floor(math.log10(bound) + 1e-9)
    return f"{round(bound / 10**exponent)}\\times10^{{{exponent}}}"


def round_up(x: float) -> float:
    """``x`` rounded up to one significant digit."""
    exponent = math.floor(math.log10(x))
    return math.ceil(x / 10**exponent - 1e-9) * 10**exponent


def test_the_book_states_the_measured_bounds(runs):
    """The bounds stated on the errata and rod-chain pages are the largest deviations over
    the windows of the cases (all but BUCKLES_FROM_REST), rounded up; the inter-LAPACK
    spread likewise."""
    kept = [n for n in runs if n not in BUCKLES_FROM_REST]
    measured = {q: max(deviation(runs[n][1], runs[n][0], q)[window(runs[n][0])].max()
                       for n in kept) for q in ("p", "u", "rm")}
    measured["spread_p"] = max(runs[n][0]["lapack_spread_p"][window(runs[n][0])].max()
                               for n in SPREAD_CASES if n in kept)
    for key, bound in BOOK_BOUNDS.items():
        assert math.isclose(round_up(measured[key]), bound), (key, measured[key])
    errata = (BOOK / "errata_rodchain.md").read_text(encoding="utf-8")
    rodchain = (BOOK / "rodchain.md").read_text(encoding="utf-8")
    for key, bound in BOOK_BOUNDS.items():
        assert latex(bound) in errata, key
    assert latex(BOOK_BOUNDS["p"]) in rodchain
