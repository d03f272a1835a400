#include "core/hand_track.hpp"

#include <array>

#include "core/error.hpp"

namespace mimic {
namespace {
constexpr std::array<GapReason, 5> kGapReasons = {GapReason::none, GapReason::no_hand, GapReason::no_depth,
                                                  GapReason::too_fast, GapReason::not_hand_shaped};
}

const char* to_string(GapReason r) {
  switch (r) {
    case GapReason::none: return "none";
    case GapReason::no_hand: return "no_hand";
    case GapReason::no_depth: return "no_depth";
    case GapReason::too_fast: return "too_fast";
    case GapReason::not_hand_shaped: return "not_hand_shaped";
  }
  return "none";
}

GapReason parse_gap_reason(const std::string& s, const std::string& field) {
  for (GapReason r : kGapReasons)
    if (s == to_string(r)) return r;
  throw InputError(field, "must be one of none, no_hand, no_depth, too_fast, not_hand_shaped, got '" + s + "'");
}

}  // namespace mimic
