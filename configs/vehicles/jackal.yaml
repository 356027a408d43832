# Clearpath Jackal UGV (differential drive, 4 wheels). Every value with its source or assumption.
name: jackal
drive: differential
mass_kg: 17.0               # Clearpath Jackal datasheet: 17 kg (URDF jackal.urdf.xacro totals ~18.4 kg with sensors; SPEC §3)
wheels: 4
wheel_radius_m: 0.098       # jackal_description URDF: wheel_radius 0.098 m
tyre_width_m: 0.040         # jackal_description URDF: wheel_width 0.040 m
wheelbase_m: 0.262          # jackal_description URDF: wheelbase 0.262 m
track_m: 0.37559            # jackal_description URDF: track 0.37559 m
footprint_length_m: 0.508   # Clearpath datasheet: 508 x 430 mm outer dimensions
footprint_width_m: 0.430
min_turning_radius_m: 0.5   # ASSUMED: the paper plans Dubins/Reeds-Shepp paths for it; 0.5 m keeps wheel slip low
speed_mps: 1.0              # SPEC §3 nominal speed (datasheet maximum is 2.0 m/s)
pitch_limit_rad: 0.52       # ASSUMED: 30 deg, below the datasheet's 45 deg maximum climb grade
roll_limit_rad: 0.44        # ASSUMED: 25 deg side slope (roll-over margin of a 0.25 m high, 0.38 m track base)
sinkage_limit: 0.8          # ASSUMED: immobilised at z/R = 0.8 (C_soil = 1 is full burial, paper §III); UCB sand (0.96) is then avoided
