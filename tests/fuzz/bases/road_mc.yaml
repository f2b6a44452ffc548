# Fuzz base (tests/fuzz/test_fuzz_beam.py): a 10 m span, 3 modes, a sprung mass on ISO 8608 class A roads,
# 3 speeds x 4 realisations, 5 m of approach.
name: fuzz_road_mc
seed: 2
model:
  kind: beam
  spans: [10.0]
  bending_stiffness: 5.0e9
  mass_per_length: 10000.0
  damping: 0.02
  modes: 3
load:
  kind: vehicle
  vehicle: {kind: sprung_mass, mass: 5000.0, stiffness: 3.0e5, damping: 1.0e4}
  roughness: {kind: iso8608, class: A}
  approach: 5.0
analysis:
  kind: vbi_monte_carlo
  speeds: {start: 15.0, stop: 25.0, num: 3}
  realisations: 4
