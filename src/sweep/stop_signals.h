#pragma once
// Graceful stop for long commands (sweep, evolve): while a StopSignals object lives, the first
// SIGINT/SIGTERM sets a flag that the command polls (no further run starts, finished work is
// committed); the handler resets itself (SA_RESETHAND), so a second Ctrl-C kills at once.
#include <atomic>
#include <csignal>

namespace sf {

class StopSignals {
 public:
  StopSignals();  ///< installs the handlers and clears the flag
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Set once a stop signal arrived (lock-free, async-signal-safe).
  static const std::atomic<bool>& requested();
  /// The signal number that asked to stop, or 0.
  static int signal_number();

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace sf
