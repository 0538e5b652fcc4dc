"""Exact JSON encoding of numpy arrays, scalars, RandomState objects and plain containers.

Arrays and numpy scalars are stored as base64 of their bytes (dtype and shape kept), so every
bit survives, NaN and infinities included. Dicts are tagged (``{"__dict__": ...}``) and tuples
too, so decoding gives back the same types.
"""

from __future__ import annotations

import base64
import math
from typing import Any

import numpy as np


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


def encode(obj: Any) -> Any:
    """Encode ``obj`` into JSON-serialisable data; raises TypeError on unsupported types."""
    if obj is None or isinstance(obj, bool | str):
        return obj
    if isinstance(obj, int) and not isinstance(obj, np.generic):
        return obj
    if isinstance(obj, float) and not isinstance(obj, np.generic):
        return obj if math.isfinite(obj) else {"__float__": obj.hex()}
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind not in "biuf":
            raise TypeError(f"cannot encode array of dtype {obj.dtype}")
        arr = np.ascontiguousarray(obj)
        return {"__nd__": arr.dtype.str, "shape": list(arr.shape), "b64": _b64(arr.tobytes())}
    if isinstance(obj, np.generic):
        return {"__np__": obj.dtype.str, "b64": _b64(obj.tobytes())}
    if isinstance(obj, np.random.RandomState):
        return {"__randomstate__": encode(obj.get_state(legacy=False))}
    if isinstance(obj, tuple):
        return {"__tuple__": [encode(v) for v in obj]}
    if isinstance(obj, list):
        return [encode(v) for v in obj]
    if isinstance(obj, dict):
        if not all(isinstance(k, str) for k in obj):
            raise TypeError("cannot encode a dict with non-string keys")
        return {"__dict__": {k: encode(v) for k, v in obj.items()}}
    raise TypeError(f"cannot encode {type(obj).__name__}")


def decode(data: Any) -> Any:
    """Inverse of :func:`encode`."""
    if isinstance(data, list):
        return [decode(v) for v in data]
    if not isinstance(data, dict):
        return data
    if "__float__" in data:
        return float.fromhex(data["__float__"])
    if "__nd__" in data:
        raw = base64.b64decode(data["b64"])
        return np.frombuffer(raw, dtype=np.dtype(data["__nd__"])).reshape(data["shape"]).copy()
    if "__np__" in data:
        return np.frombuffer(base64.b64decode(data["b64"]), dtype=np.dtype(data["__np__"]))[0]
    if "__randomstate__" in data:
        rs = np.random.RandomState()
        rs.set_state(decode(data["__randomstate__"]))
        return rs
    if "__tuple__" in data:
        return tuple(decode(v) for v in data["__tuple__"])
    if "__dict__" in data:
        return {k: decode(v) for k, v in data["__dict__"].items()}
    raise ValueError(f"unknown encoded object with keys {sorted(data)}")
