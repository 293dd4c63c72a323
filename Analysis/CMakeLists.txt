add_library(dpm_analysis STATIC LayerMetrics.cpp)
target_include_directories(dpm_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpm_analysis PUBLIC dpm_kernel)
