// mimic admin migrate --from SOURCE --to TARGET [--library NAME]...: copies skill libraries
// between stores, each a data folder (its SQLite database) or a postgresql:// URL, through the
// export/import document, and checks every copied version's digest against the source's.
// What it copies and what not: docs/postgresql.md#moving-libraries-between-stores.
#include <cstdio>
#include <filesystem>
#include <set>

#include "client/commands/commands.hpp"
#include "client/output.hpp"
#include "core/error.hpp"
#include "storage/open_store.hpp"

namespace mimic::cli {
namespace {

struct MigrateOptions {
  std::string from, to;
  std::vector<std::string> libraries;  // none: all
};

// A data folder's database, or a PostgreSQL URL; the folder must hold a database already when
// it is the source.
std::unique_ptr<storage::SkillStore> open(const std::string& where, bool source, const char* field) {
  if (storage::is_postgres_url(where)) return storage::open_store(where, "", 2);
  const std::filesystem::path db = std::filesystem::path(where) / "mimic.db";
  if (source && !std::filesystem::exists(db))
    throw InputError(field, where + " is neither a postgresql:// URL nor a data folder with a mimic.db");
  if (!source) std::filesystem::create_directories(where);
  return storage::open_store("", db.string(), 2);
}

// version -> digest, for every version of every skill in the document.
std::map<std::string, std::string> digests(const storage::SkillStore::LibraryExport& doc) {
  std::map<std::string, std::string> out;
  for (const auto& s : doc.skills)
    for (const auto& v : s.versions) out[s.skill.name + " v" + std::to_string(v.number)] = v.digest;
  return out;
}

void run(const MigrateOptions& o) {
  auto from = open(o.from, true, "--from");
  auto to = open(o.to, false, "--to");
  std::set<std::string> in_source;
  for (const auto& l : from->libraries({}, "")) in_source.insert(l.name);
  std::vector<std::string> names = o.libraries;
  if (names.empty()) names.assign(in_source.begin(), in_source.end());
  for (const auto& n : names)
    if (!in_source.count(n)) throw InputError("--library", "the source has no library '" + n + "'");
  // Refused before anything is written: a library the target has already.
  std::set<std::string> existing;
  for (const auto& l : to->libraries({}, "")) existing.insert(l.name);
  for (const auto& n : names)
    if (existing.count(n)) throw InputError("--to", "already has a library '" + n + "'; nothing was copied");
  nlohmann::json report = nlohmann::json::array();
  std::size_t skills = 0, versions = 0;
  for (const auto& n : names) {
    const auto doc = from->export_library(n);
    to->import_library(doc);
    const auto expected = digests(doc), copied = digests(to->export_library(n));
    if (copied != expected)
      throw std::runtime_error("library '" + n + "' was copied but its version digests differ from the source's");
    skills += doc.skills.size();
    versions += expected.size();
    report.push_back({{"library", n}, {"skills", doc.skills.size()}, {"versions", expected.size()}});
  }
  if (json_output()) {
    print_json({{"from", storage::store_kind(storage::is_postgres_url(o.from) ? o.from : "")},
                {"to", storage::store_kind(storage::is_postgres_url(o.to) ? o.to : "")},
                {"libraries", report}, {"digests_verified", true}});
    return;
  }
  std::printf("copied %zu librar%s (%zu skills, %zu versions); every version's digest verified\n", names.size(),
              names.size() == 1 ? "y" : "ies", skills, versions);
}

}  // namespace

void add_admin(CLI::App& app) {
  CLI::App* admin = app.add_subcommand("admin", "Operate on stores directly (no server)");
  admin->require_subcommand(1);
  auto o = std::make_shared<MigrateOptions>();
  CLI::App* migrate = admin->add_subcommand(
      "migrate", "Copy skill libraries between a data folder (SQLite) and PostgreSQL, verified by digests");
  migrate->add_option("--from", o->from, "A data folder or a postgresql:// URL")->required();
  migrate->add_option("--to", o->to, "A data folder or a postgresql:// URL")->required();
  migrate->add_option("--library", o->libraries, "Only these libraries (repeatable); default: all");
  migrate->callback([o] { run(*o); });
}

}  // namespace mimic::cli
