"""The report and a replay opened in a real browser (headless Chromium,
where the machine has it; no registry here ships one): the report's page
draws its figures, the replay's WebGL canvas draws the robot and the label."""

import shutil
import subprocess

import numpy as np
import pytest

from drake_curio.cli import main

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="no headless Chromium on this machine")


def screenshot(page, out, width=1000, height=2400):
    import cv2

    subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                    "--hide-scrollbars", f"--window-size={width},{height}", "--virtual-time-budget=4000",
                    f"--screenshot={out}", page.resolve().as_uri()], check=True, capture_output=True, timeout=120)
    return cv2.imread(str(out))


def test_the_report_and_a_replay_draw_in_a_browser(tmp_path):
    run = tmp_path / "run"
    assert main(["run", "poppy-tablet", "--algorithm", "sgim-actscl", "--episodes", "20", "--eval-every", "10",
                 "--out", str(run)]) == 0
    assert main(["report", str(run), "--out", str(tmp_path / "report")]) == 0
    assert main(["replay", str(run), "--episodes", "3..4"]) == 0
    report = screenshot(tmp_path / "report" / "report.html", tmp_path / "report.png")
    colour = np.ptp(report.astype(int), axis=2) > 60  # the figures' curves and bands; text and rules are grey
    assert colour.mean() > 6e-4  # the figures drew (a broken image draws an icon and its alt text)
    replay = screenshot(run / "replay-3-4.html", tmp_path / "replay.png", 900, 600)
    middle = replay[150:550, 200:700].reshape(-1, 3).astype(int)
    assert np.ptp(middle, axis=0).max() > 100  # the table, the tablet and the robot, not an empty canvas
    label = replay[10:70, 10:600]
    assert (label.mean(axis=2) > 240).mean() > 0.5 and (label.mean(axis=2) < 100).mean() > 0.01  # the label box
