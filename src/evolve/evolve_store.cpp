#include "evolve/evolve_store.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <type_traits>

#include "config/result_json.h"
#include "core/hash.h"
#include "store/store.h"
#include "store/store_builds.h"
#include "store/store_claims.h"
#include "store/store_sqlite.h"

namespace sf {

namespace {

constexpr std::string_view kSchema = R"(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evolutions (
  evolution_id INTEGER PRIMARY KEY, name TEXT NOT NULL, file_path TEXT NOT NULL,
  file_text TEXT NOT NULL, evolve_hash TEXT NOT NULL, base_config TEXT NOT NULL,
  genes TEXT NOT NULL, settings TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS generations (
  evolution_id INTEGER NOT NULL REFERENCES evolutions(evolution_id),
  generation INTEGER NOT NULL, best_fitness REAL NOT NULL, mean_fitness REAL NOT NULL,
  stdev_fitness REAL NOT NULL, diversity REAL NOT NULL, best_index INTEGER NOT NULL,
  rng_state TEXT NOT NULL, trial_seeds TEXT NOT NULL, wall_s REAL NOT NULL,
  PRIMARY KEY (evolution_id, generation));
CREATE TABLE IF NOT EXISTS genomes (
  evolution_id INTEGER NOT NULL, generation INTEGER NOT NULL, idx INTEGER NOT NULL,
  fitness REAL NOT NULL, genes TEXT NOT NULL, PRIMARY KEY (evolution_id, generation, idx));
CREATE TABLE IF NOT EXISTS trials (
  evolution_id INTEGER NOT NULL, generation INTEGER NOT NULL, idx INTEGER NOT NULL,
  trial INTEGER NOT NULL, seed INTEGER NOT NULL, collected INTEGER NOT NULL,
  picked_up INTEGER NOT NULL, completion_s REAL, sim_time_s REAL NOT NULL,
  PRIMARY KEY (evolution_id, generation, idx, trial));
CREATE TABLE IF NOT EXISTS evolution_claims (
  evolution_id INTEGER PRIMARY KEY, owner TEXT NOT NULL, heartbeat_s REAL NOT NULL);
)";

std::string json_reals(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + format_real(values[i]);
  return text + "]";
}

std::string json_ints(const std::vector<std::int64_t>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    text += fmt::format("{}{}", i ? ", " : "", values[i]);
  return text + "]";
}

/// Parses a JSON list of numbers as json_reals/json_ints write it ("[1, 2.5]"), strictly:
/// the store is read back as untrusted input. nullopt on anything else.
template <class T>
std::optional<std::vector<T>> parse_list(const std::string& text) {
  std::vector<T> values;
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') return std::nullopt;
  const char* p = text.data() + 1;
  const char* end = text.data() + text.size() - 1;
  auto skip_blanks = [&] {
    while (p < end && *p == ' ') ++p;
  };
  skip_blanks();
  if (p == end) return values;
  for (;;) {
    T value{};
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || next == p) return std::nullopt;
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(value)) return std::nullopt;
    values.push_back(value);
    p = next;
    skip_blanks();
    if (p == end) return values;
    if (*p != ',') return std::nullopt;
    ++p;
    skip_blanks();
  }
}

void check_store(SqliteDb& db) {
  std::vector<std::string> tables;
  {
    SqliteStatement query(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
    try {
      while (query.step()) tables.push_back(query.column_text(0));
    } catch (const StoreError&) {
      throw StoreError(
          fmt::format("{}: not an SQLite database (or unreadable)", quote_input(db.path())));
    }
  }
  if (tables.empty()) return;
  auto has = [&](std::string_view name) {
    return std::find(tables.begin(), tables.end(), name) != tables.end();
  };
  if (has("sweeps") || has("runs"))
    throw StoreError(fmt::format(
        "{}: a sweep result store (written by swarmforage sweep), not an evolve checkpoint store; "
        "use another --db file",
        quote_input(db.path())));
  if (!has("meta"))
    throw StoreError(fmt::format(
        "{}: an SQLite database but not a swarmforage store (no meta table); use a new --db file",
        quote_input(db.path())));
  SqliteStatement version(db, "SELECT value FROM meta WHERE key = 'evolve_schema_version'");
  if (!version.step())
    throw StoreError(fmt::format(
        "{}: an SQLite database with a meta table but not an evolve checkpoint store (no "
        "evolve_schema_version); use a new --db file",
        quote_input(db.path())));
  if (version.column_text(0) != std::to_string(kEvolveSchemaVersion))
    throw StoreError(fmt::format("{}: evolve schema version {}, this swarmforage writes version {}",
                                 quote_input(db.path()), quote_input(version.column_text(0)),
                                 kEvolveSchemaVersion));
}

std::string genes_json(const EvolveSpec& spec) {
  std::string text = "[";
  for (std::size_t g = 0; g < spec.genes.size(); ++g) {
    const Gene& gene = spec.genes[g];
    text += fmt::format(
        "{}{{\"key\": {}, \"min\": {}, \"max\": {}, \"sigma\": {}, \"init\": \"{}\", "
        "\"init_rate\": {}}}",
        g ? ", " : "", json_string(gene.key), json_number(gene.min), json_number(gene.max),
        json_number(gene.sigma), kGeneInitNames[static_cast<int>(gene.init)],
        json_number(gene.init_rate));
  }
  return text + "]";
}

}  // namespace

struct EvolveStore::Impl {
  explicit Impl(const std::string& path) : db(path, SqliteDb::Mode::kReadWriteCreate) {
    check_store(db);  // before WAL: never convert someone else's database
    set_wal_mode(db);
    db.exec("PRAGMA synchronous = NORMAL");
    SqliteTransaction transaction(db);
    db.exec(std::string(kSchema));
    db.exec(fmt::format("INSERT OR IGNORE INTO meta VALUES ('evolve_schema_version', '{}')",
                        kEvolveSchemaVersion));
    write_build_meta(db);
    transaction.commit();
  }
  SqliteDb db;
  double last_heartbeat_s = claim_clock_s();

  void insert_genomes(std::int64_t id, const GenerationRecord& record);
  void insert_trials(std::int64_t id, const GenerationRecord& record);
};

EvolveStore::EvolveStore(const std::string& path) {
  const NewStoreFiles new_files(path);
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const StoreError&) {
    new_files.remove_created();  // a refused --db leaves the directory as it was
    throw;
  }
}
EvolveStore::~EvolveStore() = default;

const std::string& EvolveStore::path() const { return impl_->db.path(); }

std::vector<StoredEvolution> EvolveStore::evolutions() {
  SqliteStatement query(
      impl_->db, "SELECT evolution_id, name, evolve_hash FROM evolutions ORDER BY evolution_id");
  std::vector<StoredEvolution> out;
  while (query.step())
    out.push_back({query.column_int64(0), query.column_text(1), query.column_text(2)});
  return out;
}

StoredEvolution EvolveStore::add_evolution(const EvolveSpec& spec) {
  SqliteStatement insert(impl_->db,
                         "INSERT INTO evolutions (name, file_path, file_text, evolve_hash, "
                         "base_config, genes, settings) VALUES (?, ?, ?, ?, ?, ?, ?)");
  const std::string texts[] = {spec.name,
                               spec.file_path,
                               spec.file_text,
                               evolve_hash(spec),
                               config_to_toml(spec.base),
                               genes_json(spec),
                               evolve_settings_json(spec)};
  for (int i = 0; i < 7; ++i) insert.bind(i + 1, std::string_view(texts[i]));
  insert.run();
  return {sqlite3_last_insert_rowid(impl_->db.handle()), spec.name, texts[3]};
}

StoredEvolution EvolveStore::join_or_add_evolution(const EvolveSpec& spec, bool force_new) {
  SqliteTransaction transaction(impl_->db);  // BEGIN IMMEDIATE: one writer looks and adds
  const std::string hash = evolve_hash(spec);
  const auto stored = evolutions();
  for (const auto& evolution : stored)
    if (evolution.evolve_hash == hash) return evolution;
  if (!stored.empty() && !force_new)
    throw ConfigError(
        fmt::format("{}: holds evolution '{}' (hash {}), not this evolution '{}' (hash {}); use "
                    "--force-new-evolution to add it to this store, or another --db file",
                    quote_input(path()), quote_input(stored.back().name),
                    quote_input(stored.back().evolve_hash), quote_input(spec.name), hash));
  const StoredEvolution added = add_evolution(spec);
  transaction.commit();
  return added;
}

std::optional<GenerationRecord> EvolveStore::last_generation(std::int64_t evolution_id,
                                                             const EvolveSpec& spec) {
  SqliteDb& db = impl_->db;
  std::int64_t generation = -1;
  auto damaged = [&](const std::string& what) {
    const std::string where =
        generation >= 0 ? fmt::format(" generation {}", generation) : std::string();
    return StoreError(fmt::format(
        "{}: damaged checkpoint: evolution '{}'{}: {}; repair the store or use another --db",
        quote_input(path()), quote_input(spec.name), where, what));
  };
  SqliteStatement span(db,
                       "SELECT COUNT(*), MIN(generation), MAX(generation), "
                       "SUM(typeof(generation) != 'integer') FROM generations WHERE "
                       "evolution_id = ?");
  span.bind(1, evolution_id);
  span.step();
  const std::int64_t count = span.column_int64(0);
  if (count == 0) return std::nullopt;
  if (span.column_int64(3) != 0) throw damaged("a generation number is not an integer");
  if (span.column_int64(1) != 0 || span.column_int64(2) != count - 1)
    throw damaged(fmt::format("{} generations are stored, numbered {} to {} (expected 0 to {})",
                              count, span.column_int64(1), span.column_int64(2), count - 1));
  generation = count - 1;
  SqliteStatement query(db,
                        "SELECT best_fitness, mean_fitness, stdev_fitness, diversity, "
                        "typeof(best_index), best_index, rng_state, trial_seeds, wall_s FROM "
                        "generations WHERE evolution_id = ? AND generation = ?");
  query.bind(1, evolution_id);
  query.bind(2, generation);
  if (!query.step()) throw damaged("the generation row is missing");
  GenerationRecord record;
  record.stats = {generation,
                  query.column_double(0),
                  query.column_double(1),
                  query.column_double(2),
                  query.column_double(3),
                  query.column_int64(5),
                  query.column_double(8)};
  if (query.column_text(4) != "integer" || record.stats.best_index < 0 ||
      record.stats.best_index >= spec.population)
    throw damaged(fmt::format("best_index '{}' is not a genome of a population of {}",
                              quote_input(query.column_text(5)), spec.population));
  const std::string rng = query.column_text(6);
  std::uint64_t state = 0;
  const auto [rng_end, rng_error] = std::from_chars(rng.data(), rng.data() + rng.size(), state, 16);
  if (rng.size() != 16 || rng_error != std::errc() || rng_end != rng.data() + rng.size())
    throw damaged(fmt::format("rng_state '{}' is not 16 hex digits", quote_input(rng)));
  record.rng_state = state;
  const auto seeds = parse_list<std::int64_t>(query.column_text(7));
  if (!seeds || *seeds != trial_seeds(spec, generation))
    throw damaged(fmt::format("trial_seeds '{}' are not the {} seeds this evolution derives",
                              quote_input(query.column_text(7)), spec.trials));
  record.seeds = *seeds;
  SqliteStatement genomes(db,
                          "SELECT idx, typeof(fitness), fitness, genes FROM genomes WHERE "
                          "evolution_id = ? AND generation = ? ORDER BY idx");
  genomes.bind(1, evolution_id);
  genomes.bind(2, generation);
  while (genomes.step()) {
    const auto index = static_cast<std::int64_t>(record.genomes.size());
    if (index >= spec.population)
      throw damaged(fmt::format("more than the population of {} genomes", spec.population));
    if (genomes.column_int64(0) != index)
      throw damaged(fmt::format("genome {} is missing (the next stored is {})", index,
                                genomes.column_int64(0)));
    const double fitness = genomes.column_double(2);
    const std::string type = genomes.column_text(1);
    if ((type != "real" && type != "integer") || !std::isfinite(fitness))
      throw damaged(fmt::format("genome {} has fitness '{}', not a finite number", index,
                                quote_input(genomes.column_text(2))));
    const auto genes = parse_list<double>(genomes.column_text(3));
    if (!genes || genes->size() != spec.genes.size())
      throw damaged(fmt::format("genome {} is '{}', not a list of {} numbers", index,
                                quote_input(genomes.column_text(3)), spec.genes.size()));
    for (std::size_t g = 0; g < genes->size(); ++g) {
      const Gene& gene = spec.genes[g];
      const double value = (*genes)[g];
      if (value < gene.min || value > gene.max || (gene.integer && value != std::round(value)))
        throw damaged(fmt::format("genome {}: gene '{}' = {} is outside [{}, {}]{}", index,
                                  gene.key, format_real(value), format_real(gene.min),
                                  format_real(gene.max), gene.integer ? " or not whole" : ""));
    }
    record.fitness.push_back(fitness);
    record.genomes.push_back(*genes);
  }
  if (static_cast<std::int64_t>(record.genomes.size()) != spec.population)
    throw damaged(fmt::format("{} genomes are stored, the population is {}", record.genomes.size(),
                              spec.population));
  return record;
}

bool EvolveStore::claim_evolution(std::int64_t evolution_id, std::string& owner) {
  SqliteDb& db = impl_->db;
  SqliteTransaction transaction(db);
  SqliteStatement query(db,
                        "SELECT owner, heartbeat_s FROM evolution_claims WHERE evolution_id = ?");
  query.bind(1, evolution_id);
  const double now = claim_clock_s();
  if (query.step()) {
    owner = query.column_text(0);
    if (owner != claim_owner() && claim_owner_alive(owner, query.column_double(1), now))
      return false;
  }
  SqliteStatement insert(db, "INSERT OR REPLACE INTO evolution_claims VALUES (?, ?, ?)");
  insert.bind(1, evolution_id);
  insert.bind(2, std::string_view(claim_owner()));
  insert.bind(3, now);
  insert.run();
  transaction.commit();
  impl_->last_heartbeat_s = now;
  return true;
}

void EvolveStore::heartbeat_claim() {
  heartbeat_own_claims(impl_->db, "evolution_claims", impl_->last_heartbeat_s);
}

void EvolveStore::release_claims() { release_own_claims(impl_->db, "evolution_claims"); }

std::vector<GenerationStats> EvolveStore::history(std::int64_t evolution_id) {
  SqliteStatement query(impl_->db,
                        "SELECT generation, best_fitness, mean_fitness, stdev_fitness, diversity, "
                        "best_index, wall_s FROM generations WHERE evolution_id = ? ORDER BY "
                        "generation");
  query.bind(1, evolution_id);
  std::vector<GenerationStats> out;
  while (query.step())
    out.push_back({query.column_int64(0), query.column_double(1), query.column_double(2),
                   query.column_double(3), query.column_double(4), query.column_int64(5),
                   query.column_double(6)});
  return out;
}

void EvolveStore::Impl::insert_genomes(std::int64_t id, const GenerationRecord& record) {
  SqliteStatement insert(db, "INSERT INTO genomes VALUES (?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < record.genomes.size(); ++i) {
    insert.bind(1, id);
    insert.bind(2, record.stats.generation);
    insert.bind(3, static_cast<std::int64_t>(i));
    insert.bind(4, record.fitness[i]);
    insert.bind(5, std::string_view(json_reals(record.genomes[i])));
    insert.run();
  }
}

void EvolveStore::Impl::insert_trials(std::int64_t id, const GenerationRecord& record) {
  SqliteStatement insert(db, "INSERT INTO trials VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < record.trials.size(); ++i)
    for (std::size_t t = 0; t < record.trials[i].size(); ++t) {
      const TrialResult& trial = record.trials[i][t];
      insert.bind(1, id);
      insert.bind(2, record.stats.generation);
      insert.bind(3, static_cast<std::int64_t>(i));
      insert.bind(4, static_cast<std::int64_t>(t));
      insert.bind(5, record.seeds[t]);
      insert.bind(6, trial.collected);
      insert.bind(7, trial.picked_up);
      insert.bind(8, trial.completion_s);
      insert.bind(9, trial.sim_time_s);
      insert.run();
    }
}

bool EvolveStore::write_generation(std::int64_t evolution_id, const GenerationRecord& record) {
  SqliteTransaction transaction(impl_->db);
  SqliteStatement exists(impl_->db,
                         "SELECT 1 FROM generations WHERE evolution_id = ? AND generation = ?");
  exists.bind(1, evolution_id);
  exists.bind(2, record.stats.generation);
  if (exists.step()) return false;
  SqliteStatement insert(impl_->db,
                         "INSERT INTO generations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  const GenerationStats& s = record.stats;
  insert.bind(1, evolution_id);
  insert.bind(2, s.generation);
  insert.bind(3, s.best_fitness);
  insert.bind(4, s.mean_fitness);
  insert.bind(5, s.stdev_fitness);
  insert.bind(6, s.diversity);
  insert.bind(7, s.best_index);
  insert.bind(8, std::string_view(hex64(record.rng_state)));
  insert.bind(9, std::string_view(json_ints(record.seeds)));
  insert.bind(10, s.wall_s);
  insert.run();
  impl_->insert_genomes(evolution_id, record);
  impl_->insert_trials(evolution_id, record);
  transaction.commit();
  return true;
}

GenerationStats generation_stats(const EvolveSpec& spec, std::int64_t generation,
                                 const std::vector<Genome>& genomes,
                                 const std::vector<double>& fitness) {
  GenerationStats stats;
  stats.generation = generation;
  const auto order = rank_by_score(selection_scores(spec, fitness));
  stats.best_index = static_cast<std::int64_t>(order.front());
  stats.best_fitness = fitness[order.front()];
  double sum = 0.0;
  for (const double f : fitness) sum += f;
  stats.mean_fitness = sum / static_cast<double>(fitness.size());
  double squares = 0.0;
  for (const double f : fitness) squares += (f - stats.mean_fitness) * (f - stats.mean_fitness);
  stats.stdev_fitness = std::sqrt(squares / static_cast<double>(fitness.size()));
  stats.diversity = population_diversity(spec, genomes);
  return stats;
}

}  // namespace sf
