// The aligned demonstrations a distribution keeps (learn/promp/promp.hpp AlignedSet, docs/promp.md
// "Stored and served") and what promp_from_json refuses of a stored or imported document.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "core/error.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/promp_json.hpp"
#include "learn/synth/varied_task.hpp"

using namespace mimic;

namespace {

const Promp& kept() {  // six demos, the corrupted sixth left out
  static const Promp p = [] {
    PrompOptions o;
    o.exclude_outliers = true;
    return learn_promp(synth::five_demo_task(true).demonstrations(), LearnParams{}, o);
  }();
  return p;
}

// The field and reason promp_from_json gives for the stored document changed by `edit`.
std::string refusal(const std::function<void(Json&)>& edit) {
  Json j = distribution_json(kept());
  edit(j);
  try {
    promp_from_json(j, kept().mean);  // not through text: a number past double parses as an error
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "distribution");
    return e.reason();
  }
  return "accepted";
}

}  // namespace

TEST(PrompStored, EveryInputIsKeptOnTheLearnedClockWithItsFlags) {
  const AlignedSet& a = kept().aligned;
  ASSERT_EQ(a.position.size(), 6u);
  EXPECT_EQ(a.reference, kept().quality.reference);
  EXPECT_DOUBLE_EQ(a.t.back(), kept().mean.tau);  // the kept demos' clock, not the first pass's
  EXPECT_EQ(a.t.size(), kept().mean.demo_samples);
  for (std::size_t d = 0; d < 6; ++d) {
    EXPECT_EQ(a.position[d].size(), a.t.size()) << d;
    EXPECT_EQ(a.grip[d].size(), a.t.size()) << d;
    EXPECT_EQ(a.used[d], d < 5) << d;
    EXPECT_EQ(a.outlier[d], d == 5) << d;
  }
  EXPECT_EQ(a.cost[a.reference], 0);
  EXPECT_GT(a.cost[5], 0);  // the left out one, warped onto the learned reference
  // The clock the mean skill's orientation profile was learned on.
  for (std::size_t k = 0; k < a.t.size(); ++k) EXPECT_NEAR(kept().mean.profile_u[k] * kept().mean.tau, a.t[k], 1e-9);
}

TEST(PrompStored, TheAlignedDemosComeBackFromTheStoredDocument) {
  const Promp back = promp_from_json(Json::parse(distribution_json(kept()).dump()), kept().mean);
  const AlignedSet &a = kept().aligned, &b = back.aligned;
  EXPECT_EQ(b.t, a.t);
  EXPECT_EQ(b.reference, a.reference);
  EXPECT_EQ(b.used, a.used);
  EXPECT_EQ(b.outlier, a.outlier);
  ASSERT_EQ(b.position.size(), a.position.size());
  for (std::size_t d = 0; d < a.position.size(); ++d) {
    EXPECT_EQ(b.grip[d], a.grip[d]);
    for (std::size_t k = 0; k < a.t.size(); ++k) EXPECT_EQ(b.position[d][k], a.position[d][k]);
  }
  // A document stored before they were kept reads as none.
  Json old = distribution_json(kept());
  old.erase("aligned");
  EXPECT_TRUE(promp_from_json(old, kept().mean).aligned.empty());
}

TEST(PrompStored, AHostileDocumentIsRefusedNamingDistribution) {
  EXPECT_NE(refusal([](Json& j) { j["samples"][0][0] = std::numeric_limits<double>::infinity(); }).find("not finite"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["profile_u"][1] = std::numeric_limits<double>::infinity(); }).find("not finite"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["orientation_std"][3][1] = -0.1; }).find("negative"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["used"] = {0, 1, 2, 3, 9}; }).find("used names an input past"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["used"] = {0, 1, 2}; }).find("one per sample"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["used"] = {0, 1, 2, -3, 4}; }).find("not an input index"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["used"] = {0, 2, 1, 3, 4}; }).find("not strictly increasing"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"]["t"][2] = j["aligned"]["t"][1]; }).find("aligned.t is not strictly increasing"),
            std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"]["demos"][1]["grip"].erase(0); }).find("aligned.demos[1]: position and grip"),
            std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"]["demos"][2]["position"][4][0] = "x"; }).find("aligned.demos[2].position[]"),
            std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"]["demos"] = Json::array(); }).find("fewer than 2 demos"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"]["reference"] = 6; }).find("aligned.reference"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"]["demos"][0].erase("used"); }).find("aligned.demos[0].used"), std::string::npos);
  EXPECT_NE(refusal([](Json& j) { j["aligned"] = 3; }).find("aligned is not an object"), std::string::npos);
}
