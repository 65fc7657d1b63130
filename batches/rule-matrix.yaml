# Written by tools/rule_matrix.py --write-batch from the demonstrations.
name: 'Rule matrix: the artificial city'
blocks:
- lessons:
  - first-drive
  misbehave:
  - speeding=20@edge=J1_J2
  duration_s: 120
  traffic_vph: 0
- lessons:
  - signals-and-stops
  misbehave:
  - run_red@edge=J14_J11
  duration_s: 130
  traffic_vph: 0
- lessons:
  - signals-and-stops
  misbehave:
  - roll_stop@edge=J17_J14
  duration_s: 80
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - no_indicator@edge=J1_J2
  duration_s: 130
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - wrong_way@edge=J1_J2
  duration_s: 120
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - off_road@edge=J2_J5
  duration_s: 130
  traffic_vph: 0
- lessons:
  - long-mixed
  misbehave:
  - tailgate@edge=J4_J5
  duration_s: 150
- lessons:
  - first-drive
  misbehave:
  - harsh_brake@t=40
  duration_s: 60
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - stop_in_junction@edge=J2
  duration_s: 130
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - drift@edge=J2_J5
  duration_s: 130
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - hesitate@edge=J1_J2
  duration_s: 130
  traffic_vph: 0
- lessons:
  - signals-and-stops
  misbehave:
  - stall@edge=J17_J14
  duration_s: 80
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - wrong_turn@edge=J1_J2
  duration_s: 130
  traffic_vph: 0
- lessons:
  - first-drive
  misbehave:
  - ignore_leader@edge=J2_J5
  duration_s: 130
  traffic_vph: 0
  set_pieces:
  - kind: stopped_car
    edge: J2_J5
    position_m: 100.0
    lane: 0
- lessons:
  - signals-and-stops
  misbehave:
  - run_amber@edge=J14_J11
  duration_s: 130
  traffic_vph: 0
  set_pieces:
  - kind: amber_on_approach
    junction: J11
    time_to_line_s: 3.5
    amber_s: 4.0
- lessons:
  - signals-and-stops
  misbehave:
  - no_yield@edge=J6_J5
  duration_s: 270
  traffic_vph: 0
  set_pieces:
  - kind: priority_car
    junction: J5
    route:
    - J10_J5
    - J5_J2
    trigger_distance_m: 15.0
    arrival_time_s: 5.0
- lessons:
  - first-drive
  - junction-decisions
  - long-mixed
  - signals-and-stops
