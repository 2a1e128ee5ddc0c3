#!/usr/bin/env bash
# ctest entry ci.public_headers: the installed interface, include/clraster/,
# stands alone. Every header
#  - includes only standard headers (<name>), GLM (<glm/...>) and other public
#    clraster headers ("clraster/..."), never OpenCL, JSON, OpenImageIO or host/;
#  - compiles by itself with only include/ on the path (plus the system's GLM).
#   public_headers.sh SOURCE_DIR CXX_COMPILER
set -euo pipefail
src=$1 cxx=$2
status=0 n=0
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for h in "$src"/include/clraster/*.hpp; do
  n=$((n + 1))
  name=${h#"$src/include/"}
  while IFS= read -r line; do
    inc=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*//' <<< "$line")
    if [[ ! "$inc" =~ ^\<[a-z_]+\>$ && ! "$inc" =~ ^\<glm/[A-Za-z0-9_/.]+\>$ && ! "$inc" =~ ^\"clraster/[a-z_]+\.hpp\"$ ]]; then
      echo "public_headers: $name includes $inc (only standard headers, GLM and clraster/ headers may appear)"
      status=1
    fi
  done < <(grep -E '^[[:space:]]*#[[:space:]]*include' "$h")
  # The system include path holds OpenCL, JSON and OpenImageIO headers too: the
  # rule above keeps them out; this keeps out host/ and any missing include.
  if ! "$cxx" -std=c++20 -fsyntax-only -Wall -Wextra -Werror -I "$src/include" -x c++ - \
    <<< "#include \"$name\"" 2> "$tmp"; then
    echo "public_headers: $name does not compile alone:"
    cat "$tmp"
    status=1
  fi
done
echo "public_headers: $n headers checked"
exit $status
