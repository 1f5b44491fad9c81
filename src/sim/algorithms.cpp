#include "sim/algorithms.h"

#include <algorithm>
#include <tuple>
#include <type_traits>

namespace sf {

namespace {

/// fn(std::type_identity<Row>) for the row of the run's algorithm.
template <class Fn>
void with_algorithm(const SimConfig& config, Fn&& fn) {
  int index = 0;
  Registry::for_each([&](auto row) {
    if (index++ == config.swarm.algorithm) fn(row);
  });
}

/// Calls C::f(budget, sections...) with the sections C reads.
template <class C, class Call>
auto call_with_sections(const SimConfig& config, Call&& call) {
  return [&]<class... Ps>(std::type_identity<std::tuple<Ps...>>) {
    return call(config.params<Ps>()...);
  }(std::type_identity<typename C::Params>{});
}

}  // namespace

std::string_view algorithm_name(const SimConfig& config) {
  return Registry::names.at(static_cast<std::size_t>(config.swarm.algorithm));
}

std::vector<std::string_view> algorithm_layer_keys() {
  std::vector<std::string_view> keys;
  Registry::for_each([&](auto row) {
    for (const LayerSpec& layer : decltype(row)::type::Ctrl::layers())
      if (std::find(keys.begin(), keys.end(), layer.key) == keys.end()) keys.push_back(layer.key);
  });
  return keys;
}

std::optional<std::string> section_problem(const SimConfig& config) {
  std::optional<std::string> problem;
  Registry::for_each([&](auto row) {
    using P = typename decltype(row)::type::Params;
    if constexpr (requires(const P& p) { p.problem(); })
      if (!problem) problem = config.params<P>().problem();
  });
  return problem;
}

RunCost algorithm_cost(const SimConfig& config, const RunBudget& budget) {
  RunCost cost;
  with_algorithm(config, [&](auto row) {
    using C = typename decltype(row)::type::Ctrl;
    if constexpr (requires { &C::cost; })
      cost = call_with_sections<C>(config, [&](const auto&... p) { return C::cost(budget, p...); });
  });
  return cost;
}

std::optional<std::string> algorithm_problem(const SimConfig& config, const RunBudget& budget) {
  std::optional<std::string> problem;
  with_algorithm(config, [&](auto row) {
    using C = typename decltype(row)::type::Ctrl;
    if constexpr (requires { &C::problem; })
      problem =
          call_with_sections<C>(config, [&](const auto&... p) { return C::problem(budget, p...); });
  });
  return problem;
}

const std::vector<std::string>& algorithm_selecting_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out = {"swarm.algorithm"};
    Registry::for_each([&](auto row) {
      using R = typename decltype(row)::type;
      if constexpr (requires { R::Params::kVariantKey; })
        out.push_back(std::string(R::section) + "." + std::string(R::Params::kVariantKey));
    });
    return out;
  }();
  return keys;
}

}  // namespace sf
