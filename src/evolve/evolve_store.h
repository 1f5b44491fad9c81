#pragma once
// Evolution checkpoints in an SQLite file (WAL mode): one row per evolution, and per finished
// generation its statistics, the state of the GA random stream for the next generation, every
// genome with its fitness and every trial. A generation is one transaction, so the store
// always ends at a whole generation and a re-run continues from it. Layout: docs/evolve.md.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evolve/evolve_eval.h"
#include "evolve/evolve_ga.h"
#include "evolve/evolve_spec.h"

namespace sf {

inline constexpr int kEvolveSchemaVersion = 1;

/// Summary statistics of a generation (best by the spec's direction).
struct GenerationStats {
  std::int64_t generation = 0;
  double best_fitness = 0.0;
  double mean_fitness = 0.0;
  double stdev_fitness = 0.0;
  double diversity = 0.0;
  std::int64_t best_index = 0;
  double wall_s =
      0.0;  ///< wall-clock seconds of the evaluation (the only non-deterministic column)
};

struct GenerationRecord {
  GenerationStats stats;
  std::vector<Genome> genomes;
  std::vector<double> fitness;                   ///< per genome: mean over the trials
  std::vector<std::vector<TrialResult>> trials;  ///< per genome, per trial (not reloaded)
  std::vector<std::int64_t> seeds;               ///< trial seeds of the generation
  std::uint64_t rng_state = 0;                   ///< seed of the next generation's GA stream
};

struct StoredEvolution {
  std::int64_t evolution_id = 0;
  std::string name;
  std::string evolve_hash;
};

class EvolveStore {
 public:
  /// Opens or creates the file; throws StoreError (not SQLite, other schema version, ...).
  explicit EvolveStore(const std::string& path);
  ~EvolveStore();
  EvolveStore(const EvolveStore&) = delete;
  EvolveStore& operator=(const EvolveStore&) = delete;

  const std::string& path() const;
  std::vector<StoredEvolution> evolutions();
  StoredEvolution add_evolution(const EvolveSpec& spec);
  /// The stored evolution with the spec's hash, else a new one (in an empty store, or with
  /// `force_new`), looked up and added in one write transaction (two processes starting at
  /// once get one evolution). Throws ConfigError if the store holds another evolution.
  StoredEvolution join_or_add_evolution(const EvolveSpec& spec, bool force_new);
  /// The last finished generation (genomes, fitness, seeds, RNG state), if any, checked
  /// against `spec` as untrusted input: generations 0..last without a gap, population x genes
  /// values inside the genes' bounds, finite fitness, best index, RNG state (16 hex digits)
  /// and trial seeds. Throws StoreError "PATH: damaged checkpoint: ..." otherwise.
  std::optional<GenerationRecord> last_generation(std::int64_t evolution_id,
                                                  const EvolveSpec& spec);
  /// Every finished generation's statistics, in order.
  std::vector<GenerationStats> history(std::int64_t evolution_id);
  /// Writes one generation in one transaction; false (nothing written) if that generation is
  /// already stored (by another process).
  bool write_generation(std::int64_t evolution_id, const GenerationRecord& record);

  /// Claims the evolution for this process (store_claims.h); false if another live process
  /// holds it (its owner in `owner`).
  bool claim_evolution(std::int64_t evolution_id, std::string& owner);
  /// Refreshes the claim's heartbeat (at most every kClaimHeartbeat_s).
  void heartbeat_claim();
  /// Drops this process's claims.
  void release_claims();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Fitness statistics and diversity of an evaluated generation.
GenerationStats generation_stats(const EvolveSpec& spec, std::int64_t generation,
                                 const std::vector<Genome>& genomes,
                                 const std::vector<double>& fitness);

}  // namespace sf
