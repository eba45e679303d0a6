#!/bin/sh
# One line of a study's job list (build/study_X --emit-jobs FILE): run the
# scene as `unifsi run` does, then give the result the study's cache key, as
# the study's own Runner does after a run it made.  Run from the top folder.
#   usage: sh studies/run_job.sh UNIFSI SCENE OUT_DIR KEY_FILE
# A run that diverged is a result the studies report (summary.json holds
# "diverged"); one that failed otherwise gets no key: --collect lists it.
unifsi=$1 scene=$2 out=$3 key=$4
# Already done (this key, and a summary): nothing to do, so that a job list
# sent again (Slurm after a time limit, parallel --resume) redoes only the rest.
if cmp -s "$key" "$out/cache-key" && [ -f "$out/summary.json" ]; then
    echo "run_job.sh: $out is up to date" >&2
    exit 0
fi
"$unifsi" run "$scene" --out "$out" --quiet
rc=$?
if [ "$rc" -eq 0 ] || { [ "$rc" -eq 1 ] && grep -q '"diverged"' "$out/summary.json" 2>/dev/null; }; then
    cp "$key" "$out/cache-key.tmp" && mv "$out/cache-key.tmp" "$out/cache-key" && exit 0
fi
echo "run_job.sh: $scene failed (exit status $rc): no cache key written" >&2
exit "$rc"
