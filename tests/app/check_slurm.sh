#!/bin/bash
# Usage: check_slurm.sh VISCON SBATCH SPEC WORK
# scripts/slurm/sweep.sbatch on a single-node Slurm that this test starts and stops itself:
# munged on a private socket, slurmctld and slurmd on localhost (proctrack/linuxproc,
# task/none: no cgroups), state under WORK. The array's shards and the merge job that
# depends on them must give the records and table of the unsharded run, apart from timings.
# Prints "SKIPPED: ..." (ctest's SKIP_REGULAR_EXPRESSION) when Slurm or munge is not
# installed or the test does not run as root (slurmd must be root to start jobs).
exe=$1 sbatch_script=$2 spec=$3 work=$4
for tool in munged slurmctld slurmd sbatch scontrol sinfo; do
  command -v $tool >/dev/null 2>&1 || PATH=$PATH:/usr/sbin
  command -v $tool >/dev/null 2>&1 || { echo "SKIPPED: $tool not found (slurm-wlm, munge)"; exit 0; }
done
[ "$(id -u)" = 0 ] || { echo "SKIPPED: not root (slurmd starts jobs as their user)"; exit 0; }
rm -rf "$work" && mkdir -p "$work"/{munge,state,spool,log} && cd "$work" || exit 1
fail() {
  echo "FAILED: $*"
  for f in log/slurmctld.log log/slurmd.log munge/munged.log out/*.log; do
    [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }
  done
  exit 1
}
stop() {
  for p in slurmd.pid slurmctld.pid munge/munged.pid; do
    [ -f "$work/$p" ] && kill "$(cat "$work/$p")" 2>/dev/null
  done
}
trap stop EXIT
trap 'exit 1' INT TERM  # ctest's timeout: stop the daemons on the way out
# Ports of their own, so that two builds' tests can run at once.
port=$((20000 + ($$ % 10000) * 2))
node=$(hostname -s)
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 2>/dev/null
chmod 700 munge && chmod 400 munge/munge.key
munged --force --socket="$work/munge/socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed" || fail "munged did not start"
cat >slurm.conf <<CONF
ClusterName=viscon$$
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=60
KillWait=5
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF" -i || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T | grep -q idle || fail "the node did not come up"

ids=$(VISCON=$exe bash "$sbatch_script" "$spec" "$work/out" 3 --time=5) || fail "submission: $ids"
echo "submitted: $ids"
array=$(echo "$ids" | awk '{print $2}') merge=$(echo "$ids" | awk '{print $4}')
state=
for _ in $(seq 1 180); do
  state=$(scontrol show job "$merge" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $state in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL) break ;; esac
  sleep 0.5
done
[ "$state" = COMPLETED ] || fail "the merge job ended $state"
tasks=$(ls out/slurm-"${array}"_*.log 2>/dev/null | wc -l)
[ "$tasks" -eq 3 ] || fail "expected 3 array task logs, found $tasks"
[ -f out/table.csv ] || fail "no table.csv"

untimed() { sed -e 's/,"timing":{[^}]*}}$/}/' "$@" | sort; }
"$exe" sweep "$spec" --out "$work/all" -q >/dev/null && "$exe" sweep merge "$work/all" >/dev/null || fail "unsharded run"
untimed out/shard-*-of-3.jsonl >a.txt
untimed all/shard-0-of-1.jsonl >b.txt
cmp a.txt b.txt || fail "the array's records differ from the unsharded run"
sed -e 's/,[^,]*$//' out/table.csv >a.csv
sed -e 's/,[^,]*$//' all/table.csv >b.csv
cmp a.csv b.csv || fail "the merged tables differ"
echo "slurm: array $array (3 tasks) and merge job $merge gave the unsharded run's $(wc -l <b.txt) records"
