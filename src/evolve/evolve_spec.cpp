// Parsing of evolve files (TOML). The base sections go through set_config_value; [evolve]
// and its [[evolve.genes]] are read here. Every error is one line starting with "file:line".
#include "evolve/evolve_spec.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/file_io.h"
#include "core/hash.h"
#include "evolve/evolve_limits.h"

namespace sf {

namespace {

constexpr std::int64_t kMaxPopulation = 100'000;
constexpr std::int64_t kMaxGenerations = 1'000'000;
constexpr std::int64_t kMaxTrials = 100'000;

std::string origin_of(std::string_view file, const toml::node& node) {
  const auto& where = node.source().begin;
  return where.line ? fmt::format("{}:{}", quote_input(file), where.line) : quote_input(file);
}

[[noreturn]] void fail(std::string_view origin, std::string_view key, std::string_view expected) {
  throw ConfigError(fmt::format("{}: key '{}': expected {}", origin, key, expected));
}

std::int64_t integer_in(const toml::node& node, std::string_view origin, std::string_view key,
                        std::int64_t min, std::int64_t max) {
  const auto* value = node.as_integer();
  if (!value || value->get() < min || value->get() > max)
    fail(origin, key, fmt::format("an integer in [{}, {}]", min, max));
  return value->get();
}

double real_in(const toml::node& node, std::string_view origin, std::string_view key, double min,
               double max, bool min_exclusive = false) {
  std::optional<double> value;
  if (const auto* real = node.as_floating_point()) value = real->get();
  if (const auto* integer = node.as_integer()) value = static_cast<double>(integer->get());
  const bool below = value && (min_exclusive ? !(*value > min) : !(*value >= min));
  if (!value || !std::isfinite(*value) || below || *value > max)
    fail(origin, key,
         fmt::format("a number in {}{}, {}]", min_exclusive ? "(" : "[", format_real(min),
                     format_real(max)));
  return *value;
}

template <class Enum, std::size_t N>
Enum choice_in(const toml::node& node, std::string_view origin, std::string_view key,
               const std::array<std::string_view, N>& names) {
  if (const auto* text = node.as_string())
    for (std::size_t i = 0; i < N; ++i)
      if (names[i] == text->get()) return static_cast<Enum>(i);
  std::string expected = "one of";
  for (std::size_t i = 0; i < N; ++i) expected += fmt::format("{} \"{}\"", i ? "," : "", names[i]);
  fail(origin, key, expected);
}

ConfigValue scalar_value(const toml::node& node, std::string_view origin, std::string_view key) {
  if (auto v = node.as_boolean()) return v->get();
  if (auto v = node.as_integer()) return v->get();
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_string()) return v->get();
  fail(origin, key, "a single value");
}

const ConfigEntry* find_entry(const std::vector<ConfigEntry>& entries, std::string_view key) {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

void check_config_key(std::string_view key, std::string_view origin, std::string_view hint) {
  if (!is_config_key(key)) {
    SimConfig scratch;
    set_config_value(scratch, key, ConfigValue{false}, origin);  // throws "unknown key"
  }
  if (key == "run.seed") throw ConfigError(fmt::format("{}: key 'run.seed': {}", origin, hint));
}

void apply_base_section(SimConfig& base, std::string_view file, std::string_view section,
                        const toml::node& node) {
  const auto* table = node.as_table();
  if (!table)
    throw ConfigError(
        fmt::format("{}: '{}' must be a [section] table", origin_of(file, node), section));
  for (const auto& [name, value] : *table) {
    const std::string key = fmt::format("{}.{}", section, name.str());
    const std::string origin = origin_of(file, value);
    check_config_key(key, origin, "trial seeds are derived from [evolve] seed; set that instead");
    set_config_value(base, key, scalar_value(value, origin, key), origin, config_folder(file));
  }
}

/// One key of a [[evolve.genes]] table.
void apply_gene_key(Gene& gene, std::string_view name, const toml::node& value,
                    std::string_view origin, const std::string& file) {
  const std::string key = fmt::format("evolve.genes.{}", name);
  if (name == "key") {
    const auto* text = value.as_string();
    if (!text) fail(origin, key, "a configuration key such as \"cpfa.prob_switch_to_search\"");
    gene.key = text->get();
  } else if (name == "min" || name == "max") {
    (name == "min" ? gene.min : gene.max) = real_in(value, origin, key, -1e300, 1e300);
  } else if (name == "sigma") {
    gene.sigma = real_in(value, origin, key, 0.0, 1e300, true);
  } else if (name == "init") {
    gene.init = choice_in<GeneInit>(value, origin, key, kGeneInitNames);
  } else if (name == "init_rate") {
    gene.init_rate = real_in(value, origin, key, 0.0, 1e300, true);
  } else {
    throw ConfigError(
        fmt::format("{}: unknown key '{}' (a gene has key, min, max, sigma, init, init_rate) in {}",
                    origin, quote_input(key), quote_input(file)));
  }
}

/// The bounds go through the field's own setter: type and range errors come from there.
void check_gene_bounds(Gene& gene, const toml::table& table, std::string_view file) {
  SimConfig scratch;
  const std::vector<ConfigEntry> entries = config_entries(scratch);  // outlives `entry`
  const ConfigEntry* entry = find_entry(entries, gene.key);
  if (entry->kind != FieldKind::kReal && entry->kind != FieldKind::kInteger)
    throw ConfigError(fmt::format("{}: gene '{}': only real and integer keys can evolve ({})",
                                  gene.origin, gene.key, entry->range));
  gene.integer = entry->kind == FieldKind::kInteger;
  for (const char* bound : {"min", "max"}) {
    const toml::node* node = table.get(bound);
    if (!node)
      throw ConfigError(fmt::format("{}: gene '{}': missing '{}'", gene.origin, gene.key, bound));
    set_config_value(scratch, gene.key, scalar_value(*node, origin_of(file, *node), gene.key),
                     fmt::format("{}: gene '{}' {}", origin_of(file, *node), gene.key, bound));
  }
  if (!(gene.min < gene.max))
    throw ConfigError(fmt::format("{}: gene '{}': min {} must be below max {}", gene.origin,
                                  gene.key, format_real(gene.min), format_real(gene.max)));
}

Gene parse_gene(const toml::node& node, std::string_view file) {
  const auto* table = node.as_table();
  Gene gene;
  gene.origin = origin_of(file, node);
  if (!table)
    throw ConfigError(
        fmt::format("{}: 'evolve.genes' must be [[evolve.genes]] tables", gene.origin));
  for (const auto& [name, value] : *table)
    apply_gene_key(gene, name.str(), value, origin_of(file, value), std::string(file));
  if (gene.key.empty())
    throw ConfigError(fmt::format("{}: gene without 'key' (e.g. key = \"cpfa.rate_site_fidelity\")",
                                  gene.origin));
  check_config_key(gene.key, gene.origin, "trial seeds are derived; it cannot evolve");
  check_gene_bounds(gene, *table, file);
  if (!table->get("sigma")) gene.sigma = 0.1 * (gene.max - gene.min);
  if (gene.init == GeneInit::kExponential && !table->get("init_rate"))
    throw ConfigError(fmt::format("{}: gene '{}': init = \"exponential\" needs init_rate",
                                  gene.origin, gene.key));
  return gene;
}

std::vector<Gene> parse_genes(const toml::node& node, std::string_view file) {
  const auto* list = node.as_array();
  if (!list || list->empty())
    throw ConfigError(fmt::format("{}: 'evolve.genes' must be one or more [[evolve.genes]] tables",
                                  origin_of(file, node)));
  std::vector<Gene> genes;
  for (const auto& element : *list) {
    Gene gene = parse_gene(element, file);
    for (const auto& other : genes)
      if (other.key == gene.key)
        throw ConfigError(fmt::format("{}: gene '{}' appears twice (first at {})", gene.origin,
                                      gene.key, other.origin));
    genes.push_back(std::move(gene));
  }
  return genes;
}

void apply_evolve_key(EvolveSpec& spec, std::string_view name, const toml::node& value,
                      std::string_view file) {
  const std::string origin = origin_of(file, value);
  const std::string key = fmt::format("evolve.{}", name);
  if (name == "name") {
    const auto* text = value.as_string();
    if (!text || text->get().empty()) fail(origin, key, "a non-empty string");
    if (auto problem = name_problem(text->get()))
      throw ConfigError(fmt::format("{}: key '{}': {}", origin, key, *problem));
    spec.name = text->get();
  } else if (name == "seed") {
    spec.seed = integer_in(value, origin, key, 0, INT64_MAX);
  } else if (name == "population") {
    spec.population = integer_in(value, origin, key, 2, kMaxPopulation);
  } else if (name == "generations") {
    spec.generations = integer_in(value, origin, key, 1, kMaxGenerations);
  } else if (name == "trials") {
    spec.trials = integer_in(value, origin, key, 1, kMaxTrials);
  } else if (name == "elites") {
    spec.elites = integer_in(value, origin, key, 0, kMaxPopulation);
  } else if (name == "selection") {
    spec.selection = choice_in<Selection>(value, origin, key, kSelectionNames);
  } else if (name == "tournament_size") {
    spec.tournament_size = integer_in(value, origin, key, 1, kMaxPopulation);
  } else if (name == "crossover_rate") {
    spec.crossover_rate = real_in(value, origin, key, 0.0, 1.0);
  } else if (name == "mutation_rate") {
    spec.mutation_rate = real_in(value, origin, key, 0.0, 1.0);
  } else if (name == "bounds") {
    spec.bounds = choice_in<BoundMode>(value, origin, key, kBoundModeNames);
  } else if (name == "fitness") {
    spec.fitness = choice_in<FitnessKind>(value, origin, key, kFitnessNames);
  } else if (name == "genes") {
    spec.genes = parse_genes(value, file);
  } else {
    throw ConfigError(fmt::format(
        "{}: unknown key '{}' (expected name, seed, population, generations, trials, elites, "
        "selection, tournament_size, crossover_rate, mutation_rate, bounds, fitness, genes)",
        origin, quote_input(key)));
  }
}

toml::table parse_toml(std::string_view text, std::string_view file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ConfigError(fmt::format("{}:{}:{}: TOML syntax error: {}", quote_input(file), where.line,
                                  where.column, quote_input(e.description())));
  }
}

std::int64_t checked_override(const char* flag, std::int64_t value, std::int64_t min,
                              std::int64_t max) {
  if (value < min || value > max)
    throw ConfigError(fmt::format("{} {}: expected an integer in [{}, {}]", flag, value, min, max));
  return value;
}

void apply_overrides(EvolveSpec& spec, const EvolveOverrides& o) {
  for (const auto& assignment : o.sets) {
    const std::string key = assignment.substr(0, assignment.find('='));
    if (key == "run.seed")
      throw ConfigError(fmt::format("--set {}: trial seeds are derived; use --seed", assignment));
    apply_override(spec.base, assignment);
  }
  if (o.population)
    spec.population = checked_override("--population", *o.population, 2, kMaxPopulation);
  if (o.generations)
    spec.generations = checked_override("--generations", *o.generations, 1, kMaxGenerations);
  if (o.trials) spec.trials = checked_override("--trials", *o.trials, 1, kMaxTrials);
  if (o.seed) spec.seed = checked_override("--seed", *o.seed, 0, INT64_MAX);
}

/// Cross-key checks, then validate_config with every gene at its min and at its max, then
/// the limits on the largest genome and on the whole evolution.
void check_spec(const EvolveSpec& spec) {
  if (spec.genes.empty())
    throw ConfigError(fmt::format("{}: [evolve] has no genes (add [[evolve.genes]] tables)",
                                  quote_input(spec.file_path)));
  if (spec.elites >= spec.population)
    throw ConfigError(fmt::format("{}: evolve.elites = {} must be below the population ({})",
                                  quote_input(spec.file_path), spec.elites, spec.population));
  if (spec.tournament_size > spec.population)
    throw ConfigError(fmt::format("{}: evolve.tournament_size = {} exceeds the population ({})",
                                  quote_input(spec.file_path), spec.tournament_size,
                                  spec.population));
  validate_config(spec.base, quote_input(spec.file_path));
  for (const auto& gene : spec.genes)
    for (const double value : {gene.min, gene.max}) {
      SimConfig config = spec.base;
      set_gene_value(config, gene, value);
      validate_config(config, fmt::format("{}: gene '{}' = {}", gene.origin, gene.key,
                                          gene_value_text(gene, value)));
    }
  check_evolve_limits(spec);
}

}  // namespace

void set_gene_value(SimConfig& config, const Gene& gene, double value) {
  const ConfigValue v = gene.integer ? ConfigValue{static_cast<std::int64_t>(std::llround(value))}
                                     : ConfigValue{value};
  set_config_value(config, gene.key, v, gene.origin);
}

std::string gene_value_text(const Gene& gene, double value) {
  return gene.integer ? std::to_string(std::llround(value)) : format_real(value);
}

EvolveSpec parse_evolve_text(std::string_view text, std::string_view file_path,
                             const EvolveOverrides& overrides) {
  EvolveSpec spec;
  spec.file_path = std::string(file_path);
  spec.file_text = std::string(text);
  spec.name = default_name(spec.file_path);
  const toml::table root = parse_toml(text, file_path);
  const toml::node* evolve = root.get("evolve");
  if (!evolve || !evolve->is_table())
    throw ConfigError(
        fmt::format("{}: no [evolve] table (an evolve file needs [evolve] and [[evolve.genes]])",
                    quote_input(file_path)));
  for (const auto& [name, value] : *evolve->as_table())
    apply_evolve_key(spec, name.str(), value, file_path);
  for (const auto& [section, node] : root)
    if (section.str() != "evolve") apply_base_section(spec.base, file_path, section.str(), node);
  apply_overrides(spec, overrides);
  check_spec(spec);
  return spec;
}

EvolveSpec load_evolve_file(const std::string& path, const EvolveOverrides& overrides) {
  return parse_evolve_text(read_input_file(path, "evolve file"), path, overrides);
}

std::string evolve_settings_json(const EvolveSpec& s) {
  return fmt::format(
      "{{\"seed\": {}, \"population\": {}, \"trials\": {}, \"elites\": {}, \"selection\": "
      "\"{}\", \"tournament_size\": {}, \"crossover_rate\": {}, \"mutation_rate\": {}, "
      "\"bounds\": \"{}\", \"fitness\": \"{}\"}}",
      s.seed, s.population, s.trials, s.elites, kSelectionNames[static_cast<int>(s.selection)],
      s.tournament_size, format_real(s.crossover_rate), format_real(s.mutation_rate),
      kBoundModeNames[static_cast<int>(s.bounds)], kFitnessNames[static_cast<int>(s.fitness)]);
}

std::string evolve_hash(const EvolveSpec& spec) {
  std::uint64_t hash = fnv1a64("swarmforage-evolve-v1\n");
  hash = fnv1a64(hex64(config_hash(spec.base)) + "\n", hash);
  for (const auto& g : spec.genes)
    hash = fnv1a64(fmt::format("{} {} {} {} {} {}\n", g.key, format_real(g.min), format_real(g.max),
                               format_real(g.sigma), kGeneInitNames[static_cast<int>(g.init)],
                               format_real(g.init_rate)),
                   hash);
  return hex64(fnv1a64(evolve_settings_json(spec), hash));
}

}  // namespace sf
