# UK practical driving test (DVSA DL25 marking): driving faults (minor), serious and
# dangerous faults. Pass with at most 15 driving faults and no serious or dangerous one.
title: UK practical driving test (DVSA)
scheme: uk
pass:
  max_minor: 15
rules:
  collision: {severity: dangerous, category: judgement}
  red_light: {severity: serious, category: response to signs and signals}
  amber: {severity: minor, category: response to signs and signals}
  stop_sign: {severity: serious, category: response to signs and signals}
  failure_to_yield: {severity: serious, category: junctions}
  speeding: {category: use of speed}
  wrong_way: {severity: serious, category: positioning}
  off_road: {severity: serious, category: positioning, thresholds: {MARGIN: 0.5}}
  lane_keeping: {severity: minor, category: positioning}
  indicator: {severity: minor, category: signals}
  following_distance: {severity: minor, category: following distance}
  harsh_braking: {severity: minor, category: control}
  stall: {severity: minor, category: control}
  stop_in_junction: {severity: minor, category: junctions}
  hesitation: {severity: minor, category: progress}
  off_route: {severity: advice, category: awareness and planning}
