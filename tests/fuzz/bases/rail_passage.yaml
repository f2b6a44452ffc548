# Fuzz base (tests/fuzz/test_fuzz_beam.py): a 10 m span, 2 modes, a custom four-axle train at 50 m/s.
name: fuzz_rail_passage
model:
  kind: beam
  spans: [10.0]
  bending_stiffness: 5.0e9
  mass_per_length: 10000.0
  bridge_type: steel_composite
  modes: 2
load:
  kind: train
  axles: [[0.0, 1.0e5], [3.0, 1.0e5], [18.0, 1.2e5], [21.0, 1.2e5]]
  speed: 50.0
analysis:
  kind: train_passage
  tail: 0.1
