# Published Bekker parameters from J. Y. Wong, "Theory of Ground Vehicles", 4th ed., 2008
# (terrain values table), as Wong prints them: k_c in kN/m^(n+1), k_phi in kN/m^(n+2).
# force_unit: kN converts them to N on load (x 10^3).
# Read from ../shared/data/terramechanics/values.md, section A (rows 0, 1, 3, 7, 8, 13, 17),
# which cites the retrieved Project Chrono SCM parameter function and corroborating sources.
force_unit: kN
soils:
  dry_sand:         {k_c: 0.99,  k_phi: 1528.43, n: 1.1,  source: "Wong 2008: dry sand (LLL)"}
  sandy_loam_15:    {k_c: 5.27,  k_phi: 1515.04, n: 0.7,  source: "Wong 2008: sandy loam, 15% moisture (LLL)"}
  sandy_loam_11:    {k_c: 52.53, k_phi: 1127.97, n: 0.9,  source: "Wong 2008: sandy loam, 11% (Michigan, Strong & Buchele)"}
  clayey_soil_38:   {k_c: 13.19, k_phi: 692.15,  n: 0.5,  source: "Wong 2008: clayey soil, 38% (Thailand)"}
  clayey_soil_55:   {k_c: 16.03, k_phi: 1262.53, n: 0.7,  source: "Wong 2008: clayey soil, 55% (Thailand)"}
  lete_sand:        {k_c: 102.0, k_phi: 5301.0,  n: 0.79, source: "Wong 2008: LETE sand"}
  grenville_loam:   {k_c: 0.06,  k_phi: 5880.0,  n: 1.01, source: "Wong 2008: Grenville loam, 24%"}
