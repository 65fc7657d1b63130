# The network zoo (citydrive.city.zoo): the careful autopilot on every zoo network, three
# seeds each, a route of 3 km drawn from the seed (or the longest of 3/4, 1/2, 1/3, 1/6 of
# it that the network has), a Civic and 200 vehicles/h, driven to the end of the route.
#
#     citydrive batch batches/network-zoo.yaml --out zoo-out
#     python tools/network_zoo.py zoo-out          # the zoo's tables from the results
#
# The zoo's networks are built into zoo-out/networks (net_seed: the seed they are built
# with).
name: Network zoo
networks:
  - zoo:artificial-city
  - zoo:grid-turnarounds
  - zoo:grid-multilane
  - zoo:spider
  - zoo:random
  - zoo:oneway-mixed
  - zoo:roundabouts
  - zoo:sidewalks-bikelanes
  - zoo:short-edge-clusters
seeds: [1, 2, 3]
route_km: 3
net_seed: 1
