"""viscon: robot motion planning and execution with visual and physical constraints.

Plan fine motions (peg-in-hole and similar) that stay correct for every error inside
stated bounds, using what a fixed camera sees and what contact and force tell, and
execute them in Monte Carlo trials. The same library as the ``viscon`` command line::

    import viscon
    scene = viscon.Scene.load("examples/fig3.yaml")
    plan = viscon.plan(scene)                      # viscon plan examples/fig3.yaml
    results = viscon.simulate(scene, plan, trials=1000, seed=1)
    print(plan.status, len(plan.steps), results.success_rate)

Bad input raises :class:`InputError` (a ``ValueError``) with the command line's message.
Every call releases the GIL; calls run one at a time in the process (the exact geometry
is single-threaded), so threads may call viscon safely. See docs/python.md.
"""

from __future__ import annotations

import json
import operator
import os
from collections.abc import Mapping
from typing import Optional, Sequence

import numpy as np

from ._viscon import InputError, InternalError, Scene, __version__  # noqa: F401
from . import _viscon

__all__ = ["InputError", "InternalError", "Scene", "Plan", "Step", "Results", "ServoReport",
           "plan", "simulate", "servo", "render", "__version__"]

_MAX_SEED = 2**64 - 1


def _integer(name: str, value, lo: int, hi: int) -> int:
    """``value`` as an int in [lo, hi]; TypeError for a non-integer, InputError outside."""
    if isinstance(value, bool):
        raise TypeError(f"{name}: expected an integer, got {value!r}")
    value = operator.index(value)
    if not lo <= value <= hi:
        raise InputError(f"{name}: got {value}; expected an integer in [{lo}, {hi}]")
    return value


def _number(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise TypeError(f"{name}: expected a number, got {value!r}")
    return float(value)


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise InputError(f"a value of type {type(value).__name__} cannot appear in a scene or "
                     f"task; expected numbers, strings, lists and dicts")


def _yaml_of(d, what: str) -> str:
    # JSON is YAML: the text goes through the same reader and checks as a file would.
    if not isinstance(d, Mapping):
        raise InputError(f"{what}: expected a dict, got {type(d).__name__}")
    return json.dumps(d, indent=1, default=_jsonable)


def _scene_from_dict(d, source: str = "<dict>") -> Scene:
    """Validate a scene given as a dict of the YAML file's keys (docs/SCENE_FORMAT.md).

    Same checks and messages as :meth:`Scene.load` (lines refer to the dict written as
    indented JSON). NumPy arrays are accepted as lists.
    """
    return Scene.from_yaml(_yaml_of(d, source), source)


Scene.from_dict = staticmethod(_scene_from_dict)


def _points(rows) -> np.ndarray:
    return np.asarray(rows, dtype=float).reshape(-1, 2)


class Step:
    """One plan step (viscon-plan/1, docs/planning.md).

    Attributes: ``action`` (move, along_surface, visual_compliant); ``velocity`` (unit
    commanded direction, shape (2,), for move); ``surface`` and ``direction`` (for
    along_surface); ``terminate`` (the predicate, as in the JSON); ``preimage``: the
    step's preimage as a list of (k, 2) arrays, the outer boundaries of its polygons
    (counter-clockwise; ``preimage_holes[i]`` lists polygon i's holes), or for a 1-D preimage
    its segments as (2, 2) arrays; ``expected``: the terminal set the planner proved, as a
    list of (2, 2) segment arrays and (k, 2) region boundaries. Coordinates are
    configuration coordinates (the robot frame's origin), metres.
    """

    def __init__(self, d: dict):
        self._d = d
        self.action: str = d["action"]
        self.velocity = np.asarray(d["velocity"], dtype=float) if "velocity" in d else None
        self.surface: Optional[str] = d.get("surface")
        self.direction: Optional[str] = d.get("direction")
        self.terminate: dict = d["terminate"]
        regions = d.get("preimage", [])
        self.preimage = [_points(p["outer"]) for p in regions]
        self.preimage_holes = [[_points(h) for h in p["holes"]] for p in regions]
        self.preimage += [_points(s) for s in d.get("preimage_segments", [])]
        exp = d.get("expected", {})
        self.expected = [_points(s) for s in exp.get("segments", [])]
        self.expected += [_points(p["outer"]) for p in exp.get("region", [])]

    def __repr__(self) -> str:
        return f"<viscon.Step {self.action} until {self.terminate.get('on')}>"


class Plan:
    """A plan (viscon-plan/1): ``status`` (found, infeasible, step_limit, pruned, timeout),
    ``steps`` (list of :class:`Step`), ``scene``, ``sensing``, ``planning_ms``, ``message``
    (why, when not found), ``backprojections`` and ``levels`` (work done)."""

    def __init__(self, text: str, levels: int = 0):
        self._text = text
        d = json.loads(text)
        self.status: str = d["status"]
        self.scene: str = d["scene"]
        self.sensing: list = d["sensing"]
        self.planning_ms: float = d.get("planning_ms", 0.0)
        self.message: str = d.get("message", "")
        self.backprojections: int = d.get("backprojections", 0)
        self.levels = levels
        self.steps = [Step(s) for s in d["steps"]]

    @property
    def found(self) -> bool:
        return self.status == "found"

    def to_json(self) -> str:
        """The plan as viscon-plan/1 JSON text, as ``viscon plan --json`` writes it."""
        return self._text

    def to_dict(self) -> dict:
        return json.loads(self._text)

    @staticmethod
    def from_json(text: str, source: str = "<string>") -> "Plan":
        """Read and validate viscon-plan/1 JSON text (InputError with the plan reader's
        message, e.g. ``SOURCE: steps[1].terminate.on: ...``)."""
        return Plan(_viscon._normalise_plan(text, source))

    def __repr__(self) -> str:
        return f"<viscon.Plan '{self.scene}' {self.status}, {len(self.steps)} step(s)>"


def plan(scene: Scene, sensing: Optional[Sequence[str]] = None, max_steps: Optional[int] = None,
         timeout: float = 60.0, beam: int = 0, directions: int = 32,
         max_level_nodes: int = 2000, margin: float = 0.5) -> Plan:
    """Plan ``scene`` by preimage back-chaining (``viscon plan``; same defaults, same plan).

    ``sensing`` overrides planner.sensing (``["force", "position"]`` is the force-only
    baseline); ``max_steps`` overrides planner.max_steps; ``timeout`` is the budget in
    seconds; ``beam``, ``directions``, ``max_level_nodes`` and ``margin`` (degrees) are
    the command line's --beam, --directions, --max-level-nodes and --margin. A plan that
    is not found is a status, not an error; a scene that cannot be planned (start not in
    free space, goal off the obstacles) raises InputError. Releases the GIL.
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a viscon.Scene, got {type(scene).__name__}")
    if isinstance(sensing, str):
        sensing = sensing.split(",")
    sensing = None if sensing is None else [str(s) for s in sensing]
    max_steps = None if max_steps is None else _integer("max_steps", max_steps, 1, 64)
    text, levels = _viscon._plan(
        scene, sensing, max_steps, _number("timeout", timeout),
        _integer("beam", beam, 0, 100000), _integer("directions", directions, 4, 3600),
        _integer("max_level_nodes", max_level_nodes, 1, 100000), _number("margin", margin))
    return Plan(text, levels)


class Results:
    """Monte Carlo results (viscon-results/1): ``trials``, ``successes``,
    ``success_rate``, ``failures`` (dicts: trial, step, reason, point, sensed, detail),
    ``ms_per_trial``; and per trial, NumPy arrays of length ``trials``: ``success``
    (bool), ``failed_step`` (int32, 1-based, 0 for a success) and ``reason`` (str:
    ``success`` or the failure's reason code)."""

    def __init__(self, text: str, failed_step: np.ndarray, reason: list):
        self._text = text
        d = json.loads(text)
        self.world: str = d["world"]
        self.trials: int = d["trials"]
        self.successes: int = d["successes"]
        self.failures: list = d["failures"]
        self.ms_per_trial: float = d["ms_per_trial"]
        self.seed: int = d["seed"]
        self.inflate: float = d["inflate"]
        self.failed_step = failed_step
        self.success = failed_step == 0
        self.reason = np.asarray(reason, dtype=str)

    @property
    def success_rate(self) -> float:
        return self.successes / self.trials if self.trials else 0.0

    def to_json(self) -> str:
        """The results as ``viscon simulate --json`` writes them."""
        return self._text

    def to_dict(self) -> dict:
        return json.loads(self._text)

    def __repr__(self) -> str:
        return f"<viscon.Results {self.successes}/{self.trials} in the {self.world} world>"


def simulate(scene: Scene, plan: Plan, trials: int, seed: int, world: str = "model",
             inflate: float = 1.0, threads: int = 0, images: str = "rendered") -> Results:
    """Run ``plan`` against ``scene`` in ``trials`` seeded Monte Carlo trials
    (``viscon simulate``): trial i draws its errors from hash(seed, i), so the results are
    those of the command line for the same seed. ``world``: model or physics (MuJoCo);
    ``inflate``: every error bound times K; ``threads``: 0 for one per core (the results do
    not depend on it); ``images``: the physics world's vision, rendered or geometric.
    Releases the GIL."""
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a viscon.Scene, got {type(scene).__name__}")
    if not isinstance(plan, Plan):
        raise TypeError(f"plan: expected a viscon.Plan, got {type(plan).__name__}")
    text, steps, reason = _viscon._simulate(
        scene, plan.to_json(), _integer("trials", trials, 1, 100000000),
        _integer("seed", seed, 0, _MAX_SEED), str(world), _number("inflate", inflate),
        _integer("threads", threads, 0, 1024), str(images))
    return Results(text, steps, reason)


class ServoReport:
    """A servo task's outcome (success, failed, no_image, ...), ``message``, ``summary``
    (the text ``viscon servo`` prints) and ``report`` (the viscon-servo/1 JSON as a dict)."""

    def __init__(self, outcome: str, message: str, summary: str, text: str):
        self.outcome, self.message, self.summary, self._text = outcome, message, summary, text
        self.report = json.loads(text)

    @property
    def success(self) -> bool:
        return self.outcome == "success"

    def to_json(self) -> str:
        return self._text

    def __repr__(self) -> str:
        return f"<viscon.ServoReport {self.outcome}>"


def servo(task, world: str = "auto") -> ServoReport:
    """Run a PUMA 560 visual servo task (``viscon servo``, docs/SERVO_TASKS.md): ``task``
    is a task file path or a dict of its keys. ``world``: auto, physics or kinematic.
    Releases the GIL."""
    if isinstance(task, Mapping):
        return ServoReport(*_viscon._servo(_yaml_of(task, "task"), True, str(world)))
    if isinstance(task, (str, os.PathLike)):
        return ServoReport(*_viscon._servo(os.fspath(task), False, str(world)))
    raise TypeError(f"task: expected a path or a dict, got {type(task).__name__}")


def render(scene: Scene, plan: Optional[Plan] = None, format: str = "svg",
           cspace: bool = False) -> bytes:
    """Draw ``scene`` (``viscon render``), with ``plan``'s preimages, cones and expected
    sets over it when given. Returns SVG text or PNG bytes (``format`` svg or png)."""
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a viscon.Scene, got {type(scene).__name__}")
    if plan is not None and not isinstance(plan, Plan):
        raise TypeError(f"plan: expected a viscon.Plan or None, got {type(plan).__name__}")
    return _viscon._render(scene, "" if plan is None else plan.to_json(), str(format),
                           bool(cspace))
