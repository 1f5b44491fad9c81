#include "argos_import/argos_import.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/config.h"
#include "controllers/arpc/arpc_params.h"

namespace sf {
namespace {

const std::string kData = std::string(SF_SOURCE_DIR) + "/tests/data/argos/";

ArgosImport import_data(const std::string& name) { return import_argos_file(kData + name); }

std::string error_of(std::string_view xml) {
  try {
    import_argos_text(xml, "x.argos");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// The smallest ARGoS file around a loop-functions <settings> element.
std::string with_settings(std::string_view attributes) {
  return "<argos-configuration><loop_functions label=\"CPFA_loop_functions\"><settings " +
         std::string(attributes) + "/></loop_functions></argos-configuration>";
}

TEST(ArgosImport, CpfaRandomMapsEveryAttributeWithUnitsConverted) {
  const ArgosImport in = import_data("cpfa_random.argos");
  const SimConfig& c = in.config;
  EXPECT_EQ(in.dialect, ArgosDialect::kCpfa);
  EXPECT_EQ(c.swarm.algorithm, algorithm_index("cpfa"));
  EXPECT_EQ(c.swarm.robots, 6);
  EXPECT_EQ(c.swarm.placement, Placement::kNest);
  EXPECT_EQ(c.swarm.spacing_m, 0.2);
  EXPECT_EQ(c.arena.size_m, 10.0);
  EXPECT_EQ(c.resources.distribution, Distribution::kRandom);
  EXPECT_EQ(c.resources.count, 64);
  EXPECT_EQ(c.run.seed, 7);
  EXPECT_EQ(c.run.ticks_per_second, 16);
  EXPECT_EQ(c.run.max_time_s, 3600.0);  // length 0 = unlimited: MaxSimTimeInSeconds decides
  EXPECT_EQ(c.run.end_condition, EndCondition::kLastPickup);
  EXPECT_DOUBLE_EQ(c.motion.forward_speed_mps, 0.16);  // 16 cm/s
  EXPECT_DOUBLE_EQ(c.motion.rotation_speed_mps, 0.08);
  const auto& cpfa = c.params<CpfaParams>();
  EXPECT_EQ(cpfa.prob_switch_to_search, 0.5);
  EXPECT_EQ(cpfa.prob_return_to_nest, 0.002);
  EXPECT_EQ(cpfa.uninformed_search_variation_deg, 10.0);  // degrees in both
  EXPECT_EQ(cpfa.rate_informed_search_decay, 0.3);
  EXPECT_EQ(cpfa.rate_site_fidelity, 4.0);
  EXPECT_EQ(cpfa.rate_laying_pheromone, 3.5);
  EXPECT_EQ(cpfa.rate_pheromone_decay, 0.05);
  EXPECT_EQ(cpfa.search_step_m, 0.08);
  EXPECT_EQ(c.motion.avoidance_step_m, 0.08);
  EXPECT_EQ(in.unmapped,
            (std::vector<std::string>{
                "/argos-configuration/framework/system@threads=0 (execution setting: results "
                "do not depend on it (run -j, sweep --jobs))",
                "/argos-configuration/controllers/CPFA_controller/sensors/footbot_proximity@"
                "show_rays=false (visualisation only (swarmforage draws with run --replay, "
                "frames))",
            }));
}

TEST(ArgosImport, ClusteredCountIsClustersTimesCellsAndTheEarlierTimeLimitWins) {
  const ArgosImport in = import_data("cpfa_clustered.argos");
  const SimConfig& c = in.config;
  EXPECT_EQ(c.resources.distribution, Distribution::kClustered);
  EXPECT_EQ(c.resources.cluster_count, 3);
  EXPECT_EQ(c.resources.cluster_side, 4);
  EXPECT_EQ(c.resources.count, 48);     // 3 x 4 x 4; FoodItemCount = 256 is overwritten
  EXPECT_EQ(c.run.max_time_s, 1800.0);  // ARGoS's length before the loop functions' 3600
  EXPECT_EQ(c.run.ticks_per_second, 32);
  EXPECT_EQ(c.run.seed, SimConfig{}.run.seed);  // random_seed 0 = clock: not mapped
  EXPECT_EQ(c.swarm.robots, 9);
  EXPECT_EQ(c.swarm.placement, Placement::kNest);
  EXPECT_EQ(c.swarm.spacing_m, 0.25);
  EXPECT_DOUBLE_EQ(c.motion.forward_speed_mps, 0.2);
  EXPECT_EQ(c.motion.physics_substeps, 10);
  EXPECT_EQ(c.params<CpfaParams>().search_step_m, 0.1);
  EXPECT_EQ(in.unmapped,
            (std::vector<std::string>{
                "/argos-configuration/framework/experiment@random_seed=0 (0: ARGoS seeds from "
                "the clock; run.seed keeps its default (swarmforage runs are always seeded))",
                "/argos-configuration/loop_functions/settings@FoodItemCount=256 (CPFA-ARGoS "
                "overwrites it for clusters with NumberOfClusters x ClusterWidthX x "
                "ClusterLengthY)",
            }));
}

TEST(ArgosImport, PowerLawListsTheAttributesCpfaArgosIgnores) {
  const ArgosImport in = import_data("cpfa_powerlaw.argos");
  EXPECT_EQ(in.config.resources.distribution, Distribution::kPowerlaw);
  EXPECT_EQ(in.config.resources.count, 128);
  EXPECT_EQ(in.config.run.max_time_s, 2400.0);
  EXPECT_EQ(in.config.run.seed, 3);
  const std::string settings = "/argos-configuration/loop_functions/settings@";
  EXPECT_EQ(in.unmapped,
            (std::vector<std::string>{
                "/argos-configuration/loop_functions/CPFA@PrintFinalScore=1 (output option: "
                "swarmforage run prints its result (--json for all of it))",
                settings + "NumberOfClusters=4 (not used by FoodDistribution = 2)",
                settings + "ClusterWidthX=8 (not used by FoodDistribution = 2)",
                settings + "ClusterLengthY=8 (not used by FoodDistribution = 2)",
                settings + "PowerRank=4 (not read by CPFA-ARGoS: the rank follows from "
                           "FoodItemCount)",
                settings + "DrawIDs=1 (visualisation only (swarmforage draws with run "
                           "--replay, frames))",
                "/argos-configuration/visualization/qt-opengl (visualisation only (swarmforage "
                "draws with run --replay, frames))",
            }));
}

TEST(ArgosImport, ArpcAuthorsFileSelectsTheAuthorsCodeVariantAndItsKeys) {
  const ArgosImport in = import_data("arpc_authors.argos");
  const SimConfig& c = in.config;
  EXPECT_EQ(in.dialect, ArgosDialect::kArpcAuthors);
  EXPECT_EQ(c.swarm.algorithm, algorithm_index("arpc"));
  EXPECT_EQ(c.swarm.robots, 16);
  EXPECT_EQ(c.swarm.placement, Placement::kPaperGrid);
  EXPECT_EQ(c.swarm.spacing_m, 0.2);
  EXPECT_EQ(c.arena.size_m, 14.0);
  EXPECT_EQ(c.run.max_time_s, 8000.0);
  EXPECT_EQ(c.run.seed, 11);
  const auto& arpc = c.params<ArpcParams>();
  EXPECT_EQ(arpc.variant, ArpcVariant::kAuthorsCode);
  EXPECT_EQ(arpc.alpha_m, 0.75);
  EXPECT_EQ(arpc.rho_s, 2.0);
  EXPECT_EQ(arpc.lambda, 75);
  EXPECT_DOUBLE_EQ(arpc.tau_area_fraction * 14.0 * 14.0, 0.98);  // tau = fraction x area
  EXPECT_EQ(c.params<CpfaParams>().prob_return_to_nest, 0.001);
  std::vector<std::string> attributes;
  for (const auto& line : in.unmapped) attributes.push_back(line.substr(0, line.find(" (")));
  EXPECT_EQ(attributes,
            (std::vector<std::string>{
                "/argos-configuration/framework/system@threads=0",
                "/argos-configuration/controllers/Cluster_controller/sensors/footbot_proximity@"
                "show_rays=false",
                "/argos-configuration/controllers/Cluster_controller/params/settings@"
                "PositionNoiseStdev=0.00",
                "/argos-configuration/controllers/Cluster_controller/params/settings@"
                "ResultsDirectoryPath=results/",
                "/argos-configuration/loop_functions/Cluster@ProbabilityOfSearchingLowClusters="
                "0.001",
                "/argos-configuration/loop_functions/Cluster@PrintFinalScore=1",
                "/argos-configuration/loop_functions/settings@OutputData=0",
                "/argos-configuration/loop_functions/settings@DrawDensityRate=4",
                "/argos-configuration/loop_functions/settings@DrawIDs=1",
                "/argos-configuration/loop_functions/settings@DrawTrails=0",
                "/argos-configuration/loop_functions/settings@DrawTargetRays=0",
                "/argos-configuration/loop_functions/settings@NumberOfClusters=4",
                "/argos-configuration/loop_functions/settings@ClusterWidthX=8",
                "/argos-configuration/loop_functions/settings@ClusterLengthY=8",
                "/argos-configuration/loop_functions/settings@PowerRank=4",
                "/argos-configuration/loop_functions/settings@NestElevation=0.01",
                "/argos-configuration/arena/floor",
            }));
}

TEST(ArgosImport, UnknownAttributesAndUnrepresentableValuesAreListedInDocumentOrder) {
  const ArgosImport in = import_data("cpfa_unknown.argos");
  EXPECT_EQ(in.config.swarm.placement, Placement::kRandom);  // uniform over the 8 m arena
  EXPECT_EQ(in.config.swarm.robots, 8);
  EXPECT_EQ(in.config.run.max_time_s, 600.0);
  EXPECT_EQ(in.config.params<CpfaParams>().rate_site_fidelity, 5.0);
  std::vector<std::string> attributes;
  for (const auto& line : in.unmapped) attributes.push_back(line.substr(0, line.find(" (")));
  EXPECT_EQ(attributes, (std::vector<std::string>{
                            "/argos-configuration/framework/experiment@mystery=1",
                            "/argos-configuration/framework/profiling",
                            "/argos-configuration/controllers/CPFA_controller/params/settings@"
                            "WheelWobble=0.3",
                            "/argos-configuration/loop_functions/CPFA@MysteryRate=2",
                            "/argos-configuration/loop_functions/settings@NestRadius=0.5",
                            "/argos-configuration/arena/box",
                            "/argos-configuration/arena/distribute/orientation",
                            "/argos-configuration/physics_engines/pointmass3d",
                        }));
  EXPECT_NE(in.unmapped[0].find("(not understood by import-argos)"), std::string::npos);
}

TEST(ArgosImport, TheTomlReadsBackToTheSameConfigurationWithEachKeyCommented) {
  for (const char* name : {"cpfa_random.argos", "cpfa_clustered.argos", "cpfa_powerlaw.argos",
                           "arpc_authors.argos", "cpfa_unknown.argos"}) {
    SCOPED_TRACE(name);
    const ArgosImport in = import_data(name);
    const std::string toml = imported_toml(in);
    EXPECT_EQ(config_hash(parse_config_text(toml, "out.toml")), config_hash(in.config));
    EXPECT_NE(toml.find(std::string("tests/data/argos/") + name), std::string::npos);
    for (const auto& key : in.keys)
      EXPECT_NE(toml.find(key.key.substr(key.key.find('.') + 1) + " = " + key.text + "  # "),
                std::string::npos)
          << key.key;
  }
  const std::string toml = imported_toml(import_data("cpfa_random.argos"));
  EXPECT_NE(toml.find("forward_speed_mps = 0.16  # /argos-configuration/controllers/"
                      "CPFA_controller/params/settings@RobotForwardSpeed=16.0 (cm/s -> m/s)"),
            std::string::npos)
      << toml;
}

TEST(ArgosImport, PlacementsSwarmforageCannotRepresentAreListed) {
  // Three robots in a row at the nest: swarmforage's nest grid for 3 is 2 x 2.
  const ArgosImport in = import_argos_text(
      "<argos-configuration><arena size=\"10,10,1\"><distribute>"
      "<position method=\"grid\" center=\"0,0,0\" distances=\"0.3,0.3,0\" layout=\"3,1,1\"/>"
      "<entity quantity=\"3\"><foot-bot id=\"f\"/></entity></distribute></arena>"
      "</argos-configuration>",
      "row.argos");
  EXPECT_EQ(in.config.swarm.robots, 3);
  EXPECT_EQ(in.config.swarm.placement, SimConfig{}.swarm.placement);
  ASSERT_EQ(in.unmapped.size(), 1u);
  EXPECT_EQ(in.unmapped[0].substr(0, in.unmapped[0].find(" (")),
            "/argos-configuration/arena/distribute/position");
  EXPECT_NE(in.unmapped[0].find("neither swarmforage's nest grid nor its paper grid"),
            std::string::npos);
}

TEST(ArgosImport, BadInputNamesTheFileAndWhatWasWrong) {
  EXPECT_EQ(error_of("<argos-configuration><arena size=\"10,10,1\">"),
            "x.argos:1:43: XML syntax error: Start-end tags mismatch");
  EXPECT_EQ(error_of("<experiment/>"),
            "x.argos: not an ARGoS experiment file: the root element is <experiment>, expected "
            "<argos-configuration>");
  EXPECT_EQ(error_of(with_settings("FoodItemCount=\"lots\"")),
            "x.argos: /argos-configuration/loop_functions/settings@FoodItemCount=lots: expected "
            "an integer");
  EXPECT_EQ(error_of(with_settings("FoodRadius=\"0.05m\"")),
            "x.argos: /argos-configuration/loop_functions/settings@FoodRadius=0.05m: expected a "
            "number");
  EXPECT_EQ(error_of(with_settings("FoodDistribution=\"3\"")),
            "x.argos: /argos-configuration/loop_functions/settings@FoodDistribution=3: expected 0 "
            "(random), 1 (cluster) or 2 (power law)");
  EXPECT_EQ(error_of("<argos-configuration><arena size=\"10,10\"/></argos-configuration>"),
            "x.argos: /argos-configuration/arena@size=10,10: expected 3 comma-separated numbers");
  EXPECT_EQ(error_of("<argos-configuration><arena><distribute><entity quantity=\"0\">"
                     "<foot-bot id=\"f\"/></entity></distribute></arena></argos-configuration>"),
            "x.argos: /argos-configuration/arena/distribute/entity@quantity=0: key "
            "'swarm.robots': expected an integer in [1, 100000], got 0");
  EXPECT_EQ(error_of("<argos-configuration><framework><experiment ticks_per_second=\"15\"/>"
                     "</framework></argos-configuration>")
                .substr(0, 9),
            "x.argos: ");  // the config's own cross-field check (an even tick rate)
}

}  // namespace
}  // namespace sf
