# The paper's Table I ("Representative Bekker parameters used as lookup values in both
# simulation and hardware pipelines"), SI units. Engineering estimates, not site measurements.
force_unit: N
soils:
  pavement:   {k_c: 1.0e6, k_phi: 1.0e7, n: 1.0, source: "paper Table I: pavement (compacted)"}
  gravel:     {k_c: 0.0,   k_phi: 5.0e5, n: 1.0, source: "paper Table I: gravel (3-6 mm)"}
  wood_chips: {k_c: 7.0e3, k_phi: 1.5e6, n: 0.8, source: "paper Table I: wood chips (dry)"}
  loam:       {k_c: 1.0e3, k_phi: 1.8e6, n: 1.0, source: "paper Table I: loam / field dirt"}
  grass:      {k_c: 1.0e3, k_phi: 1.2e6, n: 0.9, source: "paper Table I: grass (moist)"}
  sand:       {k_c: 2.0e3, k_phi: 5.0e5, n: 1.2, source: "paper Table I: loose dune sand"}
