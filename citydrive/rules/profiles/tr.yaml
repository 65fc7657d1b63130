# Turkish driving exam form (MEB): items marked red end the exam at the first fault,
# yellow at the second, blue at the fifth.
# thresholds: every tunable threshold of each rule at its default, by key with its unit
# (README.md, "Rule profiles", lists them); a key left out keeps its default.
title: Turkish driving exam (MEB form)
scheme: tr
pass:
  red: 1
  yellow: 2
  blue: 5
rules:
  collision:
    severity: dangerous
    mark: red
    category: causing an accident
    thresholds:
      min_speed_kmh: 0.36
      separation_s: 1
  red_light:
    severity: serious
    mark: red
    category: traffic lights
    thresholds:
      over_line_m: 2
  amber:
    severity: minor
    mark: yellow
    category: traffic lights
    thresholds:
      deceleration_m_s2: 2.8
      reaction_time_s: 0.5
      serious_room_times: 2
  stop_sign:
    severity: serious
    mark: red
    category: signs
    thresholds:
      stop_zone_m: 4
      stopped_speed_kmh: 0.36
  failure_to_yield:
    severity: serious
    mark: red
    category: right of way
    thresholds:
      foe_deceleration_m_s2: 3
      dangerous_deceleration_m_s2: 6
      watch_time_s: 3
      foe_range_m: 40
  speeding:
    mark: yellow
    category: speed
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
    mark: red
    category: direction of traffic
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
    mark: red
    category: lane use
    thresholds:
      margin_m: 0.5
      back_on_m: 0.25
      enter_after_s: 0.3
      exit_after_s: 1
      cool_down_s: 3
  lane_keeping:
    severity: minor
    mark: blue
    category: lane use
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
    mark: yellow
    category: signalling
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
    mark: yellow
    category: following distance
    thresholds:
      min_headway_s: 1
      min_speed_kmh: 18
      enter_after_s: 2
      exit_after_s: 1
      cool_down_s: 3
  harsh_braking:
    severity: minor
    mark: blue
    category: vehicle control
    thresholds:
      limit_slow_m_s2: 5
      limit_m_s2: 4
      limit_fast_m_s2: 3.5
      slow_below_kmh: 18
      fast_above_kmh: 72
      released_m_s2: 1.5
  stall: {severity: minor, mark: blue, category: vehicle control}
  stop_in_junction:
    severity: minor
    mark: blue
    category: junctions
    thresholds:
      stopped_speed_kmh: 1.8
      min_time_s: 2
      blocked_gap_m: 10
  hesitation:
    severity: minor
    mark: blue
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
    category: route
    thresholds:
      grace_s: 2
