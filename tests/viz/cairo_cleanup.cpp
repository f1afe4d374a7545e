// Linked into every viz test: after the last test, releases Cairo's and fontconfig's
// process-wide caches (font faces and the fontconfig patterns they hold), so that
// LeakSanitizer reports only real leaks. They are one-time caches, not leaks: with this
// cleanup the sanitizer build reports none. Safe here because no Cairo object outlives
// the tests; a library must not do this (its host may still use Cairo).
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <gtest/gtest.h>

namespace {

class CairoStaticDataCleanup : public testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
    FcFini();
  }
};

[[maybe_unused]] testing::Environment* const kCleanup =
    testing::AddGlobalTestEnvironment(new CairoStaticDataCleanup);

}  // namespace
