#include "demo_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "plan_text.h"
#include "viscon/common/check.h"
#include "viscon/version.h"
#include "viscon/viz/html_report.h"

namespace viscon::app {

namespace {

// The vision-benefit study (docs/STUDY.md): links to its figures, from the run recorded in
// the source tree (docs/images/study/), when they are there.
void studySection(HtmlReport& page) {
  namespace fs = std::filesystem;
  const fs::path docs(VISCON_DOCS_DIR);
  std::string links;
  for (const char* name :
       {"solved_vs_cone", "steps_vs_cone", "area_vs_visual_px", "success_vs_cone"}) {
    const fs::path png = docs / "images" / "study" / (std::string(name) + ".png");
    if (fs::exists(png))
      links += "<li><a href=\"file://" + escapeHtml(png.string()) + "\">" + name + ".png</a></li>";
  }
  if (links.empty()) return;
  page.heading("Parameter study: what vision buys as uncertainty grows", 2, "study");
  page.rawHtml(
      "<p>Vision + force against force only over the control cone, the camera's "
      "resolution and the position sensing (<code>examples/sweeps/</code>, run with "
      "<code>viscon sweep</code>); the recorded run and what it shows: <a href=\"file://" +
      escapeHtml((docs / "STUDY.md").string()) + "\">docs/STUDY.md</a>.</p><ul>" + links + "</ul>");
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
std::string full(double v) {
  return fmt("%.17g", v);
}
std::string count(std::size_t n) {
  return std::to_string(n);
}

std::string rate(const MonteCarloResults& m) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%zu / %zu (%.2f %%)", m.successes, m.trials,
                100.0 * m.successRate());
  return buf;
}

std::string seconds(double ms) {
  return fmt(ms >= 10000 ? "%.1f s" : "%.2f s", ms / 1000.0);
}

const DemoFigure* figure(const DemoResults& r, const std::string& id) {
  for (const DemoFigure& f : r.figures)
    if (f.id == id) return &f;
  return nullptr;
}

void addFigure(HtmlReport& page, const DemoResults& r, const std::string& id) {
  if (const DemoFigure* f = figure(r, id))
    page.figure(f->canvas, f->id, f->caption + " (" + f->id + ".png, " + f->id + ".svg)");
}

// Standard base64 (RFC 4648), for PNG bytes inlined in an SVG image.
std::string base64(const std::string& bytes) {
  static const char* const digits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k)
      out.push_back(k <= n ? digits[(v >> (18 - 6 * k)) & 63u] : '=');
  }
  return out;
}

// The camera views as one SVG strip, each at half size with its label under it.
std::string frameStrip(const std::vector<std::pair<std::string, std::string>>& frames) {
  constexpr int kW = 320, kH = 240, kGap = 10, kLabel = 22;
  const int width = static_cast<int>(frames.size()) * (kW + kGap) - kGap;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
                    "\" height=\"" + std::to_string(kH + kLabel) + "\" viewBox=\"0 0 " +
                    std::to_string(width) + " " + std::to_string(kH + kLabel) + "\">\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int x = static_cast<int>(i) * (kW + kGap);
    svg += "<image x=\"" + std::to_string(x) + "\" y=\"0\" width=\"" + std::to_string(kW) +
           "\" height=\"" + std::to_string(kH) + "\" href=\"data:image/png;base64," +
           base64(frames[i].second) + "\"/>\n";
    svg += "<text x=\"" + std::to_string(x + kW / 2) + "\" y=\"" + std::to_string(kH + 16) +
           "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"13\">" +
           (i == 0 ? std::string("start") : "end of step " + std::to_string(i)) + "</text>\n";
  }
  return svg + "</svg>\n";
}

std::string physicsFailures(const MonteCarloResults& m);

// The PUMA 560 executing fig3's plan: its trials, trial 0's views, the paths in the plane.
void pumaSection(HtmlReport& page, const DemoResults& r) {
  page.heading("The PUMA 560 executes fig3's plan", 2, "puma");
  if (!r.puma) {
    page.rawHtml("<p class=\"viscon-note\" id=\"puma-not-run\">PUMA 560: not run \u2014 " +
                 escapeHtml(r.puma_note) + ".</p>");
    return;
  }
  const MonteCarloResults& m = r.puma->results;
  HtmlTable t;
  t.header = {"plan", "world", "trials", "successes", "failures by step and reason",
              "ms per trial", "threads"};
  t.rows.push_back({HtmlCell("fig3, vision + force"), HtmlCell(m.world),
                    HtmlCell(count(m.trials), "puma.fig3.trials", count(m.trials)),
                    HtmlCell(rate(m), "puma.fig3.successes", count(m.successes)),
                    HtmlCell(physicsFailures(m)), HtmlCell(fmt("%.0f", m.ms_per_trial)),
                    HtmlCell(std::to_string(m.threads))});
  page.table(t);
  page.paragraph(
      "The planner's plan runs on the PUMA 560 of the servo examples' work cell: the scene "
      "stands in a vertical plane of the cell, the arm's tool carries P\u0302, each step ends "
      "on what the 640 \u00d7 480 camera, the wrist force sensor and the joints report, and "
      "every trial draws its start, control error, a wrong kinematic model (links 2 %, joint "
      "offsets 1\u00b0) and a camera pose off by 1 cm / 1\u00b0 (docs/simulation.md).");
  if (!r.puma_frames.empty())
    page.figureSvg(frameStrip(r.puma_frames), "puma_frames",
                   "Trial 0 through the PUMA's camera, at its start and at the end of each step: "
                   "P\u0302's extracted marker (cross), the true P\u0302 and the features "
                   "(squares), the plane's image row.");
  addFigure(page, r, "puma_fig3");
}

HtmlTable stepsTable(const DemoPlanRun& run) {
  HtmlTable t;
  t.caption = run.scene + ", " + run.sensing + ": " + count(run.plan.steps.size()) + " step(s)";
  t.header = {"step", "action", "terminates on", "preimage"};
  for (std::size_t i = 0; i < run.plan.steps.size(); ++i) {
    const PlanStep& s = run.plan.steps[i];
    const std::string k = "step." + run.key + "." + count(i + 1);
    t.rows.push_back({HtmlCell(count(i + 1)), HtmlCell(describeAction(s), k + ".action"),
                      HtmlCell(describeTermination(s)),
                      HtmlCell(describePreimage(s), k + ".preimage", full(s.preimageSize()))});
  }
  return t;
}

std::string statusText(const Plan& p) {
  std::string s(toString(p.status));
  if (p.status != PlanStatus::kFound && !p.message.empty()) s += ": " + p.message;
  return s;
}

std::string physicsFailures(const MonteCarloResults& m) {
  std::string out;
  for (const std::string& f : m.failureSummary()) out += (out.empty() ? "" : "; ") + f;
  for (std::size_t i = 0; i < m.failures.size() && i < 3; ++i)
    out += "; trial " + count(m.failures[i].trial) + ": " + m.failures[i].detail;
  return out.empty() ? "none" : out;
}

}  // namespace

const DemoPlanRun* DemoResults::find(const std::string& key) const {
  for (const DemoPlanRun& p : plans)
    if (p.key == key) return &p;
  return nullptr;
}

namespace {

// The comparison table of every plan run.
void comparisonSection(HtmlReport& page, const DemoResults& r) {
  page.heading("Vision + force against force only", 2, "comparison");
  HtmlTable cmp;
  cmp.header = {"scene",
                "sensing",
                "status",
                "steps",
                "planning time",
                "backprojections",
                "model world: successes",
                "physics world"};
  for (const DemoPlanRun& p : r.plans) {
    const bool found = p.plan.status == PlanStatus::kFound;
    const std::string k = "plan." + p.key;
    std::vector<HtmlCell> row{
        HtmlCell(p.scene), HtmlCell(p.sensing),
        HtmlCell(std::string(toString(p.plan.status)), k + ".status"),
        found ? HtmlCell(count(p.plan.steps.size()), k + ".steps", count(p.plan.steps.size()))
              : HtmlCell("none within " + std::string(p.plan.status == PlanStatus::kTimeout
                                                          ? "the time budget"
                                                          : "the search limits"),
                         k + ".steps", "0"),
        // The value as the plan file rounds it (to the microsecond).
        HtmlCell(seconds(p.plan.planning_ms), k + ".planning_ms",
                 full(std::round(p.plan.planning_ms * 1000.0) / 1000.0)),
        HtmlCell(count(p.plan.backprojections), k + ".backprojections")};
    if (p.model)
      row.push_back(
          HtmlCell(rate(*p.model), "mc." + p.key + ".successes", count(p.model->successes)));
    else
      row.push_back(HtmlCell(found ? "not run" : "\u2014 (no plan)"));
    if (p.physics)
      row.push_back(HtmlCell(rate(*p.physics), "physics." + p.key + ".successes",
                             count(p.physics->successes)));
    else
      row.push_back(HtmlCell(found ? "not run" : "\u2014 (no plan)", "physics." + p.key));
    cmp.rows.push_back(std::move(row));
  }
  page.table(cmp);
  page.paragraph(
      "Force only is the same planner with sensing [force, position] (no visual surfaces). "
      "The planner searches breadth first, so a found plan has the fewest steps within its "
      "action set and search limits; a status other than found names why there is none.");
}

// Figs. 1 and 2.
void paperFigures12Section(HtmlReport& page, const DemoResults& r) {
  page.heading("Fig. 1: a visual constraint surface", 2, "fig1-section");
  addFigure(page, r, "fig1");
  page.heading("Fig. 2: image displacement and world correction", 2, "fig2-section");
  HtmlTable f2;
  f2.header = {"quantity", "value"};
  f2.rows = {
      {HtmlCell("p\u2032: X\u2032_I of P\u0302"), HtmlCell(fmt("%.6f m", r.fig2.actual_xi))},
      {HtmlCell("p\u0302\u2032: desired X\u2032_I"), HtmlCell(fmt("%.6f m", r.fig2.desired_xi))},
      {HtmlCell("image displacement \u1e57\u2032"),
       HtmlCell(fmt("%.6f m", r.fig2.image_error), "fig2.image_error", full(r.fig2.image_error))},
      {HtmlCell("X\u2032_K of P\u0302"), HtmlCell(fmt("%.5f", r.fig2.xk))},
      {HtmlCell("world correction \u1e57 (gain 1)"),
       HtmlCell(format(r.fig2.correction) + " m", "fig2.correction")},
      {HtmlCell("image residual after the correction"),
       HtmlCell(fmt("%.2e m", r.fig2.residual), "fig2.residual", full(r.fig2.residual))}};
  page.table(f2);
  addFigure(page, r, "fig2");
}

// Fig. 3: both plans, vision + force and force only.
void fig3Section(HtmlReport& page, const DemoResults& r) {
  page.heading("Fig. 3: a plan with a visual constraint surface", 2, "fig3-section");
  if (const DemoPlanRun* p = r.find("fig3.vision")) {
    if (p->plan.status == PlanStatus::kFound) {
      page.table(stepsTable(*p));
      if (p->plan.steps.size() != 3)
        page.paragraph(
            "The paper draws a 3-step plan (cross S_A, a Type II motion along S_A, a "
            "compliant slide to G). viscon's breadth-first planner returns the plan "
            "with the fewest steps it finds, here " +
            count(p->plan.steps.size()) + " step(s): it is drawn as computed.");
    } else {
      page.paragraph("No vision + force plan: " + statusText(p->plan));
    }
  }
  addFigure(page, r, "fig3");
  addFigure(page, r, "fig3_trials");
  // The force-only plan beside it (paper §6: force alone needs more steps).
  if (const DemoPlanRun* p = r.find("fig3.force")) {
    page.paragraph(
        "Force only: " +
        (p->plan.status == PlanStatus::kFound ? count(p->plan.steps.size()) + " step(s)"
                                              : statusText(p->plan)) +
        " (" + seconds(p->plan.planning_ms) + ", " + count(p->plan.backprojections) +
        " backprojections). The paper argues a force-only strategy needs at least five steps.");
    if (p->plan.status == PlanStatus::kFound) page.table(stepsTable(*p));
  }
  addFigure(page, r, "fig3_force");
}

// Fig. 4: the preimage with and without vision + force.
void fig4Section(HtmlReport& page, const DemoResults& r) {
  page.heading("Fig. 4: vision + force enlarges the preimage", 2, "fig4-section");
  if (r.fig4) {
    const VisionForcePreimage& v = *r.fig4;
    const double a0 = v.area_without.area(), a1 = v.area_with.area();
    HtmlTable t;
    t.caption = "One-step preimage of G for v* = " + format(v.velocity);
    t.header = {"", "area", "contact edges from which the step succeeds"};
    t.rows = {
        {HtmlCell("compliant move alone"),
         HtmlCell(fmt("%.4g m\u00b2", a0), "fig4.area_without", full(a0)),
         HtmlCell(fmt("%.4g m", v.length_without), "fig4.length_without", full(v.length_without))},
        {HtmlCell("with goal-driven vision + force"),
         HtmlCell(fmt("%.4g m\u00b2", a1), "fig4.area_with", full(a1)),
         HtmlCell(fmt("%.4g m", v.length_with), "fig4.length_with", full(v.length_with))},
        {HtmlCell("ratio (with / without)"),
         HtmlCell(fmt("%.3g", a0 > 0 ? a1 / a0 : 0.0), "fig4.area_ratio"),
         HtmlCell(fmt("%.3g", v.length_without > 0 ? v.length_with / v.length_without : 0.0))}};
    page.table(t);
  }
  addFigure(page, r, "fig4_without");
  addFigure(page, r, "fig4_with");
  if (const DemoPlanRun* p = r.find("fig4.vision"); p && p->plan.status == PlanStatus::kFound)
    page.table(stepsTable(*p));
  if (const DemoPlanRun* p = r.find("fig4.force"))
    page.paragraph("Force only: " +
                   (p->plan.status == PlanStatus::kFound ? count(p->plan.steps.size()) + " step(s)"
                                                         : statusText(p->plan)) +
                   " (" + seconds(p->plan.planning_ms) + ").");
  addFigure(page, r, "fig4_plan");
}

// Execution: the Monte Carlo trials of every plan.
void simulationSection(HtmlReport& page, const DemoResults& r) {
  page.heading("Execution: Monte Carlo trials", 2, "simulation");
  HtmlTable mc;
  mc.header = {"plan",
               "world",
               "trials",
               "successes",
               "failures by step and reason",
               "ms per trial",
               "trials per second",
               "threads"};
  for (const DemoPlanRun& p : r.plans) {
    if (!p.model) continue;
    const MonteCarloResults& m = *p.model;
    std::string failures;
    for (const std::string& f : m.failureSummary()) failures += (failures.empty() ? "" : "; ") + f;
    mc.rows.push_back(
        {HtmlCell(p.scene + ", " + p.sensing), HtmlCell(m.world),
         HtmlCell(count(m.trials), "mc." + p.key + ".trials", count(m.trials)), HtmlCell(rate(m)),
         HtmlCell(failures.empty() ? "none" : failures), HtmlCell(fmt("%.4f", m.ms_per_trial)),
         HtmlCell(fmt("%.0f", m.trialsPerSecond())), HtmlCell(std::to_string(m.threads))});
    if (p.physics) {
      const MonteCarloResults& ph = *p.physics;
      mc.rows.push_back(
          {HtmlCell(p.scene + ", " + p.sensing), HtmlCell(ph.world),
           HtmlCell(count(ph.trials), "physics." + p.key + ".trials", count(ph.trials)),
           HtmlCell(rate(ph)), HtmlCell(physicsFailures(ph)),
           HtmlCell(fmt("%.4f", ph.ms_per_trial)), HtmlCell(fmt("%.0f", ph.trialsPerSecond())),
           HtmlCell(std::to_string(ph.threads))});
    }
  }
  page.table(mc);
  page.paragraph(
      "Every trial draws its start in the start ball and its control, position, force "
      "and image errors inside the scene's bounds (docs/simulation.md); a trial succeeds "
      "when every step ends in the set the planner proved for it and the last in G. "
      "The physics world (MuJoCo: rigid bodies, soft contacts, a velocity actuator as "
      "the generalized damper, the camera rendered offscreen) is an independent check "
      "of the planner's model; its failures, if any, are listed as they occurred.");
  std::string physics_note;
  for (const DemoPlanRun& p : r.plans)
    if (!p.physics && !p.physics_note.empty()) physics_note = p.physics_note;
  if (!physics_note.empty())
    page.rawHtml("<p class=\"viscon-note\" id=\"physics-world\">physics world: not run \u2014 " +
                 escapeHtml(physics_note) + ".</p>");
}

// The PUMA 560 visual servo examples.
void servoSection(HtmlReport& page, const DemoResults& r) {
  page.heading("PUMA 560 visual servo examples", 2, "servo");
  if (r.servo) {
    HtmlTable t;
    t.header = {"example",        "law",       "world",   "outcome", "success",
                "simulated time", "wall time", "tracking"};
    for (const ServoExampleRun& s : *r.servo)
      t.rows.push_back({HtmlCell(s.name), HtmlCell(s.law), HtmlCell(s.world),
                        HtmlCell(s.status, "servo." + s.name + ".outcome"),
                        HtmlCell(s.success ? "yes" : "no", "servo." + s.name + ".success"),
                        HtmlCell(fmt("%.3f s", s.simulated_s)), HtmlCell(fmt("%.1f ms", s.wall_ms)),
                        HtmlCell(s.summary)});
    page.table(t);
  } else {
    page.rawHtml(
        "<p class=\"viscon-note\" id=\"servo-not-available\">servo examples: not available "
        "\u2014 " +
        escapeHtml(r.servo_note) + ".</p>");
  }
}

// Timings and the files written.
void timingsSection(HtmlReport& page, const DemoResults& r) {
  page.heading("Timings", 2, "timings");
  HtmlTable tt;
  tt.header = {"phase", "wall time"};
  for (const auto& [name, s] : r.phases)
    tt.rows.push_back({HtmlCell(name), HtmlCell(fmt("%.2f s", s))});
  tt.rows.push_back(
      {HtmlCell("total"), HtmlCell(fmt("%.1f s", r.total_s), "total_s", full(r.total_s))});
  page.table(tt);
  std::string files;
  for (const DemoFigure& f : r.figures) files += (files.empty() ? "" : ", ") + f.id + ".png";
  for (const DemoPlanRun& p : r.plans) {
    files += ", " + p.plan_file;
    if (!p.model_file.empty()) files += ", " + p.model_file;
    if (!p.physics_file.empty()) files += ", " + p.physics_file;
  }
  if (r.puma) {
    files += ", fig3_vision.puma.json";
    for (const std::string& f : r.puma->frames) files += ", " + f;
  }
  page.paragraph("Files next to this report: " + files + ".");
}

}  // namespace

std::string reportHtml(const DemoResults& r) {
  HtmlReport page("viscon demo: visual constraints in robot motion planning");
  page.heading("viscon demo: visual and physical constraints in motion planning", 1);
  page.paragraph(
      "The experiments of Hutchinson, \u201cExploiting Visual Constraints in Robot Motion "
      "Planning\u201d, run end to end by viscon " +
      std::string(VISCON_VERSION) +
      ": every figure and number on this page was computed by the run described here.");
  page.paragraph("Command: " + r.command + ". Machine: " + r.machine + ". Total wall time " +
                 fmt("%.1f s", r.total_s) + ". Model-world trials per plan: " + count(r.trials) +
                 ", seed " + std::to_string(r.seed) + ".");

  comparisonSection(page, r);
  paperFigures12Section(page, r);
  fig3Section(page, r);
  fig4Section(page, r);
  simulationSection(page, r);
  pumaSection(page, r);
  servoSection(page, r);
  studySection(page);
  timingsSection(page, r);
  return page.html();
}

std::string summaryTable(const DemoResults& r) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "\n%-6s %-15s %-11s %-6s %-10s %-24s %s\n", "scene", "sensing",
                "status", "steps", "planning", "model world", "physics world");
  out += buf;
  for (const DemoPlanRun& p : r.plans) {
    const bool found = p.plan.status == PlanStatus::kFound;
    std::snprintf(buf, sizeof buf, "%-6s %-15s %-11s %-6s %-10s %-24s %s\n", p.scene.c_str(),
                  p.sensing.c_str(), std::string(toString(p.plan.status)).c_str(),
                  found ? count(p.plan.steps.size()).c_str() : "-",
                  seconds(p.plan.planning_ms).c_str(), p.model ? rate(*p.model).c_str() : "-",
                  p.physics ? rate(*p.physics).c_str() : (found ? "not run" : "-"));
    out += buf;
  }
  if (r.fig4) {
    const double a0 = r.fig4->area_without.area(), a1 = r.fig4->area_with.area();
    std::snprintf(buf, sizeof buf,
                  "Fig. 4 preimage of G: %.4g m^2 without vision + force, %.4g m^2 with (x%.3g)\n",
                  a0, a1, a0 > 0 ? a1 / a0 : 0.0);
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "Fig. 1: %d surface samples on the edge's image (max %.1e px); "
                "Fig. 2: correction residual %.1e m\n",
                r.fig1.samples, r.fig1.max_deviation_px, r.fig2.residual);
  out += buf;
  if (r.puma)
    out += "PUMA 560, fig3 vision + force: " + rate(r.puma->results) + "\n";
  else if (!r.puma_note.empty())
    out += "PUMA 560: not run (" + r.puma_note + ")\n";
  if (!r.servo)
    out += "servo examples: not available (" + r.servo_note + ")\n";
  else
    out += "servo examples: " + count(r.servo->size()) + " run(s)\n";
  for (const DemoPlanRun& p : r.plans)
    if (!p.physics && !p.physics_note.empty()) {
      out += "physics world: not run (" + p.physics_note + ")\n";
      break;
    }
  std::snprintf(buf, sizeof buf, "total %.1f s\n", r.total_s);
  out += buf;
  return out;
}

}  // namespace viscon::app
