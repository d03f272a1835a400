#pragma once
// The documents a learned version is stored with, written the same way whether it was learned from
// one demo or from several (docs/api.md, docs/promp.md): its quality report and a demo's
// entry in its lineage.
#include "core/json/json_codec.hpp"
#include "core/skill.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

// The skill's fit quality with the demo's sample count and the learned duration beside it.
inline Json version_quality(const Skill& skill) {
  Json quality = to_json(skill.quality);
  quality["demo_samples"] = skill.demo_samples;
  quality["tau"] = skill.tau;
  return quality;
}

// Which demo, by its id, its name and the digest of the recording it came from.
inline Json demo_lineage(const storage::DemoRow& demo) {
  return Json{{"demo_id", demo.id}, {"demo_name", demo.name}, {"recording_sha256", demo.recording_sha256}};
}

}  // namespace mimic::server
