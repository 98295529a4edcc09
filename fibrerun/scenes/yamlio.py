"""YAML reading that remembers where every key stands, for errors that name file:line: key.

PyYAML follows YAML 1.1, which reads ``1e-3`` (no dot) as a string; this loader resolves
YAML 1.2 floats, rejects duplicate keys, and returns the data with a map from each key
path to its line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

Path_ = tuple[str | int, ...]


class SceneError(ValueError):
    """Bad input, reported as ``file:line: key: message``."""

    def __init__(self, message: str, *, source: str = "<scene>", line: int | None = None, key: str = ""):
        self.source = source
        self.line = line
        self.key = key
        self.message = message
        where = f"{source}:{line}" if line is not None else source
        super().__init__(f"{where}: {key}: {message}" if key else f"{where}: {message}")


class _Loader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 floats (``1e-3``, ``2.0E+6``)."""


_Loader.yaml_implicit_resolvers = {k: list(v) for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


@dataclass
class Located:
    """Data read from YAML, with the line (1-based) of every key path."""

    data: Any
    source: str
    lines: dict[Path_, int] = field(default_factory=dict)
    names: dict[Path_, str] = field(default_factory=dict)
    """Key names to report where they differ from the path (a scene inside a campaign)."""

    def _anchor(self, path: Path_) -> Path_:
        path = tuple(path)
        while path and path not in self.lines:
            path = path[:-1]
        return path

    def line_of(self, path: Path_) -> int | None:
        """Line of ``path``, or of its nearest ancestor that stands in the file."""
        return self.lines.get(self._anchor(path))

    def key_of(self, path: Path_) -> str:
        """The dotted key to report for ``path``."""
        path = tuple(path)
        anchor = self._anchor(path)
        head = self.names.get(anchor, ".".join(str(p) for p in anchor))
        rest = ".".join(str(p) for p in path[len(anchor) :])
        return ".".join(part for part in (head, rest) if part)

    def error(self, path: Path_, message: str) -> SceneError:
        return SceneError(message, source=self.source, line=self.line_of(path), key=self.key_of(path))


def _construct(loader: _Loader, node: yaml.Node, path: Path_, located: Located) -> Any:
    located.lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node)
            if not isinstance(key, (str, int, float, bool)):
                raise located.error(path, f"a key must be a plain value, got {type(key).__name__}")
            name = str(key)  # paths and messages use the text of the key; the data keeps its type
            if key in out or name in map(str, out):
                raise SceneError(
                    f"duplicate key (first at line {located.lines[path + (name,)]})",
                    source=located.source,
                    line=key_node.start_mark.line + 1,
                    key=".".join(str(p) for p in path + (name,)),
                )
            located.lines[path + (name,)] = key_node.start_mark.line + 1
            out[key] = _construct(loader, value_node, path + (name,), located)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_construct(loader, item, path + (i,), located) for i, item in enumerate(node.value)]
    return loader.construct_object(node, deep=True)


def load_yaml_text(text: str, source: str = "<string>") -> Located:
    """Parse YAML text into plain dicts/lists with key lines; errors as SceneError."""
    located = Located(data=None, source=source)
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise SceneError("the file is empty", source=source, line=1)
        located.data = _construct(loader, node, (), located)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        if exc.context_mark is not None and (mark is None or mark.index >= len(text.rstrip())):
            mark = exc.context_mark  # an unclosed construct: point where it began, not at the end
        line = mark.line + 1 if mark is not None else None
        raise SceneError(f"not valid YAML: {exc.problem or exc}", source=source, line=line) from None
    except yaml.YAMLError as exc:
        raise SceneError(f"not valid YAML: {exc}", source=source) from None
    finally:
        loader.dispose()
    return located


def load_yaml_file(path: str | Path) -> Located:
    """Read and parse a YAML file; an unreadable file is a SceneError too."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"cannot read the file: {exc.__class__.__name__}: {exc}", source=str(path)) from None
    return load_yaml_text(text, source=str(path))
