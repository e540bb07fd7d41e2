"""Layout of the ensembles: the sample, the fibres each variant runs, the shards."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fibrepro.config import deep_merge
from fibrepro.ensemble.design import (
    case_for,
    case_id,
    cases,
    ensemble_sections,
    initial_directions,
    shard_count,
    shard_fibres,
    simulated_fibres,
)
from fibrepro.sampling import MIRROR
from tests.ensemble.conftest import make_small_config


@pytest.mark.parametrize(("stiffness", "label"), [(2000.0, "2e3"), (2.0e5, "2e5"),
                                                   (25000.0, "2.5e4"), (1.0, "1e0"),
                                                   (1.25e-3, "1.25e-3")])
def test_case_labels(stiffness, label):
    assert case_id(stiffness) == label


def test_sample_is_seeded_and_mirror_paired(small_config):
    p = initial_directions(small_config)
    assert p.shape == (8, 3)
    np.testing.assert_array_equal(p, initial_directions(small_config))
    np.testing.assert_array_equal(p[4:], p[:4] @ MIRROR)
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), 1.0, atol=1e-15)
    other = deep_merge(small_config, {"ensembles": {"seed": 1}})
    assert not np.allclose(initial_directions(other), p)


def test_accept_reject_sampler_lies_on_the_thesis_grid(small_config):
    config = deep_merge(small_config, {"ensembles": {"sampler": "accept_reject"}})
    p = initial_directions(config)
    theta = np.arccos(np.clip(p[:4, 2], -1, 1))
    step = np.pi / 1999  # the 2000-node theta grid of App. B 2.2
    np.testing.assert_allclose(theta / step, np.round(theta / step), atol=1e-6)


@given(n_half=st.integers(2, 60), size=st.integers(1, 25), m_half=st.integers(1, 60),
       paired=st.booleans())
def test_shards_cover_the_simulated_fibres_once(n_half, size, m_half, paired):
    small_config = make_small_config()
    n = 2 * n_half
    m = min(2 * m_half, n)
    config = deep_merge(small_config, {"ensembles": {
        "n_fibres": n, "shard_size": size, "mirror_pairs": paired,
        "cases": [{"stiffness": 1.0e4, "thesis_dt": 1e-3, "thesis_fibres": m}]}})
    case = cases(config)[0]
    for variant in ("thesis", "corrected"):
        sim = simulated_fibres(config, variant, case)
        got = np.concatenate([shard_fibres(config, variant, case, k)
                              for k in range(shard_count(config, variant, case))])
        np.testing.assert_array_equal(got, sim)
        assert len(set(sim.tolist())) == sim.size
    corrected = simulated_fibres(config, "corrected", case)
    thesis = simulated_fibres(config, "thesis", case)
    assert corrected.size == (n // 2 if paired else n)
    assert thesis.size == m
    if paired:  # the thesis variant runs whole mirror pairs
        half = thesis[: m // 2]
        np.testing.assert_array_equal(thesis[m // 2:], half + n // 2)


def test_unknown_case_and_shard_are_clear_errors(small_config):
    with pytest.raises(ValueError, match=r"no ensemble case '3e3'.*known: 2e3"):
        case_for(small_config, "3e3")
    case = case_for(small_config, "2e3")
    with pytest.raises(ValueError, match=r"shard must be an integer in \[0, 1\]"):
        shard_fibres(small_config, "corrected", case, 2)


def test_ensemble_sections_hold_one_case_and_the_constants_it_depends_on(ci_config):
    names = [c.name for c in cases(ci_config)]
    edited = deep_merge(ci_config, {"rod_chain": {"variants": ["thesis"]},
                                    "ensembles": {"source": "another note"}})
    edited["ensembles"]["cases"] = [{**c, "thesis_dt": 0.5 * c["thesis_dt"]} if k else c
                                    for k, c in enumerate(edited["ensembles"]["cases"])]
    first = ensemble_sections(ci_config, names[0])
    assert first["ensembles"]["cases"] == [ci_config["ensembles"]["cases"][0]]
    assert set(first["rod_chain"]) == {"N", "Re", "nu", "dt"}
    # editing another case, the variants or a note leaves this ensemble's sections alone
    assert ensemble_sections(edited, names[0]) == first
    assert ensemble_sections(edited, names[1]) != ensemble_sections(ci_config, names[1])
    with pytest.raises(ValueError, match=r"no ensemble case '3e3'.*known: " + names[0]):
        ensemble_sections(ci_config, "3e3")
