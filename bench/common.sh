# bench/common.sh - what the bench shell tools share; sourced, not run:
#   root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
#   source "$root/bench/common.sh"

# The clraster binary a tool runs: $2 when given, else build/rel/clraster or
# build/clraster; with none, a message naming the tool ($1) and exit 2.
#   clraster="$(clr_find_clraster ladder.sh "$clraster")"
clr_find_clraster() {
  local tool="$1" clraster="${2:-}" c
  if [ -z "$clraster" ]; then
    for c in "$root/build/rel/clraster" "$root/build/clraster"; do
      [ -x "$c" ] && { clraster="$c"; break; }
    done
  fi
  [ -n "$clraster" ] && [ -x "$clraster" ] || { echo "$tool: no clraster binary (pass its path)" >&2; exit 2; }
  echo "$clraster"
}

# Exits 0 with a message naming the tool ($1) when the bench scenes' mesh,
# ../shared/models/stanford-bunny.obj, is absent: there is nothing to run.
clr_need_bunny() {
  if [ ! -f "$root/../shared/models/stanford-bunny.obj" ]; then
    echo "$1: ../shared/models/stanford-bunny.obj is absent: nothing to run" >&2
    exit 0
  fi
}
