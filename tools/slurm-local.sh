#!/bin/sh
# slurm-local.sh: a one-node Slurm cluster on this machine, everything it
# uses in one folder, for trying farm.sh and for the tests.
#
#   slurm-local.sh start DIR   start munged, slurmctld and slurmd (as root)
#                              and wait until the node is idle; prints the
#                              SLURM_CONF line the clients need
#   slurm-local.sh stop DIR    cancel the cluster's jobs and stop its daemons
#
# DIR gets a munge key, socket and log of its own (so it shares nothing with
# a munged already running), the generated slurm.conf, the daemons' state,
# spool, pid and log files. The ports are the first two free ones from a
# start that differs from run to run (SLURM_LOCAL_PORT fixes it), so two
# clusters started at once rarely try the same. No cgroup.conf is written
# (slurm-wlm 22.05's slurmd runs jobs without one). Needs Debian's slurm-wlm
# and munge; exits 2, saying why, when this machine cannot run them.
set -u
cmd=${1:-} dir=${2:-}
die() { echo "slurm-local.sh: error: $*" >&2; exit 1; }
[ -n "$dir" ] || die "usage: slurm-local.sh start|stop DIR"
case $dir in /*) ;; *) dir=$(pwd)/$dir ;; esac
conf=$dir/slurm.conf

# detached CMD...: a daemon starts with none of the caller's descriptors but
# stderr (a lock or a pipe it inherited would stay held as long as it runs)
detached() { "$@" </dev/null >/dev/null 3>&- 4>&- 5>&- 6>&- 7>&- 8>&- 9>&-; }
# the pid in a pid file, when that process still runs
alive() { p=$(cat "$1" 2>/dev/null) && [ -n "$p" ] && kill -0 "$p" 2>/dev/null && echo "$p"; }

stop() {
    if [ -f "$conf" ] && [ -n "$(alive "$dir/run/slurmctld.pid")" ]; then
        SLURM_CONF=$conf scancel --quiet --user="$(id -un)" 2>/dev/null
    fi
    for d in slurmd slurmctld munged; do
        p=$(alive "$dir/run/$d.pid") || continue
        kill "$p" 2>/dev/null
        n=0
        while kill -0 "$p" 2>/dev/null && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
        kill -0 "$p" 2>/dev/null && kill -9 "$p" 2>/dev/null
    done
    return 0
}

# whether TCP port $1 is free (nothing listening on it)
port_free() {
    hex=$(printf '%04X' "$1")
    ! cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | awk '{ print $2 }' | grep -q ":$hex\$"
}

start() {
    for t in munged slurmctld slurmd sbatch squeue sinfo scancel; do
        command -v "$t" >/dev/null 2>&1 || [ -x "/usr/sbin/$t" ] || {
            echo "slurm-local.sh: cannot start: '$t' is not installed (Debian: slurm-wlm munge)" >&2
            exit 2; }
    done
    [ "$(id -u)" = 0 ] || { echo "slurm-local.sh: cannot start: the daemons need root" >&2; exit 2; }
    id munge >/dev/null 2>&1 || { echo "slurm-local.sh: cannot start: no 'munge' user" >&2; exit 2; }
    mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/run" "$dir/log" || die "cannot make '$dir'"
    runuser -u munge -- test -x "$dir" ||
        die "user munge cannot enter '$dir' (a folder above it is closed to others)"
    # munged runs as munge and checks that no one else can write its folders
    chmod 755 "$dir"
    chmod 700 "$dir/munge"
    [ -f "$dir/munge/munge.key" ] || dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 2>/dev/null
    chmod 400 "$dir/munge/munge.key"
    chown -R munge:munge "$dir/munge"
    sock=$dir/munge/munge.socket
    detached runuser -u munge -- /usr/sbin/munged --force --socket="$sock" --key-file="$dir/munge/munge.key" \
        --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
        --seed-file="$dir/munge/munged.seed" || { stop; die "munged did not start: $(tail -3 "$dir/munge/munged.log" 2>/dev/null)"; }
    ln -sf "$dir/munge/munged.pid" "$dir/run/munged.pid"
    port=${SLURM_LOCAL_PORT:-$((20000 + ($$ % 10000) * 2))}
    while ! port_free $port || ! port_free $((port + 1)); do port=$((port + 2)); done
    host=$(hostname -s)
    mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
    cat >"$conf" <<EOF
ClusterName=local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
SlurmctldPort=$port
SlurmdPort=$((port + 1))
NodeName=$host CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    detached /usr/sbin/slurmctld -f "$conf" || { stop; die "slurmctld did not start: $(tail -3 "$dir/log/slurmctld.log")"; }
    detached /usr/sbin/slurmd -f "$conf" || { stop; die "slurmd did not start: $(tail -3 "$dir/log/slurmd.log")"; }
    n=0
    until SLURM_CONF=$conf sinfo -h -o %T 2>/dev/null | grep -qx idle; do
        n=$((n + 1))
        [ $n -lt 300 ] || { stop; die "the node is not idle after 60 s: $(tail -3 "$dir/log/slurmctld.log")"; }
        sleep 0.2
    done
    echo "export SLURM_CONF=$conf"
}

case $cmd in
start) start ;;
stop) stop ;;
*) die "usage: slurm-local.sh start|stop DIR" ;;
esac
