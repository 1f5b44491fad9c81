#include "store/store_claims.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <vector>

#include "store/store_sqlite.h"

namespace sf {

namespace {

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  std::string text(name);
  for (char& c : text)
    if (c == ' ' || c == '\t' || c == '\n') c = '_';
  return text.empty() ? "unknown" : text;
}

/// The PID namespace's inode: PIDs can only be checked within one namespace.
std::string pid_namespace() {
  struct stat st {};
  if (::stat("/proc/self/ns/pid", &st) != 0) return "0";
  return std::to_string(static_cast<unsigned long long>(st.st_ino));
}

/// Field 22 of /proc/PID/stat (start time in clock ticks since boot): with the PID it names
/// one process, whatever PIDs were reused since. Empty if there is no such process.
std::string start_time(long pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  std::string text;
  if (!std::getline(in, text)) return "";
  const auto close = text.rfind(')');  // the command name may contain spaces and parentheses
  if (close == std::string::npos) return "";
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i)
    if (i == 22) return field;
  return "";
}

struct Owner {
  std::string host, ns;
  long pid = 0;
  std::string start;
};

/// "host ns pid start"; nullopt-like (pid 0) if malformed.
Owner parse_owner(const std::string& text) {
  std::istringstream in(text);
  Owner owner;
  if (!(in >> owner.host >> owner.ns >> owner.pid >> owner.start)) owner.pid = 0;
  return owner;
}

}  // namespace

const std::string& claim_owner() {
  static const std::string owner =
      fmt::format("{} {} {} {}", host_name(), pid_namespace(), static_cast<long>(getpid()),
                  start_time(static_cast<long>(getpid())));
  return owner;
}

bool claim_owner_alive(const std::string& text, double heartbeat_s, double now_s) {
  if (text == claim_owner()) return true;
  const Owner owner = parse_owner(text);
  const Owner me = parse_owner(claim_owner());
  if (owner.pid > 0 && owner.host == me.host && owner.ns == me.ns && !owner.start.empty() &&
      !me.start.empty())
    return start_time(owner.pid) == owner.start;
  return now_s - heartbeat_s < kClaimLease_s;
}

std::string describe_claim_owner(const std::string& text) {
  const Owner owner = parse_owner(text);
  if (owner.pid <= 0) return "an unknown process";
  return fmt::format("pid {} on {}", owner.pid, owner.host);
}

double claim_clock_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void heartbeat_own_claims(SqliteDb& db, std::string_view table, double& last_heartbeat_s) {
  const double now = claim_clock_s();
  if (now - last_heartbeat_s < kClaimHeartbeat_s) return;
  last_heartbeat_s = now;
  SqliteStatement update(db, fmt::format("UPDATE {} SET heartbeat_s = ? WHERE owner = ?", table));
  update.bind(1, now);
  update.bind(2, std::string_view(claim_owner()));
  update.run();
}

void release_own_claims(SqliteDb& db, std::string_view table) {
  SqliteStatement drop(db, fmt::format("DELETE FROM {} WHERE owner = ?", table));
  drop.bind(1, std::string_view(claim_owner()));
  drop.run();
}

}  // namespace sf
