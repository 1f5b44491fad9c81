#pragma once
// Provenance in a result store (docs/store-schema.md): the build that created the store
// (meta build_* keys), every build that wrote runs of a sweep (builds) and which build wrote
// each run (run_builds). Nothing here enters a result: the same runs give the same rows in
// runs, milestones, pickups and deliveries whatever the build.
#include <cstdint>
#include <string>
#include <string_view>

#include "store/store_sqlite.h"

namespace sf {

inline constexpr std::string_view kBuildsSchema = R"(
CREATE TABLE IF NOT EXISTS builds (
  build_id INTEGER PRIMARY KEY, sweep_id INTEGER NOT NULL REFERENCES sweeps(sweep_id),
  version TEXT NOT NULL, git TEXT NOT NULL, compiler TEXT NOT NULL, build_type TEXT NOT NULL,
  flags TEXT NOT NULL, UNIQUE (sweep_id, version, git, compiler, build_type, flags));
CREATE TABLE IF NOT EXISTS run_builds (
  run_id INTEGER PRIMARY KEY REFERENCES runs(run_id), build_id INTEGER NOT NULL);
)";

/// meta rows build_version, build_git, build_compiler, build_type, build_flags for this
/// binary, unless the store already has them (they name the build that created the store).
void write_build_meta(SqliteDb& db);

/// This binary's build as a builds row of the sweep: its build_id, and a warning line if runs
/// of the sweep come from another build (or from before builds were recorded). Throws
/// ConfigError naming both builds if so and not `allow_other_build` (nothing written then).
struct BuildUse {
  std::int64_t build_id = 0;
  std::string warning;
};
BuildUse use_build(SqliteDb& db, std::int64_t sweep_id, std::string_view sweep_name,
                   bool allow_other_build);

}  // namespace sf
