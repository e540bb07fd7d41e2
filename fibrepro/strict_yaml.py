"""Strict, bounded YAML for configuration files: the YAML 1.2 core schema and hard limits.

PyYAML implements YAML 1.1, whose resolver reads ``2e-3`` as a string and ``yes`` as a
boolean, keeps the last of two equal keys and expands aliases without bound. Configuration
files are read here instead with

- the YAML 1.2 core schema (YAML 1.2.2, Sec. 10.3): ``2e-3``, ``1E5`` and ``.5`` are
  numbers, only ``true``/``false`` are booleans, ``null``/``~``/empty is null, no dates,
  no merge keys, no octal ``0777`` (a decimal integer);
- a refusal, naming the file and line, of duplicated keys, keys that are not strings,
  nesting deeper than :data:`MAX_DEPTH`, documents that expand (aliases counted in full)
  to more than :data:`MAX_NODES` nodes or into themselves, files larger than
  :data:`MAX_BYTES`, empty files and top levels that are not a mapping.

Only :class:`StrictYAMLError` (a ``ValueError``) leaves :func:`load_mapping` for bad input.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, ClassVar

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

#: deepest nesting of mappings and sequences (the schema needs 4)
MAX_DEPTH = 20
#: most nodes of a document with every alias expanded (the thesis config has about 600)
MAX_NODES = 100_000
#: largest configuration file read
MAX_BYTES = 1_000_000


class StrictYAMLError(ValueError):
    """A configuration file breaks the YAML 1.2 core schema or one of the limits."""


_CORE = {  # YAML 1.2.2 Sec. 10.3.2, the core schema's tag resolution
    "tag:yaml.org,2002:null": r"null|Null|NULL|~",
    "tag:yaml.org,2002:bool": r"true|True|TRUE|false|False|FALSE",
    "tag:yaml.org,2002:int": r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+",
    "tag:yaml.org,2002:float": (r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                                r"|[-+]?(?:\.inf|\.Inf|\.INF)|\.nan|\.NaN|\.NAN"),
}


def _where(path: str | Path, node: Node) -> str:
    return f"{path}, line {node.start_mark.line + 1}"


class _Loader(yaml.SafeLoader):
    """SafeLoader with the core schema's resolvers and a nesting bound while composing."""

    yaml_implicit_resolvers: ClassVar[dict] = {}

    def __init__(self, stream: Any) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise StrictYAMLError(f"{mark.name}, line {mark.line + 1}: nested deeper than "
                                      f"{MAX_DEPTH} levels (accepted: at most {MAX_DEPTH})")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node: Node, deep: bool = False) -> dict[Any, Any]:
        assert isinstance(node, MappingNode)
        seen: dict[str, Node] = {}
        for key_node, _ in node.value:
            name = self.name
            if not isinstance(key_node, ScalarNode):  # a complex key: "? [a, b]" or "{a: 1}: x"
                kind = "a list" if isinstance(key_node, SequenceNode) else "a mapping"
                raise StrictYAMLError(f"{_where(name, key_node)}: a key is {kind}, not a "
                                      "string (accepted: section and field names)")
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, str):
                raise StrictYAMLError(f"{_where(name, key_node)}: key {key!r} is not a string "
                                      "(accepted: section and field names)")
            if key in seen:
                raise StrictYAMLError(
                    f"{_where(name, key_node)}: duplicated key {key!r} (first at line "
                    f"{seen[key].start_mark.line + 1}); give each key once")
            seen[key] = key_node
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node: Node) -> int:
        text = str(self.construct_scalar(node))
        if not _INT.match(text):  # an explicit !!int on a non-integer
            raise StrictYAMLError(f"{_where(self.name, node)}: {text!r} tagged !!int is not "
                                  "an integer (accepted: 12, -3, 0o17, 0x1F)")
        if text.startswith("0o"):
            return int(text[2:], 8)
        return int(text, 16) if text.startswith("0x") else int(text, 10)

    def construct_yaml_float(self, node: Node) -> float:
        text = str(self.construct_scalar(node))
        if not (_FLOAT.match(text) or _INT.match(text)):  # an explicit !!float
            raise StrictYAMLError(f"{_where(self.name, node)}: {text!r} tagged !!float is "
                                  "not a number (accepted: 2e-3, 1.5, .5, .inf, .nan)")
        text = text.lower()
        if text.lstrip("+-") == ".inf":
            return float("-inf") if text.startswith("-") else float("inf")
        if text.startswith(("0o", "0x")):
            return float(self.construct_yaml_int(node))
        return float("nan") if text == ".nan" else float(text)


_INT = re.compile(rf"^(?:{_CORE['tag:yaml.org,2002:int']})$")
_FLOAT = re.compile(rf"^(?:{_CORE['tag:yaml.org,2002:float']})$")


for _tag, _pattern in _CORE.items():
    _Loader.add_implicit_resolver(_tag, re.compile(rf"^(?:{_pattern})$"), None)
_Loader.add_implicit_resolver("tag:yaml.org,2002:null", re.compile(r"^$"), [""])
_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
_Loader.add_constructor("tag:yaml.org,2002:float", _Loader.construct_yaml_float)


def _expanded_size(node: Node, path: str | Path, sizes: dict[int, int], open_: set[int]
                   ) -> int:
    """Nodes of ``node`` with every alias expanded; refuses recursion and MAX_NODES."""
    key = id(node)
    if key in sizes:
        return sizes[key]
    if key in open_:
        raise StrictYAMLError(f"{_where(path, node)}: an alias refers to the node that "
                              "contains it (a recursive document)")
    open_.add(key)
    children: list[Node] = []
    if isinstance(node, SequenceNode):
        children = list(node.value)
    elif isinstance(node, MappingNode):
        children = [n for pair in node.value for n in pair]
    total = 1 + sum(_expanded_size(child, path, sizes, open_) for child in children)
    open_.discard(key)
    if total > MAX_NODES:
        raise StrictYAMLError(f"{_where(path, node)}: expands to more than {MAX_NODES} nodes "
                              "(aliases counted in full; accepted: a configuration, not an "
                              "alias bomb)")
    sizes[key] = total
    return total


def load_mapping(path: str | Path) -> dict[str, Any]:
    """Read one YAML (or JSON) file whose top level is a non-empty mapping.

    Raises :class:`StrictYAMLError` naming the file and line for a syntax error or any
    breach of the rules in the module docstring; ``FileNotFoundError`` and
    ``UnicodeDecodeError`` pass through for the caller to word.
    """
    size = Path(path).stat().st_size
    if size > MAX_BYTES:
        raise StrictYAMLError(f"{path}: {size} bytes is too large for a configuration file "
                              f"(accepted: at most {MAX_BYTES} bytes)")
    with open(path, encoding="utf-8") as handle:
        loader = None
        try:
            loader = _Loader(handle)  # reads the first block: NUL and control bytes
            root = loader.get_single_node()
            if root is None:
                raise StrictYAMLError(f"{path}, line 1: the file is empty (accepted: a mapping "
                                      "of sections, e.g. 'materials: {Vf: 0.1}')")
            _expanded_size(root, path, {}, set())
            if not isinstance(root, MappingNode):
                kind = "a list" if isinstance(root, SequenceNode) else (
                    f"the scalar {root.value!r}" if isinstance(root, ScalarNode) else "a node")
                raise StrictYAMLError(f"{_where(path, root)}: the top level must be a mapping "
                                      f"of sections (key: value), not {kind}")
            return loader.construct_document(root)
        except yaml.reader.ReaderError as err:  # a NUL or other control character
            line = Path(path).read_text(encoding="utf-8")[:err.position].count("\n") + 1
            raise StrictYAMLError(f"{path}, line {line}: not valid YAML: the character "
                                  f"#x{err.character:04x} is not allowed (accepted: "
                                  "printable text, tabs and line breaks)") from err
        except yaml.MarkedYAMLError as err:
            mark = err.problem_mark or err.context_mark
            line = f", line {mark.line + 1}" if mark else ""
            what = ", ".join(str(w) for w in (err.context, err.problem) if w) or str(err)
            raise StrictYAMLError(f"{path}{line}: not valid YAML: {what}") from err
        except yaml.YAMLError as err:
            raise StrictYAMLError(f"{path}: not valid YAML: {err}") from err
        finally:
            if loader is not None:
                loader.dispose()
