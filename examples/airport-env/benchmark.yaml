# A user's own data folder: one environment, an airport gate pier, built under v2's rules
# (every condition of docs/benchmark.md and the ρ spread). Its records are labelled
# v2+airport-env, never mistaken for the shipped benchmark.
version: v2
name: airport-env
seed: 21
environments: [airport]
