"""Mirror symmetry x2 -> -x2 of the rod chain in simple shear, both variants.

The flow ``v1 = x3`` is unchanged by the mirror ``M = diag(1, -1, 1)``: ``M kappa M =
kappa``. The model's equations (Eqs. 2.73-2.82) are covariant under it if positions,
rod directions and forces transform as polar vectors (``x -> M x``) and angular
velocities and torques as axial ones (``w -> det(M) M w = -M w``). The body vector ``u``
is a material line of the rod, so it is a polar vector, ``u -> M u``; the mirror then
turns a right-handed frame ``(p, u, p x u)`` into a left-handed one, and a correct twist
angle must change sign (so that ``-k_t theta p``, an axial vector, becomes
``-M(-k_t theta p)``). ``u -> -M u`` is equally valid: the sign of ``u`` does not enter
any torque. Hence:

(i) a straight fibre starting in the shear plane (``p0`` in the x1-x3 plane) must stay
    in it, ``p_2 = 0`` for every rod, for all time, if its body vector is symmetric too
    (``u0 = +-e2``, its own mirror image up to sign);
(ii) the mirrored start ``(M p0, M u0)`` must give the mirrored trajectory
    ``(M p(t), M u(t), M r(t))``.

The corrected variant satisfies both exactly (bit for bit: every operation it performs
is covariant, and ``atan2`` is odd). The thesis variant fails both; the ablation tests
below apply its fixes one at a time to show what breaks each.
"""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.rodchain import RodChainParameters, initial_vectors, simulate

M = np.diag([1.0, -1.0, 1.0])
#: the buckling in-plane case of Fig. 3.2b: p0 = x1, Nr = 30, E/(eta gamma_dot) = 2e3
IN_PLANE = np.array([1.0, 0.0, 0.0])
#: slightly out of the shear plane, buckles in the compressional quadrant by t ~ 25
OFF_PLANE = np.array([1.0, 0.1, 0.0]) / np.linalg.norm([1.0, 0.1, 0.0])


def params(variant: str, t_end: float = 40.0) -> RodChainParameters:
    return RodChainParameters(Nr=30, N=1, Re=0.1, stiffness=2e3, dt=1e-3, t_end=t_end,
                              save_every=200, variant=variant)


def out_of_plane(ds) -> float:
    """max over the run and the rods of |p_2|."""
    return float(np.abs(ds.p.values[..., 1]).max())


def mirror_error(variant: str, p0, u0=None, fixes=None, t_end: float = 40.0):
    """max |p'(t) - M p(t)| (and for u, r, the end-to-end vector) between the run from
    (p0, u0) and the run from (M p0, M u0)."""
    prm = params(variant, t_end)
    if u0 is None:
        _, u0 = initial_vectors(p0, symmetric_u0=variant == "corrected")
    a = simulate(prm, p0, u0, fixes=fixes)
    b = simulate(prm, M @ p0, M @ u0, fixes=fixes)
    return {name: float(np.abs(b[name].values - a[name].values @ M).max())
            for name in ("p", "u", "r", "p_end_to_end")}, a


# ------------------------------------------------------------- (i) in plane
def test_corrected_fibre_starting_in_the_shear_plane_stays_in_it():
    """Corrected, default u0 = e2: p_2 = 0 exactly over 40 flow units while it buckles."""
    ds = simulate(params("corrected"), IN_PLANE)
    np.testing.assert_array_equal(ds.u.values[0], np.tile([0.0, 1.0, 0.0], (30, 1)))
    assert out_of_plane(ds) == 0.0
    assert ds.end_to_end_length.values.min() < 15  # it did buckle, in the plane


def test_thesis_fibre_starting_in_the_shear_plane_leaves_it():
    """Thesis variant (listing's u0 = [1,1,1] x p0, listing's twist): the buckled fibre
    turns fully out of the plane, |p_2| -> 1 by t = 40 (1.7e-3 at t = 26, 0.28 at 32)."""
    ds = simulate(params("thesis"), IN_PLANE)
    assert out_of_plane(ds) > 0.99
    early = ds.time.values <= 20.0
    assert 1e-5 < np.abs(ds.p.values[early][..., 1]).max() < 1e-3  # grows from the start


@pytest.mark.parametrize(
    "fixes, bound",
    [({"u0"}, 0.0),  # u0 = e2: the listing's twist torque vanishes identically
     ({"twist"}, 1e-13),  # a covariant twist: only round-off leaves the plane
     ({"centre"}, None), ({"angles"}, None)],  # neither helps
)
def test_thesis_plane_breaking_needs_both_its_u0_and_its_twist(fixes, bound):
    """Ablation: either the u0 fix or the twist fix alone keeps the thesis variant in the
    plane; so the drift needs both the listing's u0 and its twist formula. With u0 = e2
    the listing's angle asin|u_{i-1} . p_i| is zero for in-plane rods; with the listing's
    u0 = (0, 1, -1)/sqrt 2, which has a component in the plane, it is not."""
    ds = simulate(params("thesis"), IN_PLANE, fixes=fixes)
    if bound is None:
        assert out_of_plane(ds) > 0.9
    else:
        assert out_of_plane(ds) <= bound


# ------------------------------------------------------------- (ii) mirror
def test_corrected_mirrored_start_gives_the_mirrored_trajectory_exactly():
    """Both with u0' = M u0 and with each start's default u0 (which is -M u0 or M u0)."""
    errors, ds = mirror_error("corrected", OFF_PLANE)
    assert ds.end_to_end_length.values.min() < 20  # buckled: round-off would be amplified
    assert max(errors.values()) == 0.0
    prm = params("corrected")
    a, b = simulate(prm, OFF_PLANE), simulate(prm, M @ OFF_PLANE)
    np.testing.assert_array_equal(b.p.values, a.p.values @ M)
    np.testing.assert_array_equal(np.abs(b.u.values), np.abs(a.u.values @ M))


def test_thesis_mirrored_start_does_not_give_the_mirrored_trajectory():
    """Thesis variant with u0' = M u0 given explicitly: by t = 40 the rod directions of the
    two runs differ by ~1.9 (end-to-end vector 0.11), so the listing's equations are not
    mirror symmetric whatever u0 is. The cause is its twist angle, ``asin|u_{i-1}.p_i|``:
    never negative, it does not change sign under the mirror, so its torque
    ``-k_t theta p_i`` transforms as a polar vector where a torque must be axial."""
    errors, _ = mirror_error("thesis", OFF_PLANE)
    assert errors["p"] > 0.5 and errors["p_end_to_end"] > 0.05
    # before the buckle the asymmetry is small, but already there: the fibre tilting out
    # of the plane (1/2, 1/2, 1/sqrt 2) stays almost straight for 40 units
    errors, _ = mirror_error("thesis", np.array([0.5, 0.5, 2**-0.5]))
    assert 1e-5 < errors["p"] < 1e-3


@pytest.mark.parametrize("fixes, bound", [({"twist"}, 0.0), ({"twist", "angles"}, 0.0),
                                           ({"u0", "centre", "angles"}, None)])
def test_thesis_mirror_breaking_is_the_twist_formula(fixes, bound):
    """Ablation (u0' = M u0 explicit, so u0 plays no part): the twist fix alone restores
    the mirror symmetry exactly; all other fixes together do not."""
    errors, _ = mirror_error("thesis", OFF_PLANE, fixes=fixes)
    if bound is None:
        assert errors["p"] > 0.5
    else:
        assert errors["p"] <= bound
