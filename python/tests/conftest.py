"""Shared helpers of the Python module's tests: the viscon tool to compare against and the
example scenes. ctest sets VISCON_EXE and VISCON_SOURCE_DIR (python/tests/CMakeLists.txt)."""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("VISCON_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE / "examples"
EXE = os.environ.get("VISCON_EXE", "viscon")

# Keys of the command line's JSON that measure time (or the machine), not results.
TIMING_KEYS = {"planning_ms", "ms_per_trial", "trials_per_second", "threads", "wall_ms",
               "wall_time_s"}


def cli(*args, check_rc=None):
    """Runs the viscon tool; returns (exit status, stdout, stderr)."""
    p = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=120)
    if check_rc is not None:
        assert p.returncode == check_rc, p.stdout + p.stderr
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The message of the tool's 'viscon: error: ...' line (exit 2 expected)."""
    rc, out, err = cli(*args)
    assert rc == 2, out + err
    lines = [l for l in err.splitlines() if l.startswith("viscon: error: ")]
    assert lines, err
    return lines[-1][len("viscon: error: "):]


def without_timings(d):
    """A JSON value with the timing keys removed, at any depth."""
    if isinstance(d, dict):
        return {k: without_timings(v) for k, v in d.items() if k not in TIMING_KEYS}
    if isinstance(d, list):
        return [without_timings(v) for v in d]
    return d


def read_json(path):
    return json.loads(Path(path).read_text())


@pytest.fixture(scope="session")
def cli_plans(tmp_path_factory):
    """The command line's plans of the examples: {(scene, sensing): path of its JSON}."""
    out = tmp_path_factory.mktemp("cli_plans")
    plans = {}
    for scene in ("fig3", "fig4"):
        for sensing in ("force,position,vision", "force,position"):
            path = out / f"{scene}_{sensing.replace(',', '_')}.json"
            rc, o, e = cli("plan", EXAMPLES / f"{scene}.yaml", "--sensing", sensing, "-q",
                           "--json", path)
            assert rc in (0, 3), o + e
            plans[(scene, sensing)] = path
    return plans
