#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for trying `--slurm` and for the tests that use it.
# Installs Debian's slurmctld, slurmd, slurm-client and munge (apt-get, as root), writes a
# slurm.conf for localhost, starts munged, slurmctld and slurmd, and waits until sinfo shows the
# node idle. Idempotent: does nothing when the node is already up.
set -euo pipefail

node_up() {
    pgrep -x munged >/dev/null && pgrep -x slurmctld >/dev/null && pgrep -x slurmd >/dev/null \
        && sinfo -h -N -o '%t' 2>/dev/null | grep -Eq '^(idle|mix|alloc)'
}

if node_up; then
    echo "slurm-localhost: node already up"
    exit 0
fi
if [ "$(id -u)" != 0 ]; then
    echo "slurm-localhost: must run as root (installs packages and starts daemons)" >&2
    exit 2
fi

if ! { command -v slurmctld && command -v slurmd && command -v sbatch && command -v munged; } >/dev/null 2>&1; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y slurmctld slurmd slurm-client munge
fi

# munge: the package creates the key; it must belong to munge and be owner-read-only.
if [ ! -s /etc/munge/munge.key ]; then
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown munge:munge /etc/munge/munge.key
chmod 400 /etc/munge/munge.key
mkdir -p /run/munge /var/log/munge /var/lib/munge
chown munge:munge /run/munge /var/log/munge /var/lib/munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    su -s /bin/sh munge -c /usr/sbin/munged
    for _ in $(seq 1 50); do
        munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break
        sleep 0.2
    done
fi

host=$(hostname)
cpus=$(nproc)
mem_mb=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 8 / 10 ))
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
cat > /etc/slurm/slurm.conf <<CONF
ClusterName=localhost
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MpiDefault=none
# backfill every second (default 30 s), so short arrays do not wait between waves of tasks
SchedulerParameters=bf_interval=1,sched_min_interval=0,batch_sched_delay=0
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd
for _ in $(seq 1 60); do
    if node_up; then
        echo "slurm-localhost: node $host idle ($cpus CPUs)"
        exit 0
    fi
    sleep 1
done
echo "slurm-localhost: node $host did not come up in 60 s; see /var/log/slurm/" >&2
sinfo >&2 || true
exit 1
