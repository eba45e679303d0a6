#!/bin/sh
# make test-slurm: studies/slurm_jobs.sh on a single-node Slurm started here
# (munge, slurmctld and slurmd of Debian's slurm-wlm, as root, their state in
# BUILD/slurm/, stopped at the end).  The quick cylinder study as a job array,
# sent twice (the second time every task finds its run done: resumable), then
# --collect, whose tables must equal, byte for byte, those of the study
# running its own runs.  Run from the top folder:  sh tests/slurm.sh BUILD
set -u
name=test-slurm sub=slurm
. tests/job_list_check.sh  # b, top, w=$top/$b/$sub
for c in munged slurmctld slurmd sbatch sinfo; do command -v $c >/dev/null 2>&1 || [ -x /usr/sbin/$c ] || fail "no $c (Debian: slurm-wlm, munge)"; done
rm -rf "$w" && mkdir -p "$w/state" "$w/spool" "$w/log" || fail "cannot make $w"

# munge: the authentication every Slurm message carries.
if ! pgrep -x munged >/dev/null 2>&1; then
    mkdir -p /run/munge && chown munge:munge /run/munge
    runuser -u munge -- /usr/sbin/munged || fail "munged did not start"
fi
munge -n | unmunge >/dev/null 2>&1 || fail "munge does not authenticate (munge -n | unmunge)"

host=$(hostname -s)
cat > "$w/slurm.conf" <<CONF
ClusterName=unifsi-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$w/state
SlurmdSpoolDir=$w/spool
SlurmctldPidFile=$w/slurmctld.pid
SlurmdPidFile=$w/slurmd.pid
SlurmctldLogFile=$w/log/slurmctld.log
SlurmdLogFile=$w/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$w/slurm.conf"
stop() {
    for d in slurmd slurmctld; do [ -f "$w/$d.pid" ] && kill "$(cat "$w/$d.pid")" 2>/dev/null; done
}
trap stop EXIT
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start (log: $w/log/slurmctld.log)"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start (log: $w/log/slurmd.log)"
i=0
until sinfo -h -o %t 2>/dev/null | grep -q idle; do
    i=$((i + 1))
    [ $i -le 30 ] || fail "the node did not come up in 30 s (sinfo: $(sinfo 2>&1 | tr '\n' ' '))"
    sleep 1
done

emit_jobs test-slurm
for pass in 1 2; do
    sbatch --wait --array=1-"$n" --chdir="$top" --output="$w/log/pass$pass-%a.out" studies/slurm_jobs.sh "$list" >/dev/null \
        || fail "the job array (pass $pass) failed: $(cat "$w"/log/pass$pass-*.out 2>/dev/null | head -5)"
done
skipped=$(grep -l "is up to date" "$w"/log/pass2-*.out 2>/dev/null | wc -l)
[ "$skipped" -eq "$n" ] || fail "pass 2 redid runs: $skipped of $n tasks found theirs up to date"
collect_and_compare test-slurm Slurm
echo "test-slurm: passed: $n runs as a Slurm job array on $host ($(sinfo -V)), resumed (all $n skipped the second time), collected; the tables equal the study's own runs"
