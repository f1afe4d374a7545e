// The compiled core of the Python module `viscon` (docs/python.md): viscon's scene, plan,
// simulate, servo and render calls. python/viscon/__init__.py builds the public API on it.
// Every call releases the GIL and then takes libraryLock() (calls.h), so that other Python
// threads run while one call plans or simulates, and viscon's single-threaded exact
// geometry never runs on two threads at once.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "calls.h"
#include "viscon/common/error.h"
#include "viscon/version.h"

namespace py = pybind11;
using namespace viscon::python;

namespace {

py::array_t<double> points(const std::vector<viscon::Vec2>& pts) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    m(i, 0) = pts[i].x();
    m(i, 1) = pts[i].y();
  }
  return a;
}

py::tuple xy(const viscon::Vec2& p) {
  return py::make_tuple(p.x(), p.y());
}

py::dict uncertainty(const viscon::SceneUncertainty& u) {
  py::dict d;
  d["start_center"] = xy(u.start_center);
  d["start_radius"] = u.start_radius;
  d["control_cone_deg"] = u.control_cone_deg;
  d["position_sensing"] = u.position_sensing;
  d["force_normal_deg"] = u.force_normal_deg;
  d["friction"] = u.friction;
  d["visual_px"] = u.visual_px;
  return d;
}

py::object camera(const std::optional<viscon::SceneCamera>& c) {
  if (!c) return py::none();
  py::dict d;
  d["center"] = xy(c->center);
  d["look"] = xy(c->look);
  d["focal_length"] = c->focal_length;
  d["pixels"] = c->pixels;
  d["width"] = c->width;
  return d;
}

void bindScene(py::module_& m) {
  py::class_<SceneValue>(m, "Scene",
                         "A validated planar task (docs/SCENE_FORMAT.md). Immutable; build it "
                         "with Scene.load(path), Scene.from_yaml(text) or Scene.from_dict(d).")
      .def_static(
          "load",
          [](const std::string& path) {
            py::gil_scoped_release r;
            return loadScene(path);
          },
          py::arg("path"),
          "Read and validate the scene file at `path` (YAML). Raises InputError with the "
          "reader's message (FILE:LINE:COL: KEY: problem; expected FORM).")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source) {
            py::gil_scoped_release r;
            return parseSceneText(text, source);
          },
          py::arg("text"), py::arg("source") = "<string>",
          "Parse and validate scene YAML text; `source` names it in messages.")
      .def_property_readonly("name", [](const SceneValue& s) { return s.scene.name; })
      .def_property_readonly(
          "source", [](const SceneValue& s) { return s.scene.source; },
          "The file (or source name) the scene was read from.")
      .def_property_readonly(
          "warnings", [](const SceneValue& s) { return s.warnings; },
          "The reader's warnings (unknown keys, ignored values).")
      .def_property_readonly(
          "bounds",
          [](const SceneValue& s) {
            const auto& b = s.scene.bounds;
            return py::make_tuple(b.xmin, b.ymin, b.xmax, b.ymax);
          },
          "world.bounds as (xmin, ymin, xmax, ymax), metres.")
      .def_property_readonly(
          "obstacles",
          [](const SceneValue& s) {
            py::dict d;
            for (const auto& o : s.scene.obstacles) d[py::str(o.name)] = points(o.polygon);
            return d;
          },
          "Obstacle name -> (k, 2) array of its counter-clockwise vertices (world frame).")
      .def_property_readonly(
          "features",
          [](const SceneValue& s) {
            py::dict d;
            for (const auto& f : s.scene.features) d[py::str(f.name)] = xy(f.point);
            return d;
          },
          "Feature name -> (x, y).")
      .def_property_readonly(
          "camera", [](const SceneValue& s) { return camera(s.scene.camera); },
          "The camera as a dict (center, look, focal_length, pixels, width), "
          "or None.")
      .def_property_readonly(
          "uncertainty", [](const SceneValue& s) { return uncertainty(s.scene.uncertainty); },
          "The uncertainty bounds as a dict (degrees, metres, pixels).")
      .def_property_readonly(
          "sensing",
          [](const SceneValue& s) {
            std::vector<std::string> out;
            for (viscon::Sensing x : s.scene.planner.sensing) out.emplace_back(toString(x));
            return out;
          },
          "planner.sensing: a list of force, position, vision.")
      .def_property_readonly("max_steps",
                             [](const SceneValue& s) { return s.scene.planner.max_steps; })
      .def("__repr__", [](const SceneValue& s) {
        return "<viscon.Scene '" + s.scene.name + "' from " + s.scene.source + ">";
      });
}

py::tuple plan(const SceneValue& scene, std::optional<std::vector<std::string>> sensing,
               std::optional<int> max_steps, double timeout, int beam, int directions,
               int max_level_nodes, double margin) {
  PlanRequest r{std::move(sensing), max_steps, timeout, beam, directions, max_level_nodes, margin};
  PlanOutput out;
  {
    py::gil_scoped_release release;
    out = planScene(scene, r);
  }
  return py::make_tuple(out.json, out.levels);
}

py::tuple simulate(const SceneValue& scene, const std::string& plan_json, long long trials,
                   std::uint64_t seed, const std::string& world, double inflate, int threads,
                   const std::string& images) {
  SimulateRequest r{trials, seed, world, images, inflate, threads};
  SimulateOutput out;
  {
    py::gil_scoped_release release;
    out = simulatePlan(scene, plan_json, r);
  }
  py::array_t<std::int32_t> steps(static_cast<py::ssize_t>(out.failed_step.size()));
  std::copy(out.failed_step.begin(), out.failed_step.end(), steps.mutable_data());
  return py::make_tuple(out.json, steps, out.reason);
}

}  // namespace

PYBIND11_MODULE(_viscon, m) {
  m.doc() = "viscon's compiled core; use the package `viscon` (docs/python.md).";
  m.attr("__version__") = VISCON_VERSION;
  static py::exception<viscon::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = "Bad input: the message names the file, key or argument and what was wrong.";
  static py::exception<viscon::InternalError> internal_error(m, "InternalError",
                                                             PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const viscon::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const viscon::InternalError& e) {
      PyErr_SetString(internal_error.ptr(), e.what());
    }
  });
  bindScene(m);
  m.def("_plan", &plan, py::arg("scene"), py::arg("sensing"), py::arg("max_steps"),
        py::arg("timeout"), py::arg("beam"), py::arg("directions"), py::arg("max_level_nodes"),
        py::arg("margin"), "(plan JSON text, levels); see viscon.plan.");
  m.def(
      "_normalise_plan",
      [](const std::string& text, const std::string& source) {
        py::gil_scoped_release r;
        return normalisePlanJson(text, source);
      },
      "Validate viscon-plan/1 text; return it as the planner writes it.");
  m.def("_simulate", &simulate, py::arg("scene"), py::arg("plan_json"), py::arg("trials"),
        py::arg("seed"), py::arg("world"), py::arg("inflate"), py::arg("threads"),
        py::arg("images"), "(results JSON, failed step per trial, reason per trial).");
  m.def(
      "_servo",
      [](const std::string& task, bool is_text, const std::string& world) {
        ServoOutput o;
        {
          py::gil_scoped_release r;
          o = runServo(task, is_text, world);
        }
        return py::make_tuple(o.outcome, o.message, o.summary, o.json);
      },
      "(outcome, message, summary, report JSON) of a servo task.");
  m.def(
      "_render",
      [](const SceneValue& scene, const std::string& plan_json, const std::string& format,
         bool cspace) {
        std::string bytes;
        {
          py::gil_scoped_release r;
          bytes = renderPicture(scene, plan_json, format, cspace);
        }
        return py::bytes(bytes);
      },
      "SVG or PNG bytes of a scene and optional plan.");
}
