#include "viscon/common/spelling.h"

#include <gtest/gtest.h>

namespace viscon {
namespace {

TEST(Spelling, EditDistanceCountsEditsAndAdjacentTranspositions) {
  EXPECT_EQ(editDistance("", ""), 0);
  EXPECT_EQ(editDistance("camera", "camera"), 0);
  EXPECT_EQ(editDistance("camra", "camera"), 1);    // deletion
  EXPECT_EQ(editDistance("cammera", "camera"), 1);  // insertion
  EXPECT_EQ(editDistance("cemera", "camera"), 1);   // substitution
  EXPECT_EQ(editDistance("caemra", "camera"), 1);   // transposition
  EXPECT_EQ(editDistance("", "goal"), 4);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  // Symmetric.
  EXPECT_EQ(editDistance("uncertainty", "uncertanity"), editDistance("uncertanity", "uncertainty"));
}

TEST(Spelling, NearestNameSuggestsOnlyNearMisses) {
  const std::vector<std::string> top{"version", "name", "world", "robot", "camera",
                                     "features", "uncertainty", "goal", "planner"};
  EXPECT_EQ(nearestName("camra", top), "camera");
  EXPECT_EQ(nearestName("uncertanity", top), "uncertainty");
  EXPECT_EQ(nearestName("Camera", top), "camera");
  EXPECT_EQ(nearestName("feature", top), "features");
  EXPECT_EQ(nearestName("gaol", top), "goal");
  EXPECT_EQ(nearestName("colour", top), "");  // nothing near
  EXPECT_EQ(nearestName("camera", top), "");  // a known key needs no suggestion
  // Short names allow one edit only; ties give no suggestion.
  EXPECT_EQ(nearestName("xy", {"ab"}), "");
  EXPECT_EQ(nearestName("cat", {"bat", "hat"}), "");
  // A name that begins a key, or a key it begins, is a near miss too.
  const std::vector<std::string> uncertainty{"start", "control_cone_deg", "position_sensing",
                                             "force_normal_deg", "friction", "visual_px"};
  EXPECT_EQ(nearestName("control_cone", uncertainty), "control_cone_deg");
  EXPECT_EQ(nearestName("position", uncertainty), "position_sensing");
  EXPECT_EQ(nearestName("frictions", uncertainty), "friction");
  EXPECT_EQ(nearestName("pos", uncertainty), "");  // too short to tell
  EXPECT_EQ(didYouMean("camra", top), "; did you mean 'camera'?");
  EXPECT_EQ(didYouMean("colour", top), "");
}

}  // namespace
}  // namespace viscon
