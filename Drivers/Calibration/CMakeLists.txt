# The calibration experiments (docs/calibration.md, docs/rotating-drum.md): they take the spreading
# drivers' powder options (PowderParameters, in dpm_spreading).
dpm_add_driver(AngleOfRepose AngleOfRepose.cpp)
target_link_libraries(AngleOfRepose PRIVATE dpm_spreading)
dpm_add_driver(ApparentDensity ApparentDensity.cpp)
target_link_libraries(ApparentDensity PRIVATE dpm_spreading)
# The rotating drum (docs/rotating-drum.md) and its surface analysis (Analysis/Drum/).
dpm_add_driver(RotatingDrum RotatingDrum.cpp)
target_link_libraries(RotatingDrum PRIVATE dpm_spreading dpm_analysis_drum)
