"""Sweeps and Monte Carlo studies over the numbers of a spec, on any executor.

A `Study` is a spec (as JSON text) and what to compute at each point: ``"analyze"`` (the
certified eigenvalues of the chain), ``"design"`` (the design loop of sec. 4 and its verdict) or
``"check"`` (the closed loop with the gains as they stand in the spec -- fixed gains -- judged
against the design's targets: certified poles, the verdict of design/verdict.hpp, the damping of
each mode). Points name spec numbers by JSON pointer (``/chain/3/mass``,
``/chain/1/position_gain``); they come from a `Grid` (every combination), from `Samples`
(random draws from stated distributions, sample ``i`` drawn from its own generator seeded by
``(seed, i)``, so that a sample does not depend on the others or on the order of execution), or
from a list of mappings.

`sweep` runs the points in-process (``executor=None``) or on any
``concurrent.futures.Executor``: a ``ProcessPoolExecutor`` for the machine's cores, a Dask
``distributed.Client(...).get_executor()`` for a cluster (pyflexarm never imports Dask). It
submits at most ``max_in_flight`` chunks at a time, returns the records in input order and
records a failing point (its error) without stopping. Each record is a small picklable
`SweepRecord`; `SweepResult` gives them as numpy arrays, JSON, or Parquet (with pyarrow).

Example::

    import numpy as np, pyflexarm as fa
    study = fa.Study.from_spec("examples/specs/case2_robustness.json", kind="check", gains="design")
    result = fa.sweep(study, fa.Grid({"/chain/3/mass": np.linspace(0, 0.5, 101)}))
    arrays = result.arrays()   # arrays["specification_met"], arrays["worst_damping_ratio"], ...
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import itertools
import json
import math
import os
from typing import Any, Iterable, Iterator, Mapping, Sequence, Union

import numpy as np

from . import _core

__all__ = [
    "Grid",
    "LogUniform",
    "Normal",
    "Samples",
    "Study",
    "SweepRecord",
    "SweepResult",
    "Uniform",
    "sweep",
]

KINDS = ("analyze", "design", "check")


# ---- distributions ---------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Uniform:
    """Uniform on [low, high]."""

    low: float
    high: float

    def draw(self, rng: np.random.Generator) -> float:
        """One value.

        Parameters
        ----------
        rng : numpy.random.Generator

        Returns
        -------
        float
        """
        return float(rng.uniform(self.low, self.high))


@dataclasses.dataclass(frozen=True)
class Normal:
    """Normal with the given mean and standard deviation."""

    mean: float
    std: float

    def draw(self, rng: np.random.Generator) -> float:
        """One value.

        Parameters
        ----------
        rng : numpy.random.Generator

        Returns
        -------
        float
        """
        return float(rng.normal(self.mean, self.std))


@dataclasses.dataclass(frozen=True)
class LogUniform:
    """log(value) uniform on [log low, log high] (low, high > 0)."""

    low: float
    high: float

    def draw(self, rng: np.random.Generator) -> float:
        """One value.

        Parameters
        ----------
        rng : numpy.random.Generator

        Returns
        -------
        float
        """
        return float(math.exp(rng.uniform(math.log(self.low), math.log(self.high))))


Distribution = Union[Uniform, Normal, LogUniform]


# ---- points ----------------------------------------------------------------------------------


class Grid:
    """Every combination of the given values (the last parameter varies fastest).

    Parameters
    ----------
    axes : Mapping[str, Sequence[float]]
        JSON pointer -> values, e.g. ``{"/chain/3/mass": np.linspace(0, 0.5, 11)}``.
    """

    def __init__(self, axes: Mapping[str, Sequence[float]]) -> None:
        if not axes:
            raise ValueError("Grid: needs at least one parameter")
        self.names = tuple(axes)
        self.axes = tuple(tuple(float(v) for v in np.asarray(values, dtype=float).ravel()) for values in axes.values())

    def __len__(self) -> int:
        return math.prod(len(a) for a in self.axes)

    def __iter__(self) -> Iterator[tuple[float, ...]]:
        return iter(itertools.product(*self.axes))


class Samples:
    """`n` random samples; sample ``i`` is drawn from ``numpy.random.default_rng([seed, i])``, so
    that it is the same whatever the order of execution and whatever `n` is.

    Parameters
    ----------
    distributions : Mapping[str, Uniform | Normal | LogUniform]
        JSON pointer -> distribution.
    n : int
        Number of samples.
    seed : int
        The study's seed.
    """

    def __init__(self, distributions: Mapping[str, Distribution], n: int, seed: int = 0) -> None:
        if not distributions:
            raise ValueError("Samples: needs at least one parameter")
        if n < 0:
            raise ValueError("Samples: n must not be negative")
        self.names = tuple(distributions)
        self.distributions = tuple(distributions.values())
        self.n = int(n)
        self.seed = int(seed)

    def sample(self, i: int) -> tuple[float, ...]:
        """The values of sample `i`.

        Parameters
        ----------
        i : int

        Returns
        -------
        tuple of float
        """
        rng = np.random.default_rng([self.seed, i])
        return tuple(d.draw(rng) for d in self.distributions)

    def __len__(self) -> int:
        return self.n

    def __iter__(self) -> Iterator[tuple[float, ...]]:
        return (self.sample(i) for i in range(self.n))


Points = Union[Grid, Samples, Sequence[Mapping[str, float]]]


def _names_and_values(points: Points) -> tuple[tuple[str, ...], int, Iterable[tuple[float, ...]]]:
    if isinstance(points, (Grid, Samples)):
        return points.names, len(points), points
    rows = list(points)
    if not rows:
        return (), 0, []
    names = tuple(rows[0])
    for k, row in enumerate(rows):
        if tuple(row) != names:
            raise ValueError(f"points[{k}]: names {sorted(row)} differ from those of points[0] {sorted(names)}")
    return names, len(rows), [tuple(float(row[n]) for n in names) for row in rows]


# ---- the study -------------------------------------------------------------------------------


def _unescape(token: str) -> str:
    return token.replace("~1", "/").replace("~0", "~")


def set_pointer(document: Any, pointer: str, value: Any) -> None:
    """Sets the value at a JSON pointer (RFC 6901) of a parsed document; the parent must exist.

    Parameters
    ----------
    document : dict or list
        The parsed JSON document (changed in place).
    pointer : str
        E.g. ``/chain/3/mass``; the last token may add a member to an object.
    value : Any

    Returns
    -------
    None

    Raises
    ------
    ValueError
        Naming the pointer, when its parent does not exist.
    """
    if not pointer.startswith("/"):
        raise _core.InvalidArgument(f"{pointer}: a JSON pointer starts with '/'")
    tokens = [_unescape(t) for t in pointer[1:].split("/")]
    node = document
    for depth, token in enumerate(tokens[:-1]):
        node = _child(node, token, "/" + "/".join(pointer[1:].split("/")[: depth + 1]))
    last = tokens[-1]
    if isinstance(node, list):
        index = _index(node, last, pointer)
        node[index] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise _core.InvalidArgument(f"{pointer}: the parent is not an object or an array")


def _index(node: list, token: str, pointer: str) -> int:
    if not token.isdigit() or int(token) >= len(node):
        raise _core.InvalidArgument(f"{pointer}: no element {token!r} (the array has {len(node)})")
    return int(token)


def _child(node: Any, token: str, pointer: str) -> Any:
    if isinstance(node, list):
        return node[_index(node, token, pointer)]
    if isinstance(node, dict) and token in node:
        return node[token]
    raise _core.InvalidArgument(f"{pointer}: no such member")


def _spec_text(spec: Any) -> str:
    """JSON text of a spec given as a path, a mapping, JSON text or an ArmSpec."""
    from . import _json_text  # the package's NaN-safe conversion

    if isinstance(spec, _core.ArmSpec):
        return _core.spec_to_json(spec)
    if isinstance(spec, Mapping):
        return _json_text(spec)
    if isinstance(spec, os.PathLike) or (isinstance(spec, str) and not spec.lstrip().startswith("{")):
        with open(os.fspath(spec), encoding="utf-8") as f:
            return f.read()
    if isinstance(spec, str):
        return spec
    raise TypeError(f"a spec is a path, a mapping, JSON text or an ArmSpec, not {type(spec).__name__}")


@dataclasses.dataclass(frozen=True)
class Study:
    """What a sweep computes at each point.

    Parameters
    ----------
    spec : str
        The base spec as JSON text (`from_spec` takes paths, mappings and ArmSpec).
    kind : str
        ``"analyze"``, ``"design"`` or ``"check"`` (the closed loop with the spec's gains).
    target_tolerance : float
        ``"check"``: a target is met within this relative distance (default 0.05; fixed gains
        meet the design's own tolerance only at the design point).
    count : int or None
        Roots searched: default ``analysis.eigenvalues`` for analyze, the design section's
        ``checked_root_count()`` (its targets and ``check_modes`` more) for check, as the
        design's own verdict.
    origin : str
        Names the spec in messages.
    """

    spec: str
    kind: str = "check"
    target_tolerance: float = 0.05
    count: int | None = None
    origin: str = "sweep"

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise _core.InvalidArgument(f"kind: unknown study kind {self.kind!r} (expected analyze, design or check)")
        base = _core.parse_spec(self.spec, self.origin)  # the base spec must be valid
        if self.kind in ("design", "check") and base.design is None:
            raise _core.InvalidArgument(f"/design: a {self.kind} study needs a design section (the targets)")

    @classmethod
    def from_spec(
        cls,
        spec: Any,
        kind: str = "check",
        gains: Any = None,
        target_tolerance: float = 0.05,
        count: int | None = None,
    ) -> Study:
        """A study of a spec given as a path, a mapping, JSON text or an ArmSpec.

        Parameters
        ----------
        spec : str, os.PathLike, Mapping or ArmSpec
        kind : str, optional
            ``"analyze"``, ``"design"`` or ``"check"`` (default).
        gains : None, "design" or (float, float), optional
            For a check: ``"design"`` runs the design loop once on the base spec and writes its
            gains into the actuated joint; a pair (kp, kv) writes those; None keeps the spec's.
        target_tolerance : float, optional
        count : int, optional

        Returns
        -------
        Study
        """
        text = _spec_text(spec)
        if gains is not None:
            base = _core.parse_spec(text, "sweep")
            if base.design is None or not base.actuators:
                raise _core.InvalidArgument("/design: gains need a design section and an actuator")
            joint = base.actuators[0].element
            if isinstance(gains, str):
                if gains != "design":
                    raise _core.InvalidArgument(f"gains: expected 'design' or (kp, kv), got {gains!r}")
                designed = _core.design(base.plant, base.design)
                kp, kv = designed.position_gain, designed.velocity_gain
            else:
                kp, kv = (float(g) for g in gains)
            document = json.loads(text)
            set_pointer(document, f"/chain/{joint}/position_gain", kp)
            set_pointer(document, f"/chain/{joint}/velocity_gain", kv)
            text = json.dumps(document)
        return cls(text, kind, target_tolerance, count)


# ---- records ---------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class SweepRecord:
    """The outcome of one point (picklable; equal records are bit-identical).

    ``ok`` is False when the point raised (``error`` holds ``"Type: message"``); the other fields
    then keep their defaults. ``specification_met`` and the verdict flags are None for analyze.
    ``poles`` are the roots found (by |s|), ``damping`` their damping ratios (None for a root at
    s = 0, which has none; ``worst_damping_ratio`` is the smallest of the others), ``dominant`` the
    roots nearest the targets (check and design). ``counted`` is -1 where the library's count
    is None (unresolved), so that the records' counts form an integer array.
    """

    index: int
    values: tuple[float, ...]
    ok: bool = False
    error: str = ""
    status: str = ""
    certified: bool = False
    found: int = 0
    counted: int = -1
    poles: tuple[complex, ...] = ()
    damping: tuple[float | None, ...] = ()
    dominant: tuple[complex, ...] = ()
    specification_met: bool | None = None
    targets_met: bool | None = None
    stable: bool | None = None
    targets_dominant: bool | None = None
    failures: tuple[str, ...] = ()
    worst_damping_ratio: float = math.nan
    smallest_decay_rate: float = math.nan
    position_gain: float = math.nan
    velocity_gain: float = math.nan
    iterations: int = 0

    def to_dict(self) -> dict[str, Any]:
        """The record as JSON-ready values (complex -> [re, im], non-finite -> None).

        Returns
        -------
        dict
        """
        out: dict[str, Any] = {}
        for field in dataclasses.fields(self):
            out[field.name] = _jsonable(getattr(self, field.name))
        return out


def _jsonable(value: Any) -> Any:
    if isinstance(value, complex):
        return [_jsonable(value.real), _jsonable(value.imag)]
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, tuple):
        return [_jsonable(v) for v in value]
    return value


def _summary(poles: Sequence[complex]) -> tuple[tuple[float | None, ...], float, float]:
    # a root at s = 0 (a rigid-body mode) has no damping ratio: None, and no part in the worst
    damping = tuple((-p.real / abs(p)) if abs(p) > 0 else None for p in poles)
    defined = [z for z in damping if z is not None]
    worst = min(defined) if defined else math.nan
    decay = min(-p.real for p in poles) if poles else math.nan
    return damping, worst, decay


def _count(counted: int | None) -> int:
    """A root count for the records' integer arrays: -1 where the count was unresolved (None)."""
    return -1 if counted is None else int(counted)


def _verdict_fields(v: Any) -> dict[str, Any]:
    return {
        "specification_met": bool(v.specification_met),
        "targets_met": bool(v.targets_met),
        "stable": bool(v.stable),
        "targets_dominant": bool(v.targets_dominant),
        "failures": tuple(v.failures),
    }


def _run_point(
    study: Study, names: tuple[str, ...], index: int, values: tuple[float, ...], seeds: Sequence[complex] = ()
) -> SweepRecord:
    try:
        document = json.loads(study.spec)
        for name, value in zip(names, values):
            set_pointer(document, name, value)
        spec = _core.parse_spec(json.dumps(document), study.origin)
        fields: dict[str, Any] = {}
        if study.kind == "analyze":
            options = spec.analysis
            if study.count is not None:
                options = _core.AnalysisOptions(study.count, 0, options.points_per_element)
            else:
                options = _core.AnalysisOptions(options.eigenvalues, 0, options.points_per_element)
            roots = _core.analyze(spec, options).roots
            poles = tuple(complex(r.value) for r in roots.roots)
            fields.update(status=str(roots.status), certified=bool(roots.certified), found=roots.found_in_disc,
                          counted=_count(roots.counted_in_disc))
        elif study.kind == "check":
            d = spec.design
            count = study.count if study.count is not None else d.checked_root_count()
            options = _core.VerdictOptions(study.target_tolerance, d.stability_margin, d.light_damping)
            check = _core.check_closed_loop(spec.chain, list(d.targets), options, count, list(seeds))
            roots = check.roots
            poles = tuple(complex(r.value) for r in roots.roots)
            joint = spec.chain.joint(spec.actuators[0].element) if spec.actuators else None
            fields.update(status=str(roots.status), certified=bool(roots.certified), found=roots.found_in_disc,
                          counted=_count(roots.counted_in_disc), dominant=tuple(complex(z) for z in check.dominant),
                          **_verdict_fields(check.verdict))
            if joint is not None:
                fields.update(position_gain=float(joint.position_gain), velocity_gain=float(joint.velocity_gain))
        else:  # design
            result = _core.design(spec.plant, spec.design)
            poles = tuple(complex(m.eigenvalue) for m in result.verdict.modes)
            targets = [complex(t) for t in result.targets]
            fields.update(status=str(result.status), certified=bool(result.higher_modes_certified),
                          found=result.higher_modes_found, counted=_count(result.higher_modes_counted),
                          dominant=_track(poles, targets), position_gain=float(result.position_gain),
                          velocity_gain=float(result.velocity_gain), iterations=len(result.iterations) - 1,
                          **_verdict_fields(result.verdict))
        damping, worst, decay = _summary(poles)
        return SweepRecord(index, tuple(values), ok=True, poles=poles, damping=damping, worst_damping_ratio=worst,
                           smallest_decay_rate=decay, **fields)
    except Exception as error:  # a failing point is recorded, the sweep goes on
        return SweepRecord(index, tuple(values), ok=False, error=f"{type(error).__name__}: {error}")


def _track(poles: Sequence[complex], targets: Sequence[complex]) -> tuple[complex, ...]:
    """For each target the nearest pole not yet taken (as design_loop.hpp's track)."""
    taken = [False] * len(poles)
    out = []
    for t in targets:
        best = -1
        for k, p in enumerate(poles):
            if not taken[k] and (best < 0 or abs(p - t) < abs(poles[best] - t)):
                best = k
        if best < 0:
            break
        taken[best] = True
        out.append(poles[best])
    return tuple(out)


def _run_chunk(study: Study, names: tuple[str, ...], chunk: list[tuple[int, tuple[float, ...]]]) -> list[SweepRecord]:
    """One task: the points of a chunk, in order (a top-level function, so that it pickles).

    In a fixed-gain check each point's root search starts from the previous point's poles
    (neighbours seed neighbours; every point is still certified). The chunks are the same
    whatever the executor, so the records are too."""
    records: list[SweepRecord] = []
    seeds: tuple[complex, ...] = ()
    for i, v in chunk:
        record = _run_point(study, names, i, v, seeds)
        seeds = record.poles if record.ok and study.kind == "check" else ()
        records.append(record)
    return records


# ---- results ---------------------------------------------------------------------------------


class SweepResult:
    """The records of a sweep in input order, with numpy, JSON and Parquet views.

    Parameters
    ----------
    kind : str
        The study's kind.
    names : tuple of str
        The swept JSON pointers (the columns of ``values``).
    records : list of SweepRecord
    """

    def __init__(self, kind: str, names: tuple[str, ...], records: list[SweepRecord]) -> None:
        self.kind = kind
        self.names = names
        self.records = records

    def __len__(self) -> int:
        return len(self.records)

    def __getitem__(self, i: int) -> SweepRecord:
        return self.records[i]

    def __iter__(self) -> Iterator[SweepRecord]:
        return iter(self.records)

    @property
    def errors(self) -> list[SweepRecord]:
        """The records of the points that failed."""
        return [r for r in self.records if not r.ok]

    def arrays(self) -> dict[str, np.ndarray]:
        """The records as numpy arrays, one entry per field.

        Returns
        -------
        dict of str to numpy.ndarray
            ``values`` (N, P); ``ok``, ``certified`` and the verdict flags (bool; False where
            unknown); ``found``, ``counted``, ``iterations`` (int); ``worst_damping_ratio``,
            ``smallest_decay_rate``, ``position_gain``, ``velocity_gain`` (float, NaN where
            unknown); ``poles``, ``dominant`` (complex) and ``damping`` (float, NaN for a root at
            s = 0), (N, K) padded with NaN.
        """
        n = len(self.records)
        out: dict[str, np.ndarray] = {
            "index": np.array([r.index for r in self.records], dtype=np.int64),
            "values": np.array([r.values for r in self.records], dtype=float).reshape(n, len(self.names)),
        }
        for name in ("ok", "certified"):
            out[name] = np.array([getattr(r, name) for r in self.records], dtype=bool)
        for name in ("specification_met", "targets_met", "stable", "targets_dominant"):
            out[name] = np.array([bool(getattr(r, name)) for r in self.records], dtype=bool)
        for name in ("found", "counted", "iterations"):
            out[name] = np.array([getattr(r, name) for r in self.records], dtype=np.int64)
        for name in ("worst_damping_ratio", "smallest_decay_rate", "position_gain", "velocity_gain"):
            out[name] = np.array([getattr(r, name) for r in self.records], dtype=float)
        for name, dtype in (("poles", complex), ("dominant", complex), ("damping", float)):
            width = max((len(getattr(r, name)) for r in self.records), default=0)
            a = np.full((n, width), np.nan, dtype=dtype)
            for i, r in enumerate(self.records):
                row = getattr(r, name)
                a[i, : len(row)] = [np.nan if v is None else v for v in row]
            out[name] = a
        return out

    def to_dict(self) -> dict[str, Any]:
        """The sweep as JSON-ready values.

        Returns
        -------
        dict
            ``{"kind", "parameters", "records": [SweepRecord.to_dict(), ...]}``.
        """
        return {"kind": self.kind, "parameters": list(self.names), "records": [r.to_dict() for r in self.records]}

    def to_json(self, indent: int | None = None) -> str:
        """The sweep as JSON text (standard JSON: non-finite numbers as null).

        Parameters
        ----------
        indent : int or None, optional

        Returns
        -------
        str
        """
        return json.dumps(self.to_dict(), indent=indent, allow_nan=False)

    def to_parquet(self, path: str | os.PathLike[str]) -> None:
        """Writes the records as a Parquet table (needs pyarrow): one column per swept parameter
        (named by its pointer) and per scalar field, list columns for poles (``poles_re``,
        ``poles_im``), ``damping``, ``dominant_re``/``dominant_im`` and ``failures``.

        Parameters
        ----------
        path : str or os.PathLike

        Returns
        -------
        None

        Raises
        ------
        ImportError
            Without pyarrow.
        """
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError as error:
            msg = "SweepResult.to_parquet needs pyarrow (pip install pyarrow)"
            raise ImportError(msg) from error
        columns: dict[str, Any] = {}
        for k, name in enumerate(self.names):
            columns[name] = [r.values[k] for r in self.records]
        for field in dataclasses.fields(SweepRecord):
            if field.name in ("values", "poles", "dominant", "damping", "failures"):
                continue
            columns[field.name] = [getattr(r, field.name) for r in self.records]
        for name in ("poles", "dominant"):
            columns[name + "_re"] = [[z.real for z in getattr(r, name)] for r in self.records]
            columns[name + "_im"] = [[z.imag for z in getattr(r, name)] for r in self.records]
        columns["damping"] = [list(r.damping) for r in self.records]
        columns["failures"] = [list(r.failures) for r in self.records]
        table = pa.table(columns)
        table = table.replace_schema_metadata({"kind": self.kind, "parameters": json.dumps(list(self.names))})
        pq.write_table(table, os.fspath(path))


# ---- the sweep -------------------------------------------------------------------------------


def _chunks(values: Iterable[tuple[float, ...]], size: int) -> Iterator[list[tuple[int, tuple[float, ...]]]]:
    chunk: list[tuple[int, tuple[float, ...]]] = []
    for item in enumerate(values):
        chunk.append(item)
        if len(chunk) == size:
            yield chunk
            chunk = []
    if chunk:
        yield chunk


def _workers(executor: cf.Executor) -> int:
    n = getattr(executor, "_max_workers", None)  # ProcessPoolExecutor, ThreadPoolExecutor
    return int(n) if isinstance(n, int) and n > 0 else (os.cpu_count() or 1)


#: Consecutive points per task; they seed each other's root searches (see sweep).
DEFAULT_CHUNK_SIZE = 16


def sweep(
    study: Study,
    points: Points,
    executor: cf.Executor | None = None,
    *,
    chunk_size: int | None = None,
    max_in_flight: int | None = None,
    progress: bool = False,
) -> SweepResult:
    """Runs a study at every point, in-process or on an executor.

    Parameters
    ----------
    study : Study
        The spec and what to compute (`Study.from_spec`).
    points : Grid, Samples or sequence of Mapping[str, float]
        The points: JSON pointer -> value.
    executor : concurrent.futures.Executor, optional
        None runs in this process; a ``ProcessPoolExecutor`` uses the machine's cores; a Dask
        ``distributed.Client(...).get_executor()`` runs on a cluster.
    chunk_size : int, optional
        Consecutive points per task (default 16, whatever the executor: a chunk's points seed
        each other's root searches, so the same chunks give bit-identical records anywhere), so
        that the per-task cost of an executor is spread over several points.
    max_in_flight : int, optional
        Tasks submitted but not finished (default 2 per worker): never all at once.
    progress : bool, optional
        A tqdm progress bar (when tqdm is installed).

    Returns
    -------
    SweepResult
        The records in input order; a point that raised has ``ok=False`` and its error.
    """
    if not isinstance(study, Study):
        raise TypeError(f"study must be a Study, not {type(study).__name__}")
    names, n, values = _names_and_values(points)
    bar = None
    if progress:
        try:
            from tqdm.auto import tqdm

            bar = tqdm(total=n, unit="point")
        except ImportError:
            bar = None
    records: list[SweepRecord | None] = [None] * n
    size = max(1, DEFAULT_CHUNK_SIZE if chunk_size is None else chunk_size)
    try:
        if executor is None:
            for chunk in _chunks(values, size):
                for r in _run_chunk(study, names, chunk):
                    records[r.index] = r
                if bar is not None:
                    bar.update(len(chunk))
        else:
            workers = _workers(executor)
            limit = max_in_flight if max_in_flight is not None else 2 * workers
            chunks = _chunks(values, size)
            pending: dict[cf.Future, list[tuple[int, tuple[float, ...]]]] = {}

            def submit_next() -> bool:
                chunk = next(chunks, None)
                if chunk is None:
                    return False
                pending[executor.submit(_run_chunk, study, names, chunk)] = chunk
                return True

            while len(pending) < max(1, limit) and submit_next():
                pass
            while pending:
                done, _ = cf.wait(list(pending), return_when=cf.FIRST_COMPLETED)
                for future in done:
                    chunk = pending.pop(future)
                    try:
                        for r in future.result():
                            records[r.index] = r
                    except Exception as error:  # the task itself failed (a worker died): its points
                        for i, v in chunk:
                            records[i] = SweepRecord(i, v, ok=False, error=f"{type(error).__name__}: {error}")
                    if bar is not None:
                        bar.update(len(chunk))
                    submit_next()
    finally:
        if bar is not None:
            bar.close()
    missing = [i for i, r in enumerate(records) if r is None]
    if missing:  # pragma: no cover - every chunk reports its points
        raise RuntimeError(f"sweep: no record for points {missing[:10]}")
    return SweepResult(study.kind, names, [r for r in records if r is not None])
