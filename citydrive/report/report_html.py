"""`report.html`: the lesson report as one self-contained page, from the report document and
its figures."""

from __future__ import annotations

from dataclasses import dataclass, field
from html import escape
from pathlib import Path
from typing import Any

from citydrive.report import formatting
from citydrive.report.html_page import image, page, table
from citydrive.report.scoring import FAULT_SEVERITIES
from citydrive.rules import NOT_ASSESSED
from citydrive.rules.profile import MARKS
from citydrive.world.set_pieces import SetPieceError, describe_set_piece, parse_set_piece

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@dataclass(frozen=True)
class Figures:
    """The report's figures as PNG bytes."""

    map_png: bytes
    speed_png: bytes
    engine_png: bytes
    spots: dict[int, bytes] = field(default_factory=dict)
    """Fault number -> its close map (`report.spots`)."""


def render_report(document: dict[str, Any], figures: Figures, lesson_dir: Path) -> str:
    """The whole page. Violation pictures are read from `lesson_dir` and embedded."""
    title = f"Lesson report: {document['lesson']['name']}"
    parts = [
        f"<h1>{escape(title)}</h1>",
        _meta(document),
        _verdict(document),
        _summary(document),
        "<h2>The route driven</h2>",
        image(figures.map_png, "map of the drive coloured by speed, faults numbered"),
        "<h2>Speed and the speed limit</h2>",
        image(figures.speed_png, "speed and limit over distance, faults marked"),
        "<h2>Engine speed and gear</h2>",
        image(figures.engine_png, "engine speed and gear over time"),
        "<h2>Faults</h2>",
        _violations(document, lesson_dir, figures.spots),
        f"<h2>Marking sheet: {escape(document['profile']['title'])}</h2>",
        _grid(document),
        "<h2>For the next lesson</h2>",
        _advice(document),
        *_instructor(document),
        f"<footer>report schema {document['schema_version']}; lesson "
        f"{document['lesson_id'][:16]}; from {escape(document['log']['file'])} "
        f"({document['log']['ticks']} ticks), faults from "
        f"{escape(document['log']['violations_from'])}</footer>",
    ]
    return page(title, "\n".join(parts))


def _meta(document: dict[str, Any]) -> str:
    started = document["started_at"] or "start time unknown"
    return (
        f'<p class="meta">Candidate <b>{escape(document["candidate"])}</b>, {escape(started)}; '
        f"{escape(document['car'])} with the {escape(document['engine'])} engine "
        f"({escape(document['gearbox'] or 'gearbox unknown')}), seed {document['seed']}</p>"
    )


def _verdict(document: dict[str, Any]) -> str:
    verdict = document["verdict"]
    passed = verdict["passed"]
    score = document["score"]["driving_score"]
    score_text = "" if score is None else f" &middot; driving score {100 * score:.0f} / 100"
    parts = []
    if not document["complete"]:
        parts.append(
            '<div class="incomplete"><b>Incomplete lesson.</b> '
            f"{escape(document['end_reason'])}. Faults are those logged up to then.</div>"
        )
    elif not document["completed"]:
        parts.append(
            '<div class="incomplete"><b>The lesson did not reach its end:</b> '
            f"{escape(document['end_reason'])}.</div>"
        )
    if not verdict.get("assessed", True):
        parts.append(
            f'<div class="verdict unassessed"><b>{NOT_ASSESSED.capitalize()}</b> under the '
            f"{escape(document['profile']['title'])}: {escape(verdict['reason'])}. A lesson "
            "is assessed only when its route is driven to the end.</div>"
        )
        return "\n".join(parts)
    parts.append(
        f'<div class="verdict {"pass" if passed else "fail"}"><b>'
        f"{'Passed' if passed else 'Not passed'}</b> under the "
        f"{escape(document['profile']['title'])}: {escape(verdict['reason'])}{score_text}</div>"
    )
    return "\n".join(parts)


def _summary(document: dict[str, Any]) -> str:
    completion = document["route_completion"]
    counts = document["score"]["counts"]
    rows = [
        ["Lesson", escape(document["lesson"]["name"])],
        ["Network", escape(document["lesson"]["network_name"])],
        ["Lesson time", f"{formatting.clock(document['duration_s'])} ({document['duration_s']} s)"],
        ["Distance", formatting.km(document["distance_m"])],
        ["Route completed", "-" if completion is None else f"{100 * completion:.0f} %"],
        ["How it ended", escape(document["end_reason"])],
        ["Faults", ", ".join(f"{counts[s]} {s}" for s in ("advice", *FAULT_SEVERITIES))],
    ]
    arranged = [_arranged(piece) for piece in document["lesson"].get("set_pieces") or []]
    if arranged:
        rows.append(["Arranged traffic", "<br>".join(escape(line) for line in arranged)])
    return table([], rows)


def _arranged(document: dict[str, Any]) -> str:
    try:
        return describe_set_piece(parse_set_piece(document))
    except SetPieceError:
        return str(document)


def _picture(violation: dict[str, Any], lesson_dir: Path) -> str:
    relative = violation.get("picture")
    if not relative:
        return ""
    try:
        png = (lesson_dir / relative).read_bytes()
    except OSError:
        return ""
    if not png.startswith(PNG_SIGNATURE):
        return ""
    return image(png, f"the moment of fault {violation['number']}", "picture", enlarge=True)


def _violations(document: dict[str, Any], lesson_dir: Path, spots: dict[int, bytes]) -> str:
    violations = document["violations"]
    if not violations:
        return "<p>No faults. Well driven.</p>"
    tr = document["profile"]["scheme"] == "tr"
    headers = ["#", "time", "place", "rule", "severity", "category"]
    headers += ["mark"] if tr else []
    headers += ["measured", "what happened", "the moment and the spot"]
    rows, attrs = [], []
    for v in violations:
        time = formatting.clock(v["t_start"])
        if v["t_end"] > v["t_start"]:
            time += f"&ndash;{formatting.clock(v['t_end'])}"
        row = [
            str(v["number"]),
            time,
            escape(formatting.place(v)),
            escape(v["rule"].replace("_", " ")),
            f'<span class="sev-{v["severity"]}">{v["severity"]}</span>',
            escape(v["category"]),
        ]
        row += [f'<span class="mark-{v["mark"]}">{v["mark"] or "-"}</span>'] if tr else []
        spot = spots.get(v["number"])
        alt = f"the spot of fault {v['number']}"
        close = "" if spot is None else image(spot, alt, "spot", enlarge=True)
        row += [escape(v["evidence"]), escape(v["message"]), _picture(v, lesson_dir) + close]
        rows.append(row)
        attrs.append(f'id="fault-{v["number"]}" data-rule="{escape(v["rule"])}"')
    legend = "".join(f'<span class="{s}"></span>{s}' for s in ("advice", *FAULT_SEVERITIES))
    note = "click a picture to see it full size"
    return f'<p class="legend">Severity:{legend} &middot; {note}</p>\n' + table(
        headers, rows, attrs
    )


def _grid(document: dict[str, Any]) -> str:
    grid = document["categories"]
    columns = list(grid[0]["counts"]) if grid else []
    limits = document["profile"]["limits"]
    names = {
        "minor": f"driving faults (at most {limits.get('max_minor', '-')})",
        "serious": "serious",
        "dangerous": "dangerous",
        **{mark: f"{mark} (the exam ends at {limits.get(mark, '-')})" for mark in MARKS},
    }
    headers = ["category", *(escape(names.get(c, c)) for c in columns), "total"]
    rows = []
    for row in grid:
        cells = [escape(row["category"])]
        for column in columns:
            count = row["counts"][column]
            style = f"mark-{column}" if column in MARKS else "cell-hit"
            cells.append(f'<span class="{style if count else ""}">{count or ""}</span>')
        cells.append(str(row["faults"] or ""))
        rows.append(cells)
    return table(headers, rows)


def _advice(document: dict[str, Any]) -> str:
    entries = document["advice"]
    if not entries:
        return "<p>Nothing to work on from this lesson: keep it up.</p>"
    return "\n".join(
        f"<p><b>{escape(entry['category'].capitalize())}.</b> {escape(entry['text'])}</p>"
        for entry in entries
    )


def _instructor(document: dict[str, Any]) -> list[str]:
    entries = document.get("instructor") or []
    if not entries:
        return []
    rows = []
    for entry in entries:
        kind = "note" if entry["note"] else "to the candidate"
        rows.append([f"{entry['t']:.1f}", kind, escape(entry["from"]), escape(entry["text"])])
    headers = ["t [s]", "kind", "from", "text"]
    return ["<h2>The instructor's notes and messages</h2>", table(headers, rows)]
