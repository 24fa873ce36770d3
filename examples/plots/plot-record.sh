#!/usr/bin/env bash
# The thesis' plots of one recorded run (chapter 6), as PNGs in OUTDIR:
#   com.png          CoM x, y, z over time (Fig. 6.5)
#   orientation.png  base roll, pitch, yaw (Fig. 6.6)
#   hip-foot.png     hip-to-foot distance per leg with d_min, d_max (Fig. 6.7)
#   velocity.png     commanded against measured velocity (vel_rms)
#   footholds.png    LIP against terrain-adapted footholds (Fig. 6.3; records with Footholds)
#   map.png          the last elevation map: elevation, normal_z, score_binary (Fig. 2.2, 2.3;
#                    records with ElevationMap frames, needs map-score)
# plus the data: series.csv (frames report --series), footholds.csv, report.txt.
# Tools are taken from PATH (frames, map-score); gnuplot from Debian's gnuplot-nox (pngcairo).
# Usage: plot-record.sh RECORD OUTDIR
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: plot-record.sh RECORD OUTDIR" >&2
  exit 64
fi
record=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
for tool in frames gnuplot; do
  command -v "$tool" > /dev/null || { echo "plot-record.sh: $tool not found in PATH" >&2; exit 69; }
done
mkdir -p "$out"

frames report "$record" > "$out/report.txt"
frames report --series "$record" > "$out/series.csv"
# Leg names, in RobotModel order, from the series' hip_foot_LEG columns.
legs=$(head -n 1 "$out/series.csv" | tr ',' '\n' | sed -n 's/^hip_foot_//p' | tr '\n' ' ')
legs=${legs% }

plot() {  # plot SCRIPT DATA PNG; a plot without data (no robot model: no CoM) is skipped
  if ! gnuplot -e "data='$2'; out='$3'; legs='$legs'" "$here/$1" 2> "$out/gnuplot.err"; then
    echo "plot-record.sh: no $(basename "$3"): $(tail -n 1 "$out/gnuplot.err")" >&2
    rm -f "$3"
  fi
  rm -f "$out/gnuplot.err"
}
plot com.gp "$out/series.csv" "$out/com.png"
plot orientation.gp "$out/series.csv" "$out/orientation.png"
plot velocity.gp "$out/series.csv" "$out/velocity.png"
if [ -n "$legs" ]; then
  plot hip-foot.gp "$out/series.csv" "$out/hip-foot.png"
fi

# Footholds: per leg lip.x, lip.z, optimized.x, optimized.z.
fields=""
i=0
for leg in $legs; do
  for f in lip.x lip.z optimized.x optimized.z; do fields+="${fields:+,}legs[$i].$f"; done
  i=$((i + 1))
done
if [ -n "$fields" ]; then
  frames csv --type Footholds --fields "$fields" "$record" > "$out/footholds.csv"
  if [ "$(wc -l < "$out/footholds.csv")" -gt 1 ]; then
    plot footholds.gp "$out/footholds.csv" "$out/footholds.png"
  else
    echo "plot-record.sh: no Footholds frames in $record: no footholds.png" >&2
  fi
fi

# Map pictures: map-score draws the last scored map of the record's ElevationMap frames.
if frames select --type ElevationMap "$record" | frames --json stats | grep -q '"ElevationMap"'; then
  if command -v map-score > /dev/null; then
    frames select --type RobotModel,RobotState,ElevationMap "$record" \
      | map-score --png "$out/map.png" > /dev/null
  else
    echo "plot-record.sh: map-score not in PATH: no map.png" >&2
  fi
fi
echo "plot-record.sh: plots of $record in $out"
