#include "experiment/report_command.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "experiment/config.h"

namespace sf {

int run_report_command(const ReportOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::exists(options.python))
    throw ConfigError(fmt::format(
        "report: {} not found: install Debian package python3 (make deps does)", options.python));
  if (!fs::exists(fs::path(options.analysis_dir) / "swarmforage_analysis"))
    throw ConfigError(
        fmt::format("report: analysis package not found in {} (set SWARMFORAGE_ANALYSIS)",
                    options.analysis_dir));
  std::vector<std::string> args = {options.python, "-m",    "swarmforage_analysis", "report",
                                   options.db,     "--out", options.out_dir};
  if (!options.sweep.empty()) args.insert(args.end(), {"--sweep", options.sweep});
  if (!options.t_test.empty()) args.insert(args.end(), {"--t-test", options.t_test});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) throw ConfigError("report: cannot start Python (fork failed)");
  if (child == 0) {
    setenv("PYTHONPATH", options.analysis_dir.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "swarmforage report: cannot run %s\n", argv[0]);
    _exit(2);
  }
  int status = 0;
  if (waitpid(child, &status, 0) < 0) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace sf
