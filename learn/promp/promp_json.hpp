#pragma once
// The quality report of a skill learned from several demonstrations as JSON (docs/promp.md,
// "Quality report"): what `mimic learn A B ...` prints and writes with --report.
#include "core/json_codec.hpp"
#include "learn/promp/promp.hpp"

namespace mimic {

Json to_json(const PrompQuality& q);
Json to_json(const GraspTiming& g);

}  // namespace mimic
