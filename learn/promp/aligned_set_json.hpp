#pragma once
// The demonstrations as learning aligned them (learn/promp/promp.hpp AlignedSet) as the member
// `aligned` of a version's stored distribution (docs/promp.md, "Stored and served"): what
// GET .../aligned_demos serves, carried by export, import and migrate with the distribution.
#include "core/json/json_codec.hpp"
#include "learn/promp/promp.hpp"

namespace mimic {

Json to_json(const AlignedSet& set);
// Throws InputError naming "distribution" (the reason names `aligned` and what is wrong): finite
// numbers, t strictly increasing from 0, every demo's arrays as long as t, the reference among them.
AlignedSet aligned_set_from_json(const Json& aligned);

}  // namespace mimic
