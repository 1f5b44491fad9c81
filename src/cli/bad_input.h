#pragma once
// Bad input that a command finds while preparing (a configuration, sweep or evolve file, or a
// store it cannot use) is reported before any work starts: one line on stderr, exit status 2,
// nothing written (docs/robustness.md).
#include <fmt/format.h>

#include <cstdio>
#include <optional>
#include <type_traits>

#include "config/config.h"
#include "store/store_sqlite.h"

namespace sf {

/// prepare(), or std::nullopt once the line of the ConfigError or StoreError it threw has
/// been printed; the caller then exits with status 2.
template <class Prepare>
std::optional<std::invoke_result_t<Prepare>> prepared_or_reported(Prepare&& prepare) {
  try {
    return prepare();
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
  } catch (const StoreError& e) {
    fmt::print(stderr, "{}\n", e.what());
  }
  return std::nullopt;
}

}  // namespace sf
