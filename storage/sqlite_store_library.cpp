// SqliteStore: libraries, skills, versions, aliases, tags, export and import.
#include "storage/library_rules.hpp"
#include "storage/sqlite_store.hpp"
#include "storage/sqlite_store_internal.hpp"

namespace mimic::storage {
namespace {

void require_library(Database& db, const std::string& name) {
  auto st = db.prepare("SELECT 1 FROM libraries WHERE name = ?");
  st.bind(1, name);
  if (!st.step()) throw NotFound("library '" + name + "' does not exist");
}

SkillRow load_skill(Database& db, const std::string& lib, const std::string& name) {
  auto st = db.prepare(
      "SELECT s.description, s.created_at, COALESCE(MAX(v.number), 0), COUNT(v.number), s.default_alias "
      "FROM skills s LEFT JOIN versions v ON v.library = s.library AND v.skill = s.name "
      "WHERE s.library = ? AND s.name = ? GROUP BY s.library, s.name");
  st.bind(1, lib).bind(2, name);
  if (!st.step()) throw NotFound("skill '" + lib + "/" + name + "' does not exist");
  SkillRow s;
  s.library = lib;
  s.name = name;
  s.description = st.text(0);
  s.created_at = st.text(1);
  s.latest_version = st.integer(2);
  s.version_count = st.integer(3);
  s.default_alias = st.optional_text(4);
  auto al = db.prepare("SELECT alias, version FROM aliases WHERE library = ? AND skill = ? ORDER BY alias");
  al.bind(1, lib).bind(2, name);
  while (al.step()) s.aliases[al.text(0)] = al.integer(1);
  auto tg = db.prepare("SELECT key, value FROM tags WHERE library = ? AND skill = ? ORDER BY key");
  tg.bind(1, lib).bind(2, name);
  while (tg.step()) s.tags[tg.text(0)] = tg.text(1);
  return s;
}

std::vector<VersionRow> load_versions(Database& db, const std::string& lib, const std::string& skill) {
  auto st = db.prepare(std::string("SELECT ") + rows::kVersionColumns +
                       " FROM versions WHERE library = ? AND skill = ? ORDER BY number");
  st.bind(1, lib).bind(2, skill);
  std::vector<VersionRow> out;
  while (st.step()) out.push_back(rows::version(st));
  return out;
}

// Something of LIB/SKILL was not found: says whether it is the library, the skill, or `what`.
[[noreturn]] void missing(Database& db, const std::string& lib, const std::string& skill, const std::string& what) {
  require_library(db, lib);
  load_skill(db, lib, skill);
  throw NotFound("skill '" + lib + "/" + skill + "' " + what);
}

}  // namespace

LibraryRow SqliteStore::create_library(const std::string& name, const std::string& description) {
  auto db = connection();
  Transaction tx(*db);
  {
    auto st = db->prepare("SELECT 1 FROM libraries WHERE name = ?");
    st.bind(1, name);
    if (st.step()) throw Conflict("library '" + name + "' already exists");
  }
  db->prepare("INSERT INTO libraries (name, description) VALUES (?, ?)").bind(1, name).bind(2, description).run();
  auto st = db->prepare("SELECT name, description, created_at FROM libraries WHERE name = ?");
  st.bind(1, name);
  st.step();
  LibraryRow row{st.text(0), st.text(1), st.text(2)};
  st.reset();
  tx.commit();
  return row;
}

std::vector<LibraryRow> SqliteStore::libraries(const Page& page, const std::string& prefix) {
  auto db = connection();
  // The prefix by substr, not LIKE: '%' and '_' in a name are data.
  auto st = db->prepare("SELECT name, description, created_at FROM libraries WHERE name > ?1 AND "
                        "substr(name, 1, length(?2)) = ?2 ORDER BY name LIMIT ?3");
  st.bind(1, page.after).bind(2, prefix).bind(3, page.limit);
  std::vector<LibraryRow> out;
  while (st.step()) out.push_back({st.text(0), st.text(1), st.text(2)});
  return out;
}

LibraryRow SqliteStore::library(const std::string& name) {
  auto db = connection();
  auto st = db->prepare("SELECT name, description, created_at FROM libraries WHERE name = ?");
  st.bind(1, name);
  if (!st.step()) throw NotFound("library '" + name + "' does not exist");
  return {st.text(0), st.text(1), st.text(2)};
}

void SqliteStore::delete_library(const std::string& name) {
  auto db = connection();
  Transaction tx(*db);
  require_library(*db, name);
  db->prepare("DELETE FROM libraries WHERE name = ?").bind(1, name).run();  // cascades
  tx.commit();
}

std::vector<SkillRow> SqliteStore::skills(const std::string& library, const Page& page,
                                          const std::optional<std::pair<std::string, std::string>>& tag) {
  auto db = connection();
  require_library(*db, library);
  std::vector<std::string> names;
  {
    auto st = db->prepare(
        "SELECT name FROM skills s WHERE library = ?1 AND name > ?2 AND (?3 IS NULL OR EXISTS (SELECT 1 FROM tags t "
        "WHERE t.library = s.library AND t.skill = s.name AND t.key = ?3 AND t.value = ?4)) ORDER BY name LIMIT ?5");
    st.bind(1, library).bind(2, page.after).bind(3, tag ? std::optional(tag->first) : std::nullopt)
        .bind(4, tag ? std::optional(tag->second) : std::nullopt).bind(5, page.limit);
    while (st.step()) names.push_back(st.text(0));
  }
  std::vector<SkillRow> out;
  for (const auto& n : names) out.push_back(load_skill(*db, library, n));
  return out;
}

SkillRow SqliteStore::skill(const std::string& library, const std::string& name) {
  auto db = connection();
  require_library(*db, library);
  return load_skill(*db, library, name);
}

void SqliteStore::update_skill(const std::string& library, const std::string& name, const SkillUpdate& update) {
  const auto& [description, tags, default_alias] = update;
  auto db = connection();
  Transaction tx(*db);
  require_library(*db, library);
  const SkillRow current = load_skill(*db, library, name);  // NotFound
  if (description)
    db->prepare("UPDATE skills SET description = ? WHERE library = ? AND name = ?")
        .bind(1, *description).bind(2, library).bind(3, name).run();
  if (default_alias) {
    if (*default_alias && !current.aliases.count(**default_alias))
      throw NotFound("skill '" + library + "/" + name + "' has no alias '" + **default_alias + "' to make its default");
    db->prepare("UPDATE skills SET default_alias = ? WHERE library = ? AND name = ?")
        .bind(1, *default_alias).bind(2, library).bind(3, name).run();
  }
  if (tags) {
    db->prepare("DELETE FROM tags WHERE library = ? AND skill = ?").bind(1, library).bind(2, name).run();
    auto ins = db->prepare("INSERT INTO tags (library, skill, key, value) VALUES (?, ?, ?, ?)");
    for (const auto& [k, v] : *tags) {
      ins.bind(1, library).bind(2, name).bind(3, k).bind(4, v);
      ins.run();
      ins.reset();
    }
  }
  tx.commit();
}

std::vector<VersionRow> SqliteStore::versions(const std::string& library, const std::string& skill, const Page& page) {
  auto db = connection();
  require_library(*db, library);
  load_skill(*db, library, skill);
  auto st = db->prepare(std::string("SELECT ") + rows::kVersionColumns +
                        " FROM versions WHERE library = ? AND skill = ? AND number > ? ORDER BY number LIMIT ?");
  const std::int64_t after = page.after.empty() ? 0 : static_cast<std::int64_t>(std::stoll(page.after));
  st.bind(1, library).bind(2, skill).bind(3, after).bind(4, page.limit);
  std::vector<VersionRow> out;
  while (st.step()) out.push_back(rows::version(st));
  return out;
}

VersionRow SqliteStore::version(const std::string& library, const std::string& skill, std::int64_t n) {
  auto db = connection();
  auto st = db->prepare(std::string("SELECT ") + rows::kVersionColumns +
                        " FROM versions WHERE library = ? AND skill = ? AND number = ?");
  st.bind(1, library).bind(2, skill).bind(3, n);
  if (st.step()) return rows::version(st);
  missing(*db, library, skill, "has no version " + std::to_string(n));
}

std::int64_t SqliteStore::latest_version(const std::string& library, const std::string& skill) {
  auto db = connection();
  auto st = db->prepare("SELECT MAX(number) FROM versions WHERE library = ? AND skill = ?");
  st.bind(1, library).bind(2, skill);
  if (st.step() && !st.is_null(0)) return st.integer(0);
  missing(*db, library, skill, "has no version yet");
}

std::string SqliteStore::version_digest(const std::string& library, const std::string& skill, std::int64_t n) {
  auto db = connection();
  auto st = db->prepare("SELECT digest FROM versions WHERE library = ? AND skill = ? AND number = ?");
  st.bind(1, library).bind(2, skill).bind(3, n);
  if (st.step()) return st.text(0);
  missing(*db, library, skill, "has no version " + std::to_string(n));
}

SkillStore::ResolvedVersion SqliteStore::resolve_version(const std::string& library, const std::string& skill,
                                                         std::optional<std::int64_t> n,
                                                         const std::optional<std::string>& alias) {
  {
    auto db = connection();
    auto st = db->prepare_cached(
        "SELECT number, digest FROM versions WHERE library = ?1 AND skill = ?2 AND number = COALESCE(?3, "
        "(SELECT version FROM aliases WHERE library = ?1 AND skill = ?2 AND alias = COALESCE(?4, "
        "(SELECT default_alias FROM skills WHERE library = ?1 AND name = ?2))), "
        "CASE WHEN ?4 IS NULL AND (SELECT default_alias FROM skills WHERE library = ?1 AND name = ?2) IS NULL "
        "THEN (SELECT MAX(number) FROM versions WHERE library = ?1 AND skill = ?2 AND archived = 0) END)");
    st.bind(1, library).bind(2, skill).bind(3, n).bind(4, alias);
    if (st.step()) return {st.integer(0), st.text(1)};
  }
  // Not found: the slower calls say what is missing.
  if (n) version_digest(library, skill, *n);
  if (alias) resolve_alias(library, skill, *alias);
  latest_version(library, skill);
  if (!n && !alias) throw NotFound("every version of skill '" + library + "/" + skill + "' is archived: ask for one by number");
  throw NotFound("skill '" + library + "/" + skill + "' has no such version");
}

void SqliteStore::update_version(const std::string& library, const std::string& skill, std::int64_t n,
                                 const std::optional<std::string>& description, const std::optional<std::string>& tags_json) {
  auto db = connection();
  Transaction tx(*db);
  db->prepare("UPDATE versions SET description = COALESCE(?1, description), tags = COALESCE(?2, tags) "
              "WHERE library = ?3 AND skill = ?4 AND number = ?5")
      .bind(1, description).bind(2, tags_json).bind(3, library).bind(4, skill).bind(5, n).run();
  if (db->changes() == 0) missing(*db, library, skill, "has no version " + std::to_string(n));
  tx.commit();
}

std::optional<VersionRow> SqliteStore::find_version(const std::string& library, const std::string& skill,
                                                    std::int64_t demo_id, const std::string& params_digest) {
  auto db = connection();
  auto st = db->prepare(std::string("SELECT ") + rows::kVersionColumns +
                        " FROM versions WHERE library = ? AND skill = ? AND demo_id = ? AND params_digest = ?");
  st.bind(1, library).bind(2, skill).bind(3, demo_id).bind(4, params_digest);
  if (st.step()) return rows::version(st);
  return std::nullopt;
}

std::int64_t SqliteStore::resolve_alias(const std::string& library, const std::string& skill,
                                        const std::string& alias) {
  auto db = connection();
  auto st = db->prepare("SELECT version FROM aliases WHERE library = ? AND skill = ? AND alias = ?");
  st.bind(1, library).bind(2, skill).bind(3, alias);
  if (st.step()) return st.integer(0);
  missing(*db, library, skill, "has no alias '" + alias + "'");
}

void SqliteStore::set_alias(const std::string& library, const std::string& skill, const std::string& alias,
                            std::int64_t version) {
  auto db = connection();
  Transaction tx(*db);
  require_library(*db, library);
  load_skill(*db, library, skill);
  {
    auto st = db->prepare("SELECT archived FROM versions WHERE library = ? AND skill = ? AND number = ?");
    st.bind(1, library).bind(2, skill).bind(3, version);
    if (!st.step())
      throw NotFound("skill '" + library + "/" + skill + "' has no version " + std::to_string(version));
    if (st.integer(0) != 0) throw Conflict(archived_version(library, skill, version));
  }
  db->prepare("INSERT INTO aliases (library, skill, alias, version) VALUES (?, ?, ?, ?) "
              "ON CONFLICT(library, skill, alias) DO UPDATE SET version = excluded.version")
      .bind(1, library).bind(2, skill).bind(3, alias).bind(4, version).run();
  tx.commit();
}

void SqliteStore::set_archived(const std::string& library, const std::string& skill, std::int64_t n, bool archived) {
  auto db = connection();
  Transaction tx(*db);
  if (archived) {
    auto al = db->prepare("SELECT alias FROM aliases WHERE library = ? AND skill = ? AND version = ? ORDER BY alias LIMIT 1");
    al.bind(1, library).bind(2, skill).bind(3, n);
    if (al.step()) throw Conflict(aliased_version(library, skill, n, al.text(0)));
  }
  db->prepare("UPDATE versions SET archived = ? WHERE library = ? AND skill = ? AND number = ?")
      .bind(1, archived ? 1 : 0).bind(2, library).bind(3, skill).bind(4, n).run();
  if (db->changes() == 0) missing(*db, library, skill, "has no version " + std::to_string(n));
  tx.commit();
}

void SqliteStore::delete_skill(const std::string& library, const std::string& skill) {
  auto db = connection();
  Transaction tx(*db);
  load_skill(*db, library, skill);
  auto jobs = db->prepare("SELECT id FROM jobs WHERE library = ? AND skill = ? AND state IN ('queued', 'running') LIMIT 1");
  jobs.bind(1, library).bind(2, skill);
  if (jobs.step()) throw Conflict(skill_being_learned(library, skill, jobs.integer(0)));
  db->prepare("DELETE FROM skills WHERE library = ? AND name = ?").bind(1, library).bind(2, skill).run();  // cascades
  tx.commit();
}

void SqliteStore::delete_alias(const std::string& library, const std::string& skill, const std::string& alias) {
  auto db = connection();
  Transaction tx(*db);
  {
    auto st = db->prepare("SELECT 1 FROM skills WHERE library = ? AND name = ? AND default_alias = ?");
    st.bind(1, library).bind(2, skill).bind(3, alias);
    if (st.step())
      throw Conflict("alias '" + alias + "' is the default of skill '" + library + "/" + skill +
                     "': unpinned requests follow it; set another default (or none) first");
  }
  db->prepare("DELETE FROM aliases WHERE library = ? AND skill = ? AND alias = ?")
      .bind(1, library).bind(2, skill).bind(3, alias).run();
  if (db->changes() == 0) missing(*db, library, skill, "has no alias '" + alias + "'");
  tx.commit();
}

SkillStore::LibraryExport SqliteStore::export_library(const std::string& name) {
  auto db = connection();
  Transaction tx(*db);  // one consistent snapshot
  LibraryExport out;
  {
    auto st = db->prepare("SELECT name, description, created_at FROM libraries WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) throw NotFound("library '" + name + "' does not exist");
    out.library = {st.text(0), st.text(1), st.text(2)};
  }
  std::vector<std::string> names;
  {
    auto st = db->prepare("SELECT name FROM skills WHERE library = ? ORDER BY name");
    st.bind(1, name);
    while (st.step()) names.push_back(st.text(0));
  }
  for (const auto& s : names) out.skills.push_back({load_skill(*db, name, s), load_versions(*db, name, s)});
  tx.commit();
  return out;
}

void SqliteStore::import_library(const LibraryExport& doc) {
  auto db = connection();
  Transaction tx(*db);
  {
    auto st = db->prepare("SELECT 1 FROM libraries WHERE name = ?");
    st.bind(1, doc.library.name);
    if (st.step()) throw Conflict("library '" + doc.library.name + "' already exists");
  }
  db->prepare("INSERT INTO libraries (name, description, created_at) VALUES (?, ?, ?)")
      .bind(1, doc.library.name).bind(2, doc.library.description).bind(3, doc.library.created_at).run();
  for (const SkillExport& s : doc.skills) {
    db->prepare("INSERT INTO skills (library, name, description, created_at) VALUES (?, ?, ?, ?)")
        .bind(1, doc.library.name).bind(2, s.skill.name).bind(3, s.skill.description).bind(4, s.skill.created_at).run();
    for (const VersionRow& v : s.versions)
      db->prepare("INSERT INTO versions (library, skill, number, demo_id, params, params_digest, skill_json, digest, "
                  "quality, lineage, created_at, description, tags, archived) VALUES (?, ?, ?, NULL, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
          .bind(1, doc.library.name).bind(2, s.skill.name).bind(3, v.number).bind(4, v.params)
          .bind(5, v.params_digest).bind(6, v.skill_json).bind(7, v.digest).bind(8, v.quality)
          .bind(9, v.lineage).bind(10, v.created_at).bind(11, v.description).bind(12, v.tags)
          .bind(13, v.archived ? 1 : 0).run();
    for (const auto& [alias, n] : s.skill.aliases)
      db->prepare("INSERT INTO aliases (library, skill, alias, version) VALUES (?, ?, ?, ?)")
          .bind(1, doc.library.name).bind(2, s.skill.name).bind(3, alias).bind(4, n).run();
    for (const auto& [k, v] : s.skill.tags)
      db->prepare("INSERT INTO tags (library, skill, key, value) VALUES (?, ?, ?, ?)")
          .bind(1, doc.library.name).bind(2, s.skill.name).bind(3, k).bind(4, v).run();
    if (s.skill.default_alias) {  // after its alias
      if (!s.skill.aliases.count(*s.skill.default_alias))
        throw Conflict("skill '" + s.skill.name + "': default_alias '" + *s.skill.default_alias + "' is not one of its aliases");
      db->prepare("UPDATE skills SET default_alias = ? WHERE library = ? AND name = ?")
          .bind(1, *s.skill.default_alias).bind(2, doc.library.name).bind(3, s.skill.name).run();
    }
  }
  tx.commit();
}

}  // namespace mimic::storage
