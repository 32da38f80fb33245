# A user's own data folder: one environment, an open-plan office, built under v2's rules
# (every condition of docs/benchmark.md and the ρ spread). Its records are labelled
# v2+office-env, never mistaken for the shipped benchmark.
version: v2
name: office-env
seed: 12
environments: [office]
