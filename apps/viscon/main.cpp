// The viscon command-line tool.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "demo_fig1.h"
#include "exit_codes.h"
#include "viscon/common/error.h"
#include "viscon/version.h"

int main(int argc, char** argv) {
  using namespace viscon::app;
  CLI::App app{
      "viscon: robot motion planning and execution with visual and physical constraints.\n"
      "Exit status: 0 success, 1 internal error, 2 bad input or usage, 3 no plan.",
      "viscon"};
  app.set_version_flag("--version", std::string("viscon ") + VISCON_VERSION);
  app.require_subcommand(0, 1);

  std::string demo_out = "out/demo";
  bool quiet = false;
  CLI::App* demo = app.add_subcommand(
      "demo", "Reproduce the paper's Fig. 1: a camera, an edge, its image and points on its "
              "visual constraint surface; printed and written as DIR/fig1.svg.");
  demo->add_option("--out", demo_out, "Output folder (created if missing)")
      ->capture_default_str();
  demo->add_flag("-q,--quiet", quiet, "Print only the summary");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*demo) return runFig1Demo(demo_out, quiet);
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const viscon::InputError& e) {
    std::fprintf(stderr, "viscon: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viscon: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
