"""The accepted range of every public function of fibrepro.orientation_models: answers at
its edges, a clear error naming the field just beyond them."""

import numpy as np
import pytest

from fibrepro.flow import simple_shear_gradient
from fibrepro.orientation_models import closures as cl
from fibrepro.orientation_models import fitting as fit
from fibrepro.orientation_models import states as s
from fibrepro.orientation_models import tensor_models as tm

K = simple_shear_gradient(1.0)
A0 = s.isotropic_a2()
T = np.array([0.0, 1.0])
IBOF = cl.closure("ibof", checked=False)


@pytest.mark.parametrize(("call", "words"), [
    (lambda: s.symmetrize4(np.zeros((3, 3, 3))), r"shape \(\.\.\., 3, 3, 3, 3\)"),
    (lambda: s.symmetrize4(np.zeros((3, 3, 3, 3)) + 1j), "complex number"),
    (lambda: s.planar_random_a2((0, 0, 0)), "normal must be a finite non-zero 3-vector"),
    (lambda: s.aligned_a4((1, np.nan, 0)), "direction must be a finite non-zero"),
    (lambda: s.check_a2(np.full((3, 3), np.nan)), "a2 must be finite"),
    (lambda: cl.ibof_coefficients(0.34, 0.0), r"II must lie in \[0, 0.333333\]"),
    (lambda: cl.ibof_coefficients(0.2, -1e-3), r"III must lie in \[0, 0.037037\]"),
    (lambda: cl.ibof_coefficients(np.inf, 0.0), "II must be finite"),
    (lambda: cl.acg_a2_eigenvalues([1.0, 0.0, 2.0]), "x must be > 0"),
    (lambda: cl.acg_a2_eigenvalues([1.0, 2.0]), r"x must have shape \(\.\.\., 3\)"),
    (lambda: cl.acg_a4_principal(np.ones((2, 3))), r"x must have shape \(3,\)"),
    (lambda: cl.closure(3), "closure must be a name"),
    (lambda: cl.orf_closure(np.eye(3)), "a2 must have unit trace"),
    (lambda: cl.exact_closure(np.diag([1.1, -0.1, 0.0])), "a2 must have eigenvalues"),
    (lambda: tm.jeffery_rate(A0, np.ones((2, 2)), 0.5, IBOF), r"kappa must have shape"),
    (lambda: tm.jeffery_rate(A0, np.full((3, 3), np.inf), 0.5, IBOF), "kappa must be finite"),
    (lambda: tm.jeffery_rate(np.ones(3), K, 0.5, IBOF), r"a2 must have shape"),
    (lambda: tm.folgar_tucker_rate(A0, K, 0.5, IBOF, C_I=np.nan), "C_I must be finite"),
    (lambda: tm.rsc_rate(A0, K, 0.5, IBOF, kappa_rsc=1.5), r"kappa_rsc must lie in"),
    (lambda: tm.strautins_latz_rate({"A": A0, "B": -A0}, K, 0.5, IBOF), r"missing \['C'\]"),
    (lambda: tm.strautins_latz_rate({"A": A0, "B": -A0, "C": np.zeros(2)}, K, 0.5, IBOF),
     r"state C must have shape"),
    (lambda: tm.strautins_latz_rate({"A": A0, "B": -A0, "C": np.zeros(3)}, K, 0.5, IBOF,
                                    k_bend=-1.0), "k_bend must be finite and >= 0"),
    (lambda: tm.integrate("jeffery", A0, [1.0, 1.0], K, 0.5, "ibof"), "increasing times"),
    (lambda: tm.integrate("jeffery", A0, [0.0, np.inf], K, 0.5, "ibof"), "finite"),
    (lambda: tm.integrate("jeffery", A0, T, K, 0.5, "ibof", rtol=0.0), r"rtol must lie"),
    (lambda: tm.integrate("jeffery", A0, T, K, 0.5, "ibof", method="euler"),
     "method must be one of RK45"),
    (lambda: tm.integrate("jeffery", A0, T, K, 0.5, "ort"), "unknown closure 'ort'"),
    (lambda: tm.integrate_rk4("jeffery", A0, T, K, 0.5, "ibof", steps_per_interval=0),
     "steps_per_interval must be an integer >= 1"),
    (lambda: tm.integrate_rk4("jeffery", A0, [1.0, 0.0], K, 0.5, "ibof"),
     "increasing times"),
    (lambda: fit.fit_model("ard", T, np.stack([A0, A0]), np.stack([[A0, A0]] * 2), K, 0.5,
                           "ibof"), "unknown model 'ard'"),
    (lambda: fit.fit_model("jeffery", T, np.stack([A0, A0]), np.stack([[A0, A0]] * 2), K,
                           0.5, "ibof"), "has no parameter to fit"),
    (lambda: fit.fit_model("folgar_tucker", [0.0], A0[None], np.stack([[A0]] * 2), K, 0.5,
                           "ibof"), "one time per frame"),
    (lambda: fit.fit_model("folgar_tucker", T, np.stack([A0, A0]), np.stack([[A0, A0]] * 2),
                           K, 0.5, "ibof", rtol=0.1), r"rtol must lie in \(0, 1e-2\]"),
])
def test_refused_by_name(call, words):
    with pytest.raises(ValueError, match=words):
        call()


def test_edges_are_accepted():
    """The edges themselves: the invariants' corners (aligned: II = III = 0; isotropic:
    1/3, 1/27), lam = +-1, C_I = 0, kappa_rsc = 1, one RK4 step."""
    for II, III in ((0.0, 0.0), (1.0 / 3.0, 1.0 / 27.0)):
        assert np.all(np.isfinite(cl.ibof_coefficients(II, III)))
    for lam in (-1.0, 1.0):
        r = tm.rsc_rate(A0, K, lam, IBOF, C_I=0.0, kappa_rsc=1.0)
        assert np.abs(np.trace(r)) < 1e-12          # d(tr a)/dt = 0
    a = tm.integrate_rk4("jeffery", A0, T, K, 1.0, "ibof", steps_per_interval=1)
    assert a.shape == (2, 3, 3) and abs(np.trace(a[-1]) - 1.0) < 1e-12
    assert np.isclose(cl.acg_a2_eigenvalues([1e-8, 1.0, 1e8]).sum(), 1.0)
