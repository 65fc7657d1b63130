# Turkish driving exam form (MEB): items marked red end the exam at the first fault,
# yellow at the second, blue at the fifth.
title: Turkish driving exam (MEB form)
scheme: tr
pass:
  red: 1
  yellow: 2
  blue: 5
rules:
  collision: {severity: dangerous, mark: red, category: causing an accident}
  red_light: {severity: serious, mark: red, category: traffic lights}
  amber: {severity: minor, mark: yellow, category: traffic lights}
  stop_sign: {severity: serious, mark: red, category: signs}
  failure_to_yield: {severity: serious, mark: red, category: right of way}
  speeding: {mark: yellow, category: speed}
  wrong_way: {severity: serious, mark: red, category: direction of traffic}
  off_road: {severity: serious, mark: red, category: lane use, thresholds: {MARGIN: 0.5}}
  lane_keeping: {severity: minor, mark: blue, category: lane use}
  indicator: {severity: minor, mark: yellow, category: signalling}
  following_distance: {severity: minor, mark: yellow, category: following distance}
  harsh_braking: {severity: minor, mark: blue, category: vehicle control}
  stall: {severity: minor, mark: blue, category: vehicle control}
  stop_in_junction: {severity: minor, mark: blue, category: junctions}
  hesitation: {severity: minor, mark: blue, category: progress}
  off_route: {severity: advice, category: route}
