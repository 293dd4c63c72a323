# The calibration experiments (docs/calibration.md): they take the spreading drivers' powder options
# (PowderParameters, in dpm_spreading).
dpm_add_driver(AngleOfRepose AngleOfRepose.cpp)
target_link_libraries(AngleOfRepose PRIVATE dpm_spreading)
dpm_add_driver(ApparentDensity ApparentDensity.cpp)
target_link_libraries(ApparentDensity PRIVATE dpm_spreading)
