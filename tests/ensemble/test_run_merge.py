"""Shards and their merge: features, mirror completion, the halving, damaged shards."""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.artifacts import ArtifactError, write_dataset
from fibrepro.config import deep_merge
from fibrepro.ensemble.design import case_for, initial_directions, shard_count
from fibrepro.ensemble.merge import merge_shards
from fibrepro.ensemble.run import _corrected_fibre, frame_times, rod_centres, run_shard
from fibrepro.rodchain.simulate import RodChainUnstable
from fibrepro.sampling import MIRROR
from fibrepro.shapes import end_to_end


def _shards(config, variant, name, folder):
    case = case_for(config, name)
    return [write_dataset(run_shard(config, variant, case, k, progress=False),
                          folder / f"{variant}_{name}_{k}.nc")
            for k in range(shard_count(config, variant, case))], case


def test_rod_centres_are_the_chain_of_the_kernels():
    rng = np.random.default_rng(0)
    p = rng.normal(size=(7, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    r = rod_centres(p, 1.0)
    # consecutive rods share a joint: head of rod i = tail of rod i + 1
    np.testing.assert_allclose(r[:-1] + p[:-1], r[1:] - p[1:], atol=1e-14)
    _, length = end_to_end(r, p, 1)
    R = (r[-1] + p[-1]) - (r[0] - p[0])
    np.testing.assert_allclose(length, np.linalg.norm(R))


def test_mirror_completion_equals_running_the_mirrored_fibres(small_config, tmp_path):
    """The merge's images against simulations started from the mirrored directions."""
    paths, case = _shards(small_config, "corrected", "2e3", tmp_path)
    merged = merge_shards(paths, small_config, "corrected", case)
    assert merged.sizes["fibre"] == 8 and merged.attrs["paired"] == 1
    p0 = initial_directions(small_config)
    t = frame_times(small_config)
    for k in (4, 6):
        feats, _ = _corrected_fibre(small_config, case, p0[k], t, k)
        m = merged.sel(fibre=k)
        np.testing.assert_allclose(m.p_end_to_end.values, feats["p_end_to_end"], atol=1e-9)
        np.testing.assert_allclose(m.A_over_L.values, feats["A_over_L"], atol=1e-9)
        np.testing.assert_allclose(m.p0.values, p0[k], atol=0)
        np.testing.assert_allclose(m.p0.values, p0[k - 4] @ MIRROR, atol=0)
        bent = feats["A_over_L"] > 1e-6
        np.testing.assert_allclose(np.cos(m.beta.values[bent]), np.cos(feats["beta"][bent]),
                                   atol=1e-6)
        np.testing.assert_allclose(np.sin(m.beta.values[bent]), np.sin(feats["beta"][bent]),
                                   atol=1e-6)


def test_shards_do_not_depend_on_the_thread_count(small_config):
    case = case_for(small_config, "2e3")
    one = run_shard(small_config, "thesis", case, 0, threads=1, progress=False)
    two = run_shard(small_config, "thesis", case, 0, threads=2, progress=False)
    for name in ("p_end_to_end", "A_over_L", "beta", "end_to_end_length"):
        np.testing.assert_array_equal(one[name].values, two[name].values)


def test_unstable_fibres_are_rerun_at_half_the_step(small_config):
    """At 2e5 the explicit scheme is stable at 1e-3, not at 4e-3: two halvings."""
    config = deep_merge(small_config, {"ensembles": {"t_end": 5.0, "cases": [
        {"stiffness": 2.0e5, "thesis_dt": 4.0e-3, "thesis_fibres": 2}]}})
    ds = run_shard(config, "thesis", case_for(config, "2e5"), 0, progress=False)
    assert set(ds.dt.values.tolist()) <= {1.0e-3, 2.0e-3}
    assert 1.0e-3 in ds.dt.values
    assert np.all(np.isfinite(ds.p_end_to_end.values))


def test_a_fibre_unstable_after_the_halvings_names_itself(small_config):
    config = deep_merge(small_config, {"ensembles": {"t_end": 5.0, "cases": [
        {"stiffness": 2.0e5, "thesis_dt": 2.0e-2, "thesis_fibres": 2}]}})
    with pytest.raises(RodChainUnstable, match=r"fibre 0: .*unstable"):
        run_shard(config, "thesis", case_for(config, "2e5"), 0, progress=False)


def test_a_corrupt_shard_is_named_deleted_and_then_regenerated(small_config, tmp_path):
    paths, case = _shards(small_config, "thesis", "2e3", tmp_path)
    data = paths[1].read_bytes()
    paths[1].write_bytes(data[: len(data) // 3])
    with pytest.raises(ArtifactError, match=f"{paths[1].name}.*deleted: rerun snakemake"):
        merge_shards(paths, small_config, "thesis", case)
    assert not paths[1].exists()


def test_a_shard_of_another_configuration_is_refused(small_config, tmp_path):
    paths, case = _shards(small_config, "thesis", "2e3", tmp_path)
    other = deep_merge(small_config, {"ensembles": {"seed": 7}})
    with pytest.raises(ArtifactError, match="does not belong to this ensemble: its "
                                            "config_sha256"):
        merge_shards(paths, other, "thesis", case)
    with pytest.raises(ArtifactError, match="expected 3 shards, got 2"):
        merge_shards(paths[:2], small_config, "thesis", case)
    with pytest.raises(ArtifactError, match="its variant is 'thesis'"):
        merge_shards(paths[:2], small_config, "corrected", case)


def test_bad_arguments_are_clear_errors(small_config):
    case = case_for(small_config, "2e3")
    with pytest.raises(ValueError, match="variant must be 'thesis' or 'corrected'"):
        run_shard(small_config, "listing", case, 0)
    with pytest.raises(ValueError, match="threads must be an integer >= 1"):
        run_shard(small_config, "thesis", case, 0, threads=0)
