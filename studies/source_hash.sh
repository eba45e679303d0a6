#!/bin/sh
# The source part of the studies' cache key (Makefile, build/version.cpp):
# one hash of every source that computes a run -- solver/, every room but
# plot/ (which only draws finished runs), and analytic/ -- in a fixed order.
# Prints 16 hex digits.  Usage: sh studies/source_hash.sh [ROOT]
# (tests/test_layout.cpp checks that a change in any room moves it).
set -e
cd "${1:-.}"
files=$(find solver analytic -type f \( -name '*.cpp' -o -name '*.hpp' \) | grep -v '^solver/plot/' | LC_ALL=C sort)
[ -n "$files" ] || { echo "source_hash.sh: no sources under $(pwd)/solver and analytic" >&2; exit 1; }
if command -v sha1sum >/dev/null 2>&1; then hash="sha1sum"
elif command -v shasum >/dev/null 2>&1; then hash="shasum -a 1"
elif command -v openssl >/dev/null 2>&1; then hash="openssl sha1 -r"
else echo "source_hash.sh: no sha1sum, shasum or openssl to hash the sources with: install coreutils or openssl" >&2; exit 1
fi
# shellcheck disable=SC2086
cat $files | $hash | cut -c1-16
