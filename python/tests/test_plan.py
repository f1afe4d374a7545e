"""viscon.plan against `viscon plan --json` on the examples, and the plan's geometry."""

import json

import numpy as np
import pytest

import viscon
from conftest import EXAMPLES, read_json, without_timings

CASES = [(s, k) for s in ("fig3", "fig4") for k in ("force,position,vision", "force,position")]


def shoelace(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def inside(point, poly):
    """Even-odd rule, an implementation independent of viscon's."""
    x, y = point
    n, c = len(poly), False
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


@pytest.mark.parametrize("scene,sensing", CASES)
def test_same_plan_as_the_command_line(scene, sensing, cli_plans):
    s = viscon.Scene.load(str(EXAMPLES / f"{scene}.yaml"))
    p = viscon.plan(s, sensing=sensing.split(","))
    expected = read_json(cli_plans[(scene, sensing)])
    assert without_timings(p.to_dict()) == without_timings(expected)
    assert p.status == expected["status"] and len(p.steps) == len(expected["steps"])
    assert p.levels >= len(p.steps) if p.found else True


def test_paper_step_counts():
    # Fig. 3: vision + force needs fewer steps than force only (the paper's point).
    s = viscon.Scene.load(str(EXAMPLES / "fig3.yaml"))
    vision = viscon.plan(s)
    force = viscon.plan(s, sensing="force,position")
    assert vision.found
    assert not force.found or len(force.steps) > len(vision.steps)


@pytest.mark.parametrize("scene", ["fig3", "fig4"])
def test_preimage_arrays(scene):
    s = viscon.Scene.load(str(EXAMPLES / f"{scene}.yaml"))
    p = viscon.plan(s)
    assert p.found
    raw = p.to_dict()["steps"]
    for step, d in zip(p.steps, raw):
        assert step.action == d["action"]
        if step.action != "move":
            continue
        assert step.velocity.shape == (2,)
        assert abs(np.linalg.norm(step.velocity) - 1.0) < 1e-12
        for poly in step.preimage + step.expected:
            assert poly.ndim == 2 and poly.shape[1] == 2 and poly.dtype == float
        # The area from the arrays (counter-clockwise outer boundaries minus holes) is the
        # planner's preimage_area.
        area = sum(shoelace(o) for o in step.preimage) - sum(
            -shoelace(h) if shoelace(h) < 0 else shoelace(h)
            for holes in step.preimage_holes for h in holes)
        assert area == pytest.approx(d["preimage_area"], rel=1e-9)
    # The first preimage contains the start ball's centre.
    centre = s.uncertainty["start_center"]
    assert any(inside(centre, o) for o in p.steps[0].preimage)


def test_json_round_trip(cli_plans):
    path = cli_plans[("fig3", "force,position,vision")]
    text = path.read_text()
    p = viscon.Plan.from_json(text, str(path))
    a, b = without_timings(p.to_dict()), without_timings(json.loads(text))
    # The reader rebuilds each region from its listed vertices, so the area it derives may
    # differ from the planner's exact one in the last bit; everything else is the same.
    for sa, sb in zip(a["steps"], b["steps"]):
        assert sa.pop("preimage_area", 0.0) == pytest.approx(sb.pop("preimage_area", 0.0), rel=1e-14)
    assert a == b
    q = viscon.Plan.from_json(p.to_json())
    assert q.to_json() == p.to_json()


def test_render_svg_and_png():
    s = viscon.Scene.load(str(EXAMPLES / "fig3.yaml"))
    p = viscon.plan(s)
    svg = viscon.render(s, p)
    assert b"<svg" in svg[:400]
    assert len(svg) > len(viscon.render(s))  # the plan adds preimages, cones, expected sets
    png = viscon.render(s, format="png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
