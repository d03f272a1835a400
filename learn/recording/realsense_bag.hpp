#pragma once
// RealSense .bag files as realsense-viewer and rs2::recorder write them (rosbag v2; none, LZ4
// or BZ2 chunks), read with Debian's rosbag_storage: Color_0 and Depth_0 image/data, their
// camera_info, the depth units option (either spelling), the depth -> colour extrinsics
// (Color_0/tf/0) and the streams' frame rates (StreamInfo); depth is aligned to colour frame by
// frame; frames pair by nearest timestamp within half the slower stream's period, by the header
// stamps or, when those come from two sensor clocks, by the bag's time (frame_pairing.hpp).
// Messages are parsed from their raw bytes, which also reads the float32 depth_units that
// librealsense >= 2.49 appends to each image message (the Depth Units option wins over it).
#include <memory>
#include <string>

#include "learn/recording/bag_structure.hpp"
#include "learn/recording/recording.hpp"

namespace mimic::recording {

bool looks_like_bag(const std::string& path);
// Throws InputError("recording", ...) for anything unreadable or unsupported, or past `limits`.
std::unique_ptr<FrameSource> open_realsense_bag(const std::string& path, const BagLimits& limits = {});

}  // namespace mimic::recording
