# A cohort's lessons: two lessons of the artificial city, three seeds each (SUMO's, the
# traffic's and every draw's), in two cars, for at most two minutes each.
#
#     citydrive batch batches/cohort.yaml --out cohort-out
#
# Every combination of the lists is one lesson (2 x 3 x 2 = 12). Keys left out keep each
# lesson's own value (see `citydrive lesson list` and networks/artificial-city/lessons/).
name: Artificial city cohort
lessons: [first-drive, signals-and-stops]
seeds: [1, 2, 3]
cars: [civic, focus]
duration_s: 120
profile: uk
