"""Shared helpers of the Python tests: the `ocplab` program (OCPLAB_PROGRAM) run with an
argument vector, never through a shell."""

import json
import os
import subprocess

import pytest


def run_program(*arguments):
    """Runs `ocplab ARGUMENTS...`; returns (exit code, stdout, stderr)."""
    completed = subprocess.run([os.environ["OCPLAB_PROGRAM"], *arguments], capture_output=True,
                               text=True, check=False)
    return completed.returncode, completed.stdout, completed.stderr


@pytest.fixture
def cli_json():
    """`ocplab solve ... --json` as a dict."""
    def solve(*arguments):
        code, out, err = run_program("solve", *arguments, "--json", "--quiet")
        assert code == 0, err
        return json.loads(out)
    return solve


@pytest.fixture
def cli_error():
    """The one-line error of a command refused as bad input (exit 2), without "error: "."""
    def error(*arguments):
        code, out, err = run_program(*arguments)
        assert code == 2, (code, out, err)
        assert out == ""
        lines = err.splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), err
        return lines[0][len("error: "):]
    return error
