#include "sweep/stop_signals.h"

namespace sf {

namespace {
std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_stop_signal{0};

void on_stop_signal(int signal_number) {
  g_stop_signal.store(signal_number);
  g_stop_requested.store(true);
}
}  // namespace

StopSignals::StopSignals() {
  g_stop_requested = false;
  g_stop_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>& StopSignals::requested() { return g_stop_requested; }
int StopSignals::signal_number() { return g_stop_signal.load(); }

}  // namespace sf
