"""Collision: contact with another vehicle, once per vehicle and incident."""

from __future__ import annotations

from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import Rule, RuleEvent
from citydrive.rules.thresholds import KM_PER_HOUR, SECONDS, Threshold
from citydrive.world.snapshot import WorldSnapshot


class CollisionRule(Rule):
    """Reports each contact with another vehicle: contact that goes on from tick to tick (or
    breaks off for less than `SEPARATION`) is one collision; a new contact after a
    separation, or with another vehicle, is a new one. A car standing still when the
    contact begins (it was hit) is not at fault."""

    rule_id = "collision"
    default_severity = "dangerous"
    MIN_SPEED = 0.1
    """Below this the ego was standing: it was hit [m/s]."""
    SEPARATION = 1.0
    """Contact with the same vehicle after at least this long without contact is a new
    collision [s]."""
    tunables = (
        Threshold(
            "min_speed",
            KM_PER_HOUR,
            "MIN_SPEED",
            "slower than this the car was standing (it was hit)",
        ),
        Threshold(
            "separation", SECONDS, "SEPARATION", "contact after this long apart is a new one"
        ),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._last_contact: dict[str, float] = {}
        """Other vehicle -> lesson time of the last tick in contact with it [s]."""

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        events = []
        ego = snapshot.ego
        for other in snapshot.collisions:
            last = self._last_contact.get(other)
            self._last_contact[other] = snapshot.t
            if last is not None and snapshot.t - last < self.SEPARATION - 1e-9:
                continue  # the same contact
            if abs(ego.speed) < self.MIN_SPEED:
                continue
            events.append(
                RuleEvent(
                    self.violation(
                        snapshot,
                        measured=abs(ego.speed),
                        threshold=self.MIN_SPEED,
                        context={"other_vehicle": other, "unit": "m/s at impact"},
                        message=f"You collided with {self.facts.places.vehicle(other)} at "
                        f"{abs(ego.speed_kmh):.0f} km/h.",
                    ),
                    final=True,
                )
            )
        return events
