#!/usr/bin/env bash
# The Slurm example on a real Slurm: a one-node cluster of this machine (munged, slurmctld and
# slurmd for localhost, all under a temporary directory), ensemble.sbatch as a job array of 2
# shards of a small study and merge.sbatch after it, then the merged runs.csv compared byte for
# byte with the same study run by `kangaroo ensemble` in one go.
#
#   KANGAROO=target/debug/kangaroo examples/slurm/test-local.sh
#
# Installs Debian's slurm-wlm and munge when they are missing (as root, with apt-get; no
# service is started by the install). Exit status: 0 when the merged study is the one-machine
# study, 1 when not (or a job failed), 77 (skipped) when Slurm cannot be installed or its daemons
# cannot start here; the reason is on stderr. Every step has a time limit, and the daemons it
# started are stopped on exit, whatever the outcome.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
KANGAROO=${KANGAROO:-${KANGAROO_BIN:-kangaroo}}
KANGAROO=$(command -v "$KANGAROO" || true)
[[ -n "$KANGAROO" ]] || { echo "test-local: no kangaroo binary: set KANGAROO" >&2; exit 1; }
KANGAROO=$(cd "$(dirname "$KANGAROO")" && pwd)/$(basename "$KANGAROO")
# The study: small, so that the whole test takes about a minute.
STUDY_FLAGS=(COUNT=8 DURATION=2 MODES=passive,pid SPEED=60 ROAD=iso8608:class=D)
SHARDS=2

skip() {
    echo "test-local: SKIP: $*" >&2
    exit 77
}
fail() {
    echo "test-local: FAIL: $*" >&2
    exit 1
}

# --- Slurm and munge, from Debian's packages when missing ---------------------------------------
need=(munged slurmctld slurmd sbatch squeue scontrol)
missing() {
    local c
    for c in "${need[@]}"; do command -v "$c" > /dev/null || return 0; done
    return 1
}
if missing; then
    [[ $(id -u) == 0 ]] || skip "slurm-wlm and munge are not installed, and installing them needs root"
    command -v apt-get > /dev/null || skip "slurm-wlm and munge are not installed, and there is no apt-get"
    # No service may start from the packages' install scripts: only this test's daemons run.
    policy=/usr/sbin/policy-rc.d
    own_policy=
    if [[ ! -e $policy ]]; then
        printf '#!/bin/sh\nexit 101\n' > "$policy" && chmod 755 "$policy" && own_policy=1
    fi
    installed=0
    if timeout 300 apt-get update -q > /dev/null 2>&1 &&
        DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -q --no-install-recommends \
            slurm-wlm munge > /dev/null 2>&1; then
        installed=1
    fi
    [[ -z $own_policy ]] || rm -f "$policy"
    [[ $installed == 1 ]] || skip "apt-get could not install slurm-wlm and munge"
    missing && skip "slurm-wlm and munge are installed, but ${need[*]} are not all on PATH"
fi

# --- A one-node cluster under a temporary directory ---------------------------------------------
work=$(mktemp -d "${TMPDIR:-/tmp}/kangaroo-slurm.XXXXXX")
chmod 700 "$work"
pids=()
jobs_submitted=()
cleanup() {
    local status=$? p
    trap - EXIT
    if ((${#jobs_submitted[@]})); then
        timeout 10 scancel "${jobs_submitted[@]}" > /dev/null 2>&1 || true
    fi
    # Stop the daemons in the reverse order of their start, each by its own process id.
    for ((p = ${#pids[@]} - 1; p >= 0; p--)); do
        kill "${pids[p]}" 2> /dev/null || true
    done
    for p in "${pids[@]}"; do
        for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
        kill -9 "$p" 2> /dev/null || true
        wait "$p" 2> /dev/null || true
    done
    if [[ $status != 0 && $status != 77 ]]; then
        for log in "$work"/log/*.log "$work"/jobs/*.log; do
            [[ -f $log ]] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
        done
    fi
    rm -rf "$work"
    exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
mkdir -p "$work"/{munge,etc,state,spool,log,jobs,study}

# munged with a key of its own on a socket of its own, in the foreground so that its id is ours.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$socket" \
    --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
    --log-file="$work/log/munged.log" > "$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || skip "munged did not start: $(tail -n 3 "$work/log/munged.out" "$work/log/munged.log" 2> /dev/null | tr '\n' ' ')"

host=$(hostname -s)
# This node as slurmd sees it (CPUs, sockets, cores, memory), less what is not configuration.
node=$(timeout 20 slurmd -C 2> /dev/null | grep '^NodeName=' |
    sed -e 's/ UpTime=.*//' -e "s/^NodeName=[^ ]*/NodeName=$host/") ||
    skip "slurmd -C could not read this machine's configuration"
[[ -n $node ]] || skip "slurmd -C printed no NodeName line"
export SLURM_CONF=$work/etc/slurm.conf
cat > "$SLURM_CONF" << EOF
ClusterName=kangaroo-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -c -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
pids+=($!)
up=
for _ in $(seq 60); do
    state=$(timeout 5 sinfo -h -n "$host" -o %T 2> /dev/null || true)
    if [[ $state == idle* || $state == mixed* ]]; then up=1 && break; fi
    for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null || break 2; done
    sleep 0.5
done
[[ -n $up ]] || skip "slurmctld and slurmd did not bring the node up (state: ${state:-none}): $(
    tail -n 3 "$work/log/slurmctld.out" "$work/log/slurmd.out" "$work/log/slurmd.log" 2> /dev/null | tr '\n' ' ')"

# --- The example's two jobs ----------------------------------------------------------------------
export KANGAROO STUDY=$work/study "${STUDY_FLAGS[@]?}"
# One CPU a task, so that the array runs on a machine of any size.
array=$(timeout 20 sbatch --parsable --chdir="$work/jobs" --array=0-$((SHARDS - 1)) --cpus-per-task=1 \
    "$here/ensemble.sbatch") || fail "sbatch of ensemble.sbatch failed"
array=${array%%;*}
jobs_submitted+=("$array")
merge=$(SHARDS=$SHARDS timeout 20 sbatch --parsable --chdir="$work/jobs" --dependency=afterok:"$array" \
    "$here/merge.sbatch") || fail "sbatch of merge.sbatch failed"
merge=${merge%%;*}
jobs_submitted+=("$merge")

# The state of job $1 (of every task of an array, one a line).
job_states() {
    timeout 10 scontrol -o show job "$1" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true
}
deadline=$((SECONDS + 180))
while :; do
    state=$(job_states "$merge")
    if (($(wc -l <<< "$state") > 1)); then
        fail "the merge ran as $(wc -l <<< "$state") tasks of an array, not as one: $(tr '\n' ' ' <<< "$state")"
    fi
    case $state in
        COMPLETED) break ;;
        FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
            fail "the merge job ended $state (the array: $(job_states "$array" | tr '\n' ' '))" ;;
    esac
    if [[ $(job_states "$array") =~ FAILED|CANCELLED|TIMEOUT ]]; then
        fail "a shard task failed: $(job_states "$array" | tr '\n' ' ')"
    fi
    ((SECONDS < deadline)) || fail "the jobs did not finish in 180 s (merge: ${state:-unknown})"
    sleep 1
done
states=$(job_states "$array" | sort -u | tr '\n' ' ')
[[ $states == "COMPLETED " ]] || fail "the shard tasks ended $states"

# --- The same study on one machine ---------------------------------------------------------------
timeout 300 "$KANGAROO" ensemble --count "$COUNT" --modes "$MODES" --road "$ROAD" --speed "$SPEED" \
    --duration "$DURATION" --quiet --out "$work/single" > /dev/null ||
    fail "kangaroo ensemble on one machine failed"
cmp "$work/study/merged/runs.csv" "$work/single/runs.csv" ||
    fail "the merged runs.csv differs from the one-machine study's"
echo "test-local: the Slurm study ($SHARDS shards, merged) is the one-machine study, byte for byte" \
    "($(($(wc -l < "$work/single/runs.csv") - 1)) runs)"
