"""Hypothesis strategies: mutations of a valid file (types swapped, containers replaced, huge, NaN
and negative numbers, unknown keys, binary bytes)."""

from __future__ import annotations

import copy
import json
from collections.abc import Callable, Iterator
from typing import Any

import yaml
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

Path = tuple[int | str, ...]

FAST = settings(max_examples=100, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
"""The default run: a hundred reproducible cases per format (seconds)."""
SLOW = settings(FAST, max_examples=2000)
"""Under ``-m slow``: two thousand cases per format."""

SPECIAL: list[Any] = [
    0, -1, 1, 2, 3, 0.5, -0.5, 2.5, 1e-12, 1e7, 1e300, -1e300, 10**400, -(10**400),
    float("nan"), float("inf"), float("-inf"), True, False, None, "", "x", "A/X1", "oscillation",
    [], [0], [1, 2], [0, 0, 0], {}, {"k": 1},
]
VALUES = st.one_of(st.sampled_from(SPECIAL).map(copy.deepcopy), st.integers(-4, 4), st.floats(-4, 4),
                   st.text(max_size=6))
"""Replacement values (fresh copies: an edit never reaches into another value)."""


def _paths(doc: Any, prefix: Path = ()) -> Iterator[Path]:
    yield prefix
    if isinstance(doc, dict):
        for key, value in doc.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(doc, list):
        for index, value in enumerate(doc):
            yield from _paths(value, (*prefix, index))


def _at(doc: Any, path: Path) -> Any:
    for part in path:
        doc = doc[part]
    return doc


@st.composite
def mutated(draw: st.DrawFn, base: Any) -> Any:
    """``base`` with one to three random edits."""
    doc = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(list(_paths(doc))))
        op = draw(st.sampled_from(["replace", "replace", "delete", "unknown key", "wrap", "scale"]))
        if not path:
            doc = draw(VALUES) if op == "replace" else doc
            if op == "unknown key" and isinstance(doc, dict):
                doc["zz_unknown"] = draw(VALUES)
            continue
        parent, key = _at(doc, path[:-1]), path[-1]
        if op == "replace":
            parent[key] = draw(VALUES)
        elif op == "delete":
            del parent[key]
        elif op == "unknown key":
            target = parent[key] if isinstance(parent[key], dict) else parent
            if isinstance(target, dict):
                target[draw(st.sampled_from(["zz", "nu", "name", "Zz/M0"]))] = draw(VALUES)
        elif op == "wrap":
            parent[key] = [parent[key]]
        elif isinstance(parent[key], int) and not isinstance(parent[key], bool):
            parent[key] = parent[key] * draw(st.sampled_from([-1, 0, 2, 10**6, 10**400]))
        elif isinstance(parent[key], float):
            parent[key] = parent[key] * draw(st.sampled_from([-1.0, 0.0, 2.0, 1e6, 1e-6, 1e300]))
    return doc


def dump_yaml(doc: Any) -> str:
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)


def dump_json(doc: Any) -> str:
    return json.dumps(doc)


@st.composite
def file_bytes(draw: st.DrawFn, base: Any, dump: Callable[[Any], str]) -> bytes:
    """The bytes of a file: mostly a mutated document, sometimes binary, spliced or truncated."""
    kind = draw(st.sampled_from(["mutated"] * 8 + ["binary", "spliced", "truncated"]))
    if kind == "mutated":
        return dump(draw(mutated(base))).encode("utf-8")
    text = dump(base).encode("utf-8")
    if kind == "binary":
        return draw(st.binary(max_size=300))
    at = draw(st.integers(0, len(text)))
    if kind == "truncated":
        return text[:at]
    return text[:at] + draw(st.binary(min_size=1, max_size=8)) + text[at:]
