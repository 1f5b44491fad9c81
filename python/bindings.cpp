// swarmforage._core: the C++ entry points behind the Python package (python/swarmforage,
// docs/python.md). Each function calls what the command line calls (resolve_config,
// timed_run, run_result_json, run_sweep) with the GIL released while it simulates, and
// returns JSON text or flat arrays that the package turns into Python objects.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "config/config.h"
#include "config/result_json.h"
#include "store/store_sqlite.h"
#include "trajectory.h"

namespace py = pybind11;

namespace {

sf::ConfigSource config_source(const std::string& file, const std::vector<std::string>& sets,
                               std::optional<std::int64_t> seed) {
  return sf::ConfigSource{file, sets, seed};
}

/// A numpy array of `shape` holding a copy of `values`.
template <class T>
py::array_t<T> to_array(const std::vector<T>& values, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::dict trajectory_dict(const sf::Trajectory& t) {
  const py::ssize_t samples = t.sample_count(), robots = t.robots;
  py::dict out;
  out["state_names"] = t.state_names;
  out["ticks"] = to_array(t.ticks, {samples});
  out["times_s"] = to_array(t.times_s, {samples});
  out["positions_m"] = to_array(t.positions_m, {samples, robots, 2});
  out["headings_rad"] = to_array(t.headings_rad, {samples, robots});
  out["states"] = to_array(t.states, {samples, robots});
  out["carrying"] = to_array(t.carrying, {samples, robots});
  return out;
}

/// The resolved configuration as run --json's "config" object (JSON text).
std::string resolved_config_json(const std::string& file, const std::vector<std::string>& sets,
                                 std::optional<std::int64_t> seed) {
  return sf::config_json(sf::resolve_config(config_source(file, sets, seed)));
}

/// One run: (run --json text, trajectory dict if `record`, else None).
py::tuple run(const std::string& file, const std::vector<std::string>& sets,
              std::optional<std::int64_t> seed, bool record, std::int64_t every_ticks) {
  std::string json;
  sf::Trajectory trajectory;
  {
    py::gil_scoped_release release;
    const sf::SimConfig config = sf::resolve_config(config_source(file, sets, seed));
    std::optional<sf::RunHooks> hooks;
    if (record) {
      sf::check_trajectory_fits(config, every_ticks);
      hooks = sf::trajectory_hooks(trajectory, every_ticks);
    }
    json = sf::run_result_json(config, sf::timed_run(config, hooks ? &*hooks : nullptr));
  }
  return py::make_tuple(json,
                        record ? py::object(trajectory_dict(trajectory)) : py::object(py::none()));
}

/// A sweep into `db`: (exit status as the command's, sweep id). `text` given: the sweep
/// file's text, `file` only names it.
py::tuple sweep(const std::string& file, std::optional<std::string> text, const std::string& db,
                int jobs, std::optional<std::int64_t> replicates,
                const std::vector<std::string>& sets, bool force_new_sweep, bool quiet) {
  const sf::SweepOptions options{.file = file,
                                 .text = std::move(text),
                                 .db = db,
                                 .jobs = jobs,
                                 .replicates = replicates,
                                 .sets = sets,
                                 .force_new_sweep = force_new_sweep,
                                 .quiet = quiet,
                                 .run_runs = {}};
  sf::SweepOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = sf::run_sweep(options);
  }
  return py::make_tuple(outcome.status, outcome.sweep_id);
}

/// Every key: (key, kind, default text, unit, range, doc), as --print-config lists them.
std::vector<py::tuple> describe() {
  static constexpr const char* kKinds[] = {"real", "integer", "boolean", "choice", "text"};
  std::vector<py::tuple> out;
  for (const auto& e : sf::config_entries(sf::SimConfig{}))
    out.push_back(
        py::make_tuple(e.key, kKinds[static_cast<int>(e.kind)], e.text, e.unit, e.range, e.doc));
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "swarmforage's C++ core (use the swarmforage package, not this module)";
  py::register_exception<sf::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<sf::StoreError>(m, "StoreError", PyExc_RuntimeError);
  m.def("config_json", &resolved_config_json, py::arg("file"), py::arg("sets"), py::arg("seed"));
  m.def("run", &run, py::arg("file"), py::arg("sets"), py::arg("seed"), py::arg("record"),
        py::arg("every_ticks"));
  m.def("sweep", &sweep, py::arg("file"), py::arg("text"), py::arg("db"), py::arg("jobs"),
        py::arg("replicates"), py::arg("sets"), py::arg("force_new_sweep"), py::arg("quiet"));
  m.def("describe", &describe);
}
