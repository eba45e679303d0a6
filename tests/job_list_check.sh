# The part of make test-slurm and make test-sshlogin that is the same: sourced
# by tests/slurm.sh and tests/sshlogin.sh (from the top folder, the build
# folder their first argument) after they set name (for messages) and sub;
# sets b (the build folder), top, and w = $top/$b/$sub (the test's own folder).
# emit_jobs TAG: the quick cylinder study's runs as a job list $b/TAG.txt (its
# outputs in $b/TAG), refused by --collect before any run; sets list and n.
# collect_and_compare TAG WHERE: --collect, then the study's own runs into
# $b/TAG-self and the tables compared byte for byte.
b=${1:-build}
top=$(pwd)
w=$top/$b/$sub
fail() { echo "$name: FAILED: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || fail "starts daemons of its own: run it as root"
emit_jobs() {
    list=$b/$1.txt
    rm -rf "$b/$1" "$b/$1-self" "$list" "$list.d"
    "$b/study_cylinder" --quick --out "$b/$1" --emit-jobs "$list" 2>/dev/null || fail "study_cylinder --emit-jobs"
    n=$(wc -l < "$list")
    [ "$n" -gt 0 ] || fail "an empty job list"
    "$b/study_cylinder" --quick --out "$b/$1" --collect >/dev/null 2>&1 && fail "--collect before any run succeeded"
    return 0
}
collect_and_compare() {
    "$b/study_cylinder" --quick --out "$b/$1" --collect >/dev/null 2>&1 || fail "--collect after the $2 runs"
    "$b/study_cylinder" --quick --out "$b/$1-self" >/dev/null 2>&1 || fail "the study's own runs"
    for f in convergence.csv interface.csv profiles_45deg.csv convergence.md README.md; do
        cmp -s "$b/$1/$f" "$b/$1-self/$f" || fail "$f differs between the $2 runs and the study's own"
    done
}
