"""Tensor models: Jeffery limits, a second integrator, Jeffery's sampled fibres."""

import numpy as np
import pytest
from scipy.linalg import expm

from fibrepro.flow import rate_of_strain, simple_shear_gradient, vorticity_tensor
from fibrepro.orientation_models import closures as cl
from fibrepro.orientation_models import states as s
from fibrepro.orientation_models import tensor_models as tm

KAPPA = simple_shear_gradient(1.0)
LAM = (30.0**2 - 1) / (30.0**2 + 1)
T = np.linspace(0.0, 30.0, 31)
A0 = np.array([[0.5, 0.1, 0.05], [0.1, 0.3, 0.0], [0.05, 0.0, 0.2]])


@pytest.mark.parametrize("model, params", [
    ("folgar_tucker", {"C_I": 0.0}),
    ("rsc", {"C_I": 0.0, "kappa_rsc": 1.0}),
    ("strautins_latz", {"k_bend": 0.0, "C_I": 0.0})])
@pytest.mark.parametrize("closure", ["hybrid", "ibof"])
def test_reduces_to_jeffery(model, params, closure):
    ref = tm.integrate("jeffery", A0, T, KAPPA, LAM, closure)
    a = tm.integrate(model, A0, T, KAPPA, LAM, closure, **params)
    assert np.abs(a - ref).max() < 1e-7


def test_rsc_with_kappa_one_is_folgar_tucker():
    ref = tm.integrate("folgar_tucker", A0, T, KAPPA, LAM, "ibof", C_I=0.01)
    a = tm.integrate("rsc", A0, T, KAPPA, LAM, "ibof", C_I=0.01, kappa_rsc=1.0)
    assert np.abs(a - ref).max() < 1e-7


def test_straight_bead_rods_follow_jeffery_with_quadratic_closure():
    """B = -A stays so under the quadratic closure: the bending term never acts (the two
    runs differ by the integrator's error only: 3e-5 at rtol 1e-8, 2e-7 at 1e-12)."""
    tol = {"rtol": 1e-12, "atol": 1e-14}
    ref = tm.integrate("jeffery", A0, T, KAPPA, LAM, "quadratic", **tol)
    a = tm.integrate("strautins_latz", A0, T, KAPPA, LAM, "quadratic", k_bend=5.0, **tol)
    assert np.abs(a - ref).max() < 2e-6
    bent = tm.integrate("strautins_latz", A0, T, KAPPA, LAM, "ibof", k_bend=5.0)
    assert np.abs(bent - tm.integrate("jeffery", A0, T, KAPPA, LAM, "ibof")).max() > 1e-4


def test_folgar_tucker_steady_state_is_isotropic_without_flow():
    a = tm.integrate("folgar_tucker", A0, np.array([0.0, 50.0]), np.zeros((3, 3)), LAM,
                     "ibof", C_I=0.1)
    # no flow: gamma = 0, so nothing moves (the diffusion scales with the shear rate)
    assert np.abs(a[-1] - A0).max() < 1e-12
    b = tm.integrate("folgar_tucker", A0, np.array([0.0, 200.0]), KAPPA, 0.0, "ibof",
                     C_I=0.1)
    # lam = 0 (spheres): rotation plus diffusion relaxes to isotropy
    assert np.abs(b[-1] - s.isotropic_a2()).max() < 1e-6


@pytest.mark.parametrize("model, params", [("jeffery", {}), ("rsc", {"C_I": 0.01,
                                                                     "kappa_rsc": 0.3}),
                                           ("strautins_latz", {"k_bend": 0.5})])
def test_second_integrator(model, params):
    a = tm.integrate(model, A0, T, KAPPA, LAM, "ibof", rtol=1e-10, atol=1e-12, **params)
    b = tm.integrate_rk4(model, A0, T, KAPPA, LAM, "ibof", steps_per_interval=20, **params)
    assert np.abs(a - b).max() < 1e-7


def test_exact_closure_reproduces_jefferys_fibres():
    """From isotropy, Jeffery's fibres are p = B p0 / |B p0| with B = expm((W + lam D) t),
    an angular central Gaussian: the tensor equation with the exact closure gives its a2."""
    t = np.linspace(0.0, 20.0, 11)
    a = tm.integrate("jeffery", s.isotropic_a2(), t, KAPPA, LAM, "exact")
    G = vorticity_tensor(KAPPA) + LAM * rate_of_strain(KAPPA)
    for tk, ak in zip(t, a, strict=True):
        B = expm(G * tk)
        c, R = np.linalg.eigh(B @ B.T)
        ref = R @ np.diag(cl.acg_a2_eigenvalues(1.0 / c)) @ R.T
        assert np.abs(ak - ref).max() < 1e-6


@pytest.mark.parametrize("kwargs, match", [
    ({"C_I": -0.1}, "C_I must be finite and >= 0"),
    ({"C_I": 0.0, "kappa_rsc": 0.0}, r"kappa_rsc must lie in \(0, 1\]")])
def test_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        tm.integrate("rsc", A0, T, KAPPA, LAM, "ibof", **kwargs)


def test_bad_model_and_lambda():
    with pytest.raises(ValueError, match="unknown model"):
        tm.integrate("ard", A0, T, KAPPA, LAM, "ibof")
    with pytest.raises(ValueError, match=r"lam must lie in \[-1, 1\]"):
        tm.integrate("jeffery", A0, T, KAPPA, 1.5, "ibof")
    with pytest.raises(ValueError, match="takes parameters"):
        tm.integrate("jeffery", A0, T, KAPPA, LAM, "ibof", C_I=0.1)


def test_strautins_latz_bending_against_the_bead_rod_vector_equations():
    """Without flow the bead-rod's vector equations (Strautins & Latz 2007: each rod
    turns by -k (q - (p.q) p) towards the other's opposite) close exactly for fibres that
    all share one opening angle, so the tensor model must follow them. With the rods
    p, q = cos(alpha) e1 +- sin(alpha) e2 (both labellings, so B = <pq> is symmetric and
    C = <p> = <q>), c = p.q = cos(2 alpha) obeys dc/dt = -2 k (1 - c^2), solved by
    c = tanh(atanh(c0) - 2 k t); then A = diag(cos^2, sin^2, 0), B = diag(cos^2, -sin^2, 0)
    and C = cos(alpha) e1 in closed form."""
    from scipy.integrate import solve_ivp

    k, c0 = 0.7, 0.2
    t = np.linspace(0.0, 2.0, 9)

    def state(c):
        cos2, sin2 = (1.0 + c) / 2.0, (1.0 - c) / 2.0
        return {"A": np.diag([cos2, sin2, 0.0]), "B": np.diag([cos2, -sin2, 0.0]),
                "C": np.array([np.sqrt(cos2), 0.0, 0.0])}

    def rhs(_t, y):
        r = tm.strautins_latz_rate({"A": y[:9].reshape(3, 3), "B": y[9:18].reshape(3, 3),
                                    "C": y[18:]}, np.zeros((3, 3)), LAM,
                                   cl.closure("ibof", checked=False), k_bend=k)
        return np.concatenate([r["A"].ravel(), r["B"].ravel(), r["C"]])

    s0 = state(c0)
    y0 = np.concatenate([s0["A"].ravel(), s0["B"].ravel(), s0["C"]])
    sol = solve_ivp(rhs, (0.0, t[-1]), y0, t_eval=t, rtol=1e-11, atol=1e-13)
    for tk, y in zip(t, sol.y.T, strict=True):
        ref = state(np.tanh(np.arctanh(c0) - 2.0 * k * tk))
        assert np.abs(y[:9] - ref["A"].ravel()).max() < 1e-8
        assert np.abs(y[9:18] - ref["B"].ravel()).max() < 1e-8
        assert np.abs(y[18:] - ref["C"]).max() < 1e-8
    assert ref["B"][1, 1] < -0.9                     # it did straighten
