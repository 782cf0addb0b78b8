#!/usr/bin/env bash
# Checks that directory trees A and B hold the same entries (files, directories, symbolic
# links) and that every file of A is byte for byte the same as its namesake in B (cmp).
# Entries whose name is one of EXCLUDED_NAME... are left out on both sides, wherever they are.
# Prints both listings (type, size, path) when they differ and the first differences of a
# file that differs; exit 0 if the trees are the same, 1 if not, 2 on a usage error.
# Usage: same_tree.sh A B [EXCLUDED_NAME...]
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: same_tree.sh A B [EXCLUDED_NAME...]" >&2; exit 2; }
a=$1 b=$2
shift 2
for d in "$a" "$b"; do
  [ -d "$d" ] || { echo "same_tree: '$d' is not a directory" >&2; exit 2; }
done

# find's test for the excluded names: ( -name X -o -name Y ) -prune -o ..., or nothing.
prune=()
for name in "$@"; do
  [ ${#prune[@]} -eq 0 ] || prune+=(-o)
  prune+=(-name "$name")
done
[ ${#prune[@]} -eq 0 ] || prune=('(' "${prune[@]}" ')' -prune -o)

# Lists "TYPE PATH" (f file, d directory, l link ...), sorted in the C locale.
listing() { find "$1" -mindepth 1 "${prune[@]}" -printf '%y %P\n' | LC_ALL=C sort; }
# The same with sizes, for people.
long_listing() { find "$1" -mindepth 1 "${prune[@]}" -printf '%y %10s %P\n' | LC_ALL=C sort -k3; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
listing "$a" >"$work/a"
listing "$b" >"$work/b"
if ! cmp -s "$work/a" "$work/b"; then
  echo "same_tree: the trees hold different entries (< only in $a, > only in $b):"
  diff "$work/a" "$work/b" | grep '^[<>]' || true
  echo "same_tree: $a:"
  long_listing "$a"
  echo "same_tree: $b:"
  long_listing "$b"
  exit 1
fi

files=0 differ=0
while read -r type path; do
  case "$type" in
    f)
      files=$((files + 1))
      if ! cmp -- "$a/$path" "$b/$path" >"$work/cmp" 2>&1; then
        differ=$((differ + 1))
        echo "same_tree: $path differs: $(cat "$work/cmp")"
        diff -- "$a/$path" "$b/$path" >"$work/diff" 2>&1 || true
        head -n 10 "$work/diff"
      fi
      ;;
    l)
      if [ "$(readlink -- "$a/$path")" != "$(readlink -- "$b/$path")" ]; then
        differ=$((differ + 1))
        echo "same_tree: link $path points elsewhere: $(readlink -- "$a/$path") vs $(readlink -- "$b/$path")"
      fi
      ;;
  esac
done <"$work/a"

long_listing "$a"
if [ $differ -gt 0 ]; then
  echo "same_tree: $differ of $files files differ between $a and $b"
  exit 1
fi
[ $files -gt 0 ] || { echo "same_tree: no file at all in $a"; exit 1; }
echo "same_tree: all $files files of $a and $b are identical${1:+ (left out: $*)}"
