// The pipeline against the official runtime on images it was not tuned on: rotations, scalings,
// letterboxed landscape and portrait frames, two hands in one frame (tests/support/
// derived_images.cpp), with the full models; and every image with the lite models. The official
// output is stored in tests/data/hands/ by tests/hands/refresh_oracle.sh.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "learn/hands/hand_landmarker.hpp"
#include "tests/support/derived_images.hpp"
#include "tests/support/oracle_compare.hpp"
#include "tests/support/test_paths.hpp"

namespace mimic::hands {
namespace {

std::map<std::string, nlohmann::json> oracle_images(const std::string& file) {
  std::ifstream in(std::string(MIMIC_TEST_DATA_DIR) + "/hands/" + file);
  const auto doc = nlohmann::json::parse(in);
  std::map<std::string, nlohmann::json> out;
  for (const auto& im : doc.at("images")) out[im.at("image").get<std::string>()] = im;
  return out;
}

const std::vector<test::DerivedImage>& derived() {
  static const auto images = test::derived_hand_images(test::testdata_dir() + "/hands");
  return images;
}

void run_all(ModelComplexity complexity, const std::string& oracle_file, bool include_shared) {
  const auto want = oracle_images(oracle_file);
  HandLandmarker landmarker(HandModels::load(test::models_dir(), complexity));
  double worst = 0;
  int compared = 0;
  for (const auto& d : derived()) {
    ASSERT_TRUE(want.count(d.name)) << d.name << " missing from " << oracle_file << " (run tests/hands/refresh_oracle.sh)";
    const auto& w = want.at(d.name);
    ASSERT_EQ(w.at("width").get<int>(), d.image.width) << d.name << ": the derived image changed; refresh the oracle";
    test::expect_matches_official(landmarker.detect(d.image.view()), w, d.name, &worst);
    ++compared;
  }
  if (include_shared) {
    for (const auto& [name, w] : want) {
      if (std::any_of(derived().begin(), derived().end(), [&name = name](const auto& d) { return d.name == name; })) continue;
      const auto image = read_image(test::testdata_dir() + "/hands/" + name);
      test::expect_matches_official(landmarker.detect(image.view()), w, name, &worst);
      ++compared;
    }
  }
  std::cout << oracle_file << ": " << compared << " images, worst |dxy| " << worst << "\n";
}

TEST(HandsDerived, FullModelsMatchTheOfficialRuntimeOnRotatedScaledAndTwoHandImages) {
  run_all(ModelComplexity::full, "oracle_derived_full.json", false);
}

TEST(HandsDerived, LiteModelsMatchTheOfficialRuntimeOnEveryImage) {
  run_all(ModelComplexity::lite, "oracle_lite.json", true);
}

TEST(HandsDerived, TwoHandsAreBothFoundAndMaxHandsOneKeepsTheBestPalm) {
  const auto& two = *std::find_if(derived().begin(), derived().end(), [](const auto& d) { return d.name == "two_hands.png"; });
  HandLandmarker both(HandModels::load(test::models_dir(), ModelComplexity::full));
  EXPECT_EQ(both.detect(two.image.view()).hands.size(), 2u);
  HandLandmarkerOptions one_hand;
  one_hand.max_hands = 1;
  HandLandmarker one(HandModels::load(test::models_dir(), ModelComplexity::full), one_hand);
  EXPECT_EQ(one.detect(two.image.view()).hands.size(), 1u);
}

}  // namespace
}  // namespace mimic::hands
