# Decisions at junctions, on the route of "Signals and stops": the signal at J11 turns amber
# as the car comes up to it, 3.5 s from the line at 50 km/h, with room to stop; at J5 a car
# with priority comes up Centre Avenue as the learner turns left out of School Street.
name: Decisions at junctions
network: ../artificial-city.net.xml
route:
  edges: [J17_J14, J14_J11, J11_J6, J6_J5, J5_J10, J10_J11]
car: civic
engine: ann
gearbox: manual
traffic: {vehicles_per_hour: 0, seed: 2}
duration_s: null
profile: uk
driver: autopilot
seed: 2
set_pieces:
  - {kind: amber_on_approach, junction: J11, time_to_line_s: 3.5, amber_s: 4}
  - {kind: priority_car, junction: J5, route: [J10_J5, J5_J2], trigger_distance_m: 30,
     arrival_time_s: 6.5}
