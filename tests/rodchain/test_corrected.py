"""Variant "corrected": each fix against its argument, and against the thesis variant.

(a) twist: the signed twist of rod i relative to the parallel-transported body vector of
rod i - 1; (b) centre: the centre of mass driven by the total hydrodynamic force;
(c) angles: atan2, no guards; (d) u0: a mirror-symmetric default body vector. The
mirror-symmetry and in-plane tests of both variants are in ``test_symmetry.py``, the
constants of Eqs. 2.77-2.80 in ``test_equations.py``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fibrepro.rodchain import (
    RodChainParameters,
    RodChainUnstable,
    initial_vectors,
    kernels,
    simulate,
    simulate_ensemble,
    symmetric_body_vector,
)
from fibrepro.rodchain.parameters import FIXES
from fibrepro.rodchain.simulate import initialise

M = np.diag([1.0, -1.0, 1.0])  # the mirror x2 -> -x2
TILTED = [0.5, 0.5, 1 / math.sqrt(2)]


def rotation(axis, angle: float) -> np.ndarray:
    """Rotation matrix about ``axis`` (normalised here) by ``angle``, right-handed."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def unit(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return x / np.linalg.norm(x)


def perpendicular(p: np.ndarray, x: np.ndarray) -> np.ndarray:
    return unit(x - (x @ p) * p)


def twist(p: np.ndarray, u: np.ndarray) -> np.ndarray:
    theta = np.empty(p.shape[0])
    kernels.twist_angles(np.ascontiguousarray(p), np.ascontiguousarray(u), theta)
    return theta


def torques(p, u, fixes, k_b=2.0, k_t=3.0):
    """``(Tb, Tt)`` of the kernels for the given fixes (joint rows ``0 .. Nr``)."""
    Nr = p.shape[0]
    Tb, Tt = np.zeros((Nr + 1, 3)), np.zeros((Nr + 1, 3))
    zeros = np.zeros((Nr, 3))
    chain = (np.ascontiguousarray(p), np.ascontiguousarray(u), zeros, zeros, zeros)
    kernels.rod_loads_variant(chain, np.zeros((3, 3)), np.zeros(3), 1.0, k_b, k_t,
                              "twist" in fixes, "angles" in fixes,
                              (zeros.copy(), zeros.copy(), Tb, Tt))
    return Tb, Tt


def random_chain(rng: np.random.Generator, Nr: int, bend: float = 0.3):
    """A bent, twisted chain: unit ``p``, unit ``u`` normal to ``p``."""
    p = np.array([0.3, -0.5, 0.8]) + bend * rng.normal(size=(Nr, 3)).cumsum(axis=0)
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    u = np.array([perpendicular(q, rng.normal(size=3)) for q in p])
    return p, u


# ------------------------------------------------------------------ (a) twist
@given(seed=st.integers(0, 2**32 - 1), bend=st.floats(0.0, 3.0),
       phi=st.floats(-3.1, 3.1))
def test_twist_angle_recovers_a_constructed_twist(seed, bend, phi):
    """Rod i = rod i - 1 swung by the minimal rotation, then twisted by phi: angle = phi.

    The frames are built with rotation matrices, independently of the kernel's
    transport formula; any bend up to 3 rad, any twist in (-pi, pi).
    """
    rng = np.random.default_rng(seed)
    p0 = unit(rng.normal(size=3))
    u0 = perpendicular(p0, rng.normal(size=3))
    axis = perpendicular(p0, rng.normal(size=3))  # normal to p0: a pure swing
    swing = rotation(axis, bend)
    p1 = swing @ p0
    u1 = rotation(p1, phi) @ swing @ u0
    theta = twist(np.array([p0, p1]), np.array([u0, u1]))
    assert theta[1] == pytest.approx(phi, abs=1e-12)


def test_twist_angle_is_invariant_under_a_common_rotation_and_odd_under_a_mirror():
    rng = np.random.default_rng(1)
    for _ in range(20):
        p, u = random_chain(rng, 8)
        theta = twist(p, u)
        Q = rotation(rng.normal(size=3), rng.uniform(0, 2 * math.pi))
        np.testing.assert_allclose(twist(p @ Q.T, u @ Q.T), theta, rtol=0, atol=2e-15)
        np.testing.assert_array_equal(twist(p @ M, u @ M), -theta)
        # the sign of a body vector is immaterial
        np.testing.assert_allclose(twist(p, -u), theta, rtol=0, atol=1e-15)


def test_pure_twist_of_a_straight_fibre_is_restored_by_the_corrected_torque_only():
    """Straight along x1, rod 1 turned by +0.3 rad about x1: torque -k_t 0.3 x1 on rod 1.

    Rod i gets ``Tt[i] - Tt[i+1]`` (Eq. 2.78): rod 1 is turned back, rod 0 forward, no
    net torque. The listing's angle, ``asin |u_{i-1} . p_i|``, is blind to pure twist.
    """
    e1 = np.array([1.0, 0.0, 0.0])
    p = np.tile(e1, (3, 1))
    u = np.array([[0, 1, 0], [0, math.cos(0.3), math.sin(0.3)],
                  [0, math.cos(0.3), math.sin(0.3)]])
    np.testing.assert_allclose(twist(p, u), [0, 0.3, 0], atol=1e-15)
    k_t = 3.0
    _, Tt = torques(p, u, {"twist", "angles"}, k_t=k_t)
    on_rod = Tt[:-1] - Tt[1:]
    np.testing.assert_allclose(on_rod, [[k_t * 0.3, 0, 0], [-k_t * 0.3, 0, 0], [0, 0, 0]],
                               atol=1e-15)
    assert on_rod[1] @ e1 < 0  # restoring: opposes the twist of rod 1
    for fixes in (set(), {"angles"}):  # the listing's angle, acos or atan2 form
        np.testing.assert_array_equal(torques(p, u, fixes)[1], 0.0)


def test_pure_bending_with_untwisted_frames_has_no_twist():
    """A planar bend whose body vectors are carried along (no twist): corrected gives 0.

    With ``u`` in the bending plane the listing's angle equals the bending angle, so the
    listing applies a twisting torque ``k_t theta_b`` to a fibre that is not twisted.
    """
    bends = np.array([0.0, 0.2, -0.1, 0.35, 0.05])
    angles = np.cumsum(bends)
    e2 = np.array([0.0, 1.0, 0.0])
    p = np.array([rotation(e2, a) @ [1.0, 0.0, 0.0] for a in angles])
    for u0 in ([0.0, 0.0, 1.0], e2, unit([0.0, 1.0, 1.0])):  # in plane, normal, between
        u = np.array([rotation(e2, a) @ u0 for a in angles])
        np.testing.assert_allclose(twist(p, u), 0.0, atol=1e-15)
        _, Tt = torques(p, u, {"twist", "angles"})
        np.testing.assert_allclose(Tt, 0.0, atol=1e-14)
    u = np.array([rotation(e2, a) @ [0.0, 0.0, 1.0] for a in angles])
    _, Tt = torques(p, u, set(), k_t=1.0)
    np.testing.assert_allclose(np.linalg.norm(Tt[1:-1], axis=1), np.abs(bends[1:]), atol=1e-12)


def twisted_straight_fibre(fixes, Nr=6):
    """Straight fibre along x1 in fluid at rest, joints twisted by 0.2 rad each."""
    params = RodChainParameters(Nr=Nr, N=1, Re=0.1, stiffness=2e3, dt=1e-3, t_end=1.0,
                                kappa=((0, 0, 0), (0, 0, 0), (0, 0, 0)))
    e1 = np.array([1.0, 0.0, 0.0])
    arrays, constants = initialise(params, e1, np.array([0.0, 1.0, 0.0]), fixes=fixes)
    for i in range(Nr):
        arrays.u[i] = rotation(e1, 0.2 * i) @ [0.0, 1.0, 0.0]
    kernels.rod_loads_variant((arrays.p, arrays.u, arrays.omega, arrays.r, arrays.v),
                              params.kappa_hat, params.omega_inf, 1.0, constants[kernels.K_BEND],
                              constants[kernels.K_TWIST], "twist" in fixes, "angles" in fixes,
                              (arrays.Fh, arrays.Th, arrays.Tb, arrays.Tt))
    return params, arrays, constants


@pytest.mark.parametrize("variant", ["thesis", "corrected"])
def test_a_twisted_straight_fibre_untwists_only_in_the_corrected_variant(variant):
    fixes = RodChainParameters(variant=variant).fixes
    params, arrays, constants = twisted_straight_fibre(fixes)
    start = np.abs(twist(arrays.p, arrays.u)).sum()
    for _ in range(params.n_steps):
        kernels.step(arrays.state, params.kappa_hat, params.omega_inf, constants,
                     arrays.r_old, arrays.work)
    end = np.abs(twist(arrays.p, arrays.u)).sum()
    np.testing.assert_allclose(arrays.p, np.tile([1.0, 0, 0], (6, 1)), atol=1e-15)  # straight
    if variant == "corrected":
        assert start == pytest.approx(1.0) and end < 1e-3 * start
    else:
        assert end == pytest.approx(start, rel=1e-12)  # no torque at all


def test_body_vectors_stay_unit_and_normal_to_their_rods():
    """Corrected: |u| = 1 and u . p = 0 at round-off; the listing's loses u . p = 0."""
    base = dict(Nr=12, stiffness=2e3, t_end=10.0, save_every=100)
    drift = {}
    for variant in ("thesis", "corrected"):
        ds = simulate(RodChainParameters(**base, variant=variant), TILTED)
        u, p = ds.u.values, ds.p.values
        assert np.abs(np.linalg.norm(u, axis=-1) - 1).max() < 1e-15
        drift[variant] = np.abs(np.einsum("tij,tij->ti", u, p)).max()
    assert drift["corrected"] < 1e-15
    assert drift["thesis"] > 1e-6


# ------------------------------------------------------------------ (b) centre
def flexible_in_plane(variant: str, **kw):
    """The Fig. 3.2b setting: Nr = 30, E/(eta gamma_dot) = 2e3, p0 = x1, buckles."""
    params = RodChainParameters(**{**dict(Nr=30, N=1, Re=0.1, stiffness=2e3, dt=1e-3,
                                          t_end=40.0, save_every=100, variant=variant), **kw})
    return simulate(params, [1.0, 0.0, 0.0])


def test_centre_of_mass_stays_put_where_the_listings_centre_runs_away():
    """p0 = x1, 2e3, t = 40: the listing's rm reaches |rm| ~ 2.5e4 radii; the centre of
    mass of the corrected fibre, started at the origin where the fluid is at rest,
    stays there to round-off while the fibre buckles."""
    thesis, corrected = flexible_in_plane("thesis"), flexible_in_plane("corrected")
    assert np.linalg.norm(thesis.rm.values, axis=1).max() > 1e4
    assert np.linalg.norm(corrected.rm.values, axis=1).max() < 1e-12
    # rm is the centre of mass: the mean of the rod centres
    np.testing.assert_allclose(corrected.r.values.mean(axis=1), corrected.rm.values, atol=1e-12)
    # and the fibre did buckle
    assert corrected.end_to_end_length.values.min() < 20


def test_the_listings_centre_drift_is_a_step_size_artefact():
    """The listing's rm increments are shape changes, not shape changes times dt, so its
    drift doubles when dt is halved (t = 20, before the out-of-plane drift): no limit."""
    drift = {}
    for dt in (1e-3, 5e-4):
        ds = flexible_in_plane("thesis", dt=dt, t_end=20.0, save_every=round(0.1 / dt))
        drift[dt] = float(np.linalg.norm(ds.rm.values[-1]))
    assert drift[1e-3] > 1.0
    assert drift[5e-4] / drift[1e-3] == pytest.approx(2.0, rel=0.02)


def centre_recurrence(x3: float, gamma: float, dt: float, n: int) -> np.ndarray:
    """x1 of the centre of mass, discrete: v += dt gamma (x3 - v), x1 += dt v."""
    v = x1 = 0.0
    out = [0.0]
    for _ in range(n):
        v = v + dt * (gamma * (x3 - v))
        x1 = x1 + dt * v
        out.append(x1)
    return np.array(out)


def test_an_offset_fibre_is_carried_by_the_local_flow():
    """Centre started at x3 = 5 (fluid velocity 5 x1 there): the corrected centre of mass
    accelerates to the local flow at the rate 6 N pi/(2 N Re) = 3 pi / Re and keeps its
    x2 and x3, whatever the fibre's shape does; the listing's rm is not advected."""
    params = RodChainParameters(Nr=12, stiffness=2e3, t_end=3.0, save_every=10,
                                variant="corrected")
    ds = simulate(params, [0.5, 0.5, -1 / math.sqrt(2)], centre=[0.0, 0.0, 5.0])
    rm = ds.rm.values
    gamma = 6 * params.N * params.translational_prefactor
    assert gamma == pytest.approx(3 * math.pi / params.Re)
    x1 = centre_recurrence(5.0, gamma, params.dt, params.n_steps)[ds.step.values]
    np.testing.assert_allclose(rm[:, 0], x1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rm[:, 1:], [[0.0, 5.0]] * len(rm), rtol=0, atol=1e-13)
    t = ds.time.values  # the continuous solution, to O(dt)
    exact = 5.0 * (t - (1 - np.exp(-gamma * t)) / gamma)
    np.testing.assert_allclose(rm[:, 0], exact, rtol=0, atol=2 * 5.0 * params.dt)
    np.testing.assert_allclose(ds.r.values.mean(axis=1), rm, atol=1e-12)
    thesis = simulate(dataclasses.replace(params, variant="thesis"),
                      [0.5, 0.5, -1 / math.sqrt(2)], centre=[0.0, 0.0, 5.0])
    assert np.abs(thesis.rm.values[:, 0]).max() < 0.1 < 0.5 * rm[-1, 0]


def test_centre_fix_leaves_the_shape_dynamics_unchanged():
    """With finite-difference rod velocities the centre fix changes where the fibre is,
    not how it moves about its centre: the uniform parts of Fh and v cancel in get_X.

    With the other fixes on (well-conditioned angles) ``p`` and ``u`` agree to a few
    ulps; with the listing's acos angles, to the ~1e-9 to which acos amplifies the
    round-off of the shifted positions (see ``test_listing.py``).
    """
    base = dict(Nr=12, stiffness=2e3, t_end=5.0, save_every=100)
    for others, p_tol, u_tol in (({"twist", "angles"}, 1e-14, 1e-14), (set(), 1e-8, 1e-7)):
        a = simulate(RodChainParameters(**base), TILTED, fixes=others)
        b = simulate(RodChainParameters(**base), TILTED, fixes=others | {"centre"})
        np.testing.assert_allclose(b.p.values, a.p.values, rtol=0, atol=p_tol)
        np.testing.assert_allclose(b.u.values, a.u.values, rtol=0, atol=u_tol)
        assert np.abs(b.rm.values - a.rm.values).max() > 1e-7  # the centres do differ


def test_rod_velocities_average_to_the_centre_of_mass_velocity():
    """Corrected kernel state: mean of the finite-difference v is vm, mean of r is rm."""
    params = RodChainParameters(Nr=9, stiffness=2e3, t_end=1.0, variant="corrected")
    p0, u0 = initial_vectors(TILTED, symmetric_u0=True)
    arrays, constants = initialise(params, p0, u0, centre=np.array([1.0, -2.0, 3.0]))
    for _ in range(500):
        kernels.step(arrays.state, params.kappa_hat, params.omega_inf, constants,
                     arrays.r_old, arrays.work)
    np.testing.assert_allclose(arrays.v.mean(axis=0), arrays.vm, rtol=0, atol=1e-10)
    np.testing.assert_allclose(arrays.r.mean(axis=0), arrays.rm, rtol=0, atol=1e-13)
    np.testing.assert_allclose(arrays.vm, params.kappa_hat @ arrays.rm, rtol=0, atol=1e-12)
    # joints shared
    p, r = arrays.p, arrays.r
    np.testing.assert_allclose(r[:-1] + p[:-1], r[1:] - p[1:], atol=1e-13)


def test_an_unstable_centre_of_mass_step_is_caught():
    """3 pi dt / Re = 3.1 > 2: the explicit centre-of-mass relaxation is unstable while the
    rotation (3 pi dt / (4 Re) = 0.8) is not; the slip check stops the run."""
    prm = RodChainParameters(Nr=1, Re=0.003, dt=1e-3, t_end=5.0, save_every=100)
    simulate(prm, TILTED, centre=[0.0, 0.0, 1.0])  # thesis: no centre dynamics
    with pytest.raises(RodChainUnstable, match="slip"):
        simulate(prm, TILTED, centre=[0.0, 0.0, 1.0], fixes={"centre"})
    ok = dataclasses.replace(prm, Re=0.01)  # 3 pi dt / Re = 0.94
    ds = simulate(ok, TILTED, centre=[0.0, 0.0, 1.0], fixes={"centre"})
    assert ds.rm.values[-1, 0] == pytest.approx(5.0, abs=0.02)


# ------------------------------------------------------------------ (c) angles
def test_bending_torque_is_accurate_and_smooth_down_to_zero_angle():
    """|Tb| = k_b theta for theta from 1e-12 to 2 rad with atan2 (relative error < 1e-14);
    the listing's acos loses digits as eps / theta^2 and its 10-eps guard returns zero
    torque below theta ~ 6.7e-8. Parallel rods give exactly zero, no NaN."""
    k_b = 2.0
    e1 = np.array([1.0, 0.0, 0.0])
    worst = {"atan2": 0.0, "acos": 0.0}
    for theta in np.geomspace(1e-12, 2.0, 60):
        p = np.array([e1, [math.cos(theta), math.sin(theta), 0.0]])
        u = np.array([[0.0, 0.0, 1.0]] * 2)
        for name, fixes in (("atan2", {"angles"}), ("acos", set())):
            Tb, _ = torques(p, u, fixes, k_b=k_b)
            assert Tb[1, 0] == 0 and Tb[1, 1] == 0  # along -x3
            worst[name] = max(worst[name], abs(-Tb[1, 2] / (k_b * theta) - 1))
    assert worst["atan2"] < 1e-14
    assert worst["acos"] == 1.0  # zeroed by the guard at small angles
    # at 1e-5 rad, above the guard, acos is off by ~1e-6 relative
    p = np.array([e1, [math.cos(1e-5), math.sin(1e-5), 0.0]])
    Tb, _ = torques(p, np.array([[0.0, 0.0, 1.0]] * 2), set(), k_b=1.0)
    assert 1e-9 < abs(-Tb[1, 2] / 1e-5 - 1) < 1e-4
    Tb, Tt = torques(np.array([e1, e1]), np.array([[0.0, 1.0, 0.0]] * 2), set(FIXES))
    assert np.all(Tb == 0) and np.all(Tt == 0)


# ------------------------------------------------------------------ (d) u0
def test_symmetric_default_body_vector():
    rng = np.random.default_rng(2)
    for p in [unit(x) for x in rng.normal(size=(200, 3))] + [np.array([0.0, 1.0, 0.0]),
                                                            np.array([0.0, -1.0, 0.0])]:
        u = symmetric_body_vector(p)
        assert abs(np.linalg.norm(u) - 1) < 1e-15 and abs(u @ p) < 1e-15
        mirrored = symmetric_body_vector(M @ p)
        assert min(np.abs(mirrored - M @ u).max(), np.abs(mirrored + M @ u).max()) < 1e-15
    # in the shear plane: e2, the plane's normal
    for angle in np.linspace(0, 2 * math.pi, 7):
        p = np.array([math.cos(angle), 0.0, math.sin(angle)])
        np.testing.assert_array_equal(symmetric_body_vector(p), [0.0, 1.0, 0.0])
    # the listing's [1, 1, 1] x p0 is not mirror-covariant
    p = unit(TILTED)
    _, u = initial_vectors(p)
    _, u_m = initial_vectors(M @ p)
    assert min(np.abs(u_m - M @ u).max(), np.abs(u_m + M @ u).max()) > 0.1


def test_corrected_variant_uses_the_symmetric_default():
    prm = RodChainParameters(Nr=4, stiffness=2e4, t_end=0.01, save_every=5,
                             variant="corrected")
    ds = simulate(prm, [1.0, 0.0, 0.0])
    np.testing.assert_array_equal(ds.u.values[0], np.tile([0.0, 1.0, 0.0], (4, 1)))
    ds = simulate(dataclasses.replace(prm, variant="thesis"), [1.0, 0, 0])
    np.testing.assert_allclose(ds.u.values[0], np.tile([0, 1, -1] / np.sqrt(2), (4, 1)),
                               atol=1e-16)


# ------------------------------------------------------------------ plumbing
def test_variants_fixes_and_bad_fixes():
    assert RodChainParameters(variant="thesis").fixes == frozenset()
    assert RodChainParameters(variant="corrected").fixes == frozenset(FIXES)
    prm = RodChainParameters(Nr=4, stiffness=2e4, t_end=0.01, save_every=5)
    with pytest.raises(ValueError, match="unknown fixes"):
        simulate(prm, [1, 0, 0], fixes={"twist", "gravity"})
    with pytest.raises(ValueError, match="centre"):
        simulate(prm, [1, 0, 0], centre=[0, 0])
    ds = simulate(prm, [1, 0, 0], fixes="twist")
    assert ds.attrs["fixes"] == "twist" and ds.attrs["variant"] == "thesis"
    ds = simulate(dataclasses.replace(prm, variant="corrected"), [1, 0, 0])
    assert ds.attrs["fixes"] == "twist,centre,angles,u0"
    assert ds.rm.attrs["long_name"] == "fibre centre of mass"


def test_corrected_ensemble_equals_single_runs_and_takes_centres():
    prm = RodChainParameters(Nr=8, stiffness=5e3, t_end=0.6, save_every=100,
                             variant="corrected")
    p0 = np.array([TILTED, [1, 0, 0], [0, 0.6, 0.8]])
    centres = np.array([[0, 0, 0], [1, 2, 3], [0, 0, -4.0]])
    ens = simulate_ensemble(prm, p0, centre=centres)
    for f, p in enumerate(p0):
        one = simulate(prm, p, centre=centres[f])
        for name in ("p", "u", "r", "rm"):
            np.testing.assert_array_equal(ens[name].values[f], one[name].values, err_msg=name)
    with pytest.raises(ValueError, match="centre"):
        simulate_ensemble(prm, p0, centre=centres[:2])
