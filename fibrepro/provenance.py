"""Provenance attributes stamped on every artifact: package version, git commit, config.

No time stamp is recorded, on purpose: the same inputs must give the same artifact.
"""

from __future__ import annotations

import json
import subprocess
from collections.abc import Mapping, Sequence
from functools import cache
from pathlib import Path
from typing import Any

from fibrepro import __version__
from fibrepro.config import section_hash

REPO_ROOT = Path(__file__).resolve().parent.parent


@cache
def git_commit(root: Path = REPO_ROOT) -> str:
    """The commit of the source tree, with ``-dirty`` if tracked files differ; else ``unknown``."""
    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-C", str(root), *args], capture_output=True, text=True, check=True, timeout=10
        ).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain", "--untracked-files=no", "--", "fibrepro")
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


def provenance_attrs(config: Mapping[str, Any], **settings: Any) -> dict[str, str]:
    """Global netCDF attributes describing how an artifact was made.

    Parameters
    ----------
    config
        The configuration sections the artifact was computed from (stored as JSON).
    **settings
        Numerical settings (integrator, tolerances, quadrature) to record beside the config.
    """
    return {
        "fibrepro_version": __version__,
        "git_commit": git_commit(),
        "config": json.dumps(config, sort_keys=True),
        "config_sha256": section_hash(config),
        "numerical_settings": json.dumps(settings, sort_keys=True),
    }


def figure_attrs(title: str, config: Mapping[str, Any], sections: Sequence[str],
                 **settings: Any) -> dict[str, str]:
    """A figure artifact's global attributes: its ``title`` and the
    :func:`provenance_attrs` of its configuration ``sections`` and numerical ``settings``."""
    return {"title": title, **provenance_attrs({s: config[s] for s in sections}, **settings)}
