# Benchmark v1: its version (and so its rules), the seed that chooses endpoint pairs, and the
# environments (one folder each under this directory; floorplan.yaml and scenarios.yaml).
version: v1
seed: 2026
environments: [supermarket, restaurant, hospital]
