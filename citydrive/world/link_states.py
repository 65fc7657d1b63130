"""SUMO's link-state letters and what each asks of a car at its stop line: one vocabulary
for the rules that judge, the autopilot that obeys, the drills and the view.

Letters (SUMO's `LinkState`): `r` red, `u` red-amber, `y` amber, `G` green with priority,
`g` green without (give way), `s` stop sign (green after a full stop), `o` signal off and
blinking (give way), `O` no signal, `M` major road, `m` minor road (give way), `=` equal
rank (right before left), `w` all-way stop, `Z` zipper merge. SUMO's capital `R`, `U`, `Y`
are read as their small ones.
"""

from __future__ import annotations

ALL = "rRuUyYGgsoOMm=wZ"
"""Every letter SUMO writes."""
RED = frozenset("rRuU")
"""Stop: red, or red-amber."""
AMBER = frozenset("yY")
"""Amber: stop if you can."""
GREEN = frozenset("Gg")
"""A signal's green, with priority or without."""
PRIORITY = frozenset("GMO")
"""The right of way: green with priority, major road, no signal."""
GIVE_WAY = frozenset("gmo=")
"""Go, giving way: green without priority, minor road, blinking signal, right before
left."""
STOP_SIGN = frozenset("sw")
"""Stop fully, then go giving way: stop sign, all-way stop."""
YIELDING = GIVE_WAY | STOP_SIGN
"""Every state in which the car has to let others go first."""
