// The scenes and plans of tests/sim/data (README.md there), for the tests that read them:
// the plans were made on these copies of the scenes, so the tests stay valid when the
// example scenes change. Needs VISCON_SIM_TEST_DATA (tests/sim/CMakeLists.txt).
#pragma once

#include <string>

#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"

namespace viscon::sim_test {

inline Scene simScene(const std::string& name) {
  return readSceneFile(std::string(VISCON_SIM_TEST_DATA) + "/" + name + ".yaml").scene;
}
inline Plan simPlan(const std::string& name) {
  return readPlanFile(std::string(VISCON_SIM_TEST_DATA) + "/" + name + ".json");
}

}  // namespace viscon::sim_test
