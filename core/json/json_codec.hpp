#pragma once
// JSON codecs of the value types. Every document carries "kind" and "schema_version"; readers
// reject other kinds, newer versions, unknown keys in params and wrongly typed fields with an
// InputError naming the field (JSON-pointer-like path, e.g. "params.bases").
// The JSON Schemas in schema/ describe exactly these documents.
#include <nlohmann/json.hpp>
#include <string>

#include "core/demonstration.hpp"
#include "core/hand_landmarks.hpp"
#include "core/hand_track.hpp"
#include "core/learn_params.hpp"
#include "core/skill.hpp"
#include "core/trajectory.hpp"

namespace mimic {

using Json = nlohmann::json;

Json to_json(const LearnParams& p);
// Starts from `base` and overrides the keys present in `j`; validates the result.
LearnParams learn_params_from_json(const Json& j, const LearnParams& base = {},
                                   const std::string& path = "params");

Json to_json(const Skill& s);
Json to_json(const SkillQuality& q);  // also the quality of a version in the store
Skill skill_from_json(const Json& j);

Json to_json(const HandTrack& t);
HandTrack hand_track_from_json(const Json& j);

// Hands found in one image (MediaPipe Hands' output conventions; see hand_landmarks.hpp).
Json to_json(const HandLandmarks& h);
Json to_json(const HandsResult& r);

Json to_json(const Demonstration& d);
Demonstration demonstration_from_json(const Json& j);
// CSV with a header: t,x,y,z,qw,qx,qy,qz,grip (what the trajectory CSV reader reads back).
std::string demonstration_to_csv(const Demonstration& d);

Json to_json(const Trajectory& t);
Trajectory trajectory_from_json(const Json& j);
// CSV with a header: t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,gripper
std::string trajectory_to_csv(const Trajectory& t);
// Reads that CSV back (columns by header name; InputError naming the line and column).
Trajectory trajectory_from_csv(const std::string& text);

}  // namespace mimic
