#!/usr/bin/env bash
# Renders a fixed set of scenes with POV-Ray and with povrs at the same size, anti-aliasing
# and thread count, several runs each, and prints median wall times, the ratio
# povrs / POV-Ray, povrs's rays per second and the peak memory of both.
#
#   benches/vs_povray.sh [--runs N] [--threads N] [--quick] [--scaling]
#
# The PSNR column compares the last two images, so a speed-up that changed the picture
# shows. A second table compares the parse times alone, as each renderer reports them
# (POV-Ray's "Parse Time", povrs's "parse" figure), for the scenes whose cost is parsing. --scaling also times both with one thread and prints their speed-ups, and whether
# povrs's two images are byte-identical.
#
# Needs `povray` on PATH (Debian: apt-get install -y povray povray-includes) and GNU time
# (/usr/bin/time). Builds povrs in release mode first. --quick uses smaller images and
# one run, to check the script itself.
set -euo pipefail

runs=3
threads=2
quick=false
scaling=false
while (($#)); do
    case $1 in
        --runs) runs=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        --quick) quick=true; runs=1; shift ;;
        --scaling) scaling=true; shift ;;
        *) echo "usage: $0 [--runs N] [--threads N] [--quick] [--scaling]" >&2; exit 2 ;;
    esac
done

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
command -v povray >/dev/null || { echo "povray is not on PATH" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "GNU time (/usr/bin/time) is needed" >&2; exit 1; }
cargo build --release --quiet
povrs="$root/target/release/povrs"

# POV-Ray only reads and writes in permitted folders (/etc/povray/3.7/povray.conf): work
# in a scratch folder under /tmp.
work=$(mktemp -d /tmp/povrs-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r scenes "$work/"
cp benches/macro-calls.pov benches/csg-field.pov benches/layered-textures.pov benches/mirrors-glass.pov "$work/"
"$povrs" generate --triangles 1000000 -o "$work/mesh-1m.pov" >/dev/null
"$povrs" generate --spheres 1000 -o "$work/spheres-1000.pov" >/dev/null

# name | scene (relative to $work) | width | height | aa (off or threshold)
if $quick; then
    big_w=320; big_h=180; mesh_w=320; mesh_h=180
else
    big_w=1920; big_h=1080; mesh_w=1280; mesh_h=720
fi
cases=(
    "lecture-phong-10|scenes/lecture/phong-10.pov|$big_w|$big_h|0.3"
    "lecture-specular-0.5|scenes/lecture/specular-0.5.pov|$big_w|$big_h|0.3"
    "bunny-smooth|scenes/bunny/bunny-smooth.pov|$big_w|$big_h|off"
    "mesh2-1M|mesh-1m.pov|$mesh_w|$mesh_h|0.3"
    "spheres-1000|spheres-1000.pov|$big_w|$big_h|off"
    "bumped-earth|scenes/maps/bumped-earth.pov|$big_w|$big_h|0.3"
    # 400 differences and intersections of boxes, spheres, cylinders and planes on a plane.
    "csg-field-400|csg-field.pov|$big_w|$big_h|off"
    # 48 balls and a floor with three layers of turbulent patterns or a texture_map each.
    "layered-textures|layered-textures.pov|$big_w|$big_h|0.3"
    # Mirrors, glass balls and a glass slab, with a 5x5 adaptive area light.
    "mirrors-glass|mirrors-glass.pov|$big_w|$big_h|0.3"
    # Parsing: 100,000 macro calls in a #while loop, a tiny image.
    "macro-calls-100k|macro-calls.pov|160|120|off"
)

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

# Each *_run prints "seconds KiB", or nothing (and the reason on stderr) when the render
# failed; the caller stops then.
# povrs's wall time (s) and peak memory (KiB) for one render of case "$@" at $1 threads;
# also leaves its image in $work/povrs-$1.png and its rays/s figure in $work/rays.
povrs_run() {
    local n=$1 scene=$2 w=$3 h=$4; shift 4
    local out
    out=$( cd "$work" && /usr/bin/time -f 'TIME %e %M' "$povrs" render "$scene" -o "$work/povrs-$n.png" \
        -W "$w" -H "$h" "$@" --threads "$n" -v 2>&1 ) || { echo "povrs failed on $scene:" >&2; echo "$out" >&2; exit 1; }
    grep -Eo 'Rays/second: *[0-9.]+ *[kMG]?rays/s' <<<"$out" | head -1 | sed 's/Rays\/second: *//' >"$work/rays" || true
    grep '^TIME' <<<"$out" | awk '{print $2, $3}'
}

# POV-Ray's wall time (s) and peak memory (KiB) for one render at $1 threads; its image
# goes to $work/pov.png.
pov_run() {
    local n=$1 scene=$2 w=$3 h=$4; shift 4
    local out
    rm -f "$work/pov.png"
    # +L: POV-Ray looks for image files beside the scene only when told to.
    out=$( cd "$work" && /usr/bin/time -f 'TIME %e %M' povray "+I$scene" "+L$(dirname "$scene")" \
        "+O$work/pov.png" "+W$w" "+H$h" "$@" -D -V -GA "+WT$n" 2>&1 >/dev/null ) || true
    [[ -s $work/pov.png ]] || { echo "POV-Ray failed on $scene:" >&2; echo "$out" >&2; exit 1; }
    grep '^TIME' <<<"$out" | awk '{print $2, $3}'
}

printf '%-20s %10s %4s %10s %10s %7s %14s %8s %8s %9s\n' \
    scene size aa "POV-Ray s" "povrs s" ratio "povrs rays/s" "POV MB" "povrs MB" "PSNR dB"
scaling_rows=()
for c in "${cases[@]}"; do
    IFS='|' read -r name scene w h aa <<<"$c"
    if [[ $aa == off ]]; then pov_aa=(-A); rs_aa=(); else pov_aa=("+A$aa" +R3); rs_aa=(--antialias "$aa"); fi
    pov_times=(); rs_times=(); one_times=(); pov_one_times=(); pov_mem=0; rs_mem=0; rays=0
    for ((i = 0; i < runs; i++)); do
        read -r t m < <(pov_run "$threads" "$scene" "$w" "$h" "${pov_aa[@]}")
        [[ -n $t ]] || exit 1
        pov_times+=("$t"); pov_mem=$(( m > pov_mem ? m : pov_mem ))
        read -r t m < <(povrs_run "$threads" "$scene" "$w" "$h" "${rs_aa[@]}")
        [[ -n $t ]] || exit 1
        rs_times+=("$t"); rs_mem=$(( m > rs_mem ? m : rs_mem )); rays=$(cat "$work/rays")
        if $scaling; then
            read -r t m < <(povrs_run 1 "$scene" "$w" "$h" "${rs_aa[@]}")
            [[ -n $t ]] || exit 1
            one_times+=("$t")
            read -r t m < <(pov_run 1 "$scene" "$w" "$h" "${pov_aa[@]}")
            [[ -n $t ]] || exit 1
            pov_one_times+=("$t")
        fi
    done
    pt=$(printf '%s\n' "${pov_times[@]}" | median)
    rt=$(printf '%s\n' "${rs_times[@]}" | median)
    ratio=$(awk -v a="$rt" -v b="$pt" 'BEGIN { printf "%.3f", (b > 0) ? a / b : 0 }')
    psnr=$("$povrs" compare "$work/pov.png" "$work/povrs-$threads.png" | awk '/^PSNR/ { print $2 }')
    speedup() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2fx", (b > 0) ? a / b : 0 }'; }
    printf '%-20s %10s %4s %10.2f %10.2f %7s %14s %8d %8d %9s\n' \
        "$name" "${w}x$h" "$aa" "$pt" "$rt" "$ratio" "${rays:--}" $((pov_mem / 1024)) $((rs_mem / 1024)) "$psnr"
    if $scaling; then
        ot=$(printf '%s\n' "${one_times[@]}" | median)
        pot=$(printf '%s\n' "${pov_one_times[@]}" | median)
        same=identical; cmp -s "$work/povrs-1.png" "$work/povrs-$threads.png" || same=DIFFERENT
        scaling_rows+=("$(printf '%-20s %9.2f %9.2f %9s %9.2f %9.2f %9s   %s' "$name" "$ot" "$rt" \
            "$(speedup "$ot" "$rt")" "$pot" "$pt" "$(speedup "$pot" "$pt")" "$same")")
    fi
done
echo "medians of $runs run(s), $threads thread(s) each, $(nproc) cores, $(date -u +%Y-%m-%d)"

if $scaling; then
    echo
    printf '%-20s %9s %9s %9s %9s %9s %9s   %s\n' scene "povrs 1" "povrs $threads" speed-up \
        "POV 1" "POV $threads" speed-up "povrs images"
    printf '%s\n' "${scaling_rows[@]}"
fi

# Parse time alone (s): POV-Ray's own "Parse Time" statistic, and the parse figure povrs
# prints after writing the image.
pov_parse() {
    ( cd "$work" && povray "+I$1" "+O$work/pov-parse.png" +W160 +H120 -A -D -V "+WT$threads" 2>&1 >/dev/null ) |
        sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' | head -1 || true
}
povrs_parse() {
    ( cd "$work" && "$povrs" render "$1" -o "$work/povrs-parse.png" -W 160 -H 120 --threads "$threads" 2>&1 ) |
        sed -n 's/.*, parse \([0-9.]*\)s,.*/\1/p' | head -1 || true
}
# name | scene (relative to $work)
parse_cases=(
    # 100,000 macro calls in a #while loop: the token layer and the macro machinery.
    "macro-calls-100k|macro-calls.pov"
)
echo
printf '%-20s %12s %12s %7s\n' scene "POV-Ray parse" "povrs parse" ratio
for c in "${parse_cases[@]}"; do
    IFS='|' read -r name scene <<<"$c"
    pov_times=(); rs_times=()
    for ((i = 0; i < runs; i++)); do
        t=$(pov_parse "$scene"); [[ -n $t ]] || { echo "no POV-Ray parse time for $scene" >&2; exit 1; }
        pov_times+=("$t")
        t=$(povrs_parse "$scene"); [[ -n $t ]] || { echo "no povrs parse time for $scene" >&2; exit 1; }
        rs_times+=("$t")
    done
    pt=$(printf '%s\n' "${pov_times[@]}" | median)
    rt=$(printf '%s\n' "${rs_times[@]}" | median)
    ratio=$(awk -v a="$rt" -v b="$pt" 'BEGIN { printf "%.3f", (b > 0) ? a / b : 0 }')
    printf '%-20s %12.3f %12.3f %7s\n' "$name" "$pt" "$rt" "$ratio"
done
echo "parse times: medians of $runs run(s), seconds"
