"""Colours of the view (RGB)."""

from __future__ import annotations

BACKGROUND = (88, 116, 78)
"""Grass around the roads."""
ROAD_COLOURS = {
    "junction": (70, 70, 74),
    "asphalt": (62, 62, 66),
    "sidewalk": (150, 148, 140),
    "bike": (140, 84, 80),
    "kerb": (168, 166, 158),
    "marking": (232, 232, 226),
    "stop_line": (246, 246, 240),
}
"""Static road layer, by shape kind."""

SIGNAL_COLOURS = {
    "red": (235, 35, 35),
    "red_amber": (255, 110, 20),
    "amber": (255, 175, 0),
    "green": (40, 215, 70),
    "off": (95, 95, 95),
    "unknown": (120, 120, 130),
}
SIGNAL_OUTLINE = (20, 20, 20)
SIGNAL_STATE_COLOURS = {
    "r": "red",
    "R": "red",
    "u": "red_amber",
    "U": "red_amber",
    "y": "amber",
    "Y": "amber",
    "G": "green",
    "g": "green",
    "s": "red",
    "o": "amber",
    "O": "off",
}
"""SUMO link state -> signal colour name; 'o' (off, blinking) blinks amber."""

ROUTE_LINE = (70, 150, 255)
"""The lesson route ahead, on the map and chase cameras."""
ROUTE_ON_ROAD = (74, 84, 108)
"""The first-person camera's subtle path of the route on the asphalt."""
STREET_LABEL = (235, 235, 225)
STREET_LABEL_PLATE = (40, 48, 40)
POINTER_RING = (250, 250, 250)
"""The ring of a pointer at the screen's edge to a light or sign off screen."""

EGO_BODY = (0, 205, 255)
"""The learner's car."""
EGO_WINDSCREEN = (10, 60, 90)
VEHICLE_BODIES = (
    (205, 205, 210),
    (48, 48, 54),
    (128, 32, 40),
    (34, 64, 124),
    (244, 244, 238),
    (96, 96, 102),
    (122, 94, 64),
    (70, 110, 70),
)
"""Other cars, picked by id."""
VEHICLE_WINDSCREEN = (28, 34, 44)
BRAKE_LIGHT = (255, 30, 30)
TAIL_LIGHT = (120, 16, 20)
"""A tail lamp not braking (first-person)."""
HEADLIGHT = (250, 246, 220)
SKY_TOP = (96, 150, 214)
SKY_HORIZON = (190, 214, 236)
"""The first-person sky, from its top down to the horizon."""
EGO_BONNET = (0, 120, 155)
"""The learner's bonnet seen from the driver's seat."""
DASHBOARD = (30, 32, 38)
POST = (70, 72, 76)
"""Posts of signs and traffic lights; the back of a sign."""
SIGNAL_HOUSING = (28, 30, 32)
INDICATOR_LIGHT = (255, 170, 0)

SEVERITY_COLOURS = {
    "advice": (40, 120, 225),
    "minor": (240, 200, 40),
    "serious": (245, 130, 20),
    "dangerous": (215, 30, 30),
}
"""Warning banner, by severity."""
SEVERITY_TEXT = {
    "advice": (255, 255, 255),
    "minor": (20, 20, 20),
    "serious": (20, 20, 20),
    "dangerous": (255, 255, 255),
}

HUD_PANEL = (18, 20, 26)
HUD_TEXT = (240, 240, 240)
HUD_DIM = (140, 145, 155)
HUD_ACCENT = (0, 205, 255)
REDLINE = (220, 40, 40)
INDICATOR_ON = (40, 220, 70)
INDICATOR_OFF = (60, 64, 72)
LIMIT_RING = (210, 20, 20)
LIMIT_FACE = (250, 250, 250)
LIMIT_TEXT = (10, 10, 10)
PAUSE_SHADE = (0, 0, 0, 150)
