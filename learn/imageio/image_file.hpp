#pragma once
// Image files in and out (OpenCV's codecs): decoding to RGB as the oracle does (cv::imread,
// which applies the EXIF orientation), and overlays of the landmarks found.
#include <cstdint>
#include <string>
#include <vector>

#include "core/hand_landmarks.hpp"
#include "core/image.hpp"

namespace mimic::hands {

// Throws InputError("image", ...) naming the path when it cannot be read or decoded.
RgbImage read_image(const std::string& path);
// Writes `image` as PNG with each hand's 21 landmarks and the hand skeleton drawn.
void write_overlay(const std::string& path, const RgbImage& image, const HandsResult& result);

// HAND_CONNECTIONS of MediaPipe Hands: the skeleton's 21 bones.
extern const int kHandConnections[21][2];

}  // namespace mimic::hands
