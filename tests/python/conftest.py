"""Shared fixtures of the Python module's tests (run by ctest: python.pytest).

CLRASTER_BINARY names the CLI the module's images are compared with (ctest
sets it; default build/clraster)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT


@pytest.fixture(scope="session")
def models() -> pathlib.Path:
    path = SHARED / "models"
    if not path.is_dir():
        pytest.skip(f"the shared models are absent here ({path})")
    return path


@pytest.fixture(scope="session")
def cli() -> pathlib.Path:
    path = pathlib.Path(os.environ.get("CLRASTER_BINARY", ROOT / "build" / "clraster"))
    assert path.is_file(), f"the clraster CLI is not built at {path}"
    return path


@pytest.fixture(scope="session")
def run_cli(cli):
    def run(*args: str, check: bool = True) -> subprocess.CompletedProcess:
        r = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True)
        if check:
            assert r.returncode == 0, r.stderr
        return r

    return run


@pytest.fixture(scope="session")
def renderer():
    import clraster

    return clraster.Renderer()
