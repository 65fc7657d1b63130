# UK practical driving test (DVSA DL25 marking): driving faults (minor), serious and
# dangerous faults. Pass with at most 15 driving faults and no serious or dangerous one.
# thresholds: every tunable threshold of each rule at its default, by key with its unit
# (README.md, "Rule profiles", lists them); a key left out keeps its default.
title: UK practical driving test (DVSA)
scheme: uk
pass:
  max_minor: 15
rules:
  collision:
    severity: dangerous
    category: judgement
    thresholds:
      min_speed_kmh: 0.36
      separation_s: 1
  red_light:
    severity: serious
    category: response to signs and signals
    thresholds:
      over_line_m: 2
  amber:
    severity: minor
    category: response to signs and signals
    thresholds:
      deceleration_m_s2: 2.8
      reaction_time_s: 0.5
      serious_room_times: 2
  stop_sign:
    severity: serious
    category: response to signs and signals
    thresholds:
      stop_zone_m: 4
      stopped_speed_kmh: 0.36
  failure_to_yield:
    severity: serious
    category: junctions
    thresholds:
      foe_deceleration_m_s2: 3
      dangerous_deceleration_m_s2: 6
      watch_time_s: 3
      foe_range_m: 40
  speeding:
    category: use of speed
    thresholds:
      tolerance_kmh: 3
      tolerance_pct: 5
      serious_above_pct: 30
      dangerous_above_pct: 50
      enter_after_s: 1
      exit_after_s: 0.3
      cool_down_s: 3
  wrong_way:
    severity: serious
    category: positioning
    thresholds:
      heading_against_deg: 120
      min_speed_kmh: 1.8
      passing_ahead_m: 45
      passing_behind_m: 30
      enter_after_s: 1
      exit_after_s: 1
      cool_down_s: 3
  off_road:
    severity: serious
    category: positioning
    thresholds:
      margin_m: 0.5
      back_on_m: 0.25
      enter_after_s: 0.3
      exit_after_s: 1
      cool_down_s: 3
  lane_keeping:
    severity: minor
    category: positioning
    thresholds:
      max_offset_m: 0.6
      max_heading_error_deg: 28.64788975654116  # 0.5 rad
      min_speed_kmh: 10.8
      lane_change_grace_s: 3
      new_lane_grace_s: 1
      off_road_grace_s: 3
      off_road_rest_m: 0.5
      enter_after_s: 1
      exit_after_s: 1
      cool_down_s: 3
  indicator:
    severity: minor
    category: signals
    thresholds:
      min_time_s: 1
      min_distance_m: 30
      move_off_standing_s: 3
      kerb_offset_m: 0.5
      moving_speed_kmh: 1.8
      lane_change_hysteresis_m: 0.5
      swerve_time_s: 5
  following_distance:
    severity: minor
    category: following distance
    thresholds:
      min_headway_s: 1
      min_speed_kmh: 18
      enter_after_s: 2
      exit_after_s: 1
      cool_down_s: 3
  harsh_braking:
    severity: minor
    category: control
    thresholds:
      limit_slow_m_s2: 5
      limit_m_s2: 4
      limit_fast_m_s2: 3.5
      slow_below_kmh: 18
      fast_above_kmh: 72
      released_m_s2: 1.5
  stall: {severity: minor, category: control}
  stop_in_junction:
    severity: minor
    category: junctions
    thresholds:
      stopped_speed_kmh: 1.8
      min_time_s: 2
      blocked_gap_m: 10
  hesitation:
    severity: minor
    category: progress
    thresholds:
      speed_share_pct: 40
      lateral_acceleration_m_s2: 2
      leader_headway_s: 4
      traffic_range_m: 60
      traffic_side_m: 8
      traffic_heading_deg: 45
      junction_clear_m: 40
      moved_off_kmh: 1.8
      enter_after_s: 10
      exit_after_s: 2
      cool_down_s: 3
  off_route:
    severity: advice
    category: awareness and planning
    thresholds:
      grace_s: 2
