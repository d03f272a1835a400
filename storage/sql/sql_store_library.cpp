// SqlStore: libraries, skills, versions, aliases, tags, export and import.
#include "storage/sql/sql_store.hpp"
#include "storage/sql/sql_store_internal.hpp"

namespace mimic::storage {
namespace {

void require_library(SqlConnection& c, const std::string& name) {
  if (c.query("SELECT 1 FROM libraries WHERE name = $1", {name}).empty())
    throw NotFound("library '" + name + "' does not exist");
}

SkillRow load_skill(SqlConnection& c, const std::string& lib, const std::string& name) {
  auto r = c.query(
      "SELECT s.description, s.created_at, COALESCE(MAX(v.number), 0), COUNT(v.number), s.default_alias "
      "FROM skills s LEFT JOIN versions v ON v.library = s.library AND v.skill = s.name "
      "WHERE s.library = $1 AND s.name = $2 GROUP BY s.library, s.name",
      {lib, name});
  if (r.empty()) throw NotFound("skill '" + lib + "/" + name + "' does not exist");
  SkillRow s;
  s.library = lib;
  s.name = name;
  s.description = r.text(0, 0);
  s.created_at = r.text(0, 1);
  s.latest_version = r.integer(0, 2);
  s.version_count = r.integer(0, 3);
  s.default_alias = r.optional_text(0, 4);
  auto al = c.query("SELECT alias, version FROM aliases WHERE library = $1 AND skill = $2 ORDER BY alias", {lib, name});
  for (int i = 0; i < al.size(); ++i) s.aliases[al.text(i, 0)] = al.integer(i, 1);
  auto tg = c.query("SELECT key, value FROM tags WHERE library = $1 AND skill = $2 ORDER BY key", {lib, name});
  for (int i = 0; i < tg.size(); ++i) s.tags[tg.text(i, 0)] = tg.text(i, 1);
  return s;
}

// The refusals of the library's rules.
std::string archived_version(const std::string& lib, const std::string& skill, std::int64_t n) {
  return "version " + std::to_string(n) + " of '" + lib + "/" + skill + "' is archived: no alias may point at it (unarchive it first)";
}

std::string aliased_version(const std::string& lib, const std::string& skill, std::int64_t n, const std::string& alias) {
  return "alias '" + alias + "' of '" + lib + "/" + skill + "' points at version " + std::to_string(n) +
         ": move or delete it before archiving the version";
}

std::string skill_being_learned(const std::string& lib, const std::string& skill, std::int64_t job) {
  return "job " + std::to_string(job) + " is learning a version of '" + lib + "/" + skill +
         "': cancel it or let it finish before deleting the skill";
}

// Something of LIB/SKILL was not found: says whether it is the library, the skill, or `what`.
[[noreturn]] void missing(SqlConnection& c, const std::string& lib, const std::string& skill, const std::string& what) {
  require_library(c, lib);
  load_skill(c, lib, skill);
  throw NotFound("skill '" + lib + "/" + skill + "' " + what);
}

// What a resolution is kept under. Names hold no NUL (the API refuses them), so NUL separates the
// parts unambiguously; '@' tells an alias from none.
std::string resolution_key(const std::string& library, const std::string& skill, std::optional<std::int64_t> n,
                           const std::optional<std::string>& alias) {
  std::string k = library;
  k += '\0';
  k += skill;
  k += '\0';
  if (n) k += std::to_string(*n);
  k += '\0';
  if (alias) k += '@' + *alias;
  return k;
}

}  // namespace

LibraryRow SqlStore::create_library(const std::string& name, const std::string& description) {
  auto c = connection();
  // ON CONFLICT: two instances creating one library at once; one creates it, the other is told.
  auto r = c->query(std::string("INSERT INTO libraries (name, description) VALUES ($1, $2) ON CONFLICT DO NOTHING "
                                "RETURNING ") + rows::kLibrary.columns,
                    {name, description});
  if (r.empty()) throw Conflict("library '" + name + "' already exists");
  return rows::read_row(r, 0, rows::kLibrary);
}

std::vector<LibraryRow> SqlStore::libraries(const Page& page, const std::string& prefix) {
  auto c = connection();
  // The prefix by substr, not LIKE: '%' and '_' in a name are data.
  auto r = c->query(std::string("SELECT ") + rows::kLibrary.columns +
                        " FROM libraries WHERE name > $1 AND substr(name, 1, length(CAST($2 AS TEXT))) = $2 "
                        "ORDER BY name LIMIT $3",
                    {page.after, prefix, rows::limit_of(page.limit)});
  return rows::read_rows(r, rows::kLibrary);
}

LibraryRow SqlStore::library(const std::string& name) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kLibrary.columns + " FROM libraries WHERE name = $1", {name});
  if (r.empty()) throw NotFound("library '" + name + "' does not exist");
  return rows::read_row(r, 0, rows::kLibrary);
}

void SqlStore::delete_library(const std::string& name) {
  const auto forget = changing_resolutions();
  auto c = connection();
  if (c->query("DELETE FROM libraries WHERE name = $1", {name}).affected() == 0)  // cascades
    throw NotFound("library '" + name + "' does not exist");
}

std::vector<SkillRow> SqlStore::skills(const std::string& library, const Page& page,
                                       const std::optional<std::pair<std::string, std::string>>& tag) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_snapshot);  // one snapshot for the names and their rows
  require_library(*c, library);
  auto r = c->query(
      "SELECT name FROM skills s WHERE library = $1 AND name > $2 AND (CAST($3 AS TEXT) IS NULL OR EXISTS (SELECT 1 "
      "FROM tags t WHERE t.library = s.library AND t.skill = s.name AND t.key = $3 AND t.value = $4)) ORDER BY name LIMIT $5",
      {library, page.after, tag ? SqlArg(tag->first) : SqlArg(std::nullopt), tag ? SqlArg(tag->second) : SqlArg(std::nullopt),
       rows::limit_of(page.limit)});
  std::vector<SkillRow> out;
  for (int i = 0; i < r.size(); ++i) out.push_back(load_skill(*c, library, r.text(i, 0)));
  tx.commit();
  return out;
}

SkillRow SqlStore::skill(const std::string& library, const std::string& name) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_snapshot);
  require_library(*c, library);
  SkillRow s = load_skill(*c, library, name);
  tx.commit();
  return s;
}

void SqlStore::update_skill(const std::string& library, const std::string& name, const SkillUpdate& update) {
  const auto forget = changing_resolutions();
  const auto& [description, tags, default_alias] = update;
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  require_library(*c, library);
  if (c->query(std::string("SELECT 1 FROM skills WHERE library = $1 AND name = $2") + d_.lock_rows, {library, name}).empty())
    throw NotFound("skill '" + library + "/" + name + "' does not exist");
  const SkillRow current = load_skill(*c, library, name);
  if (description)
    c->query("UPDATE skills SET description = $1 WHERE library = $2 AND name = $3", {*description, library, name});
  if (default_alias) {
    if (*default_alias && !current.aliases.count(**default_alias))
      throw NotFound("skill '" + library + "/" + name + "' has no alias '" + **default_alias + "' to make its default");
    c->query("UPDATE skills SET default_alias = $1 WHERE library = $2 AND name = $3", {*default_alias, library, name});
  }
  if (tags) {
    c->query("DELETE FROM tags WHERE library = $1 AND skill = $2", {library, name});
    for (const auto& [k, v] : *tags)
      c->query("INSERT INTO tags (library, skill, key, value) VALUES ($1, $2, $3, $4)", {library, name, k, v});
  }
  tx.commit();
}

std::vector<VersionRow> SqlStore::versions(const std::string& library, const std::string& skill, const Page& page) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_snapshot);
  require_library(*c, library);
  load_skill(*c, library, skill);
  const std::int64_t after = page.after.empty() ? 0 : static_cast<std::int64_t>(std::stoll(page.after));
  auto r = c->query(std::string("SELECT ") + rows::kVersion.columns +
                        " FROM versions WHERE library = $1 AND skill = $2 AND number > $3 ORDER BY number LIMIT $4",
                    {library, skill, after, rows::limit_of(page.limit)});
  tx.commit();
  return rows::read_rows(r, rows::kVersion);
}

VersionRow SqlStore::version(const std::string& library, const std::string& skill, std::int64_t n) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kVersion.columns +
                        " FROM versions WHERE library = $1 AND skill = $2 AND number = $3",
                    {library, skill, n});
  if (!r.empty()) return rows::version(r, 0);
  missing(*c, library, skill, "has no version " + std::to_string(n));
}

std::int64_t SqlStore::latest_version(const std::string& library, const std::string& skill) {
  auto c = connection();
  auto r = c->query("SELECT MAX(number) FROM versions WHERE library = $1 AND skill = $2", {library, skill});
  if (!r.is_null(0, 0)) return r.integer(0, 0);
  missing(*c, library, skill, "has no version yet");
}

std::string SqlStore::version_digest(const std::string& library, const std::string& skill, std::int64_t n) {
  auto c = connection();
  auto r = c->query("SELECT digest FROM versions WHERE library = $1 AND skill = $2 AND number = $3", {library, skill, n});
  if (!r.empty()) return r.text(0, 0);
  missing(*c, library, skill, "has no version " + std::to_string(n));
}

SkillStore::ResolvedVersion SqlStore::resolve_version(const std::string& library, const std::string& skill,
                                                      std::optional<std::int64_t> n,
                                                      const std::optional<std::string>& alias) {
  std::string key;
  ResolutionCache::Lookup cached{std::nullopt, 0};
  if (resolutions_) {
    key = resolution_key(library, skill, n, alias);
    cached = resolutions_->find(key);
    if (cached.hit) return *cached.hit;
  }
  {
    auto c = connection();
    // One round trip: the version asked for, else the alias's, else the default alias's, else the latest.
    auto r = c->query(
        "SELECT number, digest FROM versions WHERE library = $1 AND skill = $2 AND number = COALESCE(CAST($3 AS BIGINT), "
        "(SELECT version FROM aliases WHERE library = $1 AND skill = $2 AND alias = COALESCE(CAST($4 AS TEXT), "
        "(SELECT default_alias FROM skills WHERE library = $1 AND name = $2))), "
        "CASE WHEN CAST($4 AS TEXT) IS NULL AND (SELECT default_alias FROM skills WHERE library = $1 AND name = $2) IS NULL "
        "THEN (SELECT MAX(number) FROM versions WHERE library = $1 AND skill = $2 AND archived = 0) END)",
        {library, skill, n, alias});
    if (!r.empty()) {
      const ResolvedVersion found{r.integer(0, 0), r.text(0, 1)};
      if (resolutions_) resolutions_->remember(cached.generation, key, found);
      return found;
    }
  }
  // Not found: the slower calls say what is missing.
  if (n) version_digest(library, skill, *n);
  if (alias) resolve_alias(library, skill, *alias);
  latest_version(library, skill);
  if (!n && !alias) throw NotFound("every version of skill '" + library + "/" + skill + "' is archived: ask for one by number");
  throw NotFound("skill '" + library + "/" + skill + "' has no such version");
}

void SqlStore::update_version(const std::string& library, const std::string& skill, std::int64_t n,
                              const std::optional<std::string>& description, const std::optional<std::string>& tags_json) {
  auto c = connection();
  auto r = c->query("UPDATE versions SET description = COALESCE(CAST($1 AS TEXT), description), "
                    "tags = COALESCE(CAST($2 AS TEXT), tags) WHERE library = $3 AND skill = $4 AND number = $5",
                    {description, tags_json, library, skill, n});
  if (r.affected() == 0) missing(*c, library, skill, "has no version " + std::to_string(n));
}

std::optional<VersionRow> SqlStore::find_version(const std::string& library, const std::string& skill,
                                                 std::int64_t demo_id, const std::string& params_digest) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kVersion.columns +
                        " FROM versions WHERE library = $1 AND skill = $2 AND demo_id = $3 AND params_digest = $4",
                    {library, skill, demo_id, params_digest});
  if (r.empty()) return std::nullopt;
  return rows::version(r, 0);
}

std::int64_t SqlStore::resolve_alias(const std::string& library, const std::string& skill, const std::string& alias) {
  auto c = connection();
  auto r = c->query("SELECT version FROM aliases WHERE library = $1 AND skill = $2 AND alias = $3", {library, skill, alias});
  if (!r.empty()) return r.integer(0, 0);
  missing(*c, library, skill, "has no alias '" + alias + "'");
}

void SqlStore::set_alias(const std::string& library, const std::string& skill, const std::string& alias,
                         std::int64_t version) {
  const auto forget = changing_resolutions();
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  require_library(*c, library);
  load_skill(*c, library, skill);
  // The version's row locked: an archiving of it waits for this move, or this move for it.
  auto v = c->query(std::string("SELECT archived FROM versions WHERE library = $1 AND skill = $2 AND number = $3") + d_.lock_rows,
                    {library, skill, version});
  if (v.empty()) throw NotFound("skill '" + library + "/" + skill + "' has no version " + std::to_string(version));
  if (v.integer(0, 0) != 0) throw Conflict(archived_version(library, skill, version));
  // One statement: concurrent moves of one alias serialize on its row, the last one wins whole.
  c->query("INSERT INTO aliases (library, skill, alias, version) VALUES ($1, $2, $3, $4) "
           "ON CONFLICT (library, skill, alias) DO UPDATE SET version = excluded.version",
           {library, skill, alias, version});
  tx.commit();
}

void SqlStore::set_archived(const std::string& library, const std::string& skill, std::int64_t n, bool archived) {
  const auto forget = changing_resolutions();
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  if (c->query(std::string("SELECT 1 FROM versions WHERE library = $1 AND skill = $2 AND number = $3") + d_.lock_rows,
               {library, skill, n})
          .empty())
    missing(*c, library, skill, "has no version " + std::to_string(n));
  if (archived) {
    auto al = c->query("SELECT alias FROM aliases WHERE library = $1 AND skill = $2 AND version = $3 ORDER BY alias LIMIT 1",
                       {library, skill, n});
    if (!al.empty()) throw Conflict(aliased_version(library, skill, n, al.text(0, 0)));
  }
  c->query("UPDATE versions SET archived = $1 WHERE library = $2 AND skill = $3 AND number = $4",
           {archived ? 1 : 0, library, skill, n});
  tx.commit();
}

void SqlStore::delete_skill(const std::string& library, const std::string& skill) {
  const auto forget = changing_resolutions();
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  load_skill(*c, library, skill);
  // The skill's row locked: a learn job finishing now waits (and then finds no skill) or went first.
  c->query(std::string("SELECT 1 FROM skills WHERE library = $1 AND name = $2") + d_.lock_rows, {library, skill});
  auto jobs = c->query("SELECT id FROM jobs WHERE library = $1 AND skill = $2 AND state IN ('queued', 'running') LIMIT 1",
                       {library, skill});
  if (!jobs.empty()) throw Conflict(skill_being_learned(library, skill, jobs.integer(0, 0)));
  c->query("DELETE FROM skills WHERE library = $1 AND name = $2", {library, skill});  // cascades
  tx.commit();
}

void SqlStore::delete_alias(const std::string& library, const std::string& skill, const std::string& alias) {
  const auto forget = changing_resolutions();
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  if (!c->query(std::string("SELECT 1 FROM skills WHERE library = $1 AND name = $2 AND default_alias = $3") + d_.lock_rows,
                {library, skill, alias})
           .empty())
    throw Conflict("alias '" + alias + "' is the default of skill '" + library + "/" + skill +
                   "': unpinned requests follow it; set another default (or none) first");
  if (c->query("DELETE FROM aliases WHERE library = $1 AND skill = $2 AND alias = $3", {library, skill, alias}).affected() == 0)
    missing(*c, library, skill, "has no alias '" + alias + "'");
  tx.commit();
}

SkillStore::LibraryExport SqlStore::export_library(const std::string& name) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_snapshot);
  LibraryExport out;
  auto lib = c->query(std::string("SELECT ") + rows::kLibrary.columns + " FROM libraries WHERE name = $1", {name});
  if (lib.empty()) throw NotFound("library '" + name + "' does not exist");
  out.library = rows::read_row(lib, 0, rows::kLibrary);
  auto names = c->query("SELECT name FROM skills WHERE library = $1 ORDER BY name", {name});
  for (int i = 0; i < names.size(); ++i) {
    const std::string s = names.text(i, 0);
    auto vs = c->query(std::string("SELECT ") + rows::kVersion.columns +
                           " FROM versions WHERE library = $1 AND skill = $2 ORDER BY number",
                       {name, s});
    SkillExport e{load_skill(*c, name, s), rows::read_rows(vs, rows::kVersion)};
    auto ds = c->query("SELECT version, document FROM version_distributions WHERE library = $1 AND skill = $2 ORDER BY version",
                       {name, s});
    for (int k = 0; k < ds.size(); ++k) e.distributions[ds.integer(k, 0)] = ds.text(k, 1);
    out.skills.push_back(std::move(e));
  }
  tx.commit();
  return out;
}

void SqlStore::import_library(const LibraryExport& doc) {
  const auto forget = changing_resolutions();
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const std::string& lib = doc.library.name;
  if (c->query("INSERT INTO libraries (name, description, created_at) VALUES ($1, $2, $3) ON CONFLICT DO NOTHING "
               "RETURNING name",
               {lib, doc.library.description, doc.library.created_at})
          .empty())
    throw Conflict("library '" + lib + "' already exists");
  for (const SkillExport& s : doc.skills) {
    c->query("INSERT INTO skills (library, name, description, created_at) VALUES ($1, $2, $3, $4)",
             {lib, s.skill.name, s.skill.description, s.skill.created_at});
    for (const VersionRow& v : s.versions)
      c->query("INSERT INTO versions (library, skill, number, demo_id, params, params_digest, skill_json, digest, "
               "quality, lineage, created_at, description, tags, archived) VALUES ($1, $2, $3, NULL, $4, $5, $6, $7, $8, $9, "
               "$10, $11, $12, $13)",
               {lib, s.skill.name, v.number, v.params, v.params_digest, v.skill_json, v.digest, v.quality, v.lineage,
                v.created_at, v.description, v.tags, v.archived ? 1 : 0});
    for (const auto& [number, document] : s.distributions)  // after its version (the foreign key); no demos
      rows::insert_distribution(*c, lib, s.skill.name, number, document, {});
    for (const auto& [alias, n] : s.skill.aliases)
      c->query("INSERT INTO aliases (library, skill, alias, version) VALUES ($1, $2, $3, $4)", {lib, s.skill.name, alias, n});
    for (const auto& [k, v] : s.skill.tags)
      c->query("INSERT INTO tags (library, skill, key, value) VALUES ($1, $2, $3, $4)", {lib, s.skill.name, k, v});
    if (s.skill.default_alias) {  // after its alias
      if (!s.skill.aliases.count(*s.skill.default_alias))
        throw Conflict("skill '" + s.skill.name + "': default_alias '" + *s.skill.default_alias + "' is not one of its aliases");
      c->query("UPDATE skills SET default_alias = $1 WHERE library = $2 AND name = $3", {*s.skill.default_alias, lib, s.skill.name});
    }
  }
  tx.commit();
}

}  // namespace mimic::storage
