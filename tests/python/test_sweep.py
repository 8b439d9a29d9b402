"""pyflexarm.sweep: points by JSON pointer, per-sample seeding, bounded submission, failing
points recorded, and bit-identical records in-process, on a ProcessPoolExecutor and on a Dask
distributed.LocalCluster."""

from __future__ import annotations

import concurrent.futures as cf
import json
import math
import threading

import numpy as np
import pytest
from conftest import spec_path

import pyflexarm as fa

ROBUSTNESS = "case2_robustness"
MASS = "/chain/3/mass"
INERTIA = "/chain/3/inertia"


@pytest.fixture(scope="module")
def study() -> fa.Study:
    # the case-2 design's gains written into the spec: a fixed-gain check at every point
    return fa.Study.from_spec(spec_path(ROBUSTNESS), kind="check", gains="design")


def payload_points() -> list[dict[str, float]]:
    points = [{MASS: m, INERTIA: 0.01 * m} for m in np.linspace(0.0, 0.5, 7)]
    points.insert(3, {MASS: -0.1, INERTIA: 0.0})  # deliberately invalid: a negative mass
    return points


def fingerprint(result: fa.SweepResult) -> tuple[str, str, dict[str, bytes]]:
    """Bit identity: repr of every record (float repr round-trips exactly, so equal text means
    equal doubles), the JSON, and the bytes of every array."""
    arrays = {k: v.tobytes() for k, v in result.arrays().items()}
    return repr(result.records), result.to_json(), arrays


# Records are bit-identical for the same chunks: a chunk's points seed each other's root
# searches, so every comparison of executors below runs the same chunking.
CHUNK = 2


@pytest.fixture(scope="module")
def in_process(study: fa.Study) -> fa.SweepResult:
    return fa.sweep(study, payload_points(), chunk_size=CHUNK)


# ---- points ----------------------------------------------------------------------------------


def test_grid_is_every_combination_with_the_last_parameter_fastest() -> None:
    grid = fa.Grid({"/a": [1, 2], "/b": [10, 20, 30]})
    assert len(grid) == 6
    assert list(grid) == [(1, 10), (1, 20), (1, 30), (2, 10), (2, 20), (2, 30)]


def test_samples_are_seeded_per_sample() -> None:
    dists = {"/chain/0/EI": fa.Normal(1.0, 0.05), "/chain/3/mass": fa.Uniform(0.0, 0.5)}
    few, many = fa.Samples(dists, 5, seed=7), fa.Samples(dists, 50, seed=7)
    # sample 3 does not depend on how many samples there are, nor on drawing 0..2 first
    assert few.sample(3) == many.sample(3) == list(many)[3]
    # and it is exactly numpy's generator seeded by (seed, index), drawn in the stated order
    rng = np.random.default_rng([7, 3])
    assert few.sample(3) == (float(rng.normal(1.0, 0.05)), float(rng.uniform(0.0, 0.5)))
    assert fa.Samples(dists, 5, seed=8).sample(3) != few.sample(3)
    lu = fa.Samples({"/x": fa.LogUniform(1e-3, 1e3)}, 200, seed=1)
    assert all(1e-3 <= v[0] <= 1e3 for v in lu)


def test_set_pointer_follows_rfc_6901_and_names_a_missing_parent() -> None:
    from pyflexarm.sweep import set_pointer

    doc = {"chain": [{"EI": 1.0}], "a/b": {"~c": 0}}
    set_pointer(doc, "/chain/0/EI", 2.0)
    set_pointer(doc, "/a~1b/~0c", 5)
    assert doc == {"chain": [{"EI": 2.0}], "a/b": {"~c": 5}}
    with pytest.raises(ValueError, match="/chain/4: no element"):
        set_pointer(doc, "/chain/4/EI", 1.0)
    with pytest.raises(ValueError, match="/nothing: no such member"):
        set_pointer(doc, "/nothing/x", 1.0)


def test_a_study_refuses_an_unknown_kind_and_a_check_without_design() -> None:
    with pytest.raises(ValueError, match="kind: unknown study kind"):
        fa.Study.from_spec(spec_path(ROBUSTNESS), kind="simulate")
    no_design = json.loads(spec_path("book_majette_fig4_1").read_text())
    no_design.pop("design", None)
    with pytest.raises(ValueError, match="/design"):
        fa.Study.from_spec(no_design, kind="check")


# ---- in-process ------------------------------------------------------------------------------


def test_a_failing_point_is_recorded_and_the_sweep_goes_on(in_process: fa.SweepResult) -> None:
    assert len(in_process) == 8
    assert [r.index for r in in_process] == list(range(8))
    bad = in_process[3]
    assert not bad.ok
    assert "/chain/3/mass" in bad.error and "negative" in bad.error
    assert [r.index for r in in_process.errors] == [3]
    assert all(r.ok for i, r in enumerate(in_process) if i != 3)
    arrays = in_process.arrays()
    assert arrays["ok"].tolist() == [i != 3 for i in range(8)]
    assert math.isnan(arrays["worst_damping_ratio"][3])


def test_check_records_agree_with_single_analyze_runs(study: fa.Study, in_process: fa.SweepResult) -> None:
    # each record's poles against `analyze` of the spec at that payload (gains included): the
    # same chain, an independent search (10 roots, other seeds), so they agree to the roots'
    # accuracy (~1e-10 relative); 1e-8 leaves room
    base = json.loads(study.spec)
    for record in in_process:
        if not record.ok:
            continue
        doc = json.loads(json.dumps(base))
        doc["chain"][3]["mass"], doc["chain"][3]["inertia"] = record.values
        eigenvalues = fa.analyze(fa.spec_from_dict(doc)).roots.values()
        for pole, zeta in zip(record.poles, record.damping):
            assert np.min(np.abs(eigenvalues - pole)) <= 1e-8 * abs(pole)
            if pole == 0:  # a root at s = 0 has no damping ratio
                assert zeta is None
            else:
                assert zeta == pytest.approx(-pole.real / abs(pole), rel=1e-15)
        assert record.certified and record.found == record.counted
        assert record.worst_damping_ratio == min(z for z in record.damping if z is not None)
        assert record.smallest_decay_rate == min(-p.real for p in record.poles)
    # at the design point (no payload) the designed gains meet the targets
    assert in_process[0].values == (0.0, 0.0)
    assert in_process[0].specification_met is True
    target = complex(-1.36, 1.36)
    # the design's tolerance (1e-6 relative), for the target and its conjugate
    assert min(abs(d - target) for d in in_process[0].dominant) <= 1e-6 * abs(target)
    assert min(abs(d - target.conjugate()) for d in in_process[0].dominant) <= 1e-6 * abs(target)


def test_analyze_and_design_points(study: fa.Study) -> None:
    ei = [0.9, 1.1]
    analyze = fa.sweep(fa.Study(study.spec, kind="analyze"), fa.Grid({"/chain/0/EI": ei}))
    for record, value in zip(analyze, ei):
        doc = json.loads(study.spec)
        doc["chain"][0]["EI"] = value
        direct = fa.analyze(fa.spec_from_dict(doc)).roots
        assert record.poles == tuple(complex(r.value) for r in direct.roots)  # the same run
        assert record.specification_met is None
    designed = fa.sweep(fa.Study(study.spec, kind="design"), [{MASS: 0.1}])
    record = designed[0]
    assert record.ok and record.status == "converged" and record.iterations >= 1
    target = complex(-1.36, 1.36)
    assert min(abs(d - target) for d in record.dominant) <= 1e-6 * abs(target)


def test_results_as_json_and_parquet(in_process: fa.SweepResult, tmp_path) -> None:
    parsed = json.loads(in_process.to_json())
    assert parsed["parameters"] == [MASS, INERTIA]
    assert parsed["records"][3]["ok"] is False and parsed["records"][3]["worst_damping_ratio"] is None
    first = parsed["records"][0]
    assert first["poles"][0] == [in_process[0].poles[0].real, in_process[0].poles[0].imag]
    pq = pytest.importorskip("pyarrow.parquet")
    path = tmp_path / "sweep.parquet"
    in_process.to_parquet(path)
    table = pq.read_table(path)
    assert table.column(MASS).to_pylist() == [r.values[0] for r in in_process]
    assert table.column("ok").to_pylist() == [r.ok for r in in_process]
    assert table.column("poles_re").to_pylist()[0] == [p.real for p in in_process[0].poles]
    assert json.loads(table.schema.metadata[b"parameters"]) == [MASS, INERTIA]


def test_progress_bar_does_not_change_the_records(study: fa.Study, in_process: fa.SweepResult) -> None:
    pytest.importorskip("tqdm")
    again = fa.sweep(study, payload_points(), progress=True, chunk_size=CHUNK)
    assert fingerprint(again) == fingerprint(in_process)


def test_other_chunks_seed_differently_but_find_the_same_poles(study: fa.Study, in_process: fa.SweepResult) -> None:
    # chunks of 1 (no seeding) and of 3: every root certified either way, equal to rounding
    # (each run polishes to Muller's stopping rule: a few eps relative), the same verdicts
    for size in (1, 3):
        other = fa.sweep(study, payload_points(), chunk_size=size)
        for a, b in zip(other, in_process):
            assert a.ok == b.ok
            if not a.ok:
                continue
            assert a.certified and b.certified
            assert a.specification_met == b.specification_met
            np.testing.assert_allclose(np.array(a.poles), np.array(b.poles), rtol=1e-13, atol=0)


class CountingExecutor(cf.ThreadPoolExecutor):
    """A thread pool that records the most tasks it ever had submitted but unfinished."""

    def __init__(self) -> None:
        super().__init__(max_workers=2)
        self.lock = threading.Lock()
        self.in_flight = self.most = self.submitted = 0

    def submit(self, fn, /, *args, **kwargs):  # type: ignore[override]
        with self.lock:
            self.in_flight += 1
            self.submitted += 1
            self.most = max(self.most, self.in_flight)
        future = super().submit(fn, *args, **kwargs)
        future.add_done_callback(self._done)
        return future

    def _done(self, _: cf.Future) -> None:
        with self.lock:
            self.in_flight -= 1


def test_submission_is_bounded(study: fa.Study, in_process: fa.SweepResult) -> None:
    with CountingExecutor() as executor:
        result = fa.sweep(study, payload_points(), executor, chunk_size=1, max_in_flight=2)
    assert executor.submitted == 8  # one task per point
    assert executor.most <= 2  # never more than max_in_flight at once
    # threads: the same records as in-process with the same chunks
    assert fingerprint(result) == fingerprint(fa.sweep(study, payload_points(), chunk_size=1))


# ---- other processes -------------------------------------------------------------------------


def test_process_pool_gives_bit_identical_records(study: fa.Study, in_process: fa.SweepResult) -> None:
    with cf.ProcessPoolExecutor(max_workers=2) as executor:
        result = fa.sweep(study, payload_points(), executor, chunk_size=CHUNK)
    assert fingerprint(result) == fingerprint(in_process)


def test_dask_local_cluster_gives_bit_identical_records(study: fa.Study, in_process: fa.SweepResult) -> None:
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        result = fa.sweep(study, payload_points(), client.get_executor(), chunk_size=CHUNK)
    assert fingerprint(result) == fingerprint(in_process)


def test_monte_carlo_invalid_samples_are_the_negative_draws(study: fa.Study) -> None:
    # EI ~ N(1, 0.6): some draws are negative and must be recorded as errors, the rest run; the
    # same samples in another process give the same records
    samples = fa.Samples({"/chain/2/EI": fa.Normal(1.0, 0.6)}, 12, seed=3)
    negative = [i for i, (v,) in enumerate(samples) if v <= 0]
    assert negative, "the seed should give at least one negative EI"
    result = fa.sweep(study, samples)
    assert [r.index for r in result.errors] == negative
    assert all("/chain/2/EI" in r.error for r in result.errors)
    with cf.ProcessPoolExecutor(max_workers=2) as executor:
        again = fa.sweep(study, samples, executor)
    assert fingerprint(again) == fingerprint(result)
