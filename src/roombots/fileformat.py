"""Reading the project's files: text, YAML/JSON, and declarative validation with pydantic.

Every problem becomes ONE line, ``SOURCE: ENTRY: PROBLEM`` (entry as a path such as
``docks[2].b``), raised as the :class:`~roombots.errors.RoombotsError` subclass the caller names.
Structure, types and documented ranges are declared as pydantic models (:class:`Strict`: unknown
keys refused, no silent type coercion, no inf/NaN); domain checks (sockets, overlaps,
reachability) stay as code and report through :func:`fail`.
"""

from __future__ import annotations

import json
import math
import re
import types
import typing
from collections.abc import Sequence
from pathlib import Path
from typing import Annotated, Any, TypeVar

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StrictStr,
    ValidationError,
)

from roombots.errors import RoombotsError

ModelT = TypeVar("ModelT", bound=BaseModel)
ErrorT = TypeVar("ErrorT", bound=RoombotsError)

MAX_FILE_BYTES = 32 * 2**20
"""Largest file :func:`read_text` reads (bytes); every format of the project is far smaller."""
MAX_VALUES = 1_000_000
"""Most values (scalars and containers, counted with repetition) a YAML document may expand to:
anchors and aliases can make a small file expand to billions (a "billion laughs" file)."""
ANGLE_LIMIT_RAD = 1000.0
"""|angle| bound of every angle in a file (rad): joints are continuous, so only an angle modulo
2 pi matters, and at 1000 rad float64 still resolves 1e-13 rad; 1e300 is refused."""


class Strict(BaseModel):
    """Base of every file schema: unknown keys are errors, values are not coerced across types."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


def _scalar_text(value: Any) -> Any:
    if isinstance(value, int | float) and not isinstance(value, bool):
        return str(value)
    return value


Text = Annotated[StrictStr, BeforeValidator(_scalar_text)]
"""Free text: a string, or a number that YAML read as one (kept as Python's ``str`` of it)."""
Angle = Annotated[float, Field(ge=-ANGLE_LIMIT_RAD, le=ANGLE_LIMIT_RAD)]
"""An angle (rad), finite, |angle| <= :data:`ANGLE_LIMIT_RAD`."""
Amplitude = Annotated[float, Field(ge=0.0, le=ANGLE_LIMIT_RAD)]
"""An amplitude (rad), 0 <= R <= :data:`ANGLE_LIMIT_RAD`."""


def length(n: int, what: str = "integers") -> AfterValidator:
    """Annotation metadata: the list has exactly ``n`` items (``what`` names them in the message)."""

    def check(items: list[Any]) -> list[Any]:
        if len(items) != n:
            raise ValueError(f"must be a list of {n} {what}, got {len(items)} item{'' if len(items) == 1 else 's'}")
        return items

    return AfterValidator(check)


def one_line(text: str) -> str:
    """``text`` with control characters escaped and unencodable characters (lone surrogates)
    replaced: safe to print as one line on any stderr."""
    text = re.sub(r"[\x00-\x1f\x7f]", lambda m: f"\\x{ord(m.group()):02x}", text)
    return text.encode("utf-8", "backslashreplace").decode("utf-8")


def fail(error: type[ErrorT], source: str, entry: str, problem: str) -> ErrorT:
    """The one-line error ``SOURCE: ENTRY: PROBLEM`` (to raise)."""
    return error(one_line(f"{source}: {entry}: {problem}"))


def describe(value: Any) -> str:
    """A short, one-line rendering of a value found in a file (JSON spelling for scalars)."""
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    if isinstance(value, int):
        if value.bit_length() <= 64:
            return str(value)
        return f"an integer of about {int(value.bit_length() * math.log10(2)) + 1} digits"
    if isinstance(value, float):
        return json.dumps(value)  # NaN, Infinity, -Infinity as JSON writes them
    if isinstance(value, str):
        return json.dumps(value if len(value) <= 40 else value[:37] + "...")
    if isinstance(value, list | tuple):
        return f"a list of {len(value)} item{'' if len(value) == 1 else 's'}"
    if isinstance(value, dict):
        return f"a mapping of {len(value)} key{'' if len(value) == 1 else 's'}"
    return f"a value of type {type(value).__name__}"


def read_text(path: Path, *, error: type[RoombotsError], source: str | None = None,
              max_bytes: int = MAX_FILE_BYTES) -> str:
    """The file's text (UTF-8), or one line naming why it cannot be read.

    Refuses a missing path, a directory, anything that is not a regular file (a device or a
    pipe could block or never end), a file over ``max_bytes`` and bytes that are not UTF-8.
    """
    where = source or str(path)
    try:
        if not path.exists():
            raise fail(error, where, "file", "no such file")
        if path.is_dir():
            raise fail(error, where, "file", "is a directory, not a file")
        if not path.is_file():
            raise fail(error, where, "file", "is not a regular file")
        size = path.stat().st_size
        if size > max_bytes:
            raise fail(error, where, "file", f"is {size} bytes, more than the {max_bytes} a file may have")
        data = path.read_bytes()
    except OSError as exc:
        raise fail(error, where, "file", f"cannot be read ({exc.strerror or exc})") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise fail(error, where, "file", f"not a UTF-8 text file (byte {exc.start})") from None


def _empty(source: str, error: type[RoombotsError]) -> RoombotsError:
    return fail(error, source, "document", "the file is empty")


def parse_yaml(text: str, *, source: str, error: type[RoombotsError]) -> Any:
    """A YAML document (JSON is YAML too), or one line with the line of the syntax error.

    An empty document (nothing but blanks and comments) is an error too.
    """
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "document"
        problem = getattr(exc, "problem", None) or getattr(exc, "reason", None)
        detail = f" ({problem})" if problem else ""
        raise fail(error, source, where, f"not valid YAML{detail}") from None
    except (ValueError, RecursionError, OverflowError):
        raise fail(error, source, "document", "not a readable YAML document") from None
    if data is None:
        raise _empty(source, error)
    if _expanded_size(data) > MAX_VALUES:
        raise fail(error, source, "document", f"expands to more than {MAX_VALUES} values (YAML aliases)")
    return data


def _expanded_size(data: Any) -> int:
    """Number of values in ``data`` with shared (aliased) parts counted each time they appear;
    more than :data:`MAX_VALUES` as soon as that is known (a self-containing document counts as
    infinite)."""
    sizes: dict[int, int] = {}

    def size(value: Any) -> int:
        if not isinstance(value, list | dict):
            return 1
        key = id(value)
        if key in sizes:
            return sizes[key] if sizes[key] >= 0 else MAX_VALUES + 1
        sizes[key] = -1
        total = 1
        for item in value.values() if isinstance(value, dict) else value:
            total += size(item)
            if total > MAX_VALUES:
                break
        sizes[key] = total
        return total

    try:
        return size(data)
    except RecursionError:
        return MAX_VALUES + 1


def parse_json(text: str, *, source: str, error: type[RoombotsError]) -> Any:
    """A JSON document, or one line with the line of the syntax error; empty text is an error."""
    if not text.strip():
        raise _empty(source, error)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise fail(error, source, f"line {exc.lineno}", f"not valid JSON ({exc.msg})") from None
    except (ValueError, RecursionError):
        raise fail(error, source, "document", "not a readable JSON document") from None


def entry_path(location: Sequence[int | str]) -> str:
    """``('docks', 2, 'b')`` -> ``docks[2].b``; the empty location is the whole ``document``."""
    out = ""
    for part in location:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "document"


def _core(annotation: Any) -> Any:
    """``annotation`` without ``Annotated``, ``None`` alternatives and non-model union members."""
    while True:
        origin = typing.get_origin(annotation)
        if origin is Annotated:
            annotation = typing.get_args(annotation)[0]
        elif origin in (typing.Union, types.UnionType):
            options = [_core(a) for a in typing.get_args(annotation) if a is not type(None)]
            models = [a for a in options if typing.get_origin(a) or _is_model(a)]
            if len(models) != 1:
                return None
            annotation = models[0]
        else:
            return annotation


def _is_model(annotation: Any) -> bool:
    return isinstance(annotation, type) and issubclass(annotation, BaseModel)


def _keys_at(model: type[BaseModel], location: Sequence[int | str]) -> list[str]:
    """The keys allowed in the mapping at ``location`` of ``model`` ([] where not known)."""
    annotation: Any = model
    for part in location:
        annotation = _core(annotation)
        origin = typing.get_origin(annotation)
        if _is_model(annotation) and isinstance(part, str) and part in annotation.model_fields:
            annotation = annotation.model_fields[part].annotation
        elif origin is list or origin is dict:
            annotation = typing.get_args(annotation)[-1]
        else:
            return []
    annotation = _core(annotation)
    return list(annotation.model_fields) if _is_model(annotation) else []


_KINDS = {
    "int_type": "must be an integer", "float_type": "must be a finite number",
    "finite_number": "must be a finite number", "string_type": "must be a string",
    "bool_type": "must be true or false", "list_type": "must be a list", "tuple_type": "must be a list",
    "dict_type": "must be a mapping", "model_type": "must be a mapping",
    "model_attributes_type": "must be a mapping", "string_too_short": "must not be empty",
}
_BOUNDS = {"greater_than": ("gt", ">"), "greater_than_equal": ("ge", ">="), "less_than": ("lt", "<"),
           "less_than_equal": ("le", "<=")}


def _problem(error: Any, model: type[BaseModel], location: list[int | str]) -> str:
    kind, ctx, got = error["type"], error.get("ctx") or {}, describe(error.get("input"))
    if kind == "missing":
        return "missing"
    if kind == "extra_forbidden":
        keys = _keys_at(model, location[:-1])
        return f"unknown key (allowed: {', '.join(keys)})" if keys else "unknown key"
    if kind in ("value_error", "assertion_error"):
        return str(ctx.get("error", error["msg"]))
    if kind in _KINDS:
        return f"{_KINDS[kind]}, got {got}"
    if kind in _BOUNDS:
        key, sign = _BOUNDS[kind]
        return f"must be {sign} {ctx[key]:g}, got {got}"
    if kind == "literal_error":
        return f"must be {ctx['expected']}, got {got}"
    if kind in ("too_short", "too_long"):
        word, n = ("at least", ctx.get("min_length")) if kind == "too_short" else ("at most", ctx.get("max_length"))
        return f"must have {word} {n} item{'' if n == 1 else 's'}, got {ctx.get('actual_length')}"
    return str(error["msg"]).replace("Input should be", "must be") + f", got {got}"


def validate(model: type[ModelT], data: Any, *, source: str, error: type[RoombotsError],
             at: Sequence[int | str] = ()) -> ModelT:
    """``data`` as an instance of ``model``, or one line naming the first bad entry.

    ``at`` is the location of ``data`` in its file (prefixed to entry paths). A bad ``format``
    is reported first: it says the rest of the file may follow another schema.
    """
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
        first = next((e for e in errors if tuple(e["loc"]) == ("format",)), errors[0])
        location = [p for p in first["loc"]
                    if not (isinstance(p, str) and (p.startswith("function-") or p.startswith("@")))]
        key = location[-1] == "[key]" if location else False
        if key:
            location = location[:-1]
        problem = _problem(first, model, location)
        if key and problem.startswith("must"):
            problem = f"key {problem}"
        raise fail(error, source, entry_path([*at, *location]), problem) from None


MAX_TRACE_BYTES = 2**30
"""Largest trace file read (bytes): a trace grows with the run, far beyond the other formats."""


def check_trace(path: Path, *, error: type[ErrorT], source: str | None = None) -> int:
    """Check a JSON-lines trace (``reconfig run --trace``) before it is drawn; returns its events.

    Readable UTF-8 text, at least one event, every non-blank line a JSON object with a number
    ``t`` and a string ``event``, and the first event ``run_start``; else one line names the
    line and the problem.
    """
    where = source or str(path)
    text = read_text(path, error=error, source=where, max_bytes=MAX_TRACE_BYTES)
    events = 0
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            event = json.loads(line)
        except ValueError:
            raise fail(error, where, f"line {number}", "not a JSON object (not a trace of `reconfig run`)") from None
        if not isinstance(event, dict):
            raise fail(error, where, f"line {number}", f"expected a JSON object, got {describe(event)}")
        t, name = event.get("t"), event.get("event")
        if not isinstance(t, int | float) or isinstance(t, bool) or not math.isfinite(t):
            raise fail(error, where, f"line {number}.t", f"expected the event time (s), got {describe(t)}")
        if not isinstance(name, str):
            raise fail(error, where, f"line {number}.event", f"expected an event name, got {describe(name)}")
        if events == 0 and name != "run_start":
            raise fail(error, where, f"line {number}.event", f"a trace starts with run_start, got {describe(name)}")
        events += 1
    if events == 0:
        raise fail(error, where, "file", "empty: no trace events")
    return events
