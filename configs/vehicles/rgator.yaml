# John Deere R-Gator (Ackermann steering, 6 wheels), the paper's field vehicle.
name: rgator
drive: ackermann
mass_kg: 658.0              # SPEC §3: about 658 kg curb weight (Gator 6x4 family)
wheels: 6
wheel_radius_m: 0.3175      # ASSUMED tyres 25x12-9 (SPEC §3): 25 in outer diameter -> R = 0.3175 m
tyre_width_m: 0.3048        # 25x12-9: 12 in section width
wheelbase_m: 1.87           # ASSUMED: front axle to the middle of the rear tandem
track_m: 1.27               # ASSUMED
footprint_length_m: 3.0     # ASSUMED outer dimensions
footprint_width_m: 1.6
max_steering_angle_rad: 0.55  # ASSUMED; R_min = L / tan(phi_max) = 3.06 m is derived from it
speed_mps: 2.0              # ASSUMED nominal autonomous speed off-road
pitch_limit_rad: 0.35       # ASSUMED: 20 deg
roll_limit_rad: 0.26        # ASSUMED: 15 deg, utility vehicles with a high centre of mass
sinkage_limit: 0.3          # ASSUMED
