# One passage of a two-axle truck over a road bridge, with its time histories: the 25 m simply supported deck of
# configs/road_vbi.yaml (m = 12 t/m, EI = 3.0e10 N m^2, f1 = 3.97 Hz, 2 % damping, 10 modes) and its truck (a
# half car with truck_2axle's masses and geometry and the suspension one decade softer, 6e5 N/m and 1e4 N s/m per
# axle), at 80 km/h on the first realisation of an ISO 8608 class B road (good) with 50 m of approach.
# Deflection and acceleration at midspan and at the quarter point, tyre forces, body bounce and pitch.
#   bridgesim run configs/road_passage.yaml
#   bridgesim plot runs/road_passage/<hash8> -o passage.png
# With {kind: truck_2axle} (the preset's 6e6 N/m suspension) or a class C road the tyres lose contact and the
# run's messages and figure say that the results are not physical (README, Road bridges).
name: road_passage
seed: 20261215
model:
  kind: beam
  spans: [25.0]
  bending_stiffness: 3.0e10
  mass_per_length: 12000.0
  damping: 0.02
  modes: 10
load:
  kind: vehicle
  vehicle:
    kind: half_car
    body_mass: 10500.0
    pitch_inertia: 50000.0
    axles:
      - {position: 2.5, suspension_stiffness: 6.0e5, suspension_damping: 1.0e4, axle_mass: 900.0, tyre_stiffness: 1.75e6}
      - {position: -2.5, suspension_stiffness: 6.0e5, suspension_damping: 1.0e4, axle_mass: 900.0, tyre_stiffness: 1.75e6}
  speed: 22.22
  roughness: {kind: iso8608, class: B}
  approach: 50.0
analysis:
  kind: vehicle_passage
  points: [12.5, 6.25]
