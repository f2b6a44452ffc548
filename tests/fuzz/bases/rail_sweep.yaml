# Fuzz base (tests/fuzz/test_fuzz_beam.py): a 10 m simply supported span, 3 modes, HSLM-A1 at 4 speeds, a
# short tail.  Runs in about a second.
name: fuzz_rail_sweep
model:
  kind: beam
  spans: [10.0]
  bending_stiffness: 5.0e9
  mass_per_length: 10000.0
  damping: 0.01
  modes: 3
load:
  kind: train
  trains: [HSLM-A1]
analysis:
  kind: speed_sweep
  speeds: {start: 40.0, stop: 80.0, num: 4}
  tail: 0.1
  points: [5.0]
