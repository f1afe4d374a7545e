"""Every error the module raises: InputError (a ValueError) with the command line's message,
TypeError for arguments of the wrong type, and the exception types themselves."""

import math

import pytest
import yaml

import viscon
from conftest import EXAMPLES, SOURCE, cli_error

DATA = SOURCE / "tests" / "app" / "data"
IO_DATA = SOURCE / "tests" / "io" / "data"


def test_exception_types():
    assert issubclass(viscon.InputError, ValueError)
    assert issubclass(viscon.InternalError, RuntimeError)
    assert not issubclass(viscon.InternalError, ValueError)


@pytest.mark.parametrize("path", [
    IO_DATA / "bad_cone.yaml", DATA / "malformed_scene.yaml", DATA / "scene_duplicate_key.yaml",
    DATA / "scene_two_documents.yaml", DATA / "scene_huge_bounds.yaml",
    SOURCE / "no_such_scene.yaml", EXAMPLES])
def test_scene_errors_read_as_the_command_line(path):
    expected = cli_error("validate", path)
    with pytest.raises(viscon.InputError) as e:
        viscon.Scene.load(str(path))
    assert str(e.value) == expected


def test_from_dict_errors():
    d = yaml.safe_load((EXAMPLES / "fig4.yaml").read_text())
    d["uncertainty"]["control_cone_deg"] = 95
    with pytest.raises(viscon.InputError, match="control_cone_deg"):
        viscon.Scene.from_dict(d)
    with pytest.raises(viscon.InputError, match="expected a dict"):
        viscon.Scene.from_dict([1, 2])
    d["uncertainty"]["control_cone_deg"] = object()
    with pytest.raises(viscon.InputError, match="cannot appear in a scene"):
        viscon.Scene.from_dict(d)
    d["uncertainty"]["control_cone_deg"] = math.nan
    with pytest.raises(viscon.InputError, match="control_cone_deg"):
        viscon.Scene.from_dict(d)


@pytest.mark.parametrize("name", ["malformed_plan.json", "plan_number_overflow.json"])
def test_plan_file_errors_read_as_the_command_line(name):
    path = DATA / name
    expected = cli_error("render", EXAMPLES / "fig3.yaml", "--plan", path, "--svg", "/dev/null")
    with pytest.raises(viscon.InputError) as e:
        viscon.Plan.from_json(path.read_text(), str(path))
    assert str(e.value) == expected


def test_unplannable_scene_reads_as_the_command_line(tmp_path):
    d = yaml.safe_load((EXAMPLES / "fig4.yaml").read_text())
    obstacle = d["world"]["obstacles"][0]["polygon"]
    cx = sum(p[0] for p in obstacle) / len(obstacle)
    cy = sum(p[1] for p in obstacle) / len(obstacle)
    d["uncertainty"]["start"]["center"] = [cx, cy]  # inside the first obstacle
    path = tmp_path / "bad_start.yaml"
    path.write_text(yaml.safe_dump(d))
    expected = cli_error("plan", path, "-q")
    with pytest.raises(viscon.InputError) as e:
        viscon.plan(viscon.Scene.load(str(path)))
    assert str(e.value) == expected and "uncertainty.start" in expected


@pytest.fixture(scope="module")
def fig3():
    s = viscon.Scene.load(str(EXAMPLES / "fig3.yaml"))
    return s, viscon.plan(s)


@pytest.mark.parametrize("kwargs,match", [
    ({"sensing": ["sonar"]}, "unknown sensing 'sonar'"), ({"sensing": []}, "at least one"),
    ({"max_steps": 0}, r"max_steps: got 0; expected an integer in \[1, 64\]"),
    ({"timeout": -1.0}, "timeout"), ({"timeout": math.nan}, "timeout"),
    ({"directions": 2}, "directions: got 2"), ({"beam": -1}, "beam"), ({"margin": 50.0}, "margin")])
def test_plan_option_errors(fig3, kwargs, match):
    with pytest.raises(viscon.InputError, match=match):
        viscon.plan(fig3[0], **kwargs)


@pytest.mark.parametrize("kwargs,match", [
    ({"trials": 0}, r"trials: got 0; expected an integer in \[1, 100000000\]"),
    ({"seed": -1}, "seed: got -1"), ({"seed": 2**64}, "seed"),
    ({"world": "mars"}, "unknown world 'mars'"), ({"images": "dreamt"}, "unknown image model"),
    ({"inflate": 0.0}, "inflate"), ({"inflate": math.inf}, "inflate"),
    ({"inflate": math.nan}, "inflate"), ({"threads": -2}, "threads")])
def test_simulate_option_errors(fig3, kwargs, match):
    args = {"trials": 10, "seed": 1, **kwargs}
    with pytest.raises(viscon.InputError, match=match):
        viscon.simulate(fig3[0], fig3[1], **args)


def test_plan_for_another_scene(fig3):
    fig4 = viscon.Scene.load(str(EXAMPLES / "fig4.yaml"))
    with pytest.raises(viscon.InputError, match="is for scene 'fig3', not for scene 'fig4'"):
        viscon.render(fig4, fig3[1])
    with pytest.raises(viscon.InputError, match="against"):
        viscon.simulate(fig4, fig3[1], trials=10, seed=1)


def test_type_errors(fig3):
    s, p = fig3
    with pytest.raises(TypeError):
        viscon.simulate(s, p, trials="10", seed=1)
    with pytest.raises(TypeError):
        viscon.simulate(s, p, trials=True, seed=1)
    with pytest.raises(TypeError):
        viscon.plan("fig3.yaml")
    with pytest.raises(TypeError):
        viscon.simulate(s, p.to_json(), trials=10, seed=1)
    with pytest.raises(TypeError):
        viscon.servo(42)


def test_render_and_servo_errors(fig3):
    with pytest.raises(viscon.InputError, match="unknown picture format 'gif'"):
        viscon.render(fig3[0], format="gif")
    with pytest.raises(viscon.InputError, match="unknown world"):
        viscon.servo(str(EXAMPLES / "servo_type1.yaml"), world="mars")
    path = DATA / "malformed_servo_task.yaml"
    expected = cli_error("servo", path, "--world", "kinematic")
    with pytest.raises(viscon.InputError) as e:
        viscon.servo(str(path), world="kinematic")
    assert str(e.value) == expected
    with pytest.raises(viscon.InputError, match="law"):
        viscon.servo({"version": 1, "name": "t", "law": "levitate"}, world="kinematic")
