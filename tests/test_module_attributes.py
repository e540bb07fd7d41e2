"""Every ``alias.name`` that a package module reads from a fibrepro module it imported as
``import fibrepro.x as alias`` exists there.

A name moved or made local (an import moved inside the function that uses it) leaves
``alias.name`` behind in the modules that read it through the alias; Python finds out
only when that line runs, which for a figure's ``measure`` is deep inside a build.
"""

from __future__ import annotations

import ast
import importlib

import pytest

from tests.conftest import ROOT

MODULES = sorted(p for p in (ROOT / "fibrepro").rglob("*.py"))


def _aliases(tree: ast.Module) -> dict[str, str]:
    """``{alias: module}`` of the module-level ``import fibrepro.x as alias`` lines."""
    out = {}
    for node in tree.body:
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("fibrepro.") and a.asname:
                    out[a.asname] = a.name
    return out


def missing_names(source: str) -> list[str]:
    """``alias.name (line N)`` for each name ``source`` reads through a fibrepro alias
    that the aliased module does not have."""
    tree = ast.parse(source)
    aliases = _aliases(tree)
    missing = set()
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in aliases):
            module = importlib.import_module(aliases[node.value.id])
            if not hasattr(module, node.attr):
                missing.add(f"{node.value.id}.{node.attr} (line {node.lineno})")
    return sorted(missing)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_names_read_through_an_alias_exist(path):
    missing = missing_names(path.read_text(encoding="utf-8"))
    assert not missing, f"{path.name} reads names its imports do not have: {missing}"


def test_the_check_sees_a_missing_name_and_only_that():
    source = ("import numpy as np\nimport fibrepro.figures.common as fc\n"
              "def f():\n    return fc.Quantity, fc.no_such_name, np.nothing_checked\n")
    assert missing_names(source) == ["fc.no_such_name (line 4)"]
