#!/usr/bin/env bash
# Fault injection (make faults): kill -9 at random moments of a run and of a
# study, N trials each, and check after every kill what the README promises:
#   - every result file is whole or absent, and the set is one run's: either no
#     summary.json, or a summary.json whose probes.csv and fields.csv are whole
#     and agree with a reference run of the same scene;
#   - no temporary file survives the next run, and that rerun succeeds;
#   - a study resumes from its cache, never serves a half run, and leaves no
#     child still writing.
# Prints "N passed, N failed" last; exit status 1 if any check failed.
set -u
cd "$(dirname "$0")/.."
N=${1:-20}
B=build/unifsi
W=$(mktemp -d /tmp/unifsi-faults.XXXXXX)
pass=0 fail=0 hits=0 shits=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAILED: $*"; }

# A run of about 1.5 s whose files are large enough to be caught mid-write.
SCENE=studies/scenes/beam20x5.json
SETS=(--set mesh.nx=80 --set mesh.ny=20 --set time.end=0.3 --set output.probe_every=1)
$B run $SCENE "${SETS[@]}" --quiet --out "$W/reference" || { echo "reference run failed"; exit 1; }
# The old result set a rerun must not mix with: another scene's.
$B run $SCENE --set mesh.nx=20 --set mesh.ny=5 --set time.end=0.05 --quiet --out "$W/old" || exit 1

check_dir() {  # $1: directory after a kill
    local d=$1
    # A summary.json stands beside the files of its own run: the new one, or
    # the old set untouched (killed before the run removed it).
    if [ -f "$d/summary.json" ]; then
        { cmp -s "$d/probes.csv" "$W/reference/probes.csv" && cmp -s "$d/fields.csv" "$W/reference/fields.csv"; } ||
        { cmp -s "$d/summary.json" "$W/old/summary.json" && cmp -s "$d/probes.csv" "$W/old/probes.csv" \
              && cmp -s "$d/fields.csv" "$W/old/fields.csv"; } ||
            { bad "$d: summary.json beside probes/fields of another run"; return; }
    fi
    for f in probes.csv fields.csv; do
        if [ -f "$d/$f" ] && ! cmp -s "$d/$f" "$W/reference/$f" && ! cmp -s "$d/$f" "$W/old/$f"; then
            bad "$d/$f is neither the new nor the old file (torn)"; return
        fi
    done
    ok
}

for i in $(seq 1 "$N"); do
    d="$W/run$i"
    rm -rf "$d"; cp -r "$W/old" "$d"; rm -f "$d/.unifsi.lock"
    $B run $SCENE "${SETS[@]}" --quiet --out "$d" &
    pid=$!
    sleep "$(awk -v s=$RANDOM 'BEGIN { srand(s); printf "%.3f", rand() * 1.2 }')"
    kill -9 $pid 2>/dev/null && hits=$((hits + 1)); wait $pid 2>/dev/null
    check_dir "$d"
    # The rerun succeeds and leaves no temporary file.
    if $B run $SCENE "${SETS[@]}" --quiet --out "$d" && cmp -s "$d/probes.csv" "$W/reference/probes.csv" \
        && [ -z "$(find "$d" -name '*.tmp[0-9]*')" ]; then ok; else bad "rerun $i"; fi
done

# Two runs into one directory at once: the second is refused (exit 3), the first's set is whole.
$B run $SCENE "${SETS[@]}" --quiet --out "$W/both" & p1=$!
sleep 0.3
$B run $SCENE "${SETS[@]}" --quiet --out "$W/both" 2>/dev/null; rc=$?
wait $p1; rc1=$?
[ $rc = 3 ] && [ $rc1 = 0 ] && cmp -s "$W/both/probes.csv" "$W/reference/probes.csv" && ok || bad "concurrent runs: second exit $rc, first $rc1"

# A full disk (a 16 kB tmpfs; root only): exit status 3, and no file half written.
if mkdir -p "$W/full" && mount -t tmpfs -o size=16k tmpfs "$W/full" 2>/dev/null; then
    $B run $SCENE "${SETS[@]}" --quiet --out "$W/full/r" 2>/dev/null; rc=$?
    left=$(find "$W/full/r" -type f ! -name .unifsi.lock | wc -l)
    umount "$W/full"
    [ $rc = 3 ] && [ "$left" = 0 ] && ok || bad "disk full: exit $rc, $left files left"
else
    echo "faults: skipped the full-disk check (cannot mount a tmpfs here)"
fi

# A study (the quick beam study, 2 runs at a time), killed and resumed.
S="$W/study"
build/study_beam --quick --jobs 2 --out "$S/ref" > /dev/null 2>&1 || { echo "reference study failed"; exit 1; }
for i in $(seq 1 "$N"); do
    rm -rf "$S/s"
    # A part of its cache from an earlier interrupted pass (trial > 1).
    [ "$i" -gt 1 ] && [ -d "$S/keep" ] && cp -r "$S/keep" "$S/s"
    build/study_beam --quick --jobs 2 --out "$S/s" > /dev/null 2>&1 &
    pid=$!
    sleep "$(awk -v s=$RANDOM 'BEGIN { srand(s); printf "%.3f", rand() * 0.5 }')"
    kill -9 $pid 2>/dev/null && shits=$((shits + 1)); wait $pid 2>/dev/null
    sleep 0.2
    # No child of the killed study still running.
    if pgrep -f "study_beam --quick --jobs 2 --out $S/s" > /dev/null; then bad "study $i: a child survived"; else ok; fi
    rm -rf "$S/keep"; cp -r "$S/s" "$S/keep" 2>/dev/null
    # Resumed: the same tables as the uninterrupted study, every cached run whole.
    if build/study_beam --quick --jobs 2 --out "$S/s" > /dev/null 2>&1 && cmp -s "$S/s/table2.csv" "$S/ref/table2.csv" \
        && cmp -s "$S/s/table2_extended.csv" "$S/ref/table2_extended.csv" \
        && [ -z "$(find "$S/s" -name '*.tmp[0-9]*')" ]; then ok; else bad "study $i: the resumed study differs"; fi
done
rm -rf "$W"
echo "faults: $N kill trials of a run ($hits killed while running) and $N of a study ($shits killed while running)"
echo "$pass passed, $fail failed"
[ $fail = 0 ]
