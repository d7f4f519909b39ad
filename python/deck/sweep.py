"""deck.sweep: closed-loop runs over a grid of scenario parameters x seeds.

A sweep names any :class:`deck.sim.ScenarioParams` fields by their dotted path into the
nested params (``truck.speed_kmh``, ``uav.command_latency_s``, ``pipeline.gimbal_mode``; list
them with :func:`field_paths` or ``deck sweep --list-fields``), gives each a list of values,
and runs every cell of the product with the same seeds. Each run is
``deck.sim.run_truck_pass(params, seed)``, whose result depends on (params, seed) only, so the
table is identical whatever the backend (:mod:`deck.scale`) and the worker count.

Outputs in the sweep's folder:

* ``runs.parquet`` (pyarrow installed) or ``runs.csv``: the tidy table, one row per run in grid
  order then seed order: the swept fields, ``seed``, every :class:`deck.sim.RunResult` field
  (enums by name) and ``run_s`` / ``run_cpu_s`` (wall and CPU time of the run in its worker);
  ``mean_pipeline_ms``, ``run_s`` and ``run_cpu_s`` are measured times (:data:`MEASURED_COLUMNS`),
  every other column is a function of the scenario and the seed;
* ``summary.csv`` / ``summary.json``: per cell, the landed rate with its 95% Wilson interval,
  counts per outcome and the quantiles of :func:`deck.sim.summarize` (the same as ``deckbench
  sim``);
* ``heatmap.png`` (landed rate over two chosen fields) and ``outcomes.png`` (outcome breakdown
  per cell);
* ``runs.jsonl``: the journal, one line per finished run, appended and flushed as runs finish.
  A sweep restarted in the same folder reuses every run of the journal whose scenario (all
  resolved params), seed and deck build match, so a killed sweep resumes where it stopped, and
  the table is rebuilt from the journal with exactly one row per (cell, seed);
* ``sweep.json``: the sweep's definition, the column types, timing and the files written.

Example::

    from deck import sweep, scale
    spec = sweep.SweepSpec(grid={"truck.speed_kmh": [5, 15, 30],
                                 "uav.command_latency_s": [0.05, 0.15]},
                           seeds=range(1, 21))
    res = sweep.run_sweep(spec, "out/sweep", scale.Backend(jobs=2))
    for cell in res.summary:
        print(cell["truck.speed_kmh"], cell["uav.command_latency_s"], cell["landed_rate"])
"""

from __future__ import annotations

import collections
import contextlib
import csv
import datetime
import decimal
import difflib
import fcntl
import hashlib
import itertools
import json
import math
import os
import socket
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

from . import scale
from . import sim

__all__ = [
    "SweepError",
    "SweepSpec",
    "SweepResult",
    "MEASURED_COLUMNS",
    "HEATMAP_METRICS",
    "field_paths",
    "get_field",
    "set_field",
    "coerce_value",
    "parse_values",
    "parse_assignment",
    "run_task",
    "run_sweep",
    "read_table",
    "summarize_cells",
    "plot_heatmap",
    "plot_outcomes",
    "build_id",
]

#: Table columns that are measured times, not functions of (scenario, seed).
MEASURED_COLUMNS = ("mean_pipeline_ms", "run_s", "run_cpu_s")

JOURNAL = "runs.jsonl"
MANIFEST = "sweep.json"
SUMMARY_CSV = "summary.csv"
SUMMARY_JSON = "summary.json"
HEATMAP = "heatmap.png"
OUTCOMES = "outcomes.png"

#: The summary's per-run rates heatmap.png can show: soft landings (where the simulator has a
#: landing-gear limit), or deck contacts at any speed (landed or hard).
HEATMAP_METRICS = ("landed_rate", "on_deck_rate")

#: How the scenario of a cell is built before its fields are set.
BASES = {
    # ScenarioParams.for_speed(speed) with the cell's truck.speed_kmh (swept or fixed; 15 km/h
    # otherwise): the suggested trigger for the speed, as `deckbench sim --speed-kmh`.
    "for_speed": "ScenarioParams.for_speed(truck.speed_kmh), as deckbench sim",
    # ScenarioParams.default(), the tuned 15 km/h set-up, then the fields set.
    "default": "ScenarioParams.default(), then the fields",
    # for_speed with every effect added after the first simulator off (kinematic UAV, no
    # wind, camera latency, drops, gimbal lag): the first simulator's results.
    "legacy": "ScenarioParams.for_speed(truck.speed_kmh).disable_new_effects()",
}


class SweepError(ValueError):
    """A bad sweep definition (unknown field, bad value, invalid scenario) or output folder."""


# ---------------------------------------------------------------------------------------------
# Fields of the bound params structs, by dotted path (found by introspection: `_fields`).


def _is_struct(v: Any) -> bool:
    return hasattr(v, "_fields") and hasattr(v, "to_dict")


def _is_enum(v: Any) -> bool:
    return hasattr(type(v), "__members__") and hasattr(v, "name") and not isinstance(v, bool)


def _type_name(v: Any) -> str:
    if isinstance(v, bool):
        return "bool"
    if _is_enum(v):
        return type(v).__name__ + " (" + "|".join(type(v).__members__) + ")"
    if _is_array(v):
        return "list"
    return type(v).__name__


def field_paths(obj: Any = None, prefix: str = "") -> List[Tuple[str, Any]]:
    """Every leaf field of a params struct as ``(dotted path, value)``, in declaration order.
    Default: the fields of ``ScenarioParams.default()``."""
    if obj is None:
        obj = sim.ScenarioParams.default()
    out: List[Tuple[str, Any]] = []
    for name in obj._fields:
        v = getattr(obj, name)
        if _is_struct(v):
            out.extend(field_paths(v, prefix + name + "."))
        else:
            out.append((prefix + name, v))
    return out


def _walk(root: Any, path: str) -> Tuple[Any, str]:
    """(the struct holding the last part of `path`, that part), or SweepError naming the
    unknown part and the fields that exist there."""
    parts = path.split(".")
    if not path or any(not p for p in parts):
        raise SweepError(f"'{path}' is not a field path (dotted names, e.g. truck.speed_kmh)")
    obj = root
    where = type(root).__name__
    for i, part in enumerate(parts):
        names = list(obj._fields)
        if part not in names:
            near = difflib.get_close_matches(part, names, n=3)
            hint = f"; did you mean {', '.join(near)}?" if near else ""
            raise SweepError(
                f"unknown field '{path}': {where} has no field '{part}' (its fields: "
                f"{', '.join(names)}){hint}")
        if i == len(parts) - 1:
            return obj, part
        nxt = getattr(obj, part)
        if not _is_struct(nxt):
            raise SweepError(f"unknown field '{path}': '{'.'.join(parts[:i + 1])}' is a "
                             f"{_type_name(nxt)} value, not a struct with fields")
        obj = nxt
        where = type(obj).__name__ + f" ({'.'.join(parts[:i + 1])})"
    raise AssertionError("unreachable")


def get_field(root: Any, path: str) -> Any:
    """The value at a dotted path (SweepError for an unknown one)."""
    obj, name = _walk(root, path)
    return getattr(obj, name)


def _parse_bool(text: str) -> bool:
    t = text.strip().lower()
    if t in ("1", "true", "yes", "on"):
        return True
    if t in ("0", "false", "no", "off"):
        return False
    raise ValueError("not a boolean (true/false, 1/0, yes/no, on/off)")


def coerce_value(path: str, current: Any, value: Any) -> Any:
    """`value` (a Python value or the text of one) as the type of the field's `current`
    value, or SweepError naming the field and the problem."""
    try:
        if _is_struct(current):
            subs = ", ".join(current._fields)
            raise ValueError(f"it is a {type(current).__name__}; set one of its fields "
                             f"({path}.NAME with NAME one of {subs})")
        if _is_array(current):
            raise ValueError("list fields cannot be set from a sweep (set them on a base "
                             "ScenarioParams in Python)")
        if isinstance(current, bool):
            if isinstance(value, bool):
                return value
            if isinstance(value, str):
                return _parse_bool(value)
            if isinstance(value, int) and value in (0, 1):
                return bool(value)
            raise ValueError("not a boolean")
        if _is_enum(current):
            members = type(current).__members__
            if isinstance(value, type(current)):
                return value
            if isinstance(value, str):
                for name, m in members.items():
                    if name.lower() == value.strip().lower():
                        return m
            raise ValueError(f"not one of {', '.join(members)}")
        if isinstance(current, int):
            if isinstance(value, str):
                return int(value.strip())
            if isinstance(value, bool) or not float(value).is_integer():
                raise ValueError("not an integer")
            return int(value)
        if isinstance(current, float):
            if isinstance(value, bool):
                raise ValueError("not a number")
            v = float(value.strip()) if isinstance(value, str) else float(value)
            if not math.isfinite(v):
                raise ValueError("not a finite number")
            return v
        if isinstance(current, str):
            return str(value)
    except (TypeError, ValueError) as e:
        raise SweepError(f"{path}: bad value {value!r}: {e}") from None
    raise SweepError(f"{path}: a {_type_name(current)} field cannot be set from a sweep")


def set_field(root: Any, path: str, value: Any) -> Any:
    """Sets the field at `path` of `root` (a params struct, changed in place) to `value`
    converted to the field's type; returns the converted value."""
    obj, name = _walk(root, path)
    v = coerce_value(path, getattr(obj, name), value)
    setattr(obj, name, v)
    return v


def _decimal(text: str, path: str) -> decimal.Decimal:
    try:
        d = decimal.Decimal(text.strip())
    except decimal.InvalidOperation:
        raise SweepError(f"{path}: bad range bound {text!r}: not a number") from None
    if not d.is_finite():
        raise SweepError(f"{path}: bad range bound {text!r}: not finite")
    return d


def parse_values(path: str, text: str, current: Any) -> List[Any]:
    """The values of ``--grid PATH=TEXT``: a comma list (``5,10,20``, ``true,false``,
    ``TRACK_ALWAYS,FIXED_IN_SERVO``) or an inclusive range ``START:STOP:STEP`` (``5:50:5``,
    computed in decimal so ``0:0.3:0.1`` gives 0, 0.1, 0.2, 0.3), each converted to the field's
    type."""
    text = text.strip()
    if not text:
        raise SweepError(f"{path}: no values given")
    if ":" in text and "," not in text:
        bits = text.split(":")
        if len(bits) != 3:
            raise SweepError(f"{path}: a range is START:STOP:STEP, got {text!r}")
        if isinstance(current, bool) or not isinstance(current, (int, float)):
            raise SweepError(f"{path}: a range needs a number field, this one is "
                             f"{_type_name(current)}")
        a, b, s = (_decimal(x, path) for x in bits)
        if s <= 0:
            raise SweepError(f"{path}: the range step must be > 0, got {bits[2]}")
        if b < a:
            raise SweepError(f"{path}: the range stop {bits[1]} is below its start {bits[0]}")
        n = int((b - a) / s) + 1
        if n > 100000:
            raise SweepError(f"{path}: the range {text} has {n} values (at most 100000)")
        raw: List[Any] = [str(a + k * s) for k in range(n)]
    else:
        raw = [x for x in (t.strip() for t in text.split(",")) if x]
        if not raw:
            raise SweepError(f"{path}: no values given")
    values = [coerce_value(path, current, x) for x in raw]
    return values


def parse_assignment(text: str) -> Tuple[str, str]:
    """``"PATH=VALUES"`` as ``(PATH, VALUES)``."""
    path, sep, values = text.partition("=")
    if not sep or not path.strip():
        raise SweepError(f"expected FIELD=VALUES (e.g. truck.speed_kmh=5:50:5), got {text!r}")
    return path.strip(), values


def _is_array(v: Any) -> bool:
    """A list, tuple or numpy array (Eigen vectors are bound as arrays)."""
    return isinstance(v, (list, tuple)) or (hasattr(v, "tolist") and hasattr(v, "shape"))


def _plain(v: Any) -> Any:
    """A value as JSON/table data: enums by name, structs as dicts, arrays as lists."""
    if hasattr(v, "tolist") and hasattr(v, "shape"):  # numpy array or scalar
        return v.tolist()
    if _is_enum(v):
        return v.name
    if _is_struct(v):
        return {k: _plain(getattr(v, k)) for k in v._fields}
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    return v


# ---------------------------------------------------------------------------------------------
# The sweep's definition.


@dataclass
class SweepSpec:
    """A grid of ScenarioParams fields x seeds.

    ``grid``: dotted field path -> values (the product is run, cells in the order of the
    paths then of the values). ``seeds``: the seeds run in every cell. ``fixed``: fields set
    in every cell (not table columns; recorded in sweep.json). ``base``: ``"for_speed"`` (the
    default), ``"default"``, ``"legacy"`` (see :data:`BASES`) or a ScenarioParams to start
    every cell from.
    """

    grid: Mapping[str, Sequence[Any]]
    seeds: Iterable[int] = field(default_factory=lambda: range(1, 11))
    fixed: Mapping[str, Any] = field(default_factory=dict)
    base: Union[str, Any] = "for_speed"

    def __post_init__(self) -> None:
        self.seeds = [int(s) for s in self.seeds]
        if not self.seeds:
            raise SweepError("no seeds")
        if len(set(self.seeds)) != len(self.seeds):
            raise SweepError("the seeds repeat")
        if any(s < 0 for s in self.seeds):
            raise SweepError("seeds must be >= 0")
        if isinstance(self.base, str):
            if self.base not in BASES:
                raise SweepError(f"unknown base '{self.base}' (one of {', '.join(BASES)})")
        elif not isinstance(self.base, sim.ScenarioParams):
            raise SweepError("base must be one of " + ", ".join(BASES) + " or a ScenarioParams")
        probe = self._base_params(15.0)
        grid: Dict[str, List[Any]] = {}
        for path, values in dict(self.grid).items():
            current = get_field(probe, path)
            vals = list(values)
            if not vals:
                raise SweepError(f"{path}: no values given")
            vals = [coerce_value(path, current, v) for v in vals]
            if len({json.dumps(_plain(v)) for v in vals}) != len(vals):
                raise SweepError(f"{path}: a value repeats in {[_plain(v) for v in vals]}")
            grid[path] = vals
        fixed: Dict[str, Any] = {}
        for path, value in dict(self.fixed).items():
            if path in grid:
                raise SweepError(f"{path} is both swept and fixed")
            fixed[path] = coerce_value(path, get_field(probe, path), value)
        self.grid, self.fixed = grid, fixed
        self.speed_path = "truck.speed_kmh"

    def _base_params(self, speed_kmh: float):
        if isinstance(self.base, str):
            if self.base == "for_speed":
                return sim.ScenarioParams.for_speed(speed_kmh)
            if self.base == "legacy":
                p = sim.ScenarioParams.for_speed(speed_kmh)
                if not hasattr(p, "disable_new_effects"):
                    raise SweepError("base 'legacy' needs ScenarioParams.disable_new_effects "
                                     "(a deck with the quadrotor simulator)")
                p.disable_new_effects()
                return p
            return sim.ScenarioParams.default()
        return sim.ScenarioParams(**self.base.to_dict())

    @property
    def paths(self) -> List[str]:
        return list(self.grid)

    def cells(self) -> List[Dict[str, Any]]:
        """The grid's cells, each a dict path -> value, in run order."""
        return [dict(zip(self.grid, combo)) for combo in itertools.product(*self.grid.values())]

    def params_for(self, cell: Mapping[str, Any]):
        """The ScenarioParams of a cell (base, then the fixed fields, then the cell's)."""
        sets = {**self.fixed, **cell}
        speed = sets.get(self.speed_path, sim.ScenarioParams.default().truck.speed_kmh)
        p = self._base_params(float(speed))
        for path, v in sets.items():
            set_field(p, path, v)
        return p

    def base_description(self) -> str:
        return BASES[self.base] if isinstance(self.base, str) else "a given ScenarioParams"

    def to_json(self) -> Dict[str, Any]:
        return {
            "grid": {k: [_plain(v) for v in vs] for k, vs in self.grid.items()},
            "seeds": list(self.seeds),
            "fixed": {k: _plain(v) for k, v in self.fixed.items()},
            "base": self.base if isinstance(self.base, str) else _plain(self.base),
        }


def scenario_key(params: Any) -> str:
    """A digest of every resolved field of a ScenarioParams: two cells with the same key run
    the same scenario."""
    text = json.dumps(_plain(params), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:24]


_BUILD_ID: Optional[str] = None


def build_id() -> str:
    """A digest of the compiled module deck._deck: runs made by different builds are never
    mixed in one table, and a Ray node with another build is refused."""
    global _BUILD_ID
    if _BUILD_ID is None:
        from . import _deck

        h = hashlib.sha256()
        with open(_deck.__file__, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        _BUILD_ID = h.hexdigest()[:16]
    return _BUILD_ID


def _result_plain(r: Any) -> Dict[str, Any]:
    """A RunResult as a flat dict of plain values: enums by name, nested structs flattened as
    ``name.sub``, numeric vectors as ``name.0``, ``name.1``, ...; a list of anything else (e.g.
    the run's truck events, whose number varies) as one JSON text column."""
    out: Dict[str, Any] = {}

    def put(prefix: str, v: Any) -> None:
        if _is_struct(v):
            for k in v._fields:
                put(f"{prefix}.{k}", getattr(v, k))
        elif _is_array(v):
            items = _plain(v)
            if all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in items):
                for i, x in enumerate(items):
                    put(f"{prefix}.{i}", x)
            else:  # a list: its length may vary from run to run
                out[prefix] = json.dumps(items, separators=(",", ":"))
        else:
            out[prefix] = _plain(v)

    for k in r._fields:
        put(k, getattr(r, k))
    return out


def _result_from_plain(d: Mapping[str, Any]) -> Any:
    """The RunResult of a :func:`_result_plain` dict (its scalar and enum fields; flattened
    ones are left at their defaults)."""
    r = sim.RunResult()
    for k in r._fields:
        if k not in d:
            continue
        cur = getattr(r, k)
        if _is_struct(cur) or _is_array(cur):
            continue  # not used by summarize
        v = d[k]
        if _is_enum(cur):
            v = type(cur).__members__[v]
        setattr(r, k, v)
    return r


def run_task(task: Tuple[Dict[str, Any], int]) -> Dict[str, Any]:
    """One run, in a worker: ``task`` is (ScenarioParams.to_dict(), seed). Returns the result
    as plain data with the wall and CPU time and the worker's deck build and host."""
    params_dict, seed = task
    p = sim.ScenarioParams(**params_dict)
    t0, c0 = time.perf_counter(), time.process_time()
    r = sim.run_truck_pass(p, seed)
    return {
        "result": _result_plain(r),
        "run_s": time.perf_counter() - t0,
        "run_cpu_s": time.process_time() - c0,
        "build": build_id(),
        "host": socket.gethostname(),
        "node": scale.worker_node(),
    }


# ---------------------------------------------------------------------------------------------
# Journal: one JSON line per finished run, the source of the table and of resumption.


class Journal:
    """Append-only ``runs.jsonl`` of a sweep folder, locked against a second writer."""

    def __init__(self, path: Path):
        self.path = path
        self._f = None

    def open(self) -> "Journal":
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(self.path, "a+b")
        try:
            fcntl.flock(self._f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self._f.close()
            self._f = None
            raise SweepError(f"{self.path}: another sweep is writing this folder") from None
        # A run killed while writing leaves a partial last line: cut it before appending.
        self._f.seek(0, os.SEEK_END)
        size = self._f.tell()
        if size:
            self._f.seek(0)
            data = self._f.read()
            if not data.endswith(b"\n"):
                self._f.truncate(data.rfind(b"\n") + 1)
        self._f.seek(0, os.SEEK_END)
        return self

    def read(self) -> Tuple[List[Dict[str, Any]], int]:
        """(the entries, the number of unreadable lines skipped)."""
        entries: List[Dict[str, Any]] = []
        bad = 0
        if not self.path.exists():
            return entries, bad
        with open(self.path, "rb") as f:
            for line in f:
                if not line.endswith(b"\n"):
                    bad += 1  # cut by a kill; open() removes it
                    continue
                try:
                    e = json.loads(line)
                    if not all(k in e for k in ("scenario", "seed", "build", "result")):
                        raise ValueError("missing keys")
                    entries.append(e)
                except ValueError:
                    bad += 1
        return entries, bad

    def append(self, entry: Dict[str, Any]) -> None:
        assert self._f is not None
        self._f.write((json.dumps(entry, separators=(",", ":")) + "\n").encode())
        self._f.flush()
        os.fsync(self._f.fileno())

    def close(self) -> None:
        if self._f is not None:
            self._f.close()  # releases the lock
            self._f = None


# ---------------------------------------------------------------------------------------------
# Table.


def _col_type(v: Any) -> str:
    if isinstance(v, bool):
        return "bool"
    if isinstance(v, int):
        return "int"
    if isinstance(v, float):
        return "float"
    return "str"


def _columns(rows: List[Dict[str, Any]]) -> List[Tuple[str, str]]:
    cols: List[Tuple[str, str]] = []
    seen: Dict[str, str] = {}
    for row in rows:
        for k, v in row.items():
            t = _col_type(v)
            if k not in seen:
                seen[k] = t
                cols.append((k, t))
            elif seen[k] != t and {seen[k], t} == {"int", "float"}:
                seen[k] = "float"
    return [(k, seen[k]) for k, _ in cols]


def _have_pyarrow() -> bool:
    try:
        import pyarrow  # noqa: F401
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        return False
    return True


def _write_table(rows: List[Dict[str, Any]], cols: List[Tuple[str, str]], path: Path) -> None:
    tmp = path.with_name(path.name + ".tmp")
    if path.suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        types = {"bool": pa.bool_(), "int": pa.int64(), "float": pa.float64(),
                 "str": pa.string()}
        schema = pa.schema([(k, types[t]) for k, t in cols])
        data = {k: [(float(r[k]) if t == "float" and r.get(k) is not None else r.get(k))
                    for r in rows] for k, t in cols}
        pq.write_table(pa.Table.from_pydict(data, schema=schema), tmp)
    else:
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow([k for k, _ in cols])
            for r in rows:
                w.writerow([_csv_cell(r.get(k), t) for k, t in cols])
    os.replace(tmp, path)


def _csv_cell(v: Any, t: str) -> str:
    if v is None:
        return ""
    if t == "float":
        return repr(float(v))  # round-trips exactly
    if t == "bool":
        return "true" if v else "false"
    return str(v)


def read_table(path: Union[str, Path]) -> List[Dict[str, Any]]:
    """The rows of a sweep table (``runs.parquet`` or ``runs.csv``; for a CSV the column types
    come from the ``sweep.json`` beside it), as a list of dicts."""
    path = Path(path)
    if path.is_dir():
        for name in ("runs.parquet", "runs.csv"):
            if (path / name).exists():
                path = path / name
                break
        else:
            raise SweepError(f"{path}: no runs.parquet or runs.csv in this folder")
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        return pq.read_table(path).to_pylist()
    manifest = path.parent / MANIFEST
    types: Dict[str, str] = {}
    if manifest.exists():
        types = dict(json.loads(manifest.read_text()).get("columns", []))
    conv: Dict[str, Callable[[str], Any]] = {
        "bool": lambda s: s == "true", "int": int, "float": float, "str": str}
    with open(path, newline="") as f:
        return [{k: (conv[types.get(k, "str")](v) if v != "" or types.get(k) == "str" else None)
                 for k, v in row.items()} for row in csv.DictReader(f)]


# ---------------------------------------------------------------------------------------------
# Summary per cell.


def _wilson(k: int, n: int, z: float = 1.959964) -> Tuple[float, float]:
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def summarize_cells(spec: SweepSpec, results: Mapping[Tuple[int, int], Dict[str, Any]]
                    ) -> List[Dict[str, Any]]:
    """Per cell (in grid order): its field values, then :func:`deck.sim.summarize` of its
    runs flattened (``time_to_land_s.median``, ...), the 95% Wilson intervals of the landed and
    on-deck rates (``landed_rate_low`` / ``_high``, ``on_deck_rate_low`` / ``_high``) and
    ``by_detail`` ({"outcome: detail": count}).
    ``results`` maps (cell index, seed) to a run's plain result."""
    out: List[Dict[str, Any]] = []
    for ci, cell in enumerate(spec.cells()):
        rs = [_result_from_plain(results[(ci, s)]) for s in spec.seeds if (ci, s) in results]
        row: Dict[str, Any] = {k: _plain(v) for k, v in cell.items()}
        if not rs:
            out.append(row)
            continue
        s = sim.summarize(rs).to_dict()
        by_detail = dict(s.pop("by_detail"))
        for k, v in s.items():
            if isinstance(v, dict):
                for q, x in v.items():
                    row[f"{k}.{q}"] = x
            else:
                row[k] = v
        lo, hi = _wilson(int(s["landed"]), int(s["runs"]))
        row["landed_rate_low"], row["landed_rate_high"] = lo, hi
        if "on_deck_rate" in s:  # landed or hard (a deck contact above the gear limit)
            lo, hi = _wilson(int(s["landed"]) + int(s.get("hard", 0)), int(s["runs"]))
            row["on_deck_rate_low"], row["on_deck_rate_high"] = lo, hi
        row["by_detail"] = by_detail
        out.append(row)
    return out


def _write_summary(summary: List[Dict[str, Any]], folder: Path) -> None:
    (folder / SUMMARY_JSON).write_text(json.dumps(summary, indent=2) + "\n")
    cols: List[str] = []
    for row in summary:
        for k in row:
            if k not in cols:
                cols.append(k)
    with open(folder / SUMMARY_CSV, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for row in summary:
            cells = []
            for k in cols:
                v = row.get(k, "")
                if isinstance(v, dict):
                    v = "; ".join(f"{a}={b}" for a, b in v.items())
                elif isinstance(v, float):
                    v = repr(v)
                cells.append(v)
            w.writerow(cells)


# ---------------------------------------------------------------------------------------------
# Plots (matplotlib, imported here only).


def _fmt_value(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def plot_heatmap(summary: List[Dict[str, Any]], x: str, y: str, path: Union[str, Path],
                 paths: Sequence[str] = (), title: Optional[str] = None,
                 metric: str = "landed_rate") -> None:
    """A per-run rate of the summary (``landed_rate`` by default, or ``on_deck_rate``: landed
    or hard) over fields ``x`` (columns) and ``y`` (rows), each square labelled with the rate
    and its run count; other swept fields are pooled, weighted by runs (said in the title)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    xs: List[Any] = []
    ys: List[Any] = []
    for row in summary:
        if row[x] not in xs:
            xs.append(row[x])
        if row[y] not in ys:
            ys.append(row[y])
    hits = np.zeros((len(ys), len(xs)))
    runs = np.zeros((len(ys), len(xs)))
    for row in summary:
        if "runs" not in row:
            continue
        if metric not in row:
            raise SweepError(f"the summary has no '{metric}' (rates: "
                             f"{', '.join(k for k in row if k.endswith('_rate'))})")
        i, j = ys.index(row[y]), xs.index(row[x])
        hits[i, j] += row[metric] * row["runs"]
        runs[i, j] += row["runs"]
    rate = np.where(runs > 0, hits / np.maximum(runs, 1), np.nan)
    others = [k for k in paths if k not in (x, y)]
    fig, ax = plt.subplots(figsize=(max(5.0, 0.75 * len(xs) + 2.5),
                                    max(3.5, 0.55 * len(ys) + 2.0)))
    im = ax.imshow(rate, origin="lower", cmap="RdYlGn", vmin=0.0, vmax=1.0, aspect="auto")
    for i in range(len(ys)):
        for j in range(len(xs)):
            if runs[i, j] > 0:
                ax.text(j, i, f"{100 * rate[i, j]:.0f}%\n{int(runs[i, j])}", ha="center",
                        va="center", fontsize=7,
                        color="black" if 0.25 < rate[i, j] < 0.85 else "white")
    ax.set_xticks(range(len(xs)), [_fmt_value(v) for v in xs])
    ax.set_yticks(range(len(ys)), [_fmt_value(v) for v in ys])
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    label = metric.replace("_", " ")
    t = title or f"{label} (label: rate, runs)"
    if others:
        t += f"\npooled over {', '.join(others)}"
    ax.set_title(t, fontsize=10)
    fig.colorbar(im, ax=ax, label=label)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# One colour family per outcome, told apart at a glance ("hard", a deck contact above the
# landing-gear limit, in blue next to the green of "landed").
_OUTCOME_COLORS = {"landed": "Greens", "hard": "Blues", "aborted": "Oranges",
                   "missed": "Purples", "timeout": "Greys"}


def plot_outcomes(summary: List[Dict[str, Any]], paths: Sequence[str],
                  path: Union[str, Path]) -> None:
    """One horizontal bar per cell: the fraction of its runs per "outcome: detail"."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cats: Dict[str, int] = {}
    for row in summary:
        for k, n in row.get("by_detail", {}).items():
            cats[k] = cats.get(k, 0) + n
    order = sorted(cats, key=lambda k: (list(_OUTCOME_COLORS).index(k.split(":")[0])
                                        if k.split(":")[0] in _OUTCOME_COLORS else 99, -cats[k]))
    colors: Dict[str, Any] = {}
    for outcome, cmap_name in list(_OUTCOME_COLORS.items()) + [("", "RdPu")]:
        ks = [k for k in order if k.split(":")[0] == outcome or
              (outcome == "" and k.split(":")[0] not in _OUTCOME_COLORS)]
        cmap = plt.get_cmap(cmap_name)
        for i, k in enumerate(ks):
            colors[k] = cmap(0.75 - 0.45 * i / max(1, len(ks)))
    labels = [", ".join(f"{p.split('.')[-1]}={_fmt_value(row[p])}" for p in paths)
              for row in summary]
    fig, ax = plt.subplots(figsize=(9.0, max(2.5, 0.28 * len(summary) + 1.6)))
    left = [0.0] * len(summary)
    for k in order:
        w = [row.get("by_detail", {}).get(k, 0) / row["runs"] if row.get("runs") else 0.0
             for row in summary]
        ax.barh(range(len(summary)), w, left=left, color=colors[k], label=k, height=0.8)
        left = [a + b for a, b in zip(left, w)]
    ax.set_yticks(range(len(summary)), labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("fraction of runs")
    ax.set_title("outcome per cell", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Running.


@dataclass
class SweepResult:
    """What :func:`run_sweep` did and wrote."""

    spec: SweepSpec
    folder: Path
    rows: List[Dict[str, Any]]
    summary: List[Dict[str, Any]]
    table: Path
    files: List[Path]
    new_runs: int
    reused_runs: int
    elapsed_s: float  #: running the new runs, without starting Ray
    ray_init_s: float  #: starting or joining Ray (0 for local processes)
    workers: int  #: worker processes or Ray CPUs
    run_s_total: float  #: sum of the new runs' wall time inside their workers
    run_cpu_s_total: float
    nodes: Dict[str, int] = field(default_factory=dict)  #: new runs per host or Ray node

    @property
    def runs_per_s(self) -> float:
        return self.new_runs / self.elapsed_s if self.new_runs and self.elapsed_s > 0 else 0.0

    @property
    def overhead_per_run_s(self) -> float:
        """Worker time per new run not spent inside a run: scheduling, transfer, idle
        workers at the end, worker start-up (elapsed x workers / runs - mean run time)."""
        if not self.new_runs:
            return 0.0
        return (self.elapsed_s * self.workers - self.run_s_total) / self.new_runs

    def timing(self) -> Dict[str, Any]:
        mean_run = self.run_s_total / self.new_runs if self.new_runs else 0.0
        return {
            "new_runs": self.new_runs,
            "reused_runs": self.reused_runs,
            "workers": self.workers,
            "elapsed_s": self.elapsed_s,
            "ray_init_s": self.ray_init_s,
            "runs_per_s": self.runs_per_s,
            "mean_run_s": mean_run,
            "mean_run_cpu_s": self.run_cpu_s_total / self.new_runs if self.new_runs else 0.0,
            "overhead_per_run_s": self.overhead_per_run_s,
            "overhead_fraction": self.overhead_per_run_s / mean_run if mean_run > 0 else 0.0,
            "runs_per_node": dict(self.nodes),
        }


class _Progress:
    """tqdm when installed, else a plain line on stderr at most every 2 s."""

    def __init__(self, total: int, initial: int, enabled: bool, desc: str):
        self.total, self.n, self.enabled = total, initial, enabled
        self.t0 = time.perf_counter()
        self.last = 0.0
        self.start_n = initial
        self.bar = None
        if enabled:
            try:
                from tqdm import tqdm

                self.bar = tqdm(total=total, initial=initial, desc=desc, unit="run",
                                file=sys.stderr, dynamic_ncols=True, smoothing=0.1)
            except ImportError:
                pass

    @staticmethod
    def _outcomes(tally: Mapping[str, int], done: int) -> str:
        text = f"landed {tally.get('LANDED', 0)}/{done}"
        if tally.get("HARD"):  # deck contacts above the landing-gear limit
            text += f", on deck {tally.get('LANDED', 0) + tally['HARD']}"
        return text

    def update(self, tally: Mapping[str, int], done: int) -> None:
        self.n += 1
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.set_postfix_str(self._outcomes(tally, done), refresh=False)
            self.bar.update(1)
            return
        now = time.perf_counter()
        if now - self.last >= 2.0 or self.n == self.total:
            self.last = now
            rate = (self.n - self.start_n) / max(1e-9, now - self.t0)
            eta = (self.total - self.n) / rate if rate > 0 else float("inf")
            print(f"sweep: {self.n}/{self.total} runs, {rate:.2f} runs/s, ETA {eta:.0f} s, "
                  f"{self._outcomes(tally, done)}", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _table_path(folder: Path, table_format: str) -> Path:
    if table_format == "auto":
        table_format = "parquet" if _have_pyarrow() else "csv"
    if table_format == "parquet":
        if not _have_pyarrow():
            raise SweepError("a Parquet table needs pyarrow: pip install pyarrow (or "
                             "pip install 'deck[sweep]'), or choose CSV")
        return folder / "runs.parquet"
    if table_format == "csv":
        return folder / "runs.csv"
    raise SweepError(f"unknown table format '{table_format}' (auto, parquet or csv)")


def _check_writable(folder: Path) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / ".write_test"
        probe.write_text("")
        probe.unlink()
    except OSError as e:
        raise SweepError(f"{folder}: cannot write there ({e.strerror or e})") from None


def run_sweep(spec: SweepSpec, folder: Union[str, Path], backend: scale.Backend = scale.Backend(),
              *, progress: bool = True, fresh: bool = False, table_format: str = "auto",
              heatmap: Optional[Tuple[str, str]] = None, plots: bool = True,
              heatmap_metric: str = "landed_rate",
              on_run: Optional[Callable[[int, int], None]] = None) -> SweepResult:
    """Runs the sweep into `folder` (resuming from its journal unless `fresh`) and writes the
    table, the summary, sweep.json and (with `plots`) heatmap.png over `heatmap` (default: the
    first two swept fields; none when only one field is swept) and outcomes.png. `on_run(done,
    total)` is called after each new run."""
    folder = Path(folder)
    backend.validate()
    table = _table_path(folder, table_format)
    paths = spec.paths
    if heatmap is not None:
        for h in heatmap:
            if h not in paths:
                raise SweepError(f"the heatmap's field '{h}' is not swept (swept: "
                                 f"{', '.join(paths)})")
        if heatmap[0] == heatmap[1]:
            raise SweepError("the heatmap needs two different fields")
    elif len(paths) >= 2:
        heatmap = (paths[0], paths[1])
    if heatmap_metric not in HEATMAP_METRICS:
        raise SweepError(f"unknown heatmap metric '{heatmap_metric}' (one of "
                         f"{', '.join(HEATMAP_METRICS)})")
    cells = spec.cells()
    # Resolve and check every cell before anything runs.
    cell_params: List[Dict[str, Any]] = []
    keys: List[str] = []
    for cell in cells:
        p = spec.params_for(cell)
        why = p.why_invalid()
        if why:
            desc = ", ".join(f"{k}={_plain(v)}" for k, v in cell.items()) or "the scenario"
            raise SweepError(f"{desc}: {why}")
        cell_params.append(p.to_dict())
        keys.append(scenario_key(p))
    _check_writable(folder)
    build = build_id()

    journal = Journal(folder / JOURNAL)
    if fresh and journal.path.exists():
        journal.path.unlink()
    journal.open()
    try:
        entries, bad = journal.read()
        if bad:
            print(f"sweep: {journal.path}: {bad} unreadable line(s) skipped", file=sys.stderr)
        done: Dict[Tuple[str, int], Dict[str, Any]] = {}
        other_build = 0
        for e in entries:
            if e["build"] != build:
                other_build += 1
                continue
            done.setdefault((e["scenario"], int(e["seed"])), e)
        if other_build:
            print(f"sweep: {other_build} run(s) in the journal were made by another deck build; "
                  "they are not reused", file=sys.stderr)
        # Seed-major order: a sweep stopped early has about as many seeds in every cell.
        todo: List[Tuple[int, int]] = []
        for s in spec.seeds:
            for ci in range(len(cells)):
                if (keys[ci], s) not in done:
                    todo.append((ci, s))
        total = len(cells) * len(spec.seeds)
        reused = total - len(todo)
        # The same scenario may appear in two cells (a field set to its base value): run it once.
        unique: Dict[Tuple[str, int], Tuple[int, int]] = {}
        for ci, s in todo:
            unique.setdefault((keys[ci], s), (ci, s))
        tasks = list(unique.values())
        _write_manifest(folder, spec, backend, table, status="running", build=build)
        bar = _Progress(total, reused, progress and bool(tasks), "sweep")
        # The progress line counts this grid's runs only (a journal may hold other cells).
        mine = {(keys[ci], s) for ci in range(len(cells)) for s in spec.seeds} & set(done)
        tally = collections.Counter(done[k]["result"].get("outcome") for k in mine)
        n_done = len(mine)
        run_s = run_cpu = 0.0
        ray_init = 0.0
        workers = backend.jobs
        elapsed = 0.0
        nodes: Dict[str, int] = {}
        try:
            if tasks:
                items = [(cell_params[ci], s) for ci, s in tasks]
                session_cm = (scale.RaySession(backend) if backend.kind == "ray"
                              else contextlib.nullcontext())
                with session_cm as session:
                    if session is not None:  # Ray: started or joined once, timed apart
                        ray_init, workers = session.init_s, session.cpus
                    t0 = time.perf_counter()
                    for i, out in scale.imap_unordered(run_task, items, backend):
                        n_done = _record(journal, done, keys, tasks[i], out, build, tally,
                                         n_done)
                        run_s += out["run_s"]
                        run_cpu += out["run_cpu_s"]
                        node = out.get("node", out["host"])
                        nodes[node] = nodes.get(node, 0) + 1
                        bar.update(tally, n_done)
                        if on_run:
                            on_run(bar.n, total)
                    elapsed = time.perf_counter() - t0
        finally:
            bar.close()
    finally:
        journal.close()

    results = {(ci, s): done[(keys[ci], s)]["result"]
               for ci in range(len(cells)) for s in spec.seeds}
    rows: List[Dict[str, Any]] = []
    for ci, cell in enumerate(cells):
        for s in spec.seeds:
            e = done[(keys[ci], s)]
            row: Dict[str, Any] = {k: _plain(v) for k, v in cell.items()}
            row["seed"] = s
            for k, v in e["result"].items():
                if k != "seed":
                    # A result field named like a swept field (e.g. `vehicle`) keeps both.
                    row[f"result.{k}" if k in cell else k] = v
            row["run_s"] = float(e["run_s"])
            row["run_cpu_s"] = float(e["run_cpu_s"])
            rows.append(row)
    cols = _columns(rows)
    _write_table(rows, cols, table)
    summary = summarize_cells(spec, results)
    _write_summary(summary, folder)
    files = [table, folder / SUMMARY_CSV, folder / SUMMARY_JSON]
    if plots:
        if heatmap is not None:
            plot_heatmap(summary, heatmap[0], heatmap[1], folder / HEATMAP, paths,
                         title=f"{heatmap_metric.replace('_', ' ')}, {len(spec.seeds)} seeds "
                               "per cell (label: rate, runs)", metric=heatmap_metric)
            files.append(folder / HEATMAP)
        plot_outcomes(summary, paths, folder / OUTCOMES)
        files.append(folder / OUTCOMES)
    res = SweepResult(spec, folder, rows, summary, table, files, len(tasks), reused, elapsed,
                      ray_init, workers, run_s, run_cpu, nodes)
    _write_manifest(folder, spec, backend, table, status="done", build=build, cols=cols,
                    result=res)
    return res


def _record(journal: Journal, done: Dict[Tuple[str, int], Dict[str, Any]], keys: List[str],
            task: Tuple[int, int], out: Dict[str, Any], build: str,
            tally: "collections.Counter[str]", n_done: int) -> int:
    ci, seed = task
    if out["build"] != build:
        raise SweepError(
            f"a worker on host {out['host']} runs another deck build ({out['build']}, this "
            f"process {build}): install the same deck on every node (docs/scale.md)")
    entry = {"scenario": keys[ci], "seed": seed, "build": out["build"], "result": out["result"],
             "run_s": out["run_s"], "run_cpu_s": out["run_cpu_s"], "host": out["host"],
             "node": out.get("node", out["host"])}
    journal.append(entry)
    done[(keys[ci], seed)] = entry
    tally[out["result"].get("outcome")] += 1
    return n_done + 1


def _write_manifest(folder: Path, spec: SweepSpec, backend: scale.Backend, table: Path, *,
                    status: str, build: str, cols: Optional[List[Tuple[str, str]]] = None,
                    result: Optional[SweepResult] = None) -> None:
    from . import __version__

    m: Dict[str, Any] = {
        "status": status,
        "written": datetime.datetime.now().isoformat(timespec="seconds"),
        "deck_version": __version__,
        "build": build,
        "base": spec.base_description(),
        **spec.to_json(),
        "cells": len(spec.cells()),
        "runs": len(spec.cells()) * len(spec.seeds),
        "backend": backend.describe(),
        "table": table.name,
        "measured_columns": list(MEASURED_COLUMNS),
    }
    if cols is not None:
        m["columns"] = cols
    if result is not None:
        m["timing"] = result.timing()
        m["files"] = [p.name for p in result.files]
    tmp = folder / (MANIFEST + ".tmp")
    tmp.write_text(json.dumps(m, indent=2) + "\n")
    os.replace(tmp, folder / MANIFEST)
