"""Closures of a4: defining limits, the published IBOF table, sampled distributions."""

from itertools import permutations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrepro.orientation import orientation_tensor2, orientation_tensor4
from fibrepro.orientation_models import closures as cl
from fibrepro.orientation_models import states as s

STATES = {"isotropic": (s.isotropic_a2(), s.isotropic_a4()),
          "aligned": (s.aligned_a2((1, 2, 2)), s.aligned_a4((1, 2, 2))),
          "planar": (s.planar_random_a2((0, 1, 0)), s.planar_random_a4((0, 1, 0)))}

#: which closure is exact in which state (from each closure's construction)
EXACT_IN = {"linear": {"isotropic"}, "quadratic": {"aligned"},
            "hybrid": {"isotropic", "aligned"}, "ibof": {"isotropic"}, "orf": set(),
            "exact": {"isotropic", "aligned", "planar"}}
#: where a fitted closure is close but not exact: the largest component error allowed
#: (Chung & Kwon's IBOF is fitted, not constrained, in the aligned and planar states;
#: ORF is a fit everywhere)
NEAR_IN = {"ibof": {"aligned": 1e-3, "planar": 1e-4},
           "orf": {"isotropic": 2e-3, "aligned": 1.3e-2, "planar": 5e-3}}


def _random_a2(rng):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    mu = rng.dirichlet(np.ones(3))
    return q @ np.diag(mu) @ q.T


@pytest.mark.parametrize("name", list(cl.CLOSURES))
@pytest.mark.parametrize("state", list(STATES))
def test_defining_limits(name, state):
    a2, a4 = STATES[state]
    err = np.abs(cl.closure(name)(a2) - a4).max()
    if state in EXACT_IN[name]:
        assert err < 1e-8
    elif state in NEAR_IN.get(name, {}):
        assert 1e-8 < err < NEAR_IN[name][state]
    else:
        assert err > 1e-2   # not exact there: the test would notice a wrong table


def test_reference_states_are_sample_moments():
    """The builders against the moments of large samples of the same distributions."""
    rng = np.random.default_rng(3)
    v = rng.normal(size=(200000, 3))
    p = v / np.linalg.norm(v, axis=1, keepdims=True)
    assert np.abs(orientation_tensor4(p) - s.isotropic_a4()).max() < 3e-3
    phi = rng.uniform(0, 2 * np.pi, 200000)
    q = np.stack([np.cos(phi), np.zeros_like(phi), np.sin(phi)], axis=1)
    assert np.abs(orientation_tensor2(q) - s.planar_random_a2((0, 1, 0))).max() < 3e-3
    assert np.abs(orientation_tensor4(q) - s.planar_random_a4((0, 1, 0))).max() < 3e-3


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
@pytest.mark.parametrize("name", list(cl.CLOSURES))
def test_contraction_and_symmetry(name, seed):
    """a_ijkk = a_ij; full symmetry except for a_ij a_kl (quadratic, and so hybrid)."""
    a2 = _random_a2(np.random.default_rng(seed))
    a4 = cl.closure(name)(a2)
    assert np.abs(np.trace(a4, axis1=-2, axis2=-1) - a2).max() < 1e-9
    if name not in ("quadratic", "hybrid"):
        assert np.abs(a4 - s.symmetrize4(a4)).max() < 1e-12


def _jeffery_states(n=25):
    """a2 of Jeffery's fibres (ar = 100) in simple shear from isotropy, strains 0.5 .. 30:
    angular central Gaussians, whose a4 the exact closure gives (checked by sampling)."""
    from scipy.linalg import expm

    from fibrepro.flow import rate_of_strain, simple_shear_gradient, vorticity_tensor
    K = simple_shear_gradient(1.0)
    lam = (100.0**2 - 1) / (100.0**2 + 1)
    G = vorticity_tensor(K) + lam * rate_of_strain(K)
    for t in np.linspace(0.5, 30.0, n):
        B = expm(G * t)
        c, R = np.linalg.eigh(B @ B.T)
        yield R @ np.diag(cl.acg_a2_eigenvalues(1.0 / c)) @ R.T


def _worst_against_exact(name):
    return max(np.abs(cl.closure(name)(a2) - cl.exact_closure(a2)).max()
               for a2 in _jeffery_states())


def test_symmetrize4_is_the_mean_over_the_24_index_orders():
    """The one-product symmetrizer against the definition, written out with transposes."""
    t = np.random.default_rng(3).normal(size=(2, 3, 3, 3, 3))
    mean = sum(np.transpose(t, (0, *(1 + k for k in perm)))
               for perm in permutations(range(4))) / 24.0
    np.testing.assert_allclose(s.symmetrize4(t), mean, rtol=0, atol=1e-15)


def test_fitted_closures_against_the_exact_closure_on_jefferys_fibres():
    """An independent reference for the transcribed tables: along Jeffery's shear flow
    the exact closure is known; the fitted closures must be close to it and much closer
    than the hybrid. Chung & Kwon's IBOF is off by 1.7e-3 at most, ORF by 1.2e-2, the
    hybrid by 7.5e-2; the constant of b3 off by 1 % puts IBOF 1e-2 off."""
    assert _worst_against_exact("ibof") < 2.5e-3
    assert _worst_against_exact("orf") < 1.5e-2
    assert _worst_against_exact("hybrid") > 5e-2
    saved = cl.IBOF_COEFFICIENTS.copy()
    try:
        cl.IBOF_COEFFICIENTS[0, 0] *= 1.01           # the constant of b3
        assert _worst_against_exact("ibof") > 5e-3
    finally:
        cl.IBOF_COEFFICIENTS[:] = saved


#: Tucker's closeA4.m (Fiber-Orientation-Tools, case 'F') lists the ORF fit for all six
#: principal components; the last three, a_2233, a_3311, a_1122, over the same monomials
#: (1, mu1, mu1^2, mu2, mu2^2, mu1 mu2), are not used by :func:`orf_closure`, which
#: derives them from a_ijkk = a_ij
ORF_FITTED_OFF_DIAGONAL = np.array([
    [-0.146365, 0.407381, -0.262545, 0.902623, -0.765861, -0.996765],
    [-0.082617, 0.646735, -0.559003, 0.357952, -0.288046, -0.822991],
    [0.021654, -0.017978, 0.003702, 0.011208, -0.030219, 0.451773]])


def test_orf_normalisation_against_the_fitted_off_diagonal_table():
    for mu1, mu2 in [(0.4, 0.35), (0.5, 0.3), (0.7, 0.2), (0.9, 0.06), (0.5, 0.5)]:
        mu = np.array([mu1, mu2, 1.0 - mu1 - mu2])
        a4 = cl.orf_closure(np.diag(mu))
        mono = np.array([1.0, mu1, mu1**2, mu2, mu2**2, mu1 * mu2])
        fitted = ORF_FITTED_OFF_DIAGONAL @ mono
        ours = np.array([a4[1, 1, 2, 2], a4[2, 2, 0, 0], a4[0, 0, 1, 1]])
        assert np.abs(ours - fitted).max() < 5e-6    # the table's rounding to 1e-6


def test_orf_is_rotation_covariant_and_sorts_the_eigenvalues():
    rng = np.random.default_rng(11)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    mu = np.array([0.2, 0.7, 0.1])                   # unsorted on purpose
    a4 = cl.orf_closure(q @ np.diag(mu) @ q.T)
    back = np.einsum("pi,qj,rk,sl,pqrs->ijkl", q, q, q, q, a4)
    ref = cl.orf_closure(np.diag(mu))
    assert np.abs(back - ref).max() < 1e-12
    c = cl.ORF_COEFFICIENTS
    m = np.array([1.0, 0.7, 0.49, 0.2, 0.04, 0.14])
    assert abs(ref[1, 1, 1, 1] - c[0] @ m) < 1e-12   # the largest eigenvalue gets row 1


def test_exact_closure_against_sampled_acg():
    """A sampled angular central Gaussian (p = B x / |B x|): its a4 is the exact closure of
    its a2 within the sampling error, and the R_D eigenvalues match the sample a2."""
    rng = np.random.default_rng(7)
    B = np.array([[2.0, 0.3, 0.0], [0.0, 1.0, 0.2], [0.1, 0.0, 0.4]])
    x = rng.normal(size=(400000, 3)) @ B.T
    p = x / np.linalg.norm(x, axis=1, keepdims=True)
    a2, a4 = orientation_tensor2(p), orientation_tensor4(p)
    se = np.std(np.einsum("ni,nj,nk,nl->nijkl", p, p, p, p), axis=0) / np.sqrt(len(p))
    err = np.abs(cl.exact_closure(a2) - a4)
    assert np.all(err < 5 * se + 1e-6)
    c = np.linalg.eigvalsh(B @ B.T)
    mu = cl.acg_a2_eigenvalues(1.0 / c)
    assert np.allclose(np.sort(mu), np.linalg.eigvalsh(a2), atol=5e-3)
    for name in ("quadratic", "hybrid"):   # the approximate closures are visibly off here
        assert np.abs(cl.closure(name)(a2) - a4).max() > 10 * se.max()


def test_acg_quadrature_against_rd_identity():
    """sum_j a_iijj = a_ii: the trapezoidal a4 against Carlson's R_D, two methods."""
    x = np.array([0.05, 1.0, 20.0])
    a4p = cl.acg_a4_principal(x)
    assert np.allclose(a4p.sum(axis=1), cl.acg_a2_eigenvalues(x), atol=1e-12)


@pytest.mark.parametrize("bad, field", [
    (np.eye(3), "unit trace"), (np.diag([1.2, -0.2, 0.0]), "eigenvalues"),
    (np.array([[0.5, 0.1, 0], [0, 0.5, 0], [0, 0, 0]]), "symmetric"),
    (np.ones((3, 2)) / 3, "shape")])
def test_bad_a2_is_named(bad, field):
    with pytest.raises(ValueError, match=f"a2 .*{field}|a2 must have {field}"):
        cl.ibof_closure(bad)


def test_unknown_closure():
    with pytest.raises(ValueError, match=r"unknown closure 'ort'.*known: linear"):
        cl.closure("ort")
