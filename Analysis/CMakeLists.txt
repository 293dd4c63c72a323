add_library(dpm_analysis STATIC LayerMetrics.cpp CoarseGraining.cpp LayerUniformity.cpp MasterCurveFit.cpp)
target_include_directories(dpm_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpm_analysis PUBLIC dpm_kernel)

# Fits the paper's master curve cv(MF) to a set of runs' summary.json files (not a driver).
add_executable(FitMasterCurve FitMasterCurve.cpp)
target_link_libraries(FitMasterCurve PRIVATE dpm_analysis dpm_kernel)
