#include "evolve/evolve_eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "cluster/mpi_codec.h"
#include "core/hash.h"
#include "core/rng.h"
#include "sim/simulation.h"

namespace sf {

namespace {

constexpr std::uint64_t kTrialSeedIndex = 1;  ///< kEvolve stream index of trial seeds

void write_optional_int(ByteWriter& out, const std::optional<std::int64_t>& value) {
  out.u8(value ? 1 : 0);
  out.zigzag(value.value_or(0));
}

std::optional<std::int64_t> read_optional_int(ByteReader& in) {
  const bool present = in.u8() != 0;
  const std::int64_t value = in.zigzag();
  return present ? std::optional(value) : std::nullopt;
}

void write_overrides(ByteWriter& out, const EvolveOverrides& o) {
  write_strings(out, o.sets);
  for (const auto* value : {&o.population, &o.generations, &o.trials, &o.seed})
    write_optional_int(out, *value);
}

EvolveOverrides read_overrides(ByteReader& in) {
  EvolveOverrides o;
  o.sets = read_strings(in);
  for (auto* value : {&o.population, &o.generations, &o.trials, &o.seed})
    *value = read_optional_int(in);
  return o;
}

}  // namespace

std::int64_t trial_seed(const EvolveSpec& spec, std::int64_t generation, std::int64_t trial) {
  const std::uint64_t stream =
      mix_seed(static_cast<std::uint64_t>(spec.seed),
               static_cast<std::uint64_t>(StreamPurpose::kEvolve), kTrialSeedIndex);
  const std::uint64_t seed =
      mix_seed(stream, static_cast<std::uint64_t>(generation), static_cast<std::uint64_t>(trial));
  return static_cast<std::int64_t>(seed & 0x7fff'ffff'ffff'ffffULL);
}

std::vector<std::int64_t> trial_seeds(const EvolveSpec& spec, std::int64_t generation) {
  std::vector<std::int64_t> seeds;
  for (std::int64_t t = 0; t < spec.trials; ++t) seeds.push_back(trial_seed(spec, generation, t));
  return seeds;
}

SimConfig genome_config(const EvolveSpec& spec, const Genome& genome, std::int64_t seed) {
  SimConfig config = spec.base;
  for (std::size_t g = 0; g < spec.genes.size(); ++g)
    set_gene_value(config, spec.genes[g], genome[g]);
  config.run.seed = seed;
  return config;
}

double trial_fitness(const EvolveSpec& spec, const TrialResult& trial) {
  if (spec.fitness == FitnessKind::kDelivered) return static_cast<double>(trial.collected);
  return trial.completion_s.value_or(spec.base.run.max_time_s);
}

std::string genome_toml(const EvolveSpec& spec, const Genome& genome,
                        const std::vector<std::string>& comment) {
  std::string text;
  for (const auto& line : comment) text += "# " + line + "\n";
  std::vector<std::string> sections;  // in order of first appearance
  for (const auto& gene : spec.genes) {
    const std::string section = gene.key.substr(0, gene.key.find('.'));
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      sections.push_back(section);
  }
  for (const auto& section : sections) {
    text += fmt::format("[{}]\n", section);
    for (std::size_t g = 0; g < spec.genes.size(); ++g) {
      const Gene& gene = spec.genes[g];
      if (gene.key.compare(0, section.size() + 1, section + ".") != 0) continue;
      text += fmt::format("{} = {}\n", gene.key.substr(section.size() + 1),
                          gene_value_text(gene, genome[g]));
    }
  }
  return text;
}

std::string encode_generation(const GenerationJob& job) {
  ByteWriter out;
  out.str(job.file_path);
  out.str(job.file_text);
  write_overrides(out, job.overrides);
  out.str(job.evolve_hash);
  out.varint(job.genomes.size());
  for (const auto& genome : job.genomes) {
    out.varint(genome.size());
    for (const double value : genome) out.f64(value);
  }
  out.varint(job.seeds.size());
  for (const auto seed : job.seeds) out.zigzag(seed);
  return to_message(out);
}

GenerationJob decode_generation(std::string_view bytes) {
  return read_message(bytes, "generation", [](ByteReader& in) {
    GenerationJob job;
    job.file_path = in.str();
    job.file_text = in.str();
    job.overrides = read_overrides(in);
    job.evolve_hash = in.str();
    job.genomes.resize(in.count());
    for (auto& genome : job.genomes) {
      genome.resize(in.count());
      for (auto& value : genome) value = in.f64();
    }
    job.seeds.resize(in.count());
    for (auto& seed : job.seeds) seed = in.zigzag();
    return job;
  });
}

std::string encode_trial(const TrialResult& trial) {
  ByteWriter out;
  out.zigzag(trial.collected);
  out.zigzag(trial.picked_up);
  out.u8(trial.completion_s ? 1 : 0);
  out.f64(trial.completion_s.value_or(0.0));
  out.f64(trial.sim_time_s);
  return to_message(out);
}

TrialResult decode_trial(std::string_view bytes) {
  return read_message(bytes, "trial", [](ByteReader& in) {
    TrialResult trial;
    trial.collected = in.zigzag();
    trial.picked_up = in.zigzag();
    const bool complete = in.u8() != 0;
    const double completion = in.f64();
    if (complete) trial.completion_s = completion;
    trial.sim_time_s = in.f64();
    return trial;
  });
}

TaskFn evolve_task_fn(const std::string& payload) {
  auto job = std::make_shared<const GenerationJob>(decode_generation(payload));
  auto spec = std::make_shared<const EvolveSpec>(
      parse_evolve_text(job->file_text, job->file_path, job->overrides));
  if (evolve_hash(*spec) != job->evolve_hash)
    throw MpiError(
        fmt::format("{}: this rank resolves the evolve file to hash {}, rank 0 to {} "
                    "(different swarmforage builds?)",
                    job->file_path, evolve_hash(*spec), job->evolve_hash));
  const auto trials = static_cast<std::int64_t>(job->seeds.size());
  return [job, spec, trials](std::int64_t task) {
    const Genome& genome = job->genomes.at(static_cast<std::size_t>(task / trials));
    const RunResult run = simulate(genome_config(*spec, genome, job->seeds[task % trials]));
    return encode_trial({run.collected, run.picked_up, run.completion_s, run.sim_time_s});
  };
}

}  // namespace sf
