"""The package source files a module depends on, for Snakemake's rerun decisions.

Snakemake reruns a job when its inputs change; a figure's code lives in the package, not
in the rule, so each rule lists the fibrepro modules its figure imports (transitively) as
inputs. Editing ``fibrepro/figures/fig_4_8.py`` then reruns Fig. 4.8 and nothing else.

The Snakefile asks for the closures of many modules that share most of their imports, so
each module's imports are parsed once per process (a Snakemake process reads its rules
once; the files do not change while it does).
"""

from __future__ import annotations

import ast
from functools import cache
from importlib.util import find_spec
from pathlib import Path

PACKAGE = "fibrepro"


@cache
def _module_file(name: str) -> Path | None:
    try:
        spec = find_spec(name)
    except ModuleNotFoundError:  # "package.attribute": the parent is a module, not a package
        return None
    return Path(spec.origin) if spec and spec.origin and spec.origin.endswith(".py") else None


@cache
def _imports(name: str, path: Path) -> frozenset[str]:
    """Names of the fibrepro modules imported by the module ``name`` stored at ``path``."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                module = f"{base}.{node.module}" if node.module else base
            else:
                module = node.module or ""
            found.add(module)
            found |= {f"{module}.{a.name}" for a in node.names}  # submodules imported by name
    return frozenset(m for m in found if m == PACKAGE or m.startswith(PACKAGE + "."))


def source_files(module: str) -> list[str]:
    """Sorted paths of ``module`` and every fibrepro module it imports, transitively."""
    seen: dict[str, Path] = {}
    todo = [module]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        path = _module_file(name)
        if path is None:  # an attribute imported by name, not a module
            continue
        seen[name] = path
        todo += sorted(_imports(name, path) - seen.keys())
    return sorted(str(p) for p in seen.values())
