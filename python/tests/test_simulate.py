"""viscon.simulate and viscon.servo against `viscon simulate --json` and `viscon servo --json`."""

import numpy as np
import pytest

import viscon
from conftest import EXAMPLES, cli, read_json, without_timings


@pytest.mark.parametrize("scene,trials,seed,inflate", [
    ("fig3", 400, 7, 1.0), ("fig3", 400, 7, 3.0), ("fig4", 300, 123456789012, 2.5)])
def test_same_results_as_the_command_line(scene, trials, seed, inflate, cli_plans, tmp_path):
    plan_path = cli_plans[(scene, "force,position,vision")]
    out = tmp_path / "results.json"
    rc, o, e = cli("simulate", EXAMPLES / f"{scene}.yaml", "--plan", plan_path, "--trials", trials,
                   "--seed", seed, "--inflate", inflate, "-q", "--json", out)
    assert rc in (0, 4), o + e
    expected = read_json(out)
    s = viscon.Scene.load(str(EXAMPLES / f"{scene}.yaml"))
    p = viscon.Plan.from_json(plan_path.read_text())
    r = viscon.simulate(s, p, trials=trials, seed=seed, inflate=inflate)
    assert without_timings(r.to_dict()) == without_timings(expected)
    # The per-trial arrays agree with the failure list.
    assert r.success.shape == (trials,) and r.failed_step.dtype == np.int32
    assert int(r.success.sum()) == expected["successes"]
    for f in expected["failures"]:
        assert r.failed_step[f["trial"]] == f["step"] and r.reason[f["trial"]] == f["reason"]
    assert set(np.flatnonzero(~r.success)) == {f["trial"] for f in expected["failures"]}
    assert np.isfinite(r.success_rate)


def test_inflated_errors_fail_some_trials_and_the_seed_matters(cli_plans):
    s = viscon.Scene.load(str(EXAMPLES / "fig3.yaml"))
    p = viscon.Plan.from_json(cli_plans[("fig3", "force,position,vision")].read_text())
    exact = viscon.simulate(s, p, trials=500, seed=1)
    assert exact.successes == 500  # a found plan is guaranteed inside the bounds
    a = viscon.simulate(s, p, trials=500, seed=1, inflate=3.0)
    b = viscon.simulate(s, p, trials=500, seed=2, inflate=3.0)
    assert a.successes < 500
    assert not np.array_equal(a.success, b.success)
    again = viscon.simulate(s, p, trials=500, seed=1, inflate=3.0, threads=1)
    assert np.array_equal(a.failed_step, again.failed_step)  # whatever the thread count


def test_servo_matches_the_command_line(tmp_path):
    task = EXAMPLES / "servo_type1.yaml"
    out = tmp_path / "servo.json"
    rc, o, e = cli("servo", task, "--world", "kinematic", "-q", "--json", out)
    report = viscon.servo(str(task), world="kinematic")
    assert (rc == 0) == report.success
    assert without_timings(report.report) == without_timings(read_json(out))
    import yaml
    from_dict = viscon.servo(yaml.safe_load(task.read_text()), world="kinematic")
    assert from_dict.outcome == report.outcome


@pytest.mark.parametrize("images", ["geometric", "rendered"])
def test_physics_world_matches_the_command_line(images, cli_plans, tmp_path):
    plan_path = cli_plans[("fig4", "force,position,vision")]
    scene_path = EXAMPLES / "fig4.yaml"
    out = tmp_path / "physics.json"
    rc, o, e = cli("simulate", scene_path, "--plan", plan_path, "--trials", 6, "--seed", 3,
                   "--world", "physics", "--images", images, "-q", "--json", out)
    s = viscon.Scene.load(str(scene_path))
    p = viscon.Plan.from_json(plan_path.read_text())
    if rc == 2:  # no offscreen rendering here: the same refusal from both
        with pytest.raises(viscon.InputError):
            viscon.simulate(s, p, trials=6, seed=3, world="physics", images=images)
        return
    assert rc in (0, 4), o + e
    r = viscon.simulate(s, p, trials=6, seed=3, world="physics", images=images)
    assert r.world == "physics"
    assert without_timings(r.to_dict()) == without_timings(read_json(out))
