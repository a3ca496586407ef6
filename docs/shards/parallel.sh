#!/usr/bin/env bash
# Renders SCENE in N shards on this machine with GNU parallel and merges them into OUT:
#
#   docs/shards/parallel.sh SCENE OUT N [povrs render options...]
#
# Each job renders one band (`--shard auto/N` takes its number from GNU parallel's
# PARALLEL_SEQ); `povrs merge` then joins the parts, and the result is byte for byte what
# one `povrs render SCENE -o OUT` with the same options writes. Set POVRS to the povrs
# binary when it is not on PATH, and JOBS to run fewer shards at a time (default: one per
# core).
set -euo pipefail
if (($# < 3)); then
    echo "usage: $0 SCENE OUT N [povrs render options...]" >&2
    exit 2
fi
scene=$1 out=$2 n=$3
shift 3
povrs=${POVRS:-povrs}
parts=$(mktemp -d "${TMPDIR:-/tmp}/povrs-parts.XXXXXX")
trap 'rm -rf "$parts"' EXIT
seq "$n" | parallel --halt now,fail=1 --jobs "${JOBS:-100%}" \
    "$povrs" render "$scene" --shard "auto/$n" -o "$parts/part-{}.png" -q "$@"
"$povrs" merge -o "$out" "$parts"/part-*.png
