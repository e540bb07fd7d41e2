"""Merge the shards of one ensemble into one artifact, checking that they belong together.

The merged artifact holds every fibre of the ensemble the variant covers, sorted by its
index in the sample. For the corrected variant with mirror pairs, the shards hold fibres
``0 .. n/2 - 1`` and the merge appends their x2-mirror images as fibres ``n/2 .. n - 1``:
the end-to-end vector ``(p1, p2, p3) -> (p1, -p2, p3)``, the waviness and length unchanged,
the plane angle ``beta -> -beta`` (mod 2 pi; :func:`fibrepro.sampling.mirror_angles`). That
this equals running the mirrored fibres is tested (``tests/ensemble/test_merge.py``).

A shard that is missing, unreadable, truncated, from another configuration or variant, or
holding other fibres than its place in the layout, stops the merge with an
:class:`~fibrepro.artifacts.ArtifactError` naming the file. An unreadable file is deleted
first, so that rerunning Snakemake regenerates exactly that shard.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.artifacts import ArtifactError, CorruptArtifactError, read_dataset
from fibrepro.config import section_hash
from fibrepro.ensemble.design import EnsembleCase, shard_count, shard_fibres
from fibrepro.ensemble.run import FRAME_VARIABLES, shard_settings
from fibrepro.sampling import MIRROR

__all__ = ["merge_shards", "mirror_completion"]


def _read_shard(path: Path) -> xr.Dataset:
    try:
        return read_dataset(path, FRAME_VARIABLES)
    except CorruptArtifactError as error:
        path.unlink(missing_ok=True)
        raise ArtifactError(f"{error}; the damaged shard {path} was deleted: rerun "
                            "snakemake to regenerate it") from error


def _check_shard(ds: xr.Dataset, path: Path, expected: Mapping[str, Any]) -> None:
    for key, want in expected.items():
        have = ds.attrs.get(key)
        if key == "numerical_settings":
            have = json.loads(have) if isinstance(have, str) else have
        if have != want:
            raise ArtifactError(f"shard {path} does not belong to this ensemble: its {key} is "
                                f"{have!r}, expected {want!r}; delete it and rerun snakemake")


def mirror_completion(ds: xr.Dataset, n_fibres: int) -> xr.Dataset:
    """``ds`` (fibres ``0 .. n/2 - 1``) followed by its mirror images ``n/2 .. n - 1``."""
    half = n_fibres // 2
    if not np.array_equal(ds.fibre.values, np.arange(half)):
        raise ArtifactError(f"mirror completion needs fibres 0..{half - 1}, got "
                            f"{ds.fibre.values[:5]}...")
    image = ds.copy(deep=True)
    m = xr.DataArray(np.diag(MIRROR), dims="xyz")
    image["p_end_to_end"] = ds.p_end_to_end * m
    image["p0"] = ds.p0 * m
    image["beta"] = xr.where(ds.beta > 0, 2 * np.pi - ds.beta, 0.0)
    image = image.assign_coords(fibre=ds.fibre + half)
    for name in ("p_end_to_end", "p0", "beta"):
        image[name].attrs = ds[name].attrs
    out = xr.concat([ds, image], dim="fibre")
    out["simulated"] = ("fibre", np.r_[np.ones(half, bool), np.zeros(half, bool)],
                        {"long_name": "simulated (else the mirror image of fibre - n/2)",
                         "units": "1"})
    out.fibre.attrs = ds.fibre.attrs
    return out


def merge_shards(paths: Sequence[str | Path], config: Mapping[str, Any], variant: str,
                 case: EnsembleCase) -> xr.Dataset:
    """The merged ensemble of ``variant`` at ``case`` from its shard files, in shard order."""
    count = shard_count(config, variant, case)
    if len(paths) != count:
        raise ArtifactError(f"{variant} {case.name}: expected {count} shards, got {len(paths)}")
    sections = {s: config[s] for s in ("rod_chain", "ensembles")}
    expected = {"variant": variant, "case": case.name, "config_sha256": section_hash(sections),
                "numerical_settings": shard_settings(config, variant, case)}
    shards = []
    for k, path in enumerate(map(Path, paths)):
        ds = _read_shard(path)
        _check_shard(ds, path, {**expected, "shard": k})
        want = shard_fibres(config, variant, case, k)
        if not np.array_equal(ds.fibre.values, want):
            raise ArtifactError(f"shard {path} holds fibres {ds.fibre.values[:5]}..., expected "
                                f"{want[:5]}...; delete it and rerun snakemake")
        shards.append(ds)
    merged = xr.concat(shards, dim="fibre", combine_attrs="drop_conflicts")
    ens = config["ensembles"]
    n, paired = int(ens["n_fibres"]), bool(ens["mirror_pairs"])
    if variant == "corrected" and paired:
        merged = mirror_completion(merged, n)
    else:
        merged["simulated"] = ("fibre", np.ones(merged.sizes["fibre"], bool),
                               {"long_name": "simulated (else a mirror image)", "units": "1"})
    merged = merged.sortby("fibre")
    merged.attrs = {k: v for k, v in shards[0].attrs.items() if k != "shard"}
    merged.attrs.update(paired=int(paired), n_shards=count)
    return merged
