// Linked into every viz test: after the last test, releases Cairo's and fontconfig's
// process-wide caches (viscon::releaseDrawingCaches), so that LeakSanitizer reports only
// real leaks. Safe here because no Cairo object outlives the tests.
#include <gtest/gtest.h>

#include "viscon/viz/process_caches.h"

namespace {

class DrawingCacheCleanup : public testing::Environment {
 public:
  void TearDown() override { viscon::releaseDrawingCaches(); }
};

[[maybe_unused]] testing::Environment* const kCleanup =
    testing::AddGlobalTestEnvironment(new DrawingCacheCleanup);

}  // namespace
