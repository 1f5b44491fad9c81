#pragma once
// Evolve files: a base configuration (the sections of an experiment file) plus an [evolve]
// table with the genetic algorithm's settings and one [[evolve.genes]] table per evolved
// configuration key (bounds, mutation sigma, initial distribution). Syntax: docs/evolve.md.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.h"
#include "sim/sim_config.h"

namespace sf {

enum class GeneInit { kUniform, kExponential };
inline constexpr std::array<std::string_view, 2> kGeneInitNames = {"uniform", "exponential"};

enum class Selection { kTournament, kRoulette };
inline constexpr std::array<std::string_view, 2> kSelectionNames = {"tournament", "roulette"};

/// What happens to a mutated value outside [min, max].
enum class BoundMode { kClamp, kReflect };
inline constexpr std::array<std::string_view, 2> kBoundModeNames = {"clamp", "reflect"};

enum class FitnessKind { kDelivered, kCompletionTime };
inline constexpr std::array<std::string_view, 2> kFitnessNames = {"delivered", "completion-time"};

/// One evolved configuration key (a real or integer field).
struct Gene {
  std::string key;
  bool integer = false;  ///< integer field: values are rounded to whole numbers
  double min = 0.0;      ///< inclusive bounds, inside the field's own range
  double max = 1.0;
  double sigma = 0.1;  ///< Gaussian mutation step (absolute, in the key's unit)
  GeneInit init = GeneInit::kUniform;
  double init_rate = 1.0;  ///< exponential initial values: rate (mean 1/rate), clipped to max
  std::string origin;      ///< "file:line" of the gene table
};

struct EvolveSpec {
  std::string name;       ///< [evolve] name, else the file stem
  std::string file_path;  ///< as given
  std::string file_text;  ///< verbatim
  SimConfig base;         ///< defaults + file sections + --set overrides
  std::vector<Gene> genes;
  std::int64_t seed = 1;          ///< GA seed: operators and trial seeds (>= 0)
  std::int64_t population = 20;   ///< genomes per generation (>= 2)
  std::int64_t generations = 10;  ///< generations to evaluate, the initial one included
  std::int64_t trials = 5;        ///< runs per genome (same seeds for every genome of a generation)
  std::int64_t elites = 1;        ///< best genomes copied unchanged into the next generation
  Selection selection = Selection::kTournament;
  std::int64_t tournament_size = 2;
  double crossover_rate = 0.5;  ///< probability that a pair of parents is crossed (uniformly)
  double mutation_rate = 0.1;   ///< probability per gene of a Gaussian step
  BoundMode bounds = BoundMode::kClamp;
  FitnessKind fitness = FitnessKind::kDelivered;

  /// True if a larger fitness is better (delivered); completion time is minimised.
  bool maximise() const { return fitness == FitnessKind::kDelivered; }
};

/// Command-line changes applied while loading (all but generations enter the evolve hash).
struct EvolveOverrides {
  std::vector<std::string> sets;  ///< "key=value" on the base configuration
  std::optional<std::int64_t> population;
  std::optional<std::int64_t> generations;
  std::optional<std::int64_t> trials;
  std::optional<std::int64_t> seed;
};

/// Sets the gene's key in `config` to `value` (rounded to a whole number for integer keys).
void set_gene_value(SimConfig& config, const Gene& gene, double value);
/// `value` as the gene's key takes it: "12" for integer keys, else format_real.
std::string gene_value_text(const Gene& gene, double value);

/// Parses an evolve file's text; throws ConfigError ("file:line: ...") on any problem,
/// including a base configuration that fails validate_config at any gene's bounds and an
/// evolution over the limits of evolve_limits.h.
EvolveSpec parse_evolve_text(std::string_view text, std::string_view file_path,
                             const EvolveOverrides& overrides = {});
EvolveSpec load_evolve_file(const std::string& path, const EvolveOverrides& overrides = {});

/// 16 hex digits over everything that decides the evolution's course: base configuration,
/// genes, seed, population, trials and operators (not the name, not the generation count,
/// so a finished evolution can be continued for more generations).
std::string evolve_hash(const EvolveSpec& spec);
/// The settings as a JSON object (stored with the evolution).
std::string evolve_settings_json(const EvolveSpec& spec);

}  // namespace sf
