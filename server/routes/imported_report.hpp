#pragma once
// What an imported version's quality and lineage must hold for the routes and the web face that
// read them (docs/api.md, import): a version learned from several demos reports one row per input
// in quality.distribution.per_demo and lineage.demos, as many as its distribution's aligned demos.
#include <string>

#include "core/json/json_codec.hpp"

namespace mimic::server {

// `path` names the version in the document (skills[i].versions[k]). `distribution`: the version's,
// already checked by promp_from_json, or null. Throws InputError naming the field.
void check_imported_report(const Json& quality, const Json& lineage, const Json* distribution, const std::string& path);

}  // namespace mimic::server
