#pragma once
// The machinery of the algorithm registry (sim/registry.h): a row names an algorithm, the
// configuration section of its own parameters and its controller; the table is a compile-time
// list of rows, so that SimConfig holds every algorithm's parameters and the simulator runs
// each controller type without a virtual call or a lookup per robot per tick.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "controllers/controller.h"

namespace sf {

/// A string literal as a template argument: Algorithm<"cpfa", ...>.
template <std::size_t N>
struct FixedString {
  char chars[N]{};
  consteval FixedString(const char (&text)[N]) { std::copy_n(text, N, chars); }
  constexpr std::string_view view() const { return {chars, N - 1}; }
};

namespace detail {
template <class T, class Tuple>
struct InTuple : std::false_type {};
template <class T, class... Ts>
struct InTuple<T, std::tuple<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};
}  // namespace detail

/// One algorithm: its name (the value of swarm.algorithm), the section of its own parameters
/// (Params, whose visit_fields lists their keys) and its controller (run by run_algorithm<C>,
/// sim/world_runner.h). The controller may read other algorithms' sections too (C::Params:
/// GPFA, ARPC and DDSA read CPFA's), but owns this one.
template <FixedString Name, FixedString Section, class P, Controller C>
struct Algorithm {
  static constexpr std::string_view name = Name.view();
  static constexpr std::string_view section = Section.view();
  using Params = P;
  using Ctrl = C;
  static_assert(detail::InTuple<P, typename C::Params>::value,
                "a controller reads the section of its own parameters");
};

/// The registry: rows in configuration order (the order of the sections in printed
/// configurations, hashes and store columns).
template <class... Rows>
struct AlgorithmTable {
  static constexpr std::size_t size = sizeof...(Rows);
  /// Every algorithm's own parameters, in row order (SimConfig::algorithms).
  using Params = std::tuple<typename Rows::Params...>;
  /// Values of swarm.algorithm; index = the row.
  static constexpr std::array<std::string_view, size> names = {Rows::name...};

  /// Calls fn(std::type_identity<Row>{}) for every row, in order.
  template <class Fn>
  static constexpr void for_each(Fn&& fn) {
    (fn(std::type_identity<Rows>{}), ...);
  }
  /// The row of `name`, or -1.
  static constexpr int index_of(std::string_view name) {
    for (std::size_t i = 0; i < size; ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }

 private:
  static consteval bool distinct() {
    const std::array<std::string_view, size> sections = {Rows::section...};
    for (std::size_t i = 0; i < size; ++i)
      for (std::size_t j = i + 1; j < size; ++j)
        if (names[i] == names[j] || sections[i] == sections[j]) return false;
    return true;
  }
  template <class P>
  static constexpr int rows_with = (0 + ... + int{std::is_same_v<P, typename Rows::Params>});
  static_assert(distinct(), "algorithm names and sections are unique");
  static_assert(((rows_with<typename Rows::Params> == 1) && ...),
                "each algorithm's parameters are a type of their own");
};

}  // namespace sf
