# General coarse graining here; the spreading layer's metrics (MF, uniformity, master curve) in Spreading/;
# the heap profile, angle of repose and bulk densities of the calibration drivers in Calibration/
add_library(dpm_analysis STATIC CoarseGraining.cpp Calibration/HeapProfile.cpp Calibration/PackingDensity.cpp
            Spreading/LayerMetrics.cpp Spreading/LayerUniformity.cpp Spreading/MasterCurveFit.cpp
            Spreading/SlabSolidFraction.cpp)
target_link_libraries(dpm_analysis PUBLIC dpm_kernel)

# Fits the paper's master curve cv(MF) to a set of runs' summary.json files (a tool, not a driver).
add_executable(FitMasterCurve Spreading/FitMasterCurve.cpp)
target_link_libraries(FitMasterCurve PRIVATE dpm_analysis)

# The free surface and dynamic angle of repose in a rotating drum (Drum/; the RotatingDrum driver).
add_library(dpm_analysis_drum STATIC Drum/DrumSurface.cpp Drum/Avalanches.cpp)
target_link_libraries(dpm_analysis_drum PUBLIC dpm_analysis)

# Measures a finished spreading run's layer uniformity again with other coarse-graining settings
# (a tool, not a driver): the kernel width's effect on cv without rerunning.
add_executable(MeasureLayer Spreading/MeasureLayer.cpp)
target_link_libraries(MeasureLayer PRIVATE dpm_analysis dpm_io)
