"""report.html opens in a real browser (headless Chromium): every image loads and the page
is not blank."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image as mpimg
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from citydrive.report import build_report

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--virtual-time-budget=5000",
]
IMAGE_CHECK = """
<script>
window.addEventListener("load", () => {
  const images = Array.from(document.images);
  const loaded = images.filter((im) => im.complete && im.naturalWidth > 0);
  document.body.setAttribute("data-images", images.length);
  document.body.setAttribute("data-loaded", loaded.length);
});
</script>
"""

needs_chromium = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason="headless Chromium is not installed at /usr/bin/chromium (.ci/install-browser)",
)


def _chromium(tmp_path: Path, *arguments: str) -> str:
    profile = tmp_path / "chromium-profile"
    result = subprocess.run(
        [str(CHROMIUM), *FLAGS, f"--user-data-dir={profile}", *arguments],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    shutil.rmtree(profile, ignore_errors=True)
    return result.stdout


def _figure_png(tmp_path: Path) -> Path:
    figure = Figure(figsize=(2.0, 1.5))
    FigureCanvasAgg(figure)
    figure.add_subplot().plot([0, 1, 2], [0, 1, 0])
    path = tmp_path / "moment.png"
    figure.savefig(path, format="png")
    return path


@needs_chromium
def test_every_image_of_the_report_loads(lesson_copy, tmp_path):
    pictures = lesson_copy / "pictures"
    pictures.mkdir()
    signal = json.loads((lesson_copy / "violations.json").read_text())["violations"][1]
    name = f"{signal['t_start']:.1f}_indicator.png"
    shutil.copy(_figure_png(tmp_path), pictures / name)
    report = build_report(lesson_copy)
    assert report.violations[1]["picture"] == f"pictures/{name}"
    # The page allows no script: the check runs in a copy whose policy allows this one.
    html = report.html_path.read_text()
    checked = html.replace("default-src 'none'", "default-src 'none'; script-src 'unsafe-inline'")
    checked = checked.replace("</body>", IMAGE_CHECK + "</body>")
    page = tmp_path / "checked.html"
    page.write_text(checked)
    dom = _chromium(tmp_path, "--dump-dom", page.as_uri())
    images = re.search(r'data-images="(\d+)"', dom)
    loaded = re.search(r'data-loaded="(\d+)"', dom)
    assert images and loaded, dom[:500]
    assert int(images.group(1)) == 6  # map, speed, engine, the picture of fault 2, two spots
    assert loaded.group(1) == images.group(1)


@needs_chromium
def test_screenshot_of_the_report_is_not_blank(lesson_copy, tmp_path):
    report = build_report(lesson_copy)
    shot = tmp_path / "shot.png"
    _chromium(
        tmp_path, "--window-size=1100,1600", f"--screenshot={shot}", report.html_path.as_uri()
    )
    pixels = mpimg.imread(shot)[..., :3]
    assert pixels.shape[0] >= 1000 and pixels.shape[1] >= 1000
    colours = np.unique((pixels.reshape(-1, 3) * 255).round().astype(np.uint8), axis=0)
    assert len(colours) > 50, "the page rendered (nearly) blank"
    map_region = pixels[300:1000, 40:800]
    assert map_region.std() > 0.05, "no map where the map should be"
