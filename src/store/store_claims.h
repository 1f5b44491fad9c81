#pragma once
// Claims in a store shared by several processes: a sweep's runs (claims table of a result
// store) or an evolution (evolution_claims of a checkpoint store) are claimed by the process
// computing them, so that a second process on the same store joins instead of computing them
// again. A claim names its owner (host, PID namespace, PID and the process's start time) and
// carries a heartbeat; it is stale once its owner is known to be gone (same host and PID
// namespace: no process with that PID and start time) or, when that cannot be checked, once
// its heartbeat is older than kClaimLease_s.
#include <string>
#include <string_view>

namespace sf {

/// A claim whose owner cannot be checked (another host or PID namespace) lapses after this.
inline constexpr double kClaimLease_s = 60.0;
/// Owners refresh their claims' heartbeat at least this often.
inline constexpr double kClaimHeartbeat_s = 10.0;

/// This process as it signs its claims.
const std::string& claim_owner();
/// False once the owner of a claim is known to be gone (see above). Claims of this very
/// process are alive.
bool claim_owner_alive(const std::string& owner, double heartbeat_s, double now_s);
/// "pid 1234 on host" for messages.
std::string describe_claim_owner(const std::string& owner);
/// Seconds since the Unix epoch (the heartbeat clock; only compared, never stored in results).
double claim_clock_s();

class SqliteDb;
/// Refreshes the heartbeat of this process's claims in `table` (claims or evolution_claims)
/// once kClaimHeartbeat_s has passed since `last_heartbeat_s`, which it then updates.
void heartbeat_own_claims(SqliteDb& db, std::string_view table, double& last_heartbeat_s);
/// Drops this process's claims in `table`.
void release_own_claims(SqliteDb& db, std::string_view table);

}  // namespace sf
