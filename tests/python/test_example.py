"""The example script examples/python/leo_cycle.py runs and writes its two PNGs."""

import os
import subprocess
import sys

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_the_leo_example_writes_its_figures(tmp_path):
    script = os.path.join(os.environ["OCPLAB_SOURCE_DIR"], "examples", "python", "leo_cycle.py")
    # The example's defaults (the paper's 1.03-day cycle, LGR 32 x 6: under a second a solve)
    # with two altitudes of the sweep.  A 0.1-day cycle (1.5 revolutions) is no shortcut: on
    # 8 to 16 intervals its local optima lie 1e-6 to 4e-2 apart, some unverified.
    completed = subprocess.run(
        [sys.executable, script, "--out", str(tmp_path), "--altitudes", "400,500"],
        capture_output=True, text=True, check=False)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    for name in ["leo_cycle.png", "leo_sweep.png"]:
        with open(tmp_path / name, "rb") as png:
            content = png.read()
        assert content.startswith(PNG_SIGNATURE) and len(content) > 10000, name
    assert "altitude 400 km: converged" in completed.stdout
