#!/usr/bin/env bash
# ctest fixture python.install: the Python module in the virtual environment
# made by scripts/setup.sh is (re)built from this build's libraries, so the
# pytest entries test what this build made. pip reuses the module's build
# tree (build/python) and links build/'s libraries: a few seconds when
# nothing changed. Without the environment it says how to make it.
#   python_module.sh SOURCE_DIR VENV_DIR
set -euo pipefail
src=$1 venv=$2
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import scikit_build_core, pybind11, numpy, pytest" 2> /dev/null; then
  echo "python_module: no virtual environment with the build and test packages at $venv: run scripts/setup.sh" >&2
  exit 1
fi
cd "$src"
"$venv/bin/pip" install --quiet --no-build-isolation --no-deps --force-reinstall .
"$venv/bin/python" -c "import clraster; print('python_module: clraster', clraster.__version__, 'from', clraster.__file__)"
