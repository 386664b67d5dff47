#!/usr/bin/env bash
# What partial contact costs the steady solver: `hdisim steady` on a config as it is
# (contact, adhesion and friction on) and with the three turned off (the same slider,
# grid and suspension on its air bearing alone), one solver thread, plots off; the
# minimum over N runs (default 3) of the solve time the command reports and of the
# process's CPU time, and their ratios (issue 6's target: at most 2).
#   bench/steady_contact_cost.sh [CONFIG] [N] [HDISIM] [--set KEY=VALUE]...
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-configs/femto_mtp.toml}
runs=${2:-3}
hdisim=${3:-build/bin/hdisim}
shift $(($# < 3 ? $# : 3))
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
off=(--set 'contact.model="none"' --set 'adhesion.model="none"' --set 'friction.model="none"')
declare -A best_solve best_cpu
for k in $(seq "$runs"); do
  for mode in contact none; do
    extra=()
    [[ $mode == none ]] && extra=("${off[@]}")
    /usr/bin/time -f "%U %S" -o "$out/time" "$hdisim" steady "$config" -o "$out/$mode" \
      --set output.plots=false --set solver.threads=1 "${extra[@]}" "$@" >"$out/log" 2>&1 ||
      { cat "$out/log"; exit 1; }
    solve=$(sed -n 's/.*converged after .*), \([0-9.]*\) s$/\1/p' "$out/log")
    cpu=$(awk '{ printf "%.2f", $1 + $2 }' "$out/time")
    iters=$(sed -n 's/.*converged after \(.*\)), .*/\1)/p' "$out/log")
    echo "run $k, $mode: solve $solve s, CPU $cpu s ($iters)"
    best_solve[$mode]=$(awk -v a="$solve" -v b="${best_solve[$mode]:-1e9}" 'BEGIN { print (a < b) ? a : b }')
    best_cpu[$mode]=$(awk -v a="$cpu" -v b="${best_cpu[$mode]:-1e9}" 'BEGIN { print (a < b) ? a : b }')
  done
done
awk -v sc="${best_solve[contact]}" -v sn="${best_solve[none]}" -v cc="${best_cpu[contact]}" \
  -v cn="${best_cpu[none]}" -v n="$runs" 'BEGIN {
    printf "min of %d: solve %.2f s in contact, %.2f s without (ratio %.2f); CPU %.2f s, %.2f s (ratio %.2f)\n",
           n, sc, sn, sc / sn, cc, cn, cc / cn }'
