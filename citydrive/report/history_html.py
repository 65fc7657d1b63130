"""A candidate's history as one self-contained HTML page, with faults per km by category
over the lessons as a plot."""

from __future__ import annotations

import io
from html import escape
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from citydrive.report import formatting
from citydrive.report.history import CHANGE_SHARE, RECENT_LESSONS, CandidateHistory
from citydrive.report.html_page import image, page, table
from citydrive.report.plots import DPI, PNG_METADATA


def faults_per_km_figure(history: CandidateHistory) -> bytes:
    """Faults per km [1/km] of each category, lesson by lesson, as PNG bytes."""
    figure = Figure(figsize=(9.0, 4.0), layout="constrained")
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    numbers = list(range(1, len(history.lessons) + 1))
    for category in history.categories:
        rates = [lesson.per_km(category) for lesson in history.lessons]
        ax.plot(
            numbers,
            [float("nan") if r is None else r for r in rates],
            marker="o",
            linewidth=1.5,
            label=category,
        )
    labels = [
        f"{n}\n{when(lesson.date)}" + ("" if lesson.assessed else "\n(not assessed)")
        for n, lesson in zip(numbers, history.lessons, strict=True)
    ]
    ax.set_xticks(numbers, labels, fontsize=7)
    ax.set_xlabel("lesson")
    ax.set_ylabel("faults per km [1/km]")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    if history.categories:
        ax.legend(fontsize=8, loc="upper right")
    else:
        ax.text(0.5, 0.5, "no faults in any lesson", transform=ax.transAxes, ha="center")
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI, metadata=PNG_METADATA)
    return buffer.getvalue()


def when(date: str) -> str:
    """An ISO 8601 time as 'YYYY-MM-DD HH:MM' (as recorded, UTC)."""
    return date[:16].replace("T", " ")


def _report_link(entry) -> str:
    if not entry.report_html:
        return "-"
    url = Path(entry.report_html).as_uri()
    return f'<a href="{escape(url)}">report</a>'


def _rate(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def render_history(history: CandidateHistory) -> str:
    """The whole page."""
    title = f"Driving history: {history.candidate}"
    lessons = [
        [
            str(n),
            escape(when(e.date)),
            escape(e.name),
            escape(e.profile),
            e.verdict_title + ("" if e.complete else " (log cut short)"),
            formatting.km(e.distance_m),
            str(e.faults),
            "-" if e.driving_score is None else f"{100 * e.driving_score:.0f}",
            _report_link(e),
        ]
        for n, e in enumerate(history.lessons, start=1)
    ]
    trends = [
        [escape(t.category), _rate(t.earlier_per_km), _rate(t.recent_per_km), escape(t.change)]
        for t in history.trends
    ]
    better = [t.category for t in history.trends if t.change == "improved"]
    worse = [t.category for t in history.trends if t.change in ("worse", "no change")]
    summary = []
    if better:
        summary.append(f"Better than before: {escape(', '.join(better))}.")
    if worse:
        summary.append(f"Still to work on: {escape(', '.join(worse))}.")
    parts = [
        f"<h1>{escape(title)}</h1>",
        f'<p class="meta">{len(history.lessons)} lesson(s) recorded.</p>',
        "<h2>Lessons</h2>",
        table(
            ["#", "date (UTC)", "lesson", "profile", "verdict", "distance", "faults", "score", ""],
            lessons,
        )
        if lessons
        else "<p>No lessons recorded.</p>",
        "<h2>Faults per km by category</h2>",
        image(faults_per_km_figure(history), "faults per km by category over the lessons"),
        "<h2>What improved and what did not</h2>",
        f"<p>Latest: the last {RECENT_LESSONS} assessed lessons (at most half of them); "
        "earlier: the assessed lessons before those. A change under "
        f"{100 * CHANGE_SHARE:.0f} % is no change. Lessons not assessed (the route not "
        "driven to its end) are listed above but left out here.</p>",
        f"<p>{' '.join(summary)}</p>" if summary else "",
        table(["category", "earlier [1/km]", "latest [1/km]", "change"], trends)
        if trends
        else "<p>No faults to compare.</p>",
    ]
    return page(title, "\n".join(parts))
