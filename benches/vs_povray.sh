#!/usr/bin/env bash
# Renders a fixed set of scenes with POV-Ray and with povrs at the same size, anti-aliasing
# and thread count, several runs each, and prints median wall times, the ratio
# povrs / POV-Ray, povrs's rays per second and the peak memory of both.
#
#   benches/vs_povray.sh [--runs N] [--threads N] [--quick]
#
# Needs `povray` on PATH (Debian: apt-get install -y povray povray-includes) and GNU time
# (/usr/bin/time). Builds povrs in release mode first. --quick uses smaller images and
# one run, to check the script itself.
set -euo pipefail

runs=3
threads=2
quick=false
while (($#)); do
    case $1 in
        --runs) runs=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        --quick) quick=true; runs=1; shift ;;
        *) echo "usage: $0 [--runs N] [--threads N] [--quick]" >&2; exit 2 ;;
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
)
# The bumped, image-mapped scene joins when textures are supported.
if [[ -f scenes/lecture/planisphere.pov ]]; then
    cases+=("planisphere|scenes/lecture/planisphere.pov|$big_w|$big_h|0.3")
fi

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

printf '%-22s %11s %4s %10s %10s %7s %12s %10s %10s\n' \
    scene size aa "POV-Ray s" "povrs s" ratio "povrs rays/s" "POV MB" "povrs MB"
for c in "${cases[@]}"; do
    IFS='|' read -r name scene w h aa <<<"$c"
    if [[ $aa == off ]]; then pov_aa=(-A); rs_aa=(); else pov_aa=("+A$aa" +R3); rs_aa=(--antialias "$aa"); fi
    pov_times=(); rs_times=(); pov_mem=0; rs_mem=0; rays=0
    for ((i = 0; i < runs; i++)); do
        out=$( cd "$work" && /usr/bin/time -f '%e %M' povray "+I$scene" "+O$work/pov.png" "+W$w" "+H$h" \
            "${pov_aa[@]}" -D -V -GA "+WT$threads" 2>&1 >/dev/null | tail -1 )
        pov_times+=("${out% *}"); pov_mem=$(( ${out#* } > pov_mem ? ${out#* } : pov_mem ))
        out=$( cd "$work" && /usr/bin/time -f 'TIME %e %M' "$povrs" render "$scene" -o "$work/povrs.png" \
            -W "$w" -H "$h" "${rs_aa[@]}" --threads "$threads" -v 2>&1 )
        t=$(grep '^TIME' <<<"$out")
        rs_times+=("$(awk '{print $2}' <<<"$t")")
        m=$(awk '{print $3}' <<<"$t"); rs_mem=$(( m > rs_mem ? m : rs_mem ))
        rays=$(grep -Eo 'Rays/second: *[0-9.]+ *[kMG]?rays/s' <<<"$out" | head -1 | sed 's/Rays\/second: *//' || true)
    done
    pt=$(printf '%s\n' "${pov_times[@]}" | median)
    rt=$(printf '%s\n' "${rs_times[@]}" | median)
    ratio=$(awk -v a="$rt" -v b="$pt" 'BEGIN { printf "%.3f", (b > 0) ? a / b : 0 }')
    printf '%-22s %11s %4s %10.2f %10.2f %7s %12s %10d %10d\n' \
        "$name" "${w}x$h" "$aa" "$pt" "$rt" "$ratio" "${rays:--}" $((pov_mem / 1024)) $((rs_mem / 1024))
done
echo "medians of $runs run(s), $threads thread(s) each, $(nproc) cores, $(date -u +%Y-%m-%d)"
