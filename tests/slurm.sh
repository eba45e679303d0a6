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

# A folder whose name holds quotes, $(), backquotes and spaces (issue 39): the
# array's runs land in it and nothing its name spells is executed.
odd="$b/test-slurm-odd q'uo\"te \$(touch $w/PWNED1) \`touch $w/PWNED2\` x"
rm -rf "$odd" "$b/test-slurm-odd.txt" "$b/test-slurm-odd.txt.d" "$w/PWNED1" "$w/PWNED2"
ex="$b/exercises/05-stability"
"$ex" --quick --out "$odd" --emit-jobs "$b/test-slurm-odd.txt" >/dev/null 2>&1 || fail "05-stability --emit-jobs into the odd folder"
m=$(wc -l < "$b/test-slurm-odd.txt")
sbatch --wait --array=1-"$m" --chdir="$top" --output="$w/log/odd-%a.out" studies/slurm_jobs.sh "$b/test-slurm-odd.txt" >/dev/null \
    || fail "the odd folder's job array failed: $(cat "$w"/log/odd-*.out 2>/dev/null | head -5)"
[ -e "$w/PWNED1" ] || [ -e "$w/PWNED2" ] && fail "a job line executed what the folder's name spells"
"$ex" --quick --out "$odd" --collect >/dev/null 2>&1 || fail "--collect found the odd folder's runs missing"
echo "test-slurm: passed: $n runs as a Slurm job array on $host ($(sinfo -V)), resumed (all $n skipped the second time), collected; the tables equal the study's own runs; $m runs into a folder named with quotes, \$(), backquotes and spaces landed there and ran nothing the name spells"
