"""Shared fixtures of the dta module's tests: the `dta` program of the same build (DTA_BINARY,
set by ctest), the shipped data folder and a scratch folder."""
import csv
import io
import os
import pathlib
import subprocess

import pytest

DATA = pathlib.Path(os.environ.get("DTA_TEST_DATA", pathlib.Path(__file__).resolve().parents[2] / "data"))
VERIFICATION = sorted((DATA / "verification").glob("*.txt"))


def dta_binary():
    path = os.environ.get("DTA_BINARY")
    if not path:
        pytest.skip("DTA_BINARY is not set (ctest sets it to the build's dta program)")
    return path


def run_cli(*args, check=True):
    """Runs the dta program; returns (exit code, stdout, stderr)."""
    p = subprocess.run([dta_binary(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"dta {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The message of a failing dta command, without its `dta: error: ` prefix."""
    code, _, err = run_cli(*args, check=False)
    assert code != 0, f"dta {' '.join(map(str, args))} succeeded"
    line = err.strip().splitlines()[-1]
    assert line.startswith("dta: error: "), err
    return line[len("dta: error: "):]


def csv_rows(text):
    return list(csv.DictReader(io.StringIO(text)))


@pytest.fixture
def scratch(tmp_path_factory):
    root = os.environ.get("DTA_TEST_TMP")
    if root:
        pathlib.Path(root).mkdir(parents=True, exist_ok=True)
        import tempfile
        return pathlib.Path(tempfile.mkdtemp(dir=root))
    return tmp_path_factory.mktemp("dta")
