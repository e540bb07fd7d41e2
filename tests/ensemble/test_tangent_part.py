"""The part's stiffness with the waviness from the rod tangents: it is the sine model's
when the tangent integrals are the sine's closed forms, and it differs when they are not."""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.ensemble.statistics import part_stiffness
from fibrepro.micromechanics.hsiao_daniel import waviness_integrals
from tests.ensemble.test_statistics import MATERIALS, _ensemble


def _with_integrals(ds, A_over_L):
    w = waviness_integrals(2 * np.pi * A_over_L)
    for k in ("I1", "I3", "I5", "I6", "I8"):
        ds[f"tangent_{k}"] = (("time", "fibre"), getattr(w, k))
    return ds


def test_closed_form_integrals_give_the_sine_model():
    ds = _ensemble(np.random.default_rng(5), 40, frames=2)
    ds = _with_integrals(ds, ds.A_over_L.values)
    sine = part_stiffness(ds, MATERIALS, 30.0, 4, "sine")
    tangent = part_stiffness(ds, MATERIALS, 30.0, 4, "tangent")
    for c in ("E11", "E22", "nu12"):
        np.testing.assert_allclose(tangent["wavy"][0][c], sine["wavy"][0][c], rtol=1e-12)
        np.testing.assert_allclose(tangent["wavy_leave_out"][c], sine["wavy_leave_out"][c],
                                   rtol=1e-12)


def test_a_wavier_shape_than_the_fit_lowers_e11_and_bad_choice_is_named():
    ds = _ensemble(np.random.default_rng(6), 40, frames=1, wavy=0.0)
    ds = _with_integrals(ds, np.full(ds.A_over_L.shape, 0.1))  # tangents see A/L = 0.1
    sine = part_stiffness(ds, MATERIALS, 30.0, 4, "sine")
    tangent = part_stiffness(ds, MATERIALS, 30.0, 4, "tangent")
    assert np.all(tangent["wavy"][0]["E11"] < sine["wavy"][0]["E11"])
    np.testing.assert_allclose(sine["wavy"][0]["E11"], sine["straight"][0]["E11"], rtol=1e-12)
    with pytest.raises(ValueError, match="wavy_from"):
        part_stiffness(ds, MATERIALS, 30.0, 4, "cosine")
