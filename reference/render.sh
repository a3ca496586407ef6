#!/usr/bin/env bash
# Render the POV-Ray reference images listed in reference/manifest.txt.
#
# usage: reference/render.sh [--out DIR] [ID...]
#
#   --out DIR   write <id>.png into DIR (default: the reference/ folder itself)
#   ID...       render only these manifest entries (default: all of them)
#
# Every image is rendered single-threaded by POV-Ray 3.7 and then has its
# date/time and text chunks (tIME, tEXt, zTXt, iTXt) removed, so rendering the
# same entry twice gives byte-identical files. CI re-renders into a temporary
# folder and compares byte-wise with the committed references.
#
# This script installs nothing; it needs `povray` and `python3` on PATH.
set -euo pipefail

usage() {
    sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
}

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo_root=$(cd "$script_dir/.." && pwd)
manifest="$script_dir/manifest.txt"

out_dir="$script_dir"
wanted=()
while (($# > 0)); do
    case "$1" in
        --out)
            if (($# < 2)); then
                echo "render.sh: --out needs a directory" >&2
                exit 2
            fi
            out_dir=$2
            shift 2
            ;;
        --out=*)
            out_dir=${1#--out=}
            shift
            ;;
        -h | --help)
            usage
            exit 0
            ;;
        -*)
            echo "render.sh: unknown option '$1'" >&2
            usage >&2
            exit 2
            ;;
        *)
            wanted+=("$1")
            shift
            ;;
    esac
done

if ! command -v povray >/dev/null 2>&1; then
    echo "render.sh: 'povray' is not on PATH. Install POV-Ray 3.7 first," >&2
    echo "           e.g. 'apt-get install -y povray povray-includes' on Debian." >&2
    exit 1
fi
if ! command -v python3 >/dev/null 2>&1; then
    echo "render.sh: 'python3' is not on PATH (needed to strip PNG chunks)." >&2
    exit 1
fi

mkdir -p "$out_dir"
out_dir=$(cd "$out_dir" && pwd)

# POV-Ray's povray.conf only lets it write in the current directory and under
# /tmp, so each image is rendered into a scratch folder under /tmp and the
# stripped copy is written to the output folder afterwards.
work=$(mktemp -d /tmp/povrs-render.XXXXXX)
trap 'rm -rf "$work"' EXIT

# Copy a PNG, dropping the tIME, tEXt, zTXt and iTXt chunks. All other chunks
# are copied byte for byte (length, type, data and CRC); CRCs are checked.
strip_png() {
    python3 - "$1" "$2" <<'PY'
import os
import struct
import sys
import zlib

src, dst = sys.argv[1], sys.argv[2]
data = open(src, "rb").read()
signature = b"\x89PNG\r\n\x1a\n"
if data[:8] != signature:
    sys.exit(f"{src}: not a PNG file")
drop = {b"tIME", b"tEXt", b"zTXt", b"iTXt"}
out = [signature]
pos = 8
seen_end = False
while pos < len(data):
    if pos + 12 > len(data):
        sys.exit(f"{src}: truncated chunk header at byte {pos}")
    (length,) = struct.unpack(">I", data[pos:pos + 4])
    ctype = data[pos + 4:pos + 8]
    end = pos + 12 + length
    if end > len(data):
        sys.exit(f"{src}: truncated {ctype!r} chunk at byte {pos}")
    (crc,) = struct.unpack(">I", data[end - 4:end])
    if zlib.crc32(data[pos + 4:end - 4]) & 0xFFFFFFFF != crc:
        sys.exit(f"{src}: bad CRC in {ctype!r} chunk at byte {pos}")
    if ctype not in drop:
        out.append(data[pos:end])
    pos = end
    if ctype == b"IEND":
        seen_end = True
        break
if not seen_end:
    sys.exit(f"{src}: no IEND chunk")
tmp = dst + ".part"
with open(tmp, "wb") as f:
    f.write(b"".join(out))
os.replace(tmp, dst)
PY
}

# Read the manifest: id scene width height aa min_psnr min_within2 [clock].
ids=()
declare -A scene_of width_of height_of aa_of clock_of
line_no=0
while IFS= read -r line || [[ -n "$line" ]]; do
    line_no=$((line_no + 1))
    line=${line%%#*}
    read -r -a cols <<<"$line" || true
    ((${#cols[@]} == 0)) && continue
    if ((${#cols[@]} != 7 && ${#cols[@]} != 8)); then
        echo "render.sh: $manifest:$line_no: expected 7 or 8 columns, found ${#cols[@]}" >&2
        exit 1
    fi
    id=${cols[0]}
    if [[ -n "${scene_of[$id]+set}" ]]; then
        echo "render.sh: $manifest:$line_no: duplicate id '$id'" >&2
        exit 1
    fi
    if ! [[ ${cols[2]} =~ ^[1-9][0-9]*$ && ${cols[3]} =~ ^[1-9][0-9]*$ ]]; then
        echo "render.sh: $manifest:$line_no: bad size '${cols[2]} ${cols[3]}'" >&2
        exit 1
    fi
    if ! [[ ${cols[4]} == off || ${cols[4]} =~ ^0\.[0-9]+$ ]]; then
        echo "render.sh: $manifest:$line_no: aa must be 'off' or a threshold like 0.3, not '${cols[4]}'" >&2
        exit 1
    fi
    ids+=("$id")
    scene_of[$id]=${cols[1]}
    width_of[$id]=${cols[2]}
    height_of[$id]=${cols[3]}
    aa_of[$id]=${cols[4]}
    clock_of[$id]=${cols[7]:-}
done <"$manifest"

if ((${#wanted[@]} > 0)); then
    for id in "${wanted[@]}"; do
        if [[ -z "${scene_of[$id]+set}" ]]; then
            echo "render.sh: no entry '$id' in $manifest" >&2
            exit 1
        fi
    done
    ids=("${wanted[@]}")
fi

cd "$repo_root"
for id in "${ids[@]}"; do
    scene="scenes/${scene_of[$id]}"
    w=${width_of[$id]}
    h=${height_of[$id]}
    aa=${aa_of[$id]}
    if [[ ! -f "$scene" ]]; then
        echo "render.sh: $id: scene file $scene does not exist" >&2
        exit 1
    fi
    if [[ $aa == off ]]; then
        aa_opts=(-A)
    else
        aa_opts=("+A$aa" +R3)
    fi
    raw="$work/$id.png"
    # POV-Ray looks for image files in the current folder and the library paths, not
    # beside the scene: add the scene's folder as a library path.
    opts=("+I$scene" "+O$raw" "+W$w" "+H$h" "+L$(dirname "$scene")" -D -V -GA +WT1 +FN8 "${aa_opts[@]}")
    if [[ -n ${clock_of[$id]} ]]; then
        opts+=("+K${clock_of[$id]}")
    fi
    printf '%-20s %-28s %4sx%-4s aa %-4s ... ' "$id" "${scene_of[$id]}" "$w" "$h" "$aa"
    if ! povray "${opts[@]}" >"$work/$id.log" 2>&1 || [[ ! -s "$raw" ]]; then
        echo "FAILED"
        echo "render.sh: povray failed for '$id'; its messages (re-run without -GA):" >&2
        no_ga=()
        for o in "${opts[@]}"; do [[ $o == -GA ]] || no_ga+=("$o"); done
        povray "${no_ga[@]}" 2>&1 | sed -n '/\[Parsing/,$p' | sed '/^-----/,$d' >&2 || true
        exit 1
    fi
    strip_png "$raw" "$out_dir/$id.png"
    rm -f "$raw" "$work/$id.log"
    echo "ok"
done
echo "rendered ${#ids[@]} image(s) into $out_dir"
