"""Run the shards of a viscon sweep on a Dask cluster, then merge them.

Each shard is one task that runs ``viscon sweep SPEC --shard i/N --out DIR`` on a worker;
the workers share DIR (one machine, or a shared file system). A task that fails is retried
by Dask up to ``retries`` times and resumes where the shard stopped (finished cases are kept
in its shard file). When every shard is done, ``viscon sweep merge DIR`` writes
``DIR/table.csv`` and ``DIR/table.json`` (docs/SWEEP_FORMAT.md)::

    python3 -m viscon.sweep_dask SPEC --out DIR --shards 8                 # LocalCluster
    python3 -m viscon.sweep_dask SPEC --out DIR --shards 64 --scheduler tcp://head:8786

Without ``--scheduler`` it starts a ``LocalCluster``: a scheduler and ``--workers`` worker
processes (default 2, one thread each) talking over loopback TCP.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from typing import List, Optional

__all__ = ["run_shard", "run_sweep", "main"]


def run_shard(exe: str, spec: str, out: str, index: int, count: int, threads: int = 1) -> dict:
    """Runs shard ``index`` of ``count`` with the viscon tool ``exe`` (a Dask task).

    Returns its exit status, output, wall time and the worker that ran it; raises
    RuntimeError (so that Dask reports and may retry it) when the shard failed."""
    start = time.perf_counter()
    p = subprocess.run([exe, "sweep", spec, "--shard", f"{index}/{count}", "--out", out,
                        "--threads", str(threads), "-q"], capture_output=True, text=True)
    try:
        from distributed import get_worker
        worker = get_worker().address
    except (ImportError, ValueError):
        worker = "local"
    result = {"shard": index, "rc": p.returncode, "stdout": p.stdout, "stderr": p.stderr,
              "seconds": time.perf_counter() - start, "worker": worker}
    if p.returncode != 0:
        raise RuntimeError(f"shard {index}/{count} exited {p.returncode}: {p.stderr.strip()}")
    return result


def _tool(exe: Optional[str]) -> str:
    found = exe or shutil.which("viscon")
    if not found:
        raise FileNotFoundError("the viscon tool is not on PATH; pass exe= (or --exe)")
    return os.path.abspath(found)


def run_sweep(spec: str, out: str, shards: int, client=None, exe: Optional[str] = None,
              threads: int = 1, retries: int = 1, merge: bool = True) -> List[dict]:
    """Runs the ``shards`` shards of sweep file ``spec`` into folder ``out`` on the Dask
    ``client`` (a ``distributed.Client``), then merges them when ``merge``.

    Returns the shards' results (see run_shard) in shard order. Raises RuntimeError
    naming the first failed shard, or the merge's message."""
    if isinstance(shards, bool) or not isinstance(shards, int) or not 1 <= shards <= 100000:
        raise ValueError(f"shards: expected an integer in [1, 100000], got {shards!r}")
    exe, spec, out = _tool(exe), os.path.abspath(spec), os.path.abspath(out)
    os.makedirs(out, exist_ok=True)
    futures = [client.submit(run_shard, exe, spec, out, i, shards, threads, pure=False,
                             retries=retries, key=f"viscon-sweep-shard-{i}-of-{shards}")
               for i in range(shards)]
    results = client.gather(futures)
    if merge:
        p = subprocess.run([exe, "sweep", "merge", out], capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(f"viscon sweep merge {out} exited {p.returncode}: "
                               f"{p.stderr.strip()}")
    return results


def _local_cluster(workers: int):
    from distributed import LocalCluster
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                        protocol="tcp", host="127.0.0.1", dashboard_address=":0")


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m viscon.sweep_dask", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec", help="sweep file (YAML, docs/SWEEP_FORMAT.md)")
    ap.add_argument("--out", required=True, help="folder of the shard files and the table")
    ap.add_argument("--shards", type=int, required=True, help="number of shards N")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler "
                    "(default: start a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--threads", type=int, default=1, help="Monte Carlo threads per shard")
    ap.add_argument("--exe", help="the viscon tool (default: viscon on PATH)")
    args = ap.parse_args(argv)
    from distributed import Client
    cluster = None if args.scheduler else _local_cluster(args.workers)
    try:
        with Client(args.scheduler or cluster) as client:
            start = time.perf_counter()
            results = run_sweep(args.spec, args.out, args.shards, client, args.exe, args.threads)
            for r in results:
                print(f"shard {r['shard']}/{args.shards}: {r['seconds']:.1f} s on {r['worker']}")
            print(f"{args.shards} shard(s) in {time.perf_counter() - start:.1f} s; merged into "
                  f"{os.path.join(args.out, 'table.csv')}")
    except (RuntimeError, ValueError, FileNotFoundError) as e:
        print(f"viscon.sweep_dask: error: {e}", file=sys.stderr)
        return 2
    finally:
        if cluster is not None:
            cluster.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
