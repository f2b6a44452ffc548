# Fuzz base (tests/fuzz/test_fuzz_beam.py): a 10 m span, 3 modes, a quarter car over a 1 cm bump at 20 m/s,
# 5 m of approach.
name: fuzz_road_passage
seed: 1
model:
  kind: beam
  spans: [10.0]
  bending_stiffness: 5.0e9
  mass_per_length: 10000.0
  damping: 0.02
  modes: 3
load:
  kind: vehicle
  vehicle: {kind: quarter_car, body_mass: 5000.0, suspension_stiffness: 3.0e5, suspension_damping: 1.0e4,
            axle_mass: 500.0, tyre_stiffness: 1.75e6}
  roughness: {kind: bump, height: 0.01, length: 1.0, position: 4.0}
  approach: 5.0
  speed: 20.0
analysis:
  kind: vehicle_passage
  free_vibration: 0.1
