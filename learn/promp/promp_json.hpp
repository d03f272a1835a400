#pragma once
// A skill learned from several demonstrations as JSON (docs/promp.md): its quality report (what
// `mimic learn A B ...` prints and writes with --report, and a version's quality), and the whole
// distribution as the store keeps it beside the mean skill's own document.
#include "core/json/json_codec.hpp"
#include "learn/promp/promp.hpp"

namespace mimic {

Json to_json(const PrompQuality& q);
Json to_json(const GraspTiming& g);
// Everything but the mean skill, which is stored as a skill document of its own.
Json distribution_json(const Promp& p);
// Throws InputError naming "distribution" for a document that is not one.
Promp promp_from_json(const Json& distribution, Skill mean);

}  // namespace mimic
