"""Closures of a4: defining limits, the published IBOF table, sampled distributions."""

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
            "hybrid": {"isotropic", "aligned"},
            "ibof": {"isotropic", "aligned", "planar"},
            "exact": {"isotropic", "aligned", "planar"}}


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


def test_ibof_table_shape_and_against_ibof_paper_property():
    """The transcribed table: 3 x 21, and exact at isotropy to round-off (a fit would be
    off at 1e-3 with one mistyped digit in the leading coefficients)."""
    assert cl.IBOF_COEFFICIENTS.shape == (3, 21)
    tampered = cl.IBOF_COEFFICIENTS.copy()
    tampered[0, 1] *= 1.001
    II, III = np.array(1.0 / 3.0), np.array(1.0 / 27.0)
    b_ok = cl.ibof_coefficients(II, III)
    saved = cl.IBOF_COEFFICIENTS.copy()
    try:
        cl.IBOF_COEFFICIENTS[:] = tampered
        b_bad = cl.ibof_coefficients(II, III)
    finally:
        cl.IBOF_COEFFICIENTS[:] = saved
    assert abs(b_bad[2] - b_ok[2]) > 1e-3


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
    with pytest.raises(ValueError, match=r"unknown closure 'orf'.*known: linear"):
        cl.closure("orf")
