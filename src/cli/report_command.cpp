#include "cli/report_command.h"

#include <fmt/format.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "config/config.h"

namespace sf {

namespace {

std::atomic<pid_t> g_child{0};
std::atomic<int> g_signal{0};

/// While the Python child runs, a stop signal is passed on to it and the command waits for
/// it to clean up (it removes its temporary folder and leaves the output folder as it was).
void forward_signal(int number) {
  g_signal.store(number);
  const pid_t child = g_child.load();
  if (child > 0) kill(child, number);
}

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

class ForwardSignals {
 public:
  ForwardSignals() {
    struct sigaction action {};
    action.sa_handler = forward_signal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < std::size(kStopSignals); ++i)
      sigaction(kStopSignals[i], &action, &old_[i]);
  }
  ~ForwardSignals() {
    for (std::size_t i = 0; i < std::size(kStopSignals); ++i)
      sigaction(kStopSignals[i], &old_[i], nullptr);
  }
  ForwardSignals(const ForwardSignals&) = delete;
  ForwardSignals& operator=(const ForwardSignals&) = delete;

 private:
  struct sigaction old_[std::size(kStopSignals)]{};
};

/// The child's temporary folder (output_dir.py: ".NAME.report-PID-N" beside the output
/// folder), left behind only if the child was killed before it could remove it.
void remove_child_staging(const std::string& out_dir, pid_t child) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::path target = fs::absolute(out_dir, error);
  if (error) return;
  if (fs::is_symlink(fs::symlink_status(target, error))) target = fs::canonical(target, error);
  if (error) return;
  const std::string prefix = fmt::format(".{}.report-{}-", target.filename().string(), child);
  for (const auto& entry : fs::directory_iterator(target.parent_path(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.is_directory(error)) fs::remove_all(entry, error);
  }
}

}  // namespace

int run_report_command(const ReportOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::exists(options.python))
    throw ConfigError(fmt::format(
        "report: {} not found: install Debian package python3 (make deps does)", options.python));
  if (!fs::exists(fs::path(options.analysis_dir) / "swarmforage_analysis"))
    throw ConfigError(
        fmt::format("report: analysis package not found in {} (set SWARMFORAGE_ANALYSIS)",
                    quote_input(options.analysis_dir)));
  // Options as --name=value and the store after "--": a value starting with "-" is never
  // taken for an option.
  std::vector<std::string> args = {options.python, "-m", "swarmforage_analysis", "report",
                                   "--out=" + options.out_dir};
  for (const auto& sweep : options.sweeps) args.push_back("--sweep=" + sweep);
  if (!options.t_test.empty()) args.push_back("--t-test=" + options.t_test);
  if (!options.style.empty()) args.push_back("--style=" + options.style);
  args.insert(args.end(), {"--", options.db});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  g_signal.store(0);
  ForwardSignals forward;
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) throw ConfigError("report: cannot start Python (fork failed)");
  if (child == 0) {
    // The child ends if this process dies (kill -9), instead of running on unattended.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    // Ignored until the analysis installs its own handlers (an ignored signal stays ignored
    // across exec, so Python's start-up cannot die with a traceback); the parent repeats a
    // stop signal until the child ends.
    for (const int number : kStopSignals) signal(number, SIG_IGN);
    setenv("PYTHONPATH", options.analysis_dir.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "swarmforage report: cannot run %s\n", argv[0]);
    _exit(2);
  }
  g_child.store(child);
  int status = 0;
  for (int polls = 0;; ++polls) {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) {
      g_child.store(0);
      return 1;
    }
    // A stop signal is passed on again every 0.2 s: the child ignores it until its handlers
    // are in place, and ignores repeats once it is cleaning up.
    if (const int number = g_signal.load(); number != 0 && polls % 4 == 0) kill(child, number);
    usleep(50'000);
  }
  g_child.store(0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  // Killed before it could clean up (e.g. SIGKILL): its temporary folder is ours to remove.
  remove_child_staging(options.out_dir, child);
  const int number = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  std::fprintf(stderr,
               "swarmforage report: the analysis was %s by signal %d; %s holds a whole report "
               "or none, never part of one\n",
               number == g_signal.load() ? "stopped" : "killed", number,
               quote_input(options.out_dir).c_str());
  return number > 0 ? 128 + number : 1;
}

}  // namespace sf
