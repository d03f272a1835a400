#pragma once
// The JSON representations of stored rows, as the API serves them (schema/openapi.yaml).
#include "server/http/api.hpp"
#include "storage/records.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

Json demo_view(const storage::DemoRow& d);
Json job_view(const storage::JobRow& j);
Json library_view(const storage::LibraryRow& l);
Json skill_view(const storage::SkillRow& s);
// include_skill: the learned skill document itself (weights and all). `demos`: the local demos it was
// learned from (SkillStore::version_demos; the lineage's ids are the origin's for an imported one).
Json version_view(const storage::VersionRow& v, bool include_skill, const std::vector<std::int64_t>& demos);
// The same, its demos read from `store`.
Json version_view(storage::SkillStore& store, const storage::VersionRow& v, bool include_skill);

}  // namespace mimic::server
