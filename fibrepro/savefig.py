"""Saving matplotlib figures so that two builds of one commit give byte-identical files.

Matplotlib's writers embed the date (SVG ``dc:date``, PDF ``CreationDate``), the writing
software (PNG ``Software``) and, in SVG, ids drawn from a random salt unless
``svg.hashsalt`` is set. :func:`save_figure` clears the dates and software entries and fixes
the salt, so the files depend on the figure alone.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

#: salt of the ids in SVG files (any fixed string makes them repeatable)
SVG_HASH_SALT = "fibrepro"
#: accepted image suffixes, any case
FORMATS = (".png", ".svg", ".pdf")

_METADATA = {".svg": {"Date": None}, ".pdf": {"CreationDate": None, "ModDate": None},
             ".png": {"Software": None}}


def save_figure(fig: Any, paths: Sequence[str | Path], dpi: int = 150) -> None:
    """Save ``fig`` to every path (format from the suffix, any case) reproducibly.

    ``ValueError`` naming the path for a suffix outside :data:`FORMATS`.
    """
    import matplotlib as mpl

    for path in paths:
        suffix = Path(path).suffix.lower()
        if suffix not in FORMATS:
            raise ValueError(f"paths: {str(path)!r} has the unsupported image suffix "
                             f"{Path(path).suffix!r} (accepted: {', '.join(FORMATS)}, any case)")
        with mpl.rc_context({"svg.hashsalt": SVG_HASH_SALT}):
            fig.savefig(path, dpi=dpi, bbox_inches="tight", format=suffix[1:],
                        metadata=_METADATA[suffix])
