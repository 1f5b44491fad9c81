#include "store/store_builds.h"

#include <fmt/format.h>

#include "config/config.h"
#include "config/file_io.h"
#include "store/build_info.h"

namespace sf {

void write_build_meta(SqliteDb& db) {
  const BuildInfo& build = build_info();
  SqliteStatement insert(db, "INSERT OR IGNORE INTO meta VALUES (?, ?)");
  const std::pair<std::string_view, std::string_view> rows[] = {{"build_version", build.version},
                                                                {"build_git", build.git},
                                                                {"build_compiler", build.compiler},
                                                                {"build_type", build.build_type},
                                                                {"build_flags", build.flags}};
  for (const auto& [key, value] : rows) {
    insert.bind(1, key);
    insert.bind(2, value);
    insert.run();
  }
}

namespace {

/// Binds the sweep id and this binary's version, git, compiler, build type and flags to
/// parameters 1 to 6.
void bind_build(SqliteStatement& statement, std::int64_t sweep_id) {
  const BuildInfo& build = build_info();
  statement.bind(1, sweep_id);
  const std::string_view fields[] = {build.version, build.git, build.compiler, build.build_type,
                                     build.flags};
  for (int i = 0; i < 5; ++i) statement.bind(i + 2, fields[i]);
}

std::int64_t find_build(SqliteDb& db, std::int64_t sweep_id) {
  SqliteStatement query(db,
                        "SELECT build_id FROM builds WHERE sweep_id = ? AND version = ? AND "
                        "git = ? AND compiler = ? AND build_type = ? AND flags = ?");
  bind_build(query, sweep_id);
  return query.step() ? query.column_int64(0) : 0;
}

/// The last other build recorded for the sweep, or the words for runs written before builds
/// were recorded.
std::string other_build(SqliteDb& db, std::int64_t sweep_id, std::int64_t build_id) {
  SqliteStatement query(db,
                        "SELECT version, git, compiler, build_type FROM builds WHERE sweep_id = ? "
                        "AND build_id != ? ORDER BY build_id DESC LIMIT 1");
  query.bind(1, sweep_id);
  query.bind(2, build_id);
  if (!query.step()) return "a build that was not recorded (an older swarmforage)";
  const std::string version = query.column_text(0), git = query.column_text(1),
                    compiler = query.column_text(2), type = query.column_text(3);
  return describe_build({version, git, compiler, type, "", false});
}

}  // namespace

BuildUse use_build(SqliteDb& db, std::int64_t sweep_id, std::string_view sweep_name,
                   bool allow_other_build) {
  SqliteTransaction transaction(db);
  BuildUse use{find_build(db, sweep_id), {}};
  SqliteStatement others(db,
                         "SELECT COUNT(*) FROM runs r WHERE r.sweep_id = ? AND NOT EXISTS "
                         "(SELECT 1 FROM run_builds b WHERE b.run_id = r.run_id AND "
                         "b.build_id = ?)");
  others.bind(1, sweep_id);
  others.bind(2, use.build_id);
  const std::int64_t other_runs = others.step() ? others.column_int64(0) : 0;
  if (other_runs > 0) {
    const std::string text =
        fmt::format("{}: {} run(s) of sweep '{}' come from another build, {}; this is {}",
                    quote_input(db.path()), other_runs, quote_input(sweep_name),
                    other_build(db, sweep_id, use.build_id), describe_build(build_info()));
    if (!allow_other_build)
      throw ConfigError(text +
                        ": use --allow-other-build to add runs of this build (the report then "
                        "says the sweep mixes builds), or another --db");
    use.warning = "warning: " + text + "; the sweep now mixes builds";
  }
  if (use.build_id == 0) {
    SqliteStatement insert(db,
                           "INSERT INTO builds (sweep_id, version, git, compiler, build_type, "
                           "flags) VALUES (?, ?, ?, ?, ?, ?)");
    bind_build(insert, sweep_id);
    insert.run();
    use.build_id = find_build(db, sweep_id);
  }
  transaction.commit();
  return use;
}

}  // namespace sf
