#!/usr/bin/env bash
# ctest entry ci.clang_format: every C++ and OpenCL source of the project
# (host/, kernels/, include/, tests/, bench/, and any other tracked .cpp/.hpp/
# .h/.cl/.clh file) passes clang-format with the project's .clang-format, as
# Debian 12's clang-format 14 formats it. Fix a failure with
#   git ls-files '*.cpp' '*.hpp' '*.h' '*.cl' '*.clh' | xargs clang-format -i
#   format_check.sh SOURCE_DIR
set -euo pipefail
cd "$1"
command -v clang-format > /dev/null || { echo "format_check: clang-format is not installed (scripts/install-deps.sh installs it)"; exit 1; }
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cl' '*.clh')
else
  mapfile -t files < <(find host kernels include tests bench -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cl' -o -name '*.clh')
fi
echo "format_check: $(clang-format --version | head -n 1), ${#files[@]} files"
clang-format --dry-run -Werror "${files[@]}"
