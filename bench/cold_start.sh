#!/usr/bin/env bash
# Time to first image: the wall time of a whole `clraster render SCENE -o
# out.png` process, in three states of the caches, and of glref (llvmpipe)
# the same way:
#   cold      every cache empty: a new HOME (so clraster's program cache,
#             PoCL's kernel cache and Mesa's shader cache are empty) and no
#             shared cache (CLRASTER_SHARED_CACHE_DIR=off);
#   new-user  a new HOME, with the machine's shared cache filled beforehand by
#             `clraster warm` (what scripts/setup.sh does at install);
#   warm      the cold run's HOME again (its own caches filled by the cold run).
# Rounds alternate scenes and tools, so a shared machine's load falls on all
# alike. Prints every run, then the medians per scene, and the ratios to
# glref's cold run (cold, new-user) and warm run (warm).
# Usage: bench/cold_start.sh [-n ROUNDS] [-g GLREF] CLRASTER SCENE...
set -euo pipefail
rounds=3 glref=""
while getopts "n:g:" opt; do
  case $opt in
    n) rounds=$OPTARG ;;
    g) glref=$OPTARG ;;
    *) echo "usage: $0 [-n ROUNDS] [-g GLREF] CLRASTER SCENE..." >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || { echo "usage: $0 [-n ROUNDS] [-g GLREF] CLRASTER SCENE..." >&2; exit 2; }
clraster=$(realpath "$1"); shift
scenes=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "host: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) CPUs; $(uptime | sed 's/.*load/load/')"

# Seconds of wall time of "$@" with HOME=$1 and the shared cache $2 ("off": none).
timed() {
  local home=$1 shared=$2; shift 2
  local t0 t1
  t0=$(date +%s.%N)
  env -u XDG_CACHE_HOME -u CLRASTER_CACHE_DIR -u POCL_CACHE_DIR -u POCL_KERNEL_CACHE HOME="$home" \
    CLRASTER_SHARED_CACHE_DIR="$shared" "$@" > "$home.log" 2>&1 || { cat "$home.log" >&2; return 1; }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}

# The shared cache of each scene, filled once (untimed) from empty caches.
shared="$work/shared"
mkdir -p "$work/warm-home"
for scene in "${scenes[@]}"; do
  env -u XDG_CACHE_HOME -u CLRASTER_CACHE_DIR HOME="$work/warm-home" CLRASTER_SHARED_CACHE_DIR=off \
    "$clraster" warm --cache-dir "$shared" "$scene" > /dev/null
done

for ((r = 0; r < rounds; r++)); do
  for scene in "${scenes[@]}"; do
    name=$(basename "$scene" .json)
    h=$(mktemp -d "$work/home.XXXX")
    cold=$(timed "$h" off "$clraster" render "$scene" -o "$work/out.png")
    warm=$(timed "$h" off "$clraster" render "$scene" -o "$work/out.png")
    n=$(mktemp -d "$work/home.XXXX")
    new_user=$(timed "$n" "$shared" "$clraster" render "$scene" -o "$work/out.png")
    echo "clraster $name cold $cold new-user $new_user warm $warm"
    rm -rf "$h" "$n"
    if [ -n "$glref" ]; then
      g=$(mktemp -d "$work/home.XXXX")
      gcold=$(timed "$g" off "$glref" "$scene" -o "$work/glref.png")
      gwarm=$(timed "$g" off "$glref" "$scene" -o "$work/glref.png")
      echo "glref $name cold $gcold new-user $gcold warm $gwarm"
      rm -rf "$g"
    fi
  done
done | tee "$work/runs"

echo "medians (s) and ratios clraster / glref (cold and new-user against glref cold, warm against glref warm):"
python3 - "$work/runs" << 'EOF'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    f = line.split()
    runs.setdefault((f[0], f[1]), []).append({f[i]: float(f[i + 1]) for i in range(2, len(f), 2)})
med = {k: {c: statistics.median(r[c] for r in v) for c in ("cold", "new-user", "warm")} for k, v in runs.items()}
print("| scene | clraster cold | new user | warm | llvmpipe cold | warm | ratio cold | new user | warm |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for (tool, scene), m in sorted(med.items()):
    if tool != "clraster":
        continue
    g = med.get(("glref", scene))
    row = [scene, f"{m['cold']:.1f} s", f"{m['new-user']:.2f} s", f"{m['warm']:.2f} s"]
    if g:
        row += [f"{g['cold']:.2f} s", f"{g['warm']:.2f} s", f"{m['cold'] / g['cold']:.1f}x",
                f"{m['new-user'] / g['cold']:.2f}x", f"{m['warm'] / g['warm']:.2f}x"]
    else:
        row += ["-"] * 5
    print("| " + " | ".join(row) + " |")
EOF
