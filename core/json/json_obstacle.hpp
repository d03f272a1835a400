#pragma once
// Obstacles on the wire (schema/obstacles.schema.json, docs/obstacles.md):
//   {"shape": "sphere", "position": [x, y, z], "radius": r}
//   {"shape": "box", "position": [...], "size": [sx, sy, sz], "yaw": rad}
//   {"shape": "cylinder", "position": [...], "radius": r, "height": h}   (vertical, centred)
// each with optional "name", "margin" (metres, default Obstacle::kDefaultMargin) and "frame"
// ("base", the only frame: the robot's base, the frame of every trajectory).
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/obstacles/obstacle.hpp"

namespace mimic {

constexpr std::size_t kMaxObstacles = 64;  // per request: more is a scene, not a request

// Throws InputError naming the field ("obstacles[2].radius") and the reason.
Obstacle obstacle_from_json(const nlohmann::json& j, const std::string& at);
std::vector<Obstacle> obstacles_from_json(const nlohmann::json& j, const std::string& at = "obstacles");
nlohmann::json obstacle_to_json(const Obstacle& o);
nlohmann::json obstacles_to_json(const std::vector<Obstacle>& obstacles);

}  // namespace mimic
