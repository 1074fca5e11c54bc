"""The example script examples/python/leo_cycle.py runs and writes its two PNGs."""

import os
import subprocess
import sys

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_the_leo_example_writes_its_figures(tmp_path):
    script = os.path.join(os.environ["OCPLAB_SOURCE_DIR"], "examples", "python", "leo_cycle.py")
    # A short cycle (0.1 day, about 1.5 revolutions) on a small mesh keeps the test quick;
    # the defaults are the paper's 1.03-day cycle.
    completed = subprocess.run(
        [sys.executable, script, "--out", str(tmp_path), "--period-days", "0.1", "--nodes", "6",
         "--segments", "8", "--altitudes", "400,500"],
        capture_output=True, text=True, check=False)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    for name in ["leo_cycle.png", "leo_sweep.png"]:
        with open(tmp_path / name, "rb") as png:
            content = png.read()
        assert content.startswith(PNG_SIGNATURE) and len(content) > 10000, name
    assert "altitude 400 km: converged" in completed.stdout
