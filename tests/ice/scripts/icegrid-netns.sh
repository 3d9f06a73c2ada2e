#!/usr/bin/env bash
# `scc deploy` and `scc run --locator` across two hosts: two network namespaces joined by a veth
# pair (10.77.0.1 = host A, 10.77.0.2 = host B), an icegridregistry in A and an icegridnode in
# each. The descriptor scc deploy writes puts the offerer of CrashTestRemoteGroup on node B and
# that of SccUtility on node A; scc run (in A) runs the CrashTest example through the registry.
# Checked: the end state and outputs, that the offerer of the remote group runs in B, that the
# crashes of SccUtility's offerer and a kill -9 of B's offerer are restarted by IceGrid
# (activation "always") and that a later run works. Without CAP_NET_ADMIN the test is skipped
# (exit 77), never passed. Everything it starts is stopped by PID, and the namespaces deleted.
# usage: icegrid-netns.sh SCC SCC-OFFERER EXAMPLES-DIR
source "$(dirname "$0")/lib.sh"
group=$3/CrashTest/source/CrashTest/statecharts/CrashTestGroup/CrashTestGroup.scgxml
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in ip icegridregistry icegridnode icegridadmin; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (iproute2, zeroc-icegrid, zeroc-ice-utils)"
done

nsA=scc-a-$$ nsB=scc-b-$$ vethA=sccva$$ vethB=sccvb$$
addrA=10.77.0.1 addrB=10.77.0.2
locator="IceGrid/Locator:tcp -h $addrA -p 4061"
daemons=()
teardown() {
  # The daemons first (a node stops its servers), then whatever is left in our namespaces:
  # every process there was started by this test.
  for p in "${daemons[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  for ns in "$nsA" "$nsB"; do
    for p in $(ip netns pids "$ns" 2>/dev/null); do kill -9 "$p" 2>/dev/null; done
    ip netns del "$ns" 2>/dev/null
  done
  ip link del "$vethA" 2>/dev/null
  cleanup
}
trap teardown EXIT

# The two hosts. Without the privileges (CAP_NET_ADMIN, CAP_SYS_ADMIN) one of these steps fails:
# that is no verdict on scc, so the test is skipped, saying which step.
inA() { ip netns exec "$nsA" "$@"; }
inB() { ip netns exec "$nsB" "$@"; }
setup_step() {
  local err
  err=$("$@" 2>&1) || skip "cannot set up the two network namespaces ('$*' failed: $err; needs CAP_NET_ADMIN and CAP_SYS_ADMIN)"
}
setup_step ip netns add "$nsA"
setup_step ip netns add "$nsB"
setup_step ip link add "$vethA" type veth peer name "$vethB"
setup_step ip link set "$vethA" netns "$nsA"
setup_step ip link set "$vethB" netns "$nsB"
setup_step inA ip addr add "$addrA/24" dev "$vethA"
setup_step inB ip addr add "$addrB/24" dev "$vethB"
for ns in "$nsA" "$nsB"; do setup_step ip -n "$ns" link set lo up; done
setup_step inA ip link set "$vethA" up
setup_step inB ip link set "$vethB" up

mkdir -p "$tmp/registry" "$tmp/nodeA" "$tmp/nodeB"
# A node that runs as root runs its servers as "nobody" (IceGrid's rule): they must be able to
# read their configuration under the node's folder.
chmod 755 "$tmp"
cat > "$tmp/registry.cfg" <<CFG
IceGrid.InstanceName=IceGrid
IceGrid.Registry.Client.Endpoints=tcp -h $addrA -p 4061
IceGrid.Registry.Server.Endpoints=tcp -h $addrA
IceGrid.Registry.Internal.Endpoints=tcp -h $addrA
IceGrid.Registry.LMDB.Path=$tmp/registry
IceGrid.Registry.LMDB.MapSize=16
IceGrid.Registry.PermissionsVerifier=IceGrid/NullPermissionsVerifier
IceGrid.Registry.AdminPermissionsVerifier=IceGrid/NullPermissionsVerifier
IceGrid.Registry.Discovery.Enabled=0
CFG
node_cfg() {  # name address
  cat <<CFG
IceGrid.Node.Name=$1
IceGrid.Node.Endpoints=tcp -h $2
IceGrid.Node.Data=$tmp/$1
IceGrid.Node.Trace.Activator=3
Ice.Default.Locator=$locator
CFG
}
node_cfg nodeA "$addrA" > "$tmp/nodeA.cfg"
node_cfg nodeB "$addrB" > "$tmp/nodeB.cfg"
inA icegridregistry --Ice.Config="$tmp/registry.cfg" > "$tmp/registry.log" 2>&1 &
daemons+=($!)
inA icegridnode --Ice.Config="$tmp/nodeA.cfg" > "$tmp/nodeA.log" 2>&1 &
daemons+=($!)
inB icegridnode --Ice.Config="$tmp/nodeB.cfg" > "$tmp/nodeB.log" 2>&1 &
daemons+=($!)

admin() { inA icegridadmin --Ice.Default.Locator="$locator" -u scc -p scc -e "$*" 2>&1; }
deadline=$((SECONDS + 30))
until nodes=$(admin node list) && grep -qx nodeA <<< "$nodes" && grep -qx nodeB <<< "$nodes"; do
  ((SECONDS < deadline)) || { fail "the nodes did not register: $nodes"; tail "$tmp"/*.log; finish; }
  sleep 0.2
done

# The descriptor, written by scc deploy (and not over an existing file without --force).
"$scc" deploy --host nodeA=$addrA --host nodeB=$addrB --place CrashTestRemoteGroup=nodeB \
  --offerer "$offerer" -o "$tmp/app.xml" "$group" > "$tmp/deploy.out" 2>&1 || { fail "scc deploy failed"; cat "$tmp/deploy.out"; finish; }
"$scc" deploy --host nodeA=$addrA -o "$tmp/app.xml" "$group" > "$tmp/deploy2.out" 2>&1
[[ $? == 2 ]] && grep -q "exists; use --force" "$tmp/deploy2.out" || fail "scc deploy replaced an existing file without --force"
out=$(admin "application add '$tmp/app.xml'") || { fail "icegridadmin application add: $out"; finish; }

# Server PID and namespace ("" while it is not running).
server_pid() { admin "server pid $1RemoteStateOfferer" | grep -E '^[0-9]+$'; }
wait_active() {  # group [not-this-pid] -> prints the PID of its running offerer
  local deadline=$((SECONDS + 20)) p
  while ((SECONDS < deadline)); do
    p=$(server_pid "$1")
    if [[ -n "$p" && "$p" != "${2:-}" ]] && [[ $(admin "server state $1RemoteStateOfferer") == active* ]]; then
      echo "$p"
      return 0
    fi
    sleep 0.2
  done
  return 1
}
pidB=$(wait_active CrashTestRemoteGroup) || { fail "CrashTestRemoteGroup's offerer did not start"; tail -30 "$tmp/nodeB.log"; finish; }
pidA=$(wait_active SccUtility) || { fail "SccUtility's offerer did not start"; tail -30 "$tmp/nodeA.log"; finish; }
[[ $(ip netns identify "$pidB") == "$nsB" ]] || fail "CrashTestRemoteGroup's offerer $pidB is not in host B"
[[ $(ip netns identify "$pidA") == "$nsA" ]] || fail "SccUtility's offerer $pidA is not in host A"

run_chart() {  # name rounds mode
  inA "$scc" run --locator "$locator" --trace "$tmp/$1.jsonl" "$group" CrashTestMain \
    -i "mode=\"$3\"" -i afterMs=5 -i rounds="$2" > "$tmp/$1.out" 2>&1
  local status=$?
  [[ $status == 0 ]] || fail "$1: exit status $status, expected 0"
  grep -qx "end state: Recovered" "$tmp/$1.out" || fail "$1: did not end in Recovered"
  grep -qx "output failures = $2" "$tmp/$1.out" || fail "$1: not 'output failures = $2'"
  local n
  n=$(grep -c '"event":"Failure","from":"CrashingRemoteState","kind":"transition","state":"CrashTestMain"' "$tmp/$1.jsonl")
  [[ $n == "$2" ]] || fail "$1: $n Failure transitions in CrashTestMain, expected $2"
  ((failures == 0)) || { echo "--- $1:"; cat "$tmp/$1.out"; }
}
# SccUtility's offerer (host A) crashes 3 times: each is a Failure, and IceGrid restarts it.
run_chart crashes 3 segfault
pidA2=$(wait_active SccUtility "$pidA") || fail "IceGrid did not restart SccUtility's offerer"
n=$(grep -c "activating server .SccUtilityRemoteStateOfferer" "$tmp/nodeA.log")
((n >= 4)) || fail "node A activated SccUtility's offerer $n times, expected 1 + 3 restarts"

# kill -9 of the offerer on host B: IceGrid starts a new one there, and a later run works.
kill -9 "$pidB"
pidB2=$(wait_active CrashTestRemoteGroup "$pidB") || { fail "IceGrid did not restart the offerer on host B"; tail -20 "$tmp/nodeB.log"; }
[[ -n "${pidB2:-}" && $(ip netns identify "$pidB2") == "$nsB" ]] || fail "the restarted offerer ${pidB2:-?} is not in host B"
run_chart after-kill 1 exit

# IceGrid stops an offerer cleanly (through its Process facet): it exits with status 0, which
# the node's trace shows as a termination without "exit code" or "signal".
out=$(admin "server disable CrashTestRemoteGroupRemoteStateOfferer"; admin "server stop CrashTestRemoteGroupRemoteStateOfferer")
term="detected termination of server .CrashTestRemoteGroupRemoteStateOfferer"
for _ in $(seq 50); do
  (($(grep -c "$term" "$tmp/nodeB.log") >= 2)) && break
  sleep 0.1
done
sleep 0.2
end=$(awk -v t="$term" '$0 ~ t { n++ } n == 2' "$tmp/nodeB.log" | head -2)
if [[ $(grep -c "$term" <<< "$end") != 1 || $end == *"exit code"* || $end == *signal* ]]; then
  fail "icegridadmin server stop: not a clean exit of the offerer ($out; node: $end)"
fi
grep -q "deactivating .CrashTestRemoteGroupRemoteStateOfferer. using process proxy" "$tmp/nodeB.log" ||
  fail "the node did not stop the offerer through its Process facet"

# The offerers were IceGrid's: scc run started none of its own (lib.sh records any it would).
[[ ! -s "$tmp/pids" ]] || fail "scc run --locator started offerers itself: $(cat "$tmp/pids")"

echo "offerers: CrashTestRemoteGroup on host B (pid $pidB, then ${pidB2:-?}), SccUtility on host A (pid $pidA, then ${pidA2:-?})"
finish
