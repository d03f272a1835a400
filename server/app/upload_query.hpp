#pragma once
// What an upload's URL and header say, checked before a byte of its body is read (App::admit_upload)
// and again by the route: the recording's format, the skill to learn and its parameters, the
// demo's name. A mistake there costs the client a reply, not an upload.
#include <optional>
#include <string>

#include "server/http/api.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

class App;

struct UploadQuery {
  std::string format;  // csv, json, archive or bag
  std::optional<storage::LearnTarget> learn;
  std::string name = "demo";
  bool reuse = true;  // the same upload again (recording, name, learn target) is the same demo
};

// Throws ApiError (400 a malformed or unknown parameter, 404 the library, 415 the format) or
// InputError (422: a learning parameter out of bounds), naming the field.
UploadQuery parse_upload_query(App& app, const Request& r);

}  // namespace mimic::server
