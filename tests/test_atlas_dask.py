"""The atlas on dask.distributed (a two-process LocalCluster): identical to one process, streamed, resumed; the CLI."""

from __future__ import annotations

import json
import os
import signal
import threading
import time

import pandas as pd
import pytest

from pathogait.analysis.atlas import Axis, atlas, atlas_input, cells
from pathogait.analysis.atlas_dask import _claim, _parts_dir, _write_part, run_atlas, run_batch
from pathogait.analysis.request import AnalysisRequest
from pathogait.cli import main
from pathogait.errors import PathogaitError

distributed = pytest.importorskip("distributed")

BASE = AnalysisRequest(preset="poliomyelitis", max_steps=3)
X, Y = Axis("severity", 0, 100, 3), Axis("speed", 1.2, 1.6, 2)


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


@pytest.fixture(scope="module")
def one_process():
    return atlas(BASE, X, Y)


def test_the_cluster_gives_the_same_frame_as_one_process(client, one_process, tmp_path):
    out = tmp_path / "atlas.parquet"
    seen = []
    run = run_atlas(BASE, X, Y, out, client=client, batch=2, progress=lambda done, total: seen.append((done, total)))
    assert len(client.scheduler_info()["workers"]) == 2
    pd.testing.assert_frame_equal(run.frame, one_process)
    pd.testing.assert_frame_equal(pd.read_parquet(out), one_process)
    assert run.batches == 3 and run.computed == 6 and sorted(seen) == [(2, 6), (4, 6), (6, 6)]
    assert not _parts_dir(out).exists()  # the parts are joined and removed


def test_a_stopped_run_resumes_without_redoing_the_batches_on_disk(client, one_process, tmp_path):
    out = tmp_path / "atlas.csv"
    parts = _parts_dir(out)
    grid = cells(BASE, X, Y)
    _claim(parts, {**atlas_input(BASE, X, Y), "batch": 4})
    _write_part(parts / "batch-00000.parquet", run_batch(grid[:4], X, Y), X, Y)  # what a stopped run left
    run = run_atlas(BASE, X, Y, out, client=client, batch=4)
    assert run.batches == 2 and run.computed == 2  # only the second batch was computed
    pd.testing.assert_frame_equal(run.frame, one_process)
    back = pd.read_csv(out)
    assert back["status"].tolist() == one_process["status"].tolist()


def test_parts_of_another_atlas_are_not_mixed_in(client, tmp_path):
    out = tmp_path / "atlas.parquet"
    _claim(_parts_dir(out), {"another": "atlas"})
    with pytest.raises(PathogaitError) as err:
        run_atlas(BASE, X, Y, out, client=client)
    assert err.value.field == "out"


def test_the_cli_runs_on_an_existing_scheduler(client, one_process, tmp_path, capsys):
    out = tmp_path / "cli.parquet"
    code = main(["atlas", "--preset", "poliomyelitis", "--steps", "3", "--x", "severity:0:100:3",
                 "--y", "speed:1.2:1.6:2", "--out", str(out), "--scheduler", client.scheduler.address,
                 "--batch", "3", "--json"])
    summary = json.loads(capsys.readouterr().out)
    assert code == 0 and summary["cells"] == 6 and summary["computed_cells"] == 6 and summary["batches"] == 2
    assert summary["walking"] == int(one_process["walking"].sum())
    pd.testing.assert_frame_equal(pd.read_parquet(out), one_process)


@pytest.mark.parametrize("axis", ["speed:1:2", "height:0:1:3", "speed:2:1:3", "speed:1:2:1"])
def test_the_cli_refuses_a_malformed_axis(axis, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["atlas", "--x", axis, "--y", "severity:0:100:3", "--out", "x.parquet"])
    assert exc.value.code == 2 and "--x" in capsys.readouterr().err


def test_a_worker_killed_mid_run_loses_nothing(client, one_process, tmp_path):
    """SIGKILL one worker process once the first batch is in: its batches are re-run elsewhere (last test: the
    nanny restarts the worker)."""
    victim = next(iter(client.run(os.getpid).values()))
    done = []

    def kill_after_first_batch():
        while not done:
            time.sleep(0.02)
        os.kill(victim, signal.SIGKILL)

    threading.Thread(target=kill_after_first_batch, daemon=True).start()
    run = run_atlas(BASE, X, Y, tmp_path / "atlas.parquet", client=client, batch=1, progress=lambda d, t: done.append(d))
    assert run.computed == 6 and victim not in client.run(os.getpid).values()
    pd.testing.assert_frame_equal(run.frame, one_process)
