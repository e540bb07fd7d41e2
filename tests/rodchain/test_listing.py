"""The numba "thesis" variant reproduces Appendix A's own output (run in GNU Octave).

The reference data in ``tests/data/rodchain_listing/`` (see its README) are the listing's
saved rows. Agreement is to round-off, but "round-off" here has a size that depends on
the case, for reasons that lie in the listing's formulas and in the dynamics, not in this
code:

* The bending and twisting angles are ``acos`` of a dot product close to 1; for an angle
  ``theta`` a one-ulp change of the dot product changes ``theta`` by ``eps / theta``, a
  relative ``eps / theta^2``. In the stiff fibre (``E/(eta gamma_dot) = 2e5``) the joint
  angles are ~1e-5 rad, so the torques carry relative round-off ~1e-6. The only
  difference in the inputs of the two programs is the constraint solve (block Thomas here,
  LAPACK's LU in Octave, equal to ~1e-16 relative); once it reaches ``p`` at the ulp
  level, the torques differ at ~1e-7 relative and excite the fibre's (weakly damped)
  bending oscillations at ~1e-8 in ``p``. The difference then stays at that level: it
  does not grow, and it cancels in the end-to-end vector. Before it happens (the first
  few hundred steps) the two agree to ~1e-15. Flexible fibres bend more and agree better.
* A fibre buckling in the compressional quadrant amplifies any difference, exponentially
  while it is strongly bent: in ``b3`` (the flip at t ~ 85-90) from ~1e-9 to ~4e-5 over
  three flow units; in ``b2`` (compressed from the start) to ~4e-7 before it decays again.
  ``b3`` is compared tightly before the buckle and loosely over all rows, ``b2`` loosely.
* ``u`` spins about ``p`` at a rate set by differences of nearly equal twisting torques
  (the same ``acos``), and the fibre centre ``rm`` is advanced by the mean of
  finite-difference velocities, a discrete double integral of the shape changes
  (Appendix A, main code): both integrate the torque round-off in time and drift apart
  linearly. Neither feeds back into ``p`` (``rm`` does not at all; ``u`` only through the
  small twist), so they get looser bounds; the centres relative to ``rm`` get ``p``'s.

With one rod there is no constraint solve and no angle: the two programs agree bit for bit.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fibrepro.rodchain import RodChainParameters, simulate

DATA = Path(__file__).resolve().parent.parent / "data" / "rodchain_listing"

#: case -> (bound on |p - p_listing| over all rows, bound on the end-to-end vector,
#:          bound on u, bound on rm, rows with the tight bound 1e-12 on p)
CASES = {
    # rigid (2e5), Nr = 10, p0 ~ x1: agreement ~1e-17 until t ~ 0.26, then ~3e-8 (see above)
    "a_rigid_nr10": (1e-7, 1e-10, 1e-4, 1e-4, 4),
    # flexible (2e3), Nr = 30, p0 = (1/2, 1/2, 1/sqrt 2), t = 20
    "b_flexible_nr30": (2e-8, 1e-10, 1e-6, 1e-5, 1),
    # flexible (2e3), Nr = 30, p0 = (1/2, 1/2, -1/sqrt 2): compressed while it flips over in
    # the first flow unit; the compression amplifies the difference to ~4e-7 at t ~ 0.5,
    # after which it decays to ~1e-9
    "b2_compressive_nr30": (1e-6, 1e-8, 1e-4, 1e-3, 1),
    # as b to t = 90, through the buckling flip at t ~ 85-90 (end-to-end length 60 -> 27):
    # there the buckled shape amplifies the difference ~100-fold per flow unit, from 1e-9
    # at t = 87 to 4e-5 at t = 90 (chaotic amplification; see the windowed test below)
    "b3_flexible_long_nr30": (1e-4, 1e-5, 1e-2, 1e-3, 1),
    # odd Nr, N = 2, Re = 0.2, 2e4
    "c_odd_nr7": (1e-10, 1e-12, 1e-8, 1e-7, 1),
    # even Nr, 5e3
    "c_even_nr6": (1e-9, 1e-12, 1e-8, 1e-7, 1),
    # one rod, N = 3: bit for bit (1e-14 allowed)
    "d_single_nr1": (1e-14, 1e-14, 1e-14, 1e-14, 101),
}


def load(name: str) -> dict:
    with np.load(DATA / f"{name}.npz") as f:
        return {k: f[k] for k in f.files}


def run_case(ref: dict):
    params = RodChainParameters(
        Nr=int(ref["Nr"]), N=int(ref["N"]), Re=float(ref["Re"]),
        stiffness=float(ref["stiffness"]), t_end=float(ref["t_end"]), dt=float(ref["dt"]),
        save_every=int(ref["save_every"]))
    assert params.n_steps == int(ref["n_steps"])
    return simulate(params, ref["p_initial"], listing_save_rows=True)


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request):
    ref = load(request.param)
    return request.param, ref, run_case(ref)


def test_save_rows_are_the_listings(case):
    _, ref, ds = case
    np.testing.assert_array_equal(ds.time.values, ref["time"])


def test_rod_directions(case):
    name, ref, ds = case
    bound, _, _, _, tight_rows = CASES[name]
    dp = np.abs(ds.p.values - ref["p"]).max(axis=(1, 2))
    assert dp[:tight_rows].max() <= min(1e-12, bound)
    assert dp.max() <= bound, f"max |dp| = {dp.max():.3g}"


def test_end_to_end_vector(case):
    name, ref, ds = case
    _, bound, _, _, _ = CASES[name]
    assert np.abs(ds.p_end_to_end.values - ref["p_end_to_end"]).max() <= bound
    np.testing.assert_allclose(ds.end_to_end_length.values, ref["end_to_end_length"],
                               rtol=0, atol=100 * bound)


def test_body_vectors_and_centres(case):
    name, ref, ds = case
    p_bound, _, u_bound, rm_bound, _ = CASES[name]
    assert np.abs(ds.u.values - ref["u"]).max() <= u_bound
    assert np.abs(ds.rm.values - ref["rm"]).max() <= rm_bound
    # centres relative to the fibre centre carry p's error times the rod half-lengths
    shape = (ds.r.values - ds.rm.values[:, None, :]) - (ref["r"] - ref["rm"][:, None, :])
    assert np.abs(shape).max() <= 2 * int(ref["N"]) * int(ref["Nr"]) * p_bound


def test_buckling_flip_agrees_tightly_until_the_buckle_amplifies_round_off():
    """Before the strongly buckled phase (t <= 87) the flip case agrees as the others do."""
    ref = load("b3_flexible_long_nr30")
    ds = run_case(ref)
    before = ref["time"] <= 87.0
    dp = np.abs(ds.p.values - ref["p"]).max(axis=(1, 2))
    de = np.abs(ds.p_end_to_end.values - ref["p_end_to_end"]).max(axis=1)
    assert dp[before].max() <= 1e-8
    assert de[before].max() <= 1e-10
    assert np.abs(ds.u.values - ref["u"])[before].max() <= 1e-5
    # the listing's fibre does buckle: its ends come within half a length of each other
    assert ref["end_to_end_length"][-1] < 0.5 * 2 * int(ref["N"]) * int(ref["Nr"])
