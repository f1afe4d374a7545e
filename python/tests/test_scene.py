"""Scene.load, Scene.from_yaml and Scene.from_dict against the YAML files themselves."""

import numpy as np
import pytest
import yaml

import viscon
from conftest import EXAMPLES


@pytest.mark.parametrize("name", ["fig3", "fig4"])
def test_load_matches_the_file(name):
    path = EXAMPLES / f"{name}.yaml"
    d = yaml.safe_load(path.read_text())
    s = viscon.Scene.load(str(path))
    assert s.name == d["name"]
    assert s.source == str(path)
    assert s.bounds == tuple(d["world"]["bounds"])
    for o in d["world"]["obstacles"]:
        np.testing.assert_array_equal(s.obstacles[o["name"]], np.array(o["polygon"], float))
    u = d["uncertainty"]
    assert s.uncertainty["control_cone_deg"] == u["control_cone_deg"]
    assert s.uncertainty["start_radius"] == u["start"]["radius"]
    assert s.uncertainty["start_center"] == tuple(u["start"]["center"])
    assert s.sensing == d["planner"]["sensing"]
    assert (s.camera is None) == ("camera" not in d)
    if "camera" in d:
        assert s.camera["center"] == tuple(d["camera"]["center"])
    for f in d.get("features", []):
        assert s.features[f["name"]] == tuple(f["point"])


@pytest.mark.parametrize("name", ["fig3", "fig4"])
def test_from_dict_and_from_yaml_give_the_same_scene_and_plan(name):
    path = EXAMPLES / f"{name}.yaml"
    d = yaml.safe_load(path.read_text())
    a = viscon.Scene.load(str(path))
    b = viscon.Scene.from_dict(d)
    c = viscon.Scene.from_yaml(path.read_text(), "text")
    assert b.source == "<dict>" and c.source == "text"
    for s in (b, c):
        assert (s.name, s.bounds, s.uncertainty, s.sensing) == (a.name, a.bounds, a.uncertainty,
                                                                 a.sensing)
    pa, pb = viscon.plan(a), viscon.plan(b)
    da, db = pa.to_dict(), pb.to_dict()
    da.pop("planning_ms"), db.pop("planning_ms")
    assert da == db


def test_from_dict_takes_numpy_arrays():
    d = yaml.safe_load((EXAMPLES / "fig4.yaml").read_text())
    d["world"]["bounds"] = np.array(d["world"]["bounds"], float)
    d["uncertainty"]["control_cone_deg"] = np.float64(d["uncertainty"]["control_cone_deg"])
    s = viscon.Scene.from_dict(d)
    assert s.bounds == tuple(float(x) for x in d["world"]["bounds"])


def test_unknown_key_is_a_warning_with_a_suggestion():
    d = yaml.safe_load((EXAMPLES / "fig4.yaml").read_text())
    d["uncertainty"]["fricton"] = 0.3
    s = viscon.Scene.from_dict(d)
    assert any("fricton" in w and "friction" in w for w in s.warnings), s.warnings
