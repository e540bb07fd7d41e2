"""Limit cases and thermodynamic admissibility of the Tandon-Weng lamina.

Independent arguments, not outputs of the code under test:
- Hill (1964): for continuous aligned fibres with equal phase Poisson ratios the
  longitudinal modulus is exactly the rule of mixtures, E11 = Vf Ef + (1 - Vf) Em; the
  long-fibre limit of Tandon-Weng must reach it.
- A positive-definite transversely isotropic compliance needs E11, E22, G12, G23 > 0,
  -1 < nu23 < 1 - 2 nu12^2 E22/E11 and |nu12| < sqrt(E11/E22) (e.g. Christensen,
  Mechanics of Composite Materials, Ch. 4).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fibrepro.micromechanics import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_compliance,
    transversely_isotropic_stiffness,
)

lamina = st.fixed_dictionaries(
    dict(
        Ef=st.floats(1.0, 1000.0),
        nu_f=st.floats(-0.5, 0.49),
        Em=st.just(1.0),
        nu_m=st.floats(-0.5, 0.49),
        Vf=st.floats(1e-4, 0.7),
        ar=st.floats(np.log(1.01), np.log(1e5)).map(np.exp),
    )
)


@pytest.mark.parametrize("Vf", [0.03, 0.3, 0.6])
def test_long_fibres_reach_hills_rule_of_mixtures(Vf):
    c = tandon_weng_constants(Constituents(Ef=100.0, nu_f=0.3, Em=1.0, nu_m=0.3, Vf=Vf, ar=1e6))
    assert c.E11 == pytest.approx(Vf * 100.0 + (1 - Vf) * 1.0, rel=1e-6)


def test_e11_plateau_with_aspect_ratio():
    ar = np.geomspace(1e3, 1e6, 4)
    c = tandon_weng_constants(Constituents(Ef=100.0, nu_f=0.3, Em=1.0, nu_m=0.35, Vf=0.03, ar=ar))
    steps = np.abs(np.diff(c.E11)) / c.E11[1:]
    assert np.all(steps < 2e-2) and np.all(np.diff(steps) < 0)  # converging, not drifting


@given(lamina)
def test_lamina_is_admissible(params):
    c = tandon_weng_constants(Constituents(**params))
    for name in ("E11", "E22", "G12", "G23"):
        assert getattr(c, name) > 0, name
    assert -1.0 < c.nu23 < 1.0 - 2.0 * c.nu12**2 * c.E22 / c.E11
    assert abs(c.nu12) < np.sqrt(c.E11 / c.E22)
    for matrix in (transversely_isotropic_stiffness(c), transversely_isotropic_compliance(c)):
        np.testing.assert_allclose(matrix, matrix.T, rtol=1e-12, atol=0)
        assert np.linalg.eigvalsh(matrix).min() > 0
