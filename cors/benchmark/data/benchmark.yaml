# Benchmark v2 (the default): its version (and so its rules), the seed that chooses endpoint
# pairs, the environments (one folder each under this directory) and the files of each.
# The situation catalogue (situations.yaml) is shared with v1 (benchmark-v1.yaml).
version: v2
seed: 2026
environments: [supermarket, restaurant, hospital]
files: {floorplan: floorplan-v2.yaml, scenarios: scenarios-v2.yaml}
