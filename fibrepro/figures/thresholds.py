"""The thresholds a figure's ``judge`` uses, with the reason each is documented by.

A threshold is a named number: a module-level constant that ``judge`` reads, directly
or through a function of the figure's own module or of another figure-helper module it
calls (``fc.above(q, BENT)``, ``ec.drift_verdict(...)`` reading ``DRIFT_MIN``). Its reason
is the ``#:`` comment block right above its assignment (Sphinx's convention for a
documented attribute), in the module that defines it. :func:`thresholds` finds both by
reading the source (:mod:`ast`), so that a constant the judge starts to use cannot be
left off its page; :func:`fibrepro.book_text.thresholds_block` is the page's generated
list (``_generated/<fig>_findings.md``, :func:`fibrepro.book.findings_table`).

The constants of :mod:`fibrepro.figures.common` that every verdict shares (the interval
width ``Z``, ``CONVERGED_FRACTION``) are reached only where a figure names them itself:
the claims page states them once for all. A whole number or a half-integer written
inline in a judge (``above(count, 0.5)``: at least one event) is a count's boundary,
not a threshold; :func:`inline_numbers` lists any other number written there.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import math
import numbers
from dataclasses import dataclass
from functools import cache
from types import ModuleType

#: modules whose functions a judge's call is followed into; the shared vocabulary of
#: :mod:`fibrepro.figures.common` is not (see the module docstring)
FOLLOWED = ("fibrepro.figures.",)
NOT_FOLLOWED = ("fibrepro.figures.common",)


@dataclass(frozen=True)
class Threshold:
    """A named number a judge uses: ``name`` as the judge's module writes it
    (``BENT``, ``ec.DRIFT_MIN``), where it is defined, its value and its ``#:`` reason
    ("" when it has none)."""

    name: str
    module: str
    value: float
    reason: str


@cache
def _tree(module_name: str) -> ast.Module:
    return ast.parse(inspect.getsource(importlib.import_module(module_name)))


@cache
def documented(module_name: str) -> dict[str, str]:
    """The ``#:`` comment block right above each module-level assignment of
    ``module_name``, joined into one line, by the assigned name."""
    module = importlib.import_module(module_name)
    lines = inspect.getsource(module).splitlines()
    out: dict[str, str] = {}
    for node in _tree(module_name).body:
        targets = (node.targets if isinstance(node, ast.Assign) else
                   [node.target] if isinstance(node, ast.AnnAssign) else [])
        k, block = node.lineno - 2, []
        while k >= 0 and lines[k].lstrip().startswith("#:"):
            block.insert(0, lines[k].lstrip()[2:].strip())
            k -= 1
        for t in targets:
            for name in ast.walk(t):
                if isinstance(name, ast.Name) and block:
                    out[name.id] = " ".join(block)
    return out


@cache
def _functions(module_name: str) -> dict[str, ast.FunctionDef]:
    return {n.name: n for n in _tree(module_name).body if isinstance(n, ast.FunctionDef)}


def _is_number(value: object) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _followed(module_name: str) -> bool:
    return module_name.startswith(FOLLOWED) and module_name not in NOT_FOLLOWED


def _origin(module: ModuleType, name: str) -> str:
    """The module that defines ``module.name``: ``module`` itself, or the one it imports
    the name from (``from fibrepro.figures.common import Z``)."""
    for node in _tree(module.__name__).body:
        if isinstance(node, ast.ImportFrom) and node.module and any(
                (a.asname or a.name) == name for a in node.names):
            return node.module
    return module.__name__


def _reached(module_name: str, function: str,
             seen: set[tuple[str, str]]) -> list[tuple[str, str, str]]:
    """``(module where read, name as written there, defining module and name)`` of every
    number ``function`` of ``module_name`` reads, following calls (see :data:`FOLLOWED`)."""
    if (module_name, function) in seen or function not in _functions(module_name):
        return []
    seen.add((module_name, function))
    module = importlib.import_module(module_name)
    found: list[tuple[str, str, str]] = []
    body = sorted(ast.walk(_functions(module_name)[function]),
                  key=lambda n: (getattr(n, "lineno", 0), getattr(n, "col_offset", 0)))
    for node in body:
        if isinstance(node, ast.Name):
            value = getattr(module, node.id, None)
            if node.id in _functions(module_name):
                found += _reached(module_name, node.id, seen)
            elif node.id.isupper() and _is_number(value):
                found.append((module_name, node.id, f"{_origin(module, node.id)}.{node.id}"))
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            other = getattr(module, node.value.id, None)
            if not isinstance(other, ModuleType):
                continue
            if _is_number(getattr(other, node.attr, None)) and node.attr.isupper():
                found.append((module_name, f"{node.value.id}.{node.attr}",
                              f"{_origin(other, node.attr)}.{node.attr}"))
            elif _followed(other.__name__):
                found += _reached(other.__name__, node.attr, seen)
    return found


def thresholds(module: ModuleType) -> list[Threshold]:
    """Every named number ``module.judge`` uses (see the module docstring), once each,
    in the order the code reads them."""
    out: dict[str, Threshold] = {}
    for _, _, qualified in _reached(module.__name__, "judge", set()):
        origin, name = qualified.rsplit(".", 1)
        if qualified in out:
            continue
        value = float(getattr(importlib.import_module(origin), name))
        label = name if origin == module.__name__ else f"{origin.rsplit('.', 1)[-1]}.{name}"
        out[qualified] = Threshold(label, origin, value, documented(origin).get(name, ""))
    return list(out.values())


def inline_numbers(module: ModuleType) -> list[tuple[str, int, float]]:
    """``(function, line, value)`` of each number written inline in ``judge`` or a
    function of its module it calls that is neither whole nor a half-integer (a count's
    boundary): such a number is a threshold without a name or a reason."""
    names = _functions(module.__name__)
    todo, seen, out = ["judge"], set(), []
    while todo:
        f = todo.pop()
        if f in seen or f not in names:
            continue
        seen.add(f)
        for node in ast.walk(names[f]):
            if isinstance(node, ast.Name) and node.id in names:
                todo.append(node.id)
            if (isinstance(node, ast.Constant) and _is_number(node.value)
                    and math.isfinite(node.value) and (2 * node.value) % 1 != 0):
                out.append((f, node.lineno, float(node.value)))
    return sorted(out)
