# The benchmark's problem set: its version, the seed that chooses endpoint pairs, and the
# environments (one folder each under this directory).
version: v1
seed: 2026
environments: [supermarket, restaurant, hospital]
