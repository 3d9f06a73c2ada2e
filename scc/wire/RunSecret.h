#pragma once
// Access control for the loopback endpoints of one `scc run`: the run, the offerers it starts
// and the components it serves share a random secret (SCC_RUN_SECRET, which a process inherits
// from its parent and which /proc shows to the same user only, unlike the command line). Every
// communicator of such a process sends it with each request (Ice's implicit context), and each
// of its servants refuses a request without it as if the object did not exist. So another
// local user can connect to the ports but can neither list, call nor re-register anything.
// Without a secret (offerers deployed by IceGrid, a scc-offerer started by hand) nothing is
// checked: those are reached over the network the deployment trusts.
#include <memory>
#include <string>

#include <Ice/Ice.h>

namespace scc::wire {

inline constexpr const char* kRunSecretVariable = "SCC_RUN_SECRET";
inline constexpr const char* kRunSecretContextKey = "scc.run-secret";

// The secret of this process's run, or "" when it has none.
std::string runSecret();
// A new random secret for this run, in SCC_RUN_SECRET for the processes it starts. Call it
// before any communicator is made and before a second thread exists (it calls setenv).
// Returns false (and sets `error`) if the system has no randomness to give.
bool createRunSecret(std::string& error);
// `servant`, behind a check of the run's secret; `servant` itself when there is no secret.
std::shared_ptr<Ice::Object> secretChecked(std::shared_ptr<Ice::Object> servant);

}  // namespace scc::wire
