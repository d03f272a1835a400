#pragma once
// What the commands that talk to mimicd share: one call with its reply checked, and waiting for a
// job with its progress.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/http/http_client.hpp"

namespace mimic::cli {

// The JSON reply of a call that must succeed (ServerError otherwise: exit status 4).
nlohmann::json call(HttpClient& c, const std::string& method, const std::string& target, const nlohmann::json& body = nullptr);

// KEY=VALUE pairs (--param, --tag) as a JSON object of strings; InputError naming `option`.
nlohmann::json key_values(const std::vector<std::string>& pairs, const std::string& option);

// Every page of a listing: the `key` items of GET path?limit=1000&after=...&filter ("&k=v..."),
// following next_after (an id, a number or a name) to the last page.
nlohmann::json all_pages(HttpClient& c, const std::string& path, const std::string& key, const std::string& filter = "");

// Polls job `id` until it is done; an extraction shows the demo's frames as it goes. A failed
// job, or one still running after `timeout_s`, ends the command with exit status 3.
nlohmann::json wait_for_job(HttpClient& c, long long id, int timeout_s);
// The version a POST .../versions answered (`reply`: {version, job}): the one named, or the one its
// job learned, waited for (at most timeout_s) and fetched from `skill_path` (/v1/libraries/L/skills/S).
nlohmann::json learned_version(HttpClient& c, const std::string& skill_path, const nlohmann::json& reply, int timeout_s);

}  // namespace mimic::cli
