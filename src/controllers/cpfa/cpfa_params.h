#pragma once
// CPFA parameters. Defaults: the evolved values shipped with CPFA-ARGoS master (cpfa-argos.md
// §2.1).
#include "core/fields.h"

namespace sf {

struct CpfaParams {
  double prob_switch_to_search = 0.504;  ///< p_s, per 0.5 s check while departing uninformed
  double prob_return_to_nest = 0.001;    ///< p_r, per 0.5 s check at a reached search target
  double uninformed_search_variation_deg =
      7.0;                                   ///< omega, turn sigma of the correlated random walk
  double rate_informed_search_decay = 0.28;  ///< lambda_id, per informed step
  double rate_site_fidelity = 4.27;          ///< lambda_sf, Poisson rate
  double rate_laying_pheromone = 3.75;       ///< lambda_lp, Poisson rate
  double rate_pheromone_decay = 0.03;        ///< lambda_pd, per simulated second
  double search_step_m = 0.08;               ///< SearchStepSize
  double food_detection_radius_m = 0.13;     ///< FoodDistanceTolerance
  double density_radius_m =
      0.28284271247461906;             ///< sqrt(2 * (4 r)^2): resources counted at a pickup
  double pheromone_threshold = 0.001;  ///< pheromones at or below this weight are pruned
  /// Reference quirk: SEARCHING compares a squared distance with the linear 0.05 m tolerance, so a
  /// search target counts as reached within sqrt(0.05) = 0.224 m.
  bool squared_reached_quirk = true;
  /// Reference quirk: pheromone creation time is floored to whole seconds.
  bool floor_pheromone_time = true;

  void visit_fields(FieldVisitor& v) {
    v.real("prob_switch_to_search", prob_switch_to_search, {0.0, 1.0}, "",
           "p_s: probability per 0.5 s of starting to search while departing uninformed");
    v.real("prob_return_to_nest", prob_return_to_nest, {0.0, 1.0}, "",
           "p_r: probability per 0.5 s (at a reached search target) of giving up");
    v.real("uninformed_search_variation_deg", uninformed_search_variation_deg, {0.0, 720.0}, "deg",
           "omega: turn-angle sigma of the uninformed correlated random walk");
    v.real("rate_informed_search_decay", rate_informed_search_decay, {0.0, 100.0}, "1/step",
           "lambda_id: decay of the informed-search turn sigma");
    v.real("rate_site_fidelity", rate_site_fidelity, {0.0, 100.0}, "",
           "lambda_sf: Poisson rate of the site-fidelity CDF");
    v.real("rate_laying_pheromone", rate_laying_pheromone, {0.0, 100.0}, "",
           "lambda_lp: Poisson rate of the pheromone-laying CDF");
    v.real("rate_pheromone_decay", rate_pheromone_decay, {0.0, 100.0}, "1/s",
           "lambda_pd: exponential pheromone decay rate");
    v.real("search_step_m", search_step_m, {0.001, 10.0, true}, "m", "search step length");
    v.real("food_detection_radius_m", food_detection_radius_m, {0.001, 10.0, true}, "m",
           "a resource within this distance of the robot centre is picked up");
    v.real("density_radius_m", density_radius_m, {0.0, 10.0}, "m",
           "radius of the local resource count at a pickup");
    v.real("pheromone_threshold", pheromone_threshold, {0.0, 1.0}, "",
           "pheromones at or below this weight are removed");
    v.boolean("squared_reached_quirk", squared_reached_quirk,
              "search target 'reached' within sqrt(0.05) m as in CPFA-ARGoS");
    v.boolean("floor_pheromone_time", floor_pheromone_time,
              "pheromone creation time floored to whole seconds as in CPFA-ARGoS");
  }
};

}  // namespace sf
