// Fuzzes the text codecs a user hands the CLI and the server: demonstration CSV, trajectory CSV,
// and the JSON documents of demonstrations, trajectories, hand tracks, skills and learning
// parameters. Input: a selector byte, then the text. The only way out allowed is InputError.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/csv/demonstration_csv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mimic;
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 7) {
      case 0: demonstration_from_csv(text); break;
      case 1: trajectory_from_csv(text); break;
      default: {
        const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
        if (j.is_discarded()) return 0;
        switch (data[0] % 7) {
          case 2: demonstration_from_json(j); break;
          case 3: trajectory_from_json(j); break;
          case 4: hand_track_from_json(j); break;
          case 5: skill_from_json(j); break;
          default: learn_params_from_json(j); break;
        }
      }
    }
  } catch (const InputError& e) {
    fuzz::expected(e);
  }
  return 0;
}
