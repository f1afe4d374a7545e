"""The Dask driver on a real LocalCluster (a scheduler and 2 worker processes over loopback
TCP): its merged table and records equal those of the unsharded `viscon sweep` run."""

import re
from pathlib import Path

import pytest

from conftest import EXE, SOURCE, cli

distributed = pytest.importorskip("distributed")
from viscon import sweep_dask  # noqa: E402

SPEC = SOURCE / "tests" / "app" / "data" / "sweep_small.yaml"


def untimed_records(folder: Path):
    lines = []
    for f in sorted(folder.glob("shard-*-of-*.jsonl")):
        lines += [re.sub(r',"timing":\{[^}]*\}\}$', "}", l) for l in f.read_text().splitlines()]
    return sorted(lines)


def untimed_table(path: Path):
    return [re.sub(r",[^,]*$", "", l) for l in path.read_text().splitlines()]


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       protocol="tcp", host="127.0.0.1", dashboard_address=":0")
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_dask_shards_equal_the_unsharded_run(client, tmp_path):
    workers = client.scheduler_info()["workers"]
    assert len(workers) == 2 and all(a.startswith("tcp://127.0.0.1:") for a in workers)
    results = sweep_dask.run_sweep(str(SPEC), str(tmp_path / "dask"), 3, client, exe=EXE)
    assert [r["shard"] for r in results] == [0, 1, 2]
    assert all(r["worker"] in workers for r in results)
    assert sorted(p.name for p in (tmp_path / "dask").glob("shard-*")) == [
        "shard-0-of-3.jsonl", "shard-1-of-3.jsonl", "shard-2-of-3.jsonl"]
    cli("sweep", SPEC, "--out", tmp_path / "all", "-q", check_rc=0)
    cli("sweep", "merge", tmp_path / "all", check_rc=0)
    records = untimed_records(tmp_path / "dask")
    assert len(records) == 16 and records == untimed_records(tmp_path / "all")
    assert untimed_table(tmp_path / "dask" / "table.csv") == untimed_table(
        tmp_path / "all" / "table.csv")


def test_a_failing_shard_is_reported(client, tmp_path):
    bad = tmp_path / "bad.yaml"
    text = SPEC.read_text().replace("../../../examples", str(SOURCE / "examples"))
    bad.write_text(text.replace("trials: 100", "trials: -1"))
    with pytest.raises(Exception, match="trials: expected an integer"):
        sweep_dask.run_sweep(str(bad), str(tmp_path / "out"), 2, client, exe=EXE, retries=0)


def test_command_line_with_its_own_local_cluster(tmp_path, capsys):
    rc = sweep_dask.main([str(SPEC), "--out", str(tmp_path / "m"), "--shards", "2", "--exe",
                          EXE])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "2 shard(s)" in out and (tmp_path / "m" / "table.json").exists()
