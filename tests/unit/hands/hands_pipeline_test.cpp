// The MediaPipe Hands pipeline against Google's own output: every stage against the reference
// tensors (../shared/testdata/hands/reference-tensors), and the end result against the official
// runtime's landmarks (golden.json, produced by the oracle).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "learn/hands/hand_landmarker.hpp"
#include "learn/imageio/image_file.hpp"
#include "learn/hands/image_to_tensor.hpp"
#include "learn/hands/palm_detection.hpp"
#include "learn/hands/roi.hpp"
#include "tests/support/npz.hpp"
#include "tests/support/oracle_compare.hpp"
#include "tests/support/test_paths.hpp"

namespace mimic::hands {
namespace {

using test::testdata_dir;

std::string hands_dir() { return testdata_dir() + "/hands"; }

std::shared_ptr<const HandModels> full_models() {
  static const auto models = HandModels::load(test::models_dir(), ModelComplexity::full);
  return models;
}

double max_abs_diff(const std::vector<float>& got, const std::vector<double>& want) {
  EXPECT_EQ(got.size(), want.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(got.size(), want.size()); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
  return worst;
}

TEST(HandsPipeline, AnchorsMatchTheReference) {
  const auto ref = test::read_npz(hands_dir() + "/reference-tensors/thumbs_up.npz").at("anchors");
  const auto& anchors = palm_anchors();
  ASSERT_EQ(anchors.size() * 2, ref.values.size());
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    EXPECT_FLOAT_EQ(anchors[i].x(), static_cast<float>(ref.values[2 * i]));
    EXPECT_FLOAT_EQ(anchors[i].y(), static_cast<float>(ref.values[2 * i + 1]));
  }
}

TEST(HandsPipeline, PreprocessingAndRoiMatchTheReferenceTensors) {
  for (const char* name : {"thumbs_up", "pointing_up", "victory"}) {
    const auto ref = test::read_npz(hands_dir() + "/reference-tensors/" + name + ".npz");
    const auto image = read_image(hands_dir() + "/" + name + ".jpg");
    const auto box = letterbox(image.width, image.height, 192, 192);
    std::vector<float> palm_input(192 * 192 * 3);
    image_to_tensor(image.view(), {image.width / 2.0, image.height / 2.0, box.width, box.height, 0}, 192, 192,
                    Border::zero, palm_input.data());
    EXPECT_LT(max_abs_diff(palm_input, ref.at("palm_input").values), 1e-6) << name;

    // The reference ROI, recomputed from the reference palm outputs.
    std::vector<float> boxes(ref.at("palm_raw_boxes").values.begin(), ref.at("palm_raw_boxes").values.end());
    std::vector<float> scores(ref.at("palm_raw_scores").values.begin(), ref.at("palm_raw_scores").values.end());
    auto palms = weighted_nms(decode_palms(boxes.data(), scores.data(), 0.5));
    EXPECT_EQ(static_cast<double>(
                  decode_palms(boxes.data(), scores.data(), 0.5).size()),
              ref.at("num_candidates_above_thresh").values[0]) << name;
    ASSERT_FALSE(palms.empty()) << name;
    remove_letterbox(palms[0], box.pad_x, box.pad_y);
    const auto roi = palm_to_roi(palms[0], image.width, image.height);
    const auto& want = ref.at("roi_0").values;
    EXPECT_NEAR(roi.x_center, want[0], 1e-6) << name;
    EXPECT_NEAR(roi.y_center, want[1], 1e-6) << name;
    EXPECT_NEAR(roi.width, want[2], 1e-6) << name;
    EXPECT_NEAR(roi.height, want[3], 1e-6) << name;
    EXPECT_NEAR(roi.rotation, want[4], 1e-6) << name;

    const auto crop_box = letterbox(roi.width * image.width, roi.height * image.height, 224, 224);
    std::vector<float> crop(224 * 224 * 3);
    image_to_tensor(image.view(),
                    {roi.x_center * image.width, roi.y_center * image.height, crop_box.width, crop_box.height,
                     roi.rotation},
                    224, 224, Border::replicate, crop.data());
    EXPECT_LT(max_abs_diff(crop, ref.at("crop_input_0").values), 1e-5) << name;
  }
}

struct GoldenImage {
  std::string file;
  nlohmann::json expected;
};

std::vector<GoldenImage> golden_images() {
  std::ifstream in(hands_dir() + "/golden.json");
  const auto golden = nlohmann::json::parse(in);
  std::vector<GoldenImage> out;
  for (const auto& im : golden.at("images")) out.push_back({im.at("image").get<std::string>(), im});
  return out;
}

TEST(HandsPipeline, StaticModeMatchesTheOfficialRuntimeOnEveryGoldenImage) {
  HandLandmarker landmarker(full_models());
  double worst = 0;
  const auto images = golden_images();
  ASSERT_GE(images.size(), 7u);
  for (const auto& g : images) {
    const auto image = read_image(hands_dir() + "/" + g.file);
    test::expect_matches_official(landmarker.detect(image.view()), g.expected, g.file, &worst);
  }
  std::cout << "worst |dxy| against the official runtime: " << worst << "\n";
}

TEST(HandsPipeline, NoHandImageFindsNone) {
  HandLandmarker landmarker(full_models());
  const auto image = read_image(hands_dir() + "/nohand_gray_640x480.png");
  EXPECT_TRUE(landmarker.detect(image.view()).hands.empty());
}

}  // namespace
}  // namespace mimic::hands
