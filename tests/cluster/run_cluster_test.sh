#!/usr/bin/env bash
# Cluster test of profiles/slurm (.ci/run runs it as root where slurm-wlm and munge install; see tests/cluster/README.md).
#
#   sudo bash tests/cluster/run_cluster_test.sh
#
# 1. installs Debian's slurm-wlm and munge if missing, starts munged and a one-node
#    SLURM (slurmctld + slurmd on this machine, config from slurm.conf.template);
# 2. copies the working tree twice (results/, figures/, logs/, .snakemake/ left out),
#    so the main checkout is not touched;
# 3. builds the quick profile's map for one damping model locally (copy A) and with
#    `snakemake --executor slurm --profile profiles/slurm` (copy B);
# 4. checks that every job of the target's dry run outside the Snakefile's localrules ran as a
#    SLURM job (expected_jobs.py: derived, not typed), and that the two maps are identical
#    (compare_maps.py); prints PASS or FAIL and exits non-zero on failure.
# Daemons are stopped at the end if, and only if, this script started them.
# Re-running it is safe: the copies and the test cluster's state are recreated.
#
# Environment (all optional):
#   VENV                  virtual environment with the pinned requirements and the SLURM plugin
#                         (default: <repo>/.venv, the one the README creates)
#   DAMPING               damping model of the map (default rayleigh)
#   CLUSTER_TEST_WORKDIR  where the two copies go (default /tmp/drillstring-cluster-test)
#   SLURM_TEST_STATE      config, state and logs of the test cluster (default /var/tmp/drillstring-slurm-test)
#   SLURM_TEST_EXISTING=1 use the SLURM that sbatch/squeue already reach (no install, no daemons)
#   SLURM_TEST_PARTITION  partition name of the test cluster (default debug)
#   SLURM_TEST_CTLD_PORT, SLURM_TEST_SLURMD_PORT   ports of the test cluster (default 16817, 16818)
#   CORES                 --cores of the local run (default 2); JOBS: --jobs of the SLURM run (default 2)
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
if [[ -z "${VENV:-}" ]]; then
    VENV=$REPO/.venv  # the README's virtual environment; set VENV to use another
fi
DAMPING=${DAMPING:-rayleigh}
WORKDIR=${CLUSTER_TEST_WORKDIR:-/tmp/drillstring-cluster-test}
STATE=${SLURM_TEST_STATE:-/var/tmp/drillstring-slurm-test}
USE_EXISTING=${SLURM_TEST_EXISTING:-0}
PARTITION=${SLURM_TEST_PARTITION:-debug}
CTLD_PORT=${SLURM_TEST_CTLD_PORT:-16817}
SLURMD_PORT=${SLURM_TEST_SLURMD_PORT:-16818}
CORES=${CORES:-2}
JOBS=${JOBS:-2}
TARGET=results/quick/maps/map_${DAMPING}.nc
HOST=$(hostname -s)
# The config goes to the default location: snakemake's jobstep executor drops SLURM_* variables
# (SLURM_CONF included) before the srun inside each job, so srun must find it without them.
CONF=/etc/slurm/slurm.conf
MARKER="# written by drillstring tests/cluster/run_cluster_test.sh"

T0=$(date +%s)
STEP="start"
RESULT="FAIL"
REASON=""
STARTED_MUNGE=0
STARTED_CTLD=0
STARTED_SLURMD=0
WROTE_CONF=0
MUNGE_PID=""
CTLD_PID=""
SLURMD_PID=""

say() { printf '[cluster-test %s] %s\n' "$(date +%T)" "$*"; }
step() { STEP=$*; say "== $*"; }
fail() { REASON=$*; exit 1; }

# pid of a live process named $2 whose pid is in file $1 (empty if none)
pid_from_file() {
    local file=$1 name=$2 pid
    [[ -s $file ]] || return 0
    pid=$(tr -dc '0-9' <"$file")
    [[ -n $pid && -r /proc/$pid/comm && $(cat "/proc/$pid/comm") == "$name" ]] && echo "$pid"
    return 0
}

stop_pid() {
    local name=$1 pid=$2 i
    [[ -n $pid ]] && kill -0 "$pid" 2>/dev/null || return 0
    say "stopping $name (pid $pid)"
    kill -TERM "$pid" 2>/dev/null || return 0
    for ((i = 0; i < 60; i++)); do
        kill -0 "$pid" 2>/dev/null || return 0
        sleep 0.5
    done
    say "$name (pid $pid) did not stop in 30 s: SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
}

stop_daemons() {
    if ((STARTED_SLURMD)); then stop_pid slurmd "$SLURMD_PID"; STARTED_SLURMD=0; fi
    if ((STARTED_CTLD)); then stop_pid slurmctld "$CTLD_PID"; STARTED_CTLD=0; fi
    if ((STARTED_MUNGE)); then stop_pid munged "$MUNGE_PID"; rm -f "$STATE/munged.started"; STARTED_MUNGE=0; fi
    # remove the test config again (only ours: it starts with the marker line)
    if ((WROTE_CONF)) && [[ -f $CONF ]] && head -1 "$CONF" | grep -qF "$MARKER"; then
        rm -f "$CONF"
        say "removed $CONF"
    fi
    WROTE_CONF=0
}

finish() {
    local rc=$?
    trap - EXIT INT TERM
    stop_daemons || true
    local took=$(( $(date +%s) - T0 ))
    if ((rc == 0)) && [[ $RESULT == PASS ]]; then
        say "PASS: the SLURM profile built $TARGET through SLURM and it equals the local run (${took} s)"
    else
        ((rc != 0)) || rc=1
        say "FAIL: ${REASON:-a command failed (exit $rc)} [step: $STEP] (${took} s; logs in $WORKDIR and $STATE/log)"
    fi
    exit "$rc"
}
trap finish EXIT
trap 'REASON="interrupted"; exit 130' INT TERM

say "repository $REPO, venv $VENV, target $TARGET, host $HOST"
[[ -x $VENV/bin/snakemake && -x $VENV/bin/python ]] || fail "no snakemake in VENV=$VENV (create it as the README says, or set VENV)"
"$VENV/bin/python" -c "import snakemake_executor_plugin_slurm" 2>/dev/null \
    || fail "snakemake-executor-plugin-slurm is not installed in $VENV (pip install -r envs/requirements.txt)"

# ------------------------------------------------------------------ 1. the cluster
if [[ $USE_EXISTING == 1 ]]; then
    step "using the existing SLURM cluster (SLURM_TEST_EXISTING=1)"
    command -v sbatch >/dev/null || fail "SLURM_TEST_EXISTING=1 but sbatch is not on PATH"
    sinfo || fail "sinfo cannot reach the existing cluster"
else
    [[ $EUID -eq 0 ]] || fail "installing and starting SLURM needs root (or run with SLURM_TEST_EXISTING=1 against a running cluster)"

    step "install slurm-wlm and munge (skipped when installed)"
    missing=()
    for pkg in slurm-wlm munge; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
    done
    if ((${#missing[@]})); then
        say "apt-get install ${missing[*]}"
        export DEBIAN_FRONTEND=noninteractive
        apt-get install -y --no-install-recommends "${missing[@]}" \
            || { apt-get update && apt-get install -y --no-install-recommends "${missing[@]}"; } \
            || fail "apt-get install ${missing[*]} failed"
    else
        say "already installed: $(dpkg-query -W -f='${Package} ${Version}  ' slurm-wlm munge)"
    fi
    for cmd in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol; do
        command -v "$cmd" >/dev/null || fail "$cmd not found after installing slurm-wlm and munge"
    done

    mkdir -p "$STATE"
    # daemons left running by an earlier, interrupted run of this script (their pid
    # files are in our private state directory): stop them, then start afresh
    old_ctld=$(pid_from_file "$STATE/slurmctld.pid" slurmctld)
    if [[ -n $old_ctld ]] && [[ -e $CONF ]] && head -1 "$CONF" | grep -qF "$MARKER"; then
        # its jobs are this test's jobs (the cluster is private to it): cancel them first
        mapfile -t old_jobs < <(squeue -h -t PENDING,CONFIGURING,RUNNING,COMPLETING -o %i 2>/dev/null || true)
        if ((${#old_jobs[@]})); then
            say "cancelling jobs left over from an earlier run: ${old_jobs[*]}"
            scancel "${old_jobs[@]}" || true
            for ((i = 0; i < 60; i++)); do
                [[ -z $(squeue -h -t PENDING,CONFIGURING,RUNNING,COMPLETING -o %i 2>/dev/null) ]] && break
                sleep 0.5
            done
        fi
    fi
    for pair in slurmd:slurmd.pid slurmctld:slurmctld.pid; do
        old=$(pid_from_file "$STATE/${pair#*:}" "${pair%%:*}")
        [[ -z $old ]] || { say "left over from an earlier run:"; stop_pid "${pair%%:*}" "$old"; }
    done

    step "munge"
    if [[ ! -s /etc/munge/munge.key ]]; then
        say "creating /etc/munge/munge.key"
        install -d -o munge -g munge -m 0700 /etc/munge
        if command -v mungekey >/dev/null; then
            mungekey --create --keyfile /etc/munge/munge.key
        else
            dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none
        fi
        chown munge:munge /etc/munge/munge.key
        chmod 0400 /etc/munge/munge.key
    fi
    if munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
        if [[ -e $STATE/munged.started ]]; then
            MUNGE_PID=$(pid_from_file /run/munge/munged.pid munged)
            [[ -z $MUNGE_PID ]] || STARTED_MUNGE=1  # ours, from an interrupted run: stop it at the end
        fi
        if ((STARTED_MUNGE)); then
            say "munged (pid $MUNGE_PID) was started by an earlier, interrupted run of this script: using it, stopping it at the end"
        else
            say "munged is already running (pid $(cat /run/munge/munged.pid 2>/dev/null || echo ?)): using it, leaving it running"
        fi
    else
        install -d -o munge -g munge -m 0755 /run/munge
        install -d -o munge -g munge -m 0700 /var/lib/munge /var/log/munge
        if ! runuser -u munge -- /usr/sbin/munged 2>"$STATE/munged.err"; then
            say "munged as user munge failed ($(tr '\n' ' ' <"$STATE/munged.err")); trying munged --force as root"
            /usr/sbin/munged --force
        fi
        for ((i = 0; i < 20; i++)); do
            munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1 && break
            sleep 0.5
        done
        munge -n </dev/null | unmunge >/dev/null || fail "munged does not answer (see /var/log/munge/munged.log)"
        MUNGE_PID=$(pid_from_file /run/munge/munged.pid munged)
        STARTED_MUNGE=1
        touch "$STATE/munged.started"
        say "started munged (pid ${MUNGE_PID:-?})"
    fi

    step "slurm.conf and daemons"
    CPUS=$(nproc)
    MEM_TOTAL=$(free -m | awk '/^Mem:/ {print $2}')
    MEM_MB=$((MEM_TOTAL * 9 / 10))
    rm -rf "$STATE/ctld" "$STATE/slurmd" "$STATE/log"
    mkdir -p "$STATE/ctld" "$STATE/slurmd" "$STATE/log"
    if [[ -e $CONF ]] && ! head -1 "$CONF" | grep -qF "$MARKER"; then
        fail "$CONF exists and was not written by this test: this machine has its own SLURM (run with SLURM_TEST_EXISTING=1 to test against it)"
    fi
    unset SLURM_CONF
    { echo "$MARKER ($(date -Is)); removed when the test ends"
      sed -e "s|@HOST@|$HOST|g" -e "s|@CPUS@|$CPUS|g" -e "s|@MEM_MB@|$MEM_MB|g" -e "s|@STATE@|$STATE|g" \
          -e "s|@PARTITION@|$PARTITION|g" -e "s|@CTLD_PORT@|$CTLD_PORT|g" -e "s|@SLURMD_PORT@|$SLURMD_PORT|g" \
          "$HERE/slurm.conf.template"; } >"$STATE/slurm.conf"
    mkdir -p "$(dirname "$CONF")"
    cp "$STATE/slurm.conf" "$CONF"
    WROTE_CONF=1
    say "wrote $CONF (copy in $STATE): node $HOST, CPUs=$CPUS, RealMemory=$MEM_MB MB, partition $PARTITION, ports $CTLD_PORT/$SLURMD_PORT"
    if scontrol ping 2>/dev/null | grep -q "is UP"; then
        fail "a slurmctld not started by this script already answers on port $CTLD_PORT; stop it or set SLURM_TEST_CTLD_PORT"
    fi

    slurmctld -c -i >"$STATE/log/slurmctld.out" 2>&1 \
        || { cat "$STATE/log/slurmctld.out" "$STATE/log/slurmctld.log" 2>/dev/null | tail -20; fail "slurmctld did not start"; }
    for ((i = 0; i < 60; i++)); do
        CTLD_PID=$(pid_from_file "$STATE/slurmctld.pid" slurmctld)
        [[ -n $CTLD_PID ]] && scontrol ping 2>/dev/null | grep -q "is UP" && break
        sleep 0.5
    done
    [[ -n $CTLD_PID ]] && STARTED_CTLD=1
    scontrol ping | grep -q "is UP" || { tail -20 "$STATE/log/slurmctld.log" || true; fail "slurmctld does not answer"; }
    say "started slurmctld (pid $CTLD_PID)"

    slurmd >"$STATE/log/slurmd.out" 2>&1 \
        || { cat "$STATE/log/slurmd.out" "$STATE/log/slurmd.log" 2>/dev/null | tail -20; fail "slurmd did not start"; }
    for ((i = 0; i < 20; i++)); do
        SLURMD_PID=$(pid_from_file "$STATE/slurmd.pid" slurmd)
        [[ -n $SLURMD_PID ]] && break
        sleep 0.5
    done
    [[ -n $SLURMD_PID ]] || { tail -20 "$STATE/log/slurmd.log" || true; fail "slurmd did not write its pid file"; }
    STARTED_SLURMD=1
    say "started slurmd (pid $SLURMD_PID)"

    state=""
    for ((i = 0; i < 120; i++)); do
        state=$(sinfo -h -N -n "$HOST" -o %T 2>/dev/null | head -1)
        case $state in
            idle) break ;;
            down | drained | draining | fail) scontrol update nodename="$HOST" state=resume || true ;;
        esac
        sleep 0.5
    done
    [[ $state == idle ]] || { sinfo -R || true; tail -20 "$STATE/log/slurmd.log" || true; fail "node $HOST is '$state', not idle"; }
    sinfo
fi

# ------------------------------------------------------------------ 2. two copies of the working tree
step "copy the working tree to $WORKDIR/{local,slurm}"
rm -rf "$WORKDIR"
mkdir -p "$WORKDIR/local" "$WORKDIR/slurm"
for dest in "$WORKDIR/local" "$WORKDIR/slurm"; do
    tar -C "$REPO" -cf - --exclude=./results --exclude=./figures --exclude=./logs --exclude=./.snakemake \
        --exclude=./rendered --exclude=./manuscript/build --exclude=./.venv --exclude=./.pytest_cache \
        --exclude=__pycache__ . | tar -C "$dest" -xf -
done
say "copied $(du -sh "$WORKDIR/local" | cut -f1) twice"

# The jobs to expect come from the workflow itself: the dry run of the same target in a third copy
# (before either run), minus the Snakefile's localrules.
step "expected SLURM jobs: the dry run of $TARGET, minus localrules"
mkdir -p "$WORKDIR/dry"
tar -C "$REPO" -cf - --exclude=./results --exclude=./figures --exclude=./logs --exclude=./.snakemake \
    --exclude=./rendered --exclude=./manuscript/build --exclude=./.venv --exclude=./.pytest_cache \
    --exclude=__pycache__ . | tar -C "$WORKDIR/dry" -xf -
(cd "$WORKDIR/dry" && PYTHONPATH="$WORKDIR/dry/src" "$VENV/bin/snakemake" "$TARGET" -n --quiet rules \
    --config size=quick) >"$WORKDIR/dry.log" 2>&1 || { tail -20 "$WORKDIR/dry.log"; fail "the dry run failed"; }
expected_out=$("$VENV/bin/python" "$HERE/expected_jobs.py" "$WORKDIR/dry/Snakefile" "$WORKDIR/dry.log") \
    || fail "expected_jobs.py could not read the dry run (log: $WORKDIR/dry.log)"
mapfile -t EXPECTED <<<"$expected_out"
[[ -n $expected_out ]] || fail "the dry run of $TARGET plans no job outside localrules (log: $WORKDIR/dry.log)"
# the shards are the point of the test: a localrules entry that kept them off SLURM must fail it
printf '%s\n' "${EXPECTED[@]}" | grep -q '^map_shard ' || fail "map_shard is not among the SLURM jobs (${EXPECTED[*]}): is it in localrules?"
expected=0
for row in "${EXPECTED[@]}"; do expected=$((expected + ${row#* })); done
say "expected: ${EXPECTED[*]} (rule count; $expected jobs)"

# ------------------------------------------------------------------ 3. local and SLURM runs
# PYTHONPATH: the jobs import drillstring from their copy, not from wherever VENV's editable install points
step "local run (copy A): snakemake $TARGET --cores $CORES --config size=quick"
t=$(date +%s)
# (targets before --config: --config takes every following word as a key=value pair)
(cd "$WORKDIR/local" && PYTHONPATH="$WORKDIR/local/src" "$VENV/bin/snakemake" "$TARGET" --cores "$CORES" \
    --printshellcmds --config size=quick) >"$WORKDIR/local.log" 2>&1 \
    || { tail -30 "$WORKDIR/local.log"; fail "the local run failed (log: $WORKDIR/local.log)"; }
say "local run done in $(($(date +%s) - t)) s"

step "SLURM run (copy B): snakemake --executor slurm --profile profiles/slurm --jobs $JOBS"
# squeue, not sacct: the test cluster has no accounting database (MinJobAge=600 keeps finished jobs in squeue)
SLURM_ARGS=(--executor slurm --profile profiles/slurm --workflow-profile none --jobs "$JOBS"
    --slurm-status-command squeue --slurm-keep-successful-logs --slurm-init-seconds-before-status-checks 5
    --config size=quick)
say "snakemake $TARGET ${SLURM_ARGS[*]}"
t=$(date +%s)
(cd "$WORKDIR/slurm" && PYTHONPATH="$WORKDIR/slurm/src" "$VENV/bin/snakemake" "$TARGET" "${SLURM_ARGS[@]}") \
    >"$WORKDIR/slurm.log" 2>&1 \
    || { tail -40 "$WORKDIR/slurm.log"; fail "the SLURM run failed (log: $WORKDIR/slurm.log)"; }
say "SLURM run done in $(($(date +%s) - t)) s"

# ------------------------------------------------------------------ 4. checks
step "check that the jobs ran through SLURM"
grep -E "submitted with SLURM jobid" "$WORKDIR/slurm.log" || fail "no 'submitted with SLURM jobid' line in $WORKDIR/slurm.log"
mapfile -t JOBIDS < <(sed -n 's/.*submitted with SLURM jobid \([0-9_]*\).*/\1/p' "$WORKDIR/slurm.log")
((${#JOBIDS[@]} == expected)) || fail "expected $expected SLURM jobs (${EXPECTED[*]}), got ${#JOBIDS[@]}: ${JOBIDS[*]}"
say "squeue (finished jobs stay listed for MinJobAge):"
squeue --states=all -o "%.6i %.10P %.38j %.10T %.8M %.5C %.8m %N %k" -j "$(IFS=,; echo "${JOBIDS[*]}")" || true
for id in "${JOBIDS[@]}"; do
    info=$(scontrol -o show job "$id" 2>/dev/null || true)
    if [[ -n $info ]]; then
        jstate=$(sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' <<<"$info")
        exitc=$(sed -n 's/.* ExitCode=\([0-9:]*\).*/\1/p' <<<"$info")
        say "job $id: JobState=$jstate ExitCode=$exitc $(grep -o 'Comment=[^ ]*' <<<"$info") $(grep -o 'BatchHost=[^ ]*' <<<"$info")"
        [[ $jstate == COMPLETED && $exitc == 0:0 ]] || fail "SLURM job $id is $jstate (exit $exitc)"
    elif [[ $USE_EXISTING != 1 ]]; then
        fail "SLURM job $id is not known to scontrol (MinJobAge should keep it)"
    fi
    log=$(find "$WORKDIR/slurm/.snakemake/slurm_logs" -name "$id.log" | head -1)
    [[ -n $log ]] || fail "no SLURM log file for job $id under .snakemake/slurm_logs"
    say "  slurm log ${log#"$WORKDIR/slurm/"}"
done
for row in "${EXPECTED[@]}"; do
    rule=${row% *}; want=${row#* }
    n=$(find "$WORKDIR/slurm/.snakemake/slurm_logs/rule_$rule" -name '*.log' 2>/dev/null | wc -l)
    ((n == want)) || fail "expected $want SLURM log(s) of rule $rule, found $n"
done
say "all $expected jobs (${EXPECTED[*]}) ran as SLURM jobs and completed"

step "compare the maps"
"$VENV/bin/python" "$HERE/compare_maps.py" "$WORKDIR/local/$TARGET" "$WORKDIR/slurm/$TARGET" \
    || fail "the SLURM map differs from the local map (see compare_maps output above)"

RESULT=PASS
