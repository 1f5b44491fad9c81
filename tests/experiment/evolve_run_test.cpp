// Whole evolutions on the shipped toy configuration: fitness improves over the first
// generation, the store is identical at 1 and 2 threads and when repeated, and a run
// continued from its checkpoint equals an uninterrupted one.
#include <gtest/gtest.h>

#include <string>

#include "cli/evolve_command.h"
#include "evolve/evolve_eval.h"
#include "evolve/evolve_store.h"
#include "store/store_sqlite.h"
#include "store_test_support.h"

namespace sf {
namespace {

using testing_support::query_int;
using testing_support::read_text;
using testing_support::ScratchDir;

const std::string kToy = std::string(SF_SOURCE_DIR) + "/experiments/evolve/toy.toml";

EvolveOptions toy_options(const ScratchDir& dir, const std::string& db) {
  EvolveOptions options;
  options.file = kToy;
  options.db = dir.file(db);
  options.quiet = true;
  return options;
}

int evolve(const EvolveOptions& options, int threads) {
  ThreadTaskRunner runner(threads, evolve_task_fn);
  return run_evolve_on(options, runner);
}

/// Every checkpoint row except wall_s, in key order.
std::string dump(const std::string& db_path) {
  SqliteDb db(db_path, SqliteDb::Mode::kReadOnly);
  std::string text;
  for (const char* sql :
       {"SELECT evolution_id, name, evolve_hash, base_config, genes, settings FROM evolutions "
        "ORDER BY evolution_id",
        "SELECT evolution_id, generation, best_fitness, mean_fitness, stdev_fitness, diversity, "
        "best_index, rng_state, trial_seeds FROM generations ORDER BY evolution_id, generation",
        "SELECT * FROM genomes ORDER BY evolution_id, generation, idx",
        "SELECT * FROM trials ORDER BY evolution_id, generation, idx, trial"}) {
    SqliteStatement query(db, sql);
    while (query.step()) {
      for (int c = 0; c < query.column_count(); ++c)
        text += (query.column_type(c) == 5 ? "NULL" : query.column_text(c)) + "|";
      text += "\n";
    }
  }
  return text;
}

TEST(EvolveRun, ImprovesOnTheToyAndIsDeterministic) {
  ScratchDir dir;
  EvolveOptions options = toy_options(dir, "a.sqlite");
  options.best_out = dir.file("best.toml");
  ASSERT_EQ(evolve(options, 2), 0);
  EvolveStore store(options.db);
  const auto history = store.history(1);
  ASSERT_EQ(history.size(), 5u);
  EXPECT_GT(history.back().mean_fitness, history.front().mean_fitness + 2.0);
  // The best genome of a generation is re-evaluated on new trial seeds, so best fitness is
  // noisy from one generation to the next; it must stay above the first generation's mean.
  EXPECT_GT(history.back().best_fitness, history.front().mean_fitness);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM trials"), 5 * 8 * 2);

  const std::string best = read_text(options.best_out);
  EXPECT_NE(best.find("[cpfa]\nprob_return_to_nest = "), std::string::npos) << best;
  // The fragment is a valid experiment file: it parses with the rest of the defaults.
  EXPECT_NO_THROW(parse_config_text(best, "best.toml"));

  EvolveOptions again = toy_options(dir, "b.sqlite");
  ASSERT_EQ(evolve(again, 1), 0);
  EXPECT_EQ(dump(options.db), dump(again.db));
}

TEST(EvolveRun, ContinuingFromACheckpointEqualsAnUninterruptedRun) {
  ScratchDir dir;
  const EvolveOptions whole = toy_options(dir, "whole.sqlite");
  ASSERT_EQ(evolve(whole, 2), 0);
  EvolveOptions part = toy_options(dir, "part.sqlite");
  part.generations = 2;
  ASSERT_EQ(evolve(part, 2), 0);
  EXPECT_EQ(query_int(part.db, "SELECT COUNT(*) FROM generations"), 2);
  part.generations.reset();
  ASSERT_EQ(evolve(part, 1), 0);  // continues at generation 2, on another thread count
  EXPECT_EQ(dump(whole.db), dump(part.db));
  ASSERT_EQ(evolve(part, 2), 0);  // nothing left to do
  EXPECT_EQ(dump(whole.db), dump(part.db));
}

TEST(EvolveRun, RefusesAnotherEvolutionUnlessForced) {
  ScratchDir dir;
  EvolveOptions options = toy_options(dir, "s.sqlite");
  options.generations = 1;
  ASSERT_EQ(evolve(options, 2), 0);
  options.seed = 99;
  EXPECT_EQ(evolve(options, 2), 2);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM evolutions"), 1);
  options.force_new_evolution = true;
  EXPECT_EQ(evolve(options, 2), 0);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM evolutions"), 2);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM generations WHERE evolution_id = 2"), 1);
}

TEST(EvolveRun, CompletionTimeCountsCensoredRunsAsTheLimit) {
  EvolveSpec spec;
  spec.fitness = FitnessKind::kCompletionTime;
  spec.base.run.max_time_s = 900.0;
  EXPECT_DOUBLE_EQ(trial_fitness(spec, {10, 12, std::nullopt, 900.0}), 900.0);
  EXPECT_DOUBLE_EQ(trial_fitness(spec, {12, 12, 432.5, 432.5}), 432.5);
  spec.fitness = FitnessKind::kDelivered;
  EXPECT_DOUBLE_EQ(trial_fitness(spec, {10, 12, std::nullopt, 900.0}), 10.0);
}

}  // namespace
}  // namespace sf
