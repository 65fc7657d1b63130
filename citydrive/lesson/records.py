"""The lesson log's line for one tick, and the lesson's closing files."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from citydrive.lesson.listeners import TickReport


def tick_record(tick: TickReport) -> dict[str, Any]:
    """One tick as the lesson log keeps it: pose, motion, controls and road, rounded, and
    what happened (junctions, collisions, warnings, violations, messages, drills)."""
    state, controls, snapshot = tick.state, tick.controls, tick.snapshot
    events = snapshot_events(snapshot)
    events += [
        {"type": "warning", "rule": w.rule, "severity": w.severity, "message": w.message}
        for w in tick.warnings
    ]
    events += [{"type": "violation", **v.to_dict()} for v in tick.violations]
    events += message_events(tick.messages)
    events += list(tick.drills)
    stop = snapshot.next_stop
    return {
        "t": tick.t,
        "x": round(state.x, 3),
        "y": round(state.y, 3),
        "heading": round(state.heading, 5),
        "speed": round(state.speed, 4),
        "rpm": round(state.rpm, 1),
        "gear": state.gear,
        "steer": round(controls.steer, 4),
        "throttle": round(controls.throttle, 4),
        "brake": round(controls.brake, 4),
        "clutch": round(controls.clutch, 4),
        "indicator": controls.indicator,
        "engine_running": state.engine_running,
        "lane": snapshot.lane_id,
        "edge": snapshot.edge_id,
        "lane_pos": None if snapshot.lane_pos is None else round(snapshot.lane_pos, 3),
        "offset": None if snapshot.lateral_offset is None else round(snapshot.lateral_offset, 3),
        "limit": None if snapshot.speed_limit is None else round(snapshot.speed_limit, 3),
        "off_road": None
        if snapshot.off_road_distance is None
        else round(snapshot.off_road_distance, 2),
        "leader_gap": None if snapshot.leader is None else round(snapshot.leader.gap, 2),
        "stop": None if stop is None else [round(stop.distance, 2), stop.link_state],
        "events": events,
    }


def message_events(messages) -> list[dict[str, Any]]:
    """Instructor messages and notes as log events."""
    return [
        {"type": "note" if m.note else "message", "from": m.source, "text": m.text}
        for m in messages
    ]


def snapshot_events(snapshot) -> list[dict[str, Any]]:
    """Junction entries and exits and collisions of one snapshot."""
    events: list[dict[str, Any]] = []
    entry = snapshot.junction_entry
    if entry is not None:
        events.append(
            {
                "type": "junction_entry",
                "junction": entry.junction_id,
                "link_state": entry.link_state,
            }
        )
    exit_ = snapshot.junction_exit
    if exit_ is not None:
        events.append(
            {"type": "junction_exit", "junction": exit_.junction_id, "direction": exit_.direction}
        )
    for other in snapshot.collisions:
        events.append({"type": "collision", "with": other})
    return events


def write_json(path: Path, document: Any) -> None:
    """Write `document` as indented JSON with a final newline."""
    path.write_text(json.dumps(document, indent=2) + "\n", encoding="utf-8")
