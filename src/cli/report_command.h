#pragma once
// `swarmforage report STORE --out DIR`: runs the Python analysis package (analysis/) on
// Debian's /usr/bin/python3.
#include <string>
#include <vector>

namespace sf {

struct ReportOptions {
  std::string db;
  std::string out_dir;
  std::vector<std::string> sweeps;  ///< sweep names or ids; none = the only one
  std::string t_test;               ///< "welch" (default) or "student"
  std::string style;                ///< matplotlib style file; empty = the built-in paper style
  std::string analysis_dir;         ///< folder that holds swarmforage_analysis/
  std::string python = "/usr/bin/python3";
};

/// Exit status of the analysis: 0 written, 2 bad input (nothing written), 128 + the signal
/// when SIGINT, SIGTERM or SIGHUP stopped it (passed on to the Python child, which leaves the
/// output folder as it was; the command waits for it), 1 internal error. The child gets
/// SIGTERM if the command dies.
int run_report_command(const ReportOptions& options);

}  // namespace sf
