#include "experiment/evolve_store.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <charconv>
#include <cmath>

#include "core/hash.h"
#include "experiment/result_json.h"
#include "experiment/store_sqlite.h"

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

/// Parses json_reals/json_ints output (our own files only).
template <class T>
std::vector<T> parse_list(const std::string& text, const std::string& path) {
  std::vector<T> values;
  const char* p = text.data() + 1;
  const char* end = text.data() + text.size() - 1;
  while (text.size() > 2 && p < end) {
    while (p < end && (*p == ' ' || *p == ',')) ++p;
    T value{};
    auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc()) throw StoreError(fmt::format("{}: bad list '{}' in store", path, text));
    values.push_back(value);
    p = next;
  }
  return values;
}

void check_store(SqliteDb& db) {
  SqliteStatement tables(db, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'");
  tables.step();
  const bool empty = tables.column_int64(0) == 0;
  SqliteStatement meta(db, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'meta'");
  meta.step();
  if (!empty && meta.column_int64(0) == 0)
    throw StoreError(fmt::format(
        "{}: an SQLite database but not a swarmforage store (no meta table); use a new --db file",
        db.path()));
  if (empty) return;
  SqliteStatement version(db, "SELECT value FROM meta WHERE key = 'evolve_schema_version'");
  if (version.step() && version.column_text(0) != std::to_string(kEvolveSchemaVersion))
    throw StoreError(fmt::format("{}: evolve schema version {}, this swarmforage writes version {}",
                                 db.path(), version.column_text(0), kEvolveSchemaVersion));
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
    try {
      db.exec("PRAGMA journal_mode = WAL");
    } catch (const StoreError&) {
      throw StoreError(fmt::format("{}: not an SQLite database (or unreadable)", path));
    }
    db.exec("PRAGMA synchronous = NORMAL");
    check_store(db);
    SqliteTransaction transaction(db);
    db.exec(std::string(kSchema));
    db.exec(fmt::format("INSERT OR IGNORE INTO meta VALUES ('evolve_schema_version', '{}')",
                        kEvolveSchemaVersion));
    transaction.commit();
  }
  SqliteDb db;

  void insert_genomes(std::int64_t id, const GenerationRecord& record);
  void insert_trials(std::int64_t id, const GenerationRecord& record);
};

EvolveStore::EvolveStore(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}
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

std::optional<GenerationRecord> EvolveStore::last_generation(std::int64_t evolution_id) {
  SqliteStatement query(impl_->db,
                        "SELECT generation, best_fitness, mean_fitness, stdev_fitness, diversity, "
                        "best_index, rng_state, trial_seeds, wall_s FROM generations WHERE "
                        "evolution_id = ? ORDER BY generation DESC LIMIT 1");
  query.bind(1, evolution_id);
  if (!query.step()) return std::nullopt;
  GenerationRecord record;
  record.stats = {query.column_int64(0),  query.column_double(1), query.column_double(2),
                  query.column_double(3), query.column_double(4), query.column_int64(5),
                  query.column_double(8)};
  record.rng_state = std::stoull(query.column_text(6), nullptr, 16);
  record.seeds = parse_list<std::int64_t>(query.column_text(7), path());
  SqliteStatement genomes(impl_->db,
                          "SELECT fitness, genes FROM genomes WHERE evolution_id = ? AND "
                          "generation = ? ORDER BY idx");
  genomes.bind(1, evolution_id);
  genomes.bind(2, record.stats.generation);
  while (genomes.step()) {
    record.fitness.push_back(genomes.column_double(0));
    record.genomes.push_back(parse_list<double>(genomes.column_text(1), path()));
  }
  return record;
}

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

void EvolveStore::write_generation(std::int64_t evolution_id, const GenerationRecord& record) {
  SqliteTransaction transaction(impl_->db);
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
