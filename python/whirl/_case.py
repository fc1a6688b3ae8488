"""Cases: a path, TOML text or a dict, and dotted-key edits of a dict case."""

from __future__ import annotations

import copy
import os
import sys
from pathlib import Path
from typing import Any, Mapping, Optional, Union

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python < 3.11 only
    import tomli as tomllib

import tomli_w

#: What every function takes as a case: a path to a TOML file, the TOML text itself, or a
#: dict of the file's tables (as ``load_case`` returns).
Case = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def load_case(path: Union[str, "os.PathLike[str]"]) -> dict:
    """The case file at ``path`` as a dict (its tables as nested dicts, SI units as written).

    A relative ``rotor_file`` is made absolute, so that the dict runs from any folder."""
    path = Path(path)
    with open(path, "rb") as f:
        case = tomllib.load(f)
    rotor = case.get("rotor_file")
    if isinstance(rotor, str) and not os.path.isabs(rotor):
        case["rotor_file"] = str((path.parent / rotor).resolve())
    return case


def source(case: Case) -> dict:
    """The keyword arguments of the native functions for ``case``: ``path`` or ``text``.

    A ``str`` holding a newline or a ``=`` is TOML text, any other ``str`` (and any
    ``os.PathLike``) a path; a mapping is written as TOML text."""
    if isinstance(case, os.PathLike):
        return {"path": os.fspath(case)}
    if isinstance(case, str):
        if "\n" in case or "=" in case:
            return {"text": case}
        return {"path": case}
    if isinstance(case, Mapping):
        return {"text": tomli_w.dumps(_plain(case))}
    raise TypeError(
        f"a case is a path, TOML text or a dict, not {type(case).__name__}"
    )


def _plain(v: Any) -> Any:
    """Tuples as lists and NumPy scalars as Python numbers, for the TOML writer."""
    if isinstance(v, Mapping):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if hasattr(v, "item") and callable(v.item) and not isinstance(v, (str, bytes)):
        return v.item()
    return v


def _segments(key: str) -> list:
    """``"film[0].fluid.temperature"`` -> ``["film", 0, "fluid", "temperature"]``;
    ``film.0.x`` and ``film[*].x`` (every element) are read too."""
    out: list = []
    for part in key.split("."):
        while "[" in part:
            head, rest = part.split("[", 1)
            if head:
                out.append(head)
            index, part = rest.split("]", 1)
            out.append("*" if index == "*" else int(index))
        if part:
            out.append(int(part) if part.isdigit() else part)
    if not out:
        raise KeyError(f"empty key {key!r}")
    return out


def _set(node: Any, path: list, value: Any, key: str) -> None:
    head, rest = path[0], path[1:]
    if isinstance(node, list):
        if head == "*":
            targets = range(len(node))
        elif isinstance(head, int) and -len(node) <= head < len(node):
            targets = [head]
        else:
            raise KeyError(f"{key}: no element {head} in a list of {len(node)}")
        for i in targets:
            if rest:
                _set(node[i], rest, value, key)
            else:
                node[i] = copy.deepcopy(value)
        return
    if not isinstance(node, dict) or not isinstance(head, str):
        raise KeyError(f"{key}: {head!r} is not a table key here")
    if rest:
        if head not in node:
            node[head] = [] if isinstance(rest[0], int) else {}
        _set(node[head], rest, value, key)
    else:
        node[head] = copy.deepcopy(value)


def apply_edits(case: Mapping[str, Any], edits: Mapping[str, Any]) -> dict:
    """A copy of the dict ``case`` with ``edits`` applied: ``{dotted key: value}``, e.g.
    ``{"operating.load": [0.0, -3000.0]}`` (N) or ``{"film[*].fluid.temperature": 350.0}``
    (K, every film). A missing table or key is created (the run then checks it); values
    keep the case file's units."""
    out = copy.deepcopy(dict(case))
    for key, value in edits.items():
        _set(out, _segments(key), value, key)
    return out


def as_dict(case: Case) -> dict:
    """``case`` as a dict: a path is loaded (``load_case``), TOML text parsed, a dict copied."""
    s = source(case)
    if "path" in s:
        return load_case(s["path"])
    if isinstance(case, Mapping):
        return copy.deepcopy(dict(case))
    return tomllib.loads(s["text"])


def base_dir(case: Case) -> Optional[str]:
    """The folder a path case's relative files are read from (None for text and dicts)."""
    s = source(case)
    return str(Path(s["path"]).resolve().parent) if "path" in s else None
