"""The batch's summary page (`OUT/summary.html`): the cohort's faults per km by rule and by
network, a map of each network with where its faults happened, the slowest lessons and the
failed ones. One self-contained file, as the lesson reports are (`report.html_page`)."""

from __future__ import annotations

import os
from collections import Counter
from collections.abc import Sequence
from html import escape
from pathlib import Path
from typing import Any

from citydrive.batch.fault_map import hot_spots, network_fault_map
from citydrive.report.html_page import image, page, table
from citydrive.report.network import load_geometry
from citydrive.rules import NOT_ASSESSED

SUMMARY_NAME = "summary.html"
SLOWEST = 10
"""The slowest lessons listed."""


def per_km(count: int, km: float) -> str:
    """Faults per km as text, '-' without distance."""
    return f"{count / km:.2f}" if km > 0 else "-"


def _km(rows: Sequence[dict[str, Any]]) -> float:
    return sum(row["distance_m"] for row in rows if row["error"] is None) / 1000.0


def _link(row: dict[str, Any]) -> str:
    target = row["report"] or row["folder"]
    return f'<a href="{escape(target)}">{escape(row["folder"])}</a>'


def _overview(rows: Sequence[dict[str, Any]]) -> str:
    ran = [row for row in rows if row["error"] is None]
    verdicts = Counter(row["verdict"] for row in ran)
    faults = sum(row["violations"] for row in ran)
    km = _km(rows)
    cells = [
        ["lessons", len(rows)],
        ["failed to run", len(rows) - len(ran)],
        ["passed / failed / not assessed",
         f"{verdicts['passed']} / {verdicts['failed']} / {verdicts[NOT_ASSESSED]}"],
        ["distance driven [km]", f"{km:.2f}"],
        ["faults", faults],
        ["faults per km", per_km(faults, km)],
    ]  # fmt: skip
    return table([], [[escape(str(a)), escape(str(b))] for a, b in cells])


def _by_rule(rows: Sequence[dict[str, Any]]) -> str:
    counts: Counter[str] = Counter()
    lessons: Counter[str] = Counter()
    for row in rows:
        if row["error"] is None:
            counts.update(row["rules"])
            lessons.update(row["rules"].keys())
    km = _km(rows)
    ordered = sorted(counts.items(), key=lambda item: (-item[1], item[0]))
    body = [[escape(rule), n, per_km(n, km), lessons[rule]] for rule, n in ordered]
    if not body:
        return "<p>No faults.</p>"
    return table(["rule", "faults", "faults per km", "lessons with it"], body)


def _by_network(rows: Sequence[dict[str, Any]]) -> str:
    body = []
    for network in dict.fromkeys(row["network"] for row in rows):
        mine = [row for row in rows if row["network"] == network]
        ran = [row for row in mine if row["error"] is None]
        faults = sum(row["violations"] for row in ran)
        rules: Counter[str] = Counter()
        for row in ran:
            rules.update(row["rules"])
        top = ", ".join(f"{escape(r)} ×{n}" for r, n in rules.most_common(3)) or "-"
        km = _km(mine)
        body.append([escape(network), len(mine), len(mine) - len(ran), f"{km:.2f}", faults,
                     per_km(faults, km), top])  # fmt: skip
    headers = ["network", "lessons", "failed", "km", "faults", "faults per km", "most frequent"]
    return table(headers, body)


def _maps(rows: Sequence[dict[str, Any]], faults: Sequence[dict[str, Any]], out: Path) -> str:
    parts = []
    files = {row["network"]: out / row["network_file"] for row in rows}
    for network, file in files.items():
        mine = [f for f in faults if f["network"] == network]
        geometry = load_geometry(str(file))
        parts.append(f"<h3>{escape(network)}</h3>")
        if geometry is None:
            parts.append(f"<p>The network {escape(str(file))} cannot be read: no map.</p>")
        else:
            title = f"{network}: {len(mine)} faults; rings mark the places with the most"
            parts.append(image(network_fault_map(geometry, mine, title), title, enlarge=True))
        spots = hot_spots(mine)
        if spots:
            body = [
                [number, spot["count"],
                 escape(", ".join(f"{rule} ×{n}" for rule, n in spot["rules"])),
                 escape(", ".join(spot["edges"][:3]) or "-"),
                 f"{spot['x']:.0f}, {spot['y']:.0f}"]
                for number, spot in enumerate(spots, start=1)
            ]  # fmt: skip
            parts.append(table(["spot", "faults", "rules", "edges", "x, y [m]"], body))
    return "\n".join(parts)


def _slowest(rows: Sequence[dict[str, Any]]) -> str:
    ordered = sorted(rows, key=lambda row: -row["wall_s"])[:SLOWEST]
    body = [
        [escape(row["lesson"]), escape(row["network"]), row["seed"], escape(row["car"] or ""),
         escape(row["misbehave"]), f"{row['wall_s']:.1f}", f"{row['simulated_s']:.0f}",
         _link(row)]
        for row in ordered
    ]  # fmt: skip
    headers = ["lesson", "network", "seed", "car", "knobs", "wall [s]", "simulated [s]", "folder"]
    return table(headers, body)


def _failed(rows: Sequence[dict[str, Any]]) -> str:
    failed = [row for row in rows if row["error"] is not None]
    if not failed:
        return "<p>Every lesson ran.</p>"
    body = [
        [escape(row["lesson"]), escape(row["network"]), row["seed"], escape(row["misbehave"]),
         escape(row["error"]), _link(row)]
        for row in failed
    ]  # fmt: skip
    return table(["lesson", "network", "seed", "knobs", "error", "folder"], body)


def render_summary(
    rows: Sequence[dict[str, Any]],
    faults: Sequence[dict[str, Any]],
    out: Path,
    title: str = "Batch",
) -> str:
    """The summary page of the `rows` and `faults` (`ResultStore.rows`, `.faults`) of the
    batch in folder `out`."""
    body = [
        f"<h1>{escape(title)}</h1>",
        _overview(rows),
        "<h2>Faults per km by rule</h2>",
        _by_rule(rows),
        "<h2>Faults per km by network</h2>",
        _by_network(rows),
        "<h2>Where the faults happened</h2>",
        '<p class="legend">severity: <span class="advice"></span>advice'
        '<span class="minor"></span>minor<span class="serious"></span>serious'
        '<span class="dangerous"></span>dangerous</p>',
        _maps(rows, faults, out),
        "<h2>The slowest lessons</h2>",
        _slowest(rows),
        "<h2>Lessons that failed to run</h2>",
        _failed(rows),
    ]
    return page(title, "\n".join(body))


def write_summary(
    path: Path,
    rows: Sequence[dict[str, Any]],
    faults: Sequence[dict[str, Any]],
    title: str = "Batch",
) -> Path:
    """Write the summary page to `path` in the batch's folder (through a rename: never half
    a file)."""
    partial = path.with_name(f".{path.name}.{os.getpid()}.partial")
    partial.write_text(render_summary(rows, faults, path.parent, title), encoding="utf-8")
    os.replace(partial, path)
    return path
