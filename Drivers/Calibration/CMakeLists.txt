# The calibration experiments: they take the spreading drivers' powder options (PowderParameters,
# in dpm_spreading).
# The rotating drum (docs/rotating-drum.md) and its surface analysis (Analysis/Drum/).
dpm_add_driver(RotatingDrum RotatingDrum.cpp)
target_link_libraries(RotatingDrum PRIVATE dpm_spreading dpm_analysis_drum)
