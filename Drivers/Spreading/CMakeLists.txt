add_library(dpm_spreading STATIC PowderParameters.cpp SpreadingParameters.cpp SpreadingSimulation.cpp SpreadingState.cpp)
target_link_libraries(dpm_spreading PUBLIC dpm_kernel dpm_analysis)
dpm_add_driver(BladeSpreading BladeSpreading.cpp)
target_link_libraries(BladeSpreading PRIVATE dpm_spreading)
dpm_add_driver(RollerSpreading RollerSpreading.cpp)
target_link_libraries(RollerSpreading PRIVATE dpm_spreading)
dpm_add_driver(MultiLayerSpreading MultiLayerSpreading.cpp MultiLayerOutput.cpp MultiLayerState.cpp
               MultiLayerParameters.cpp MultiLayerMain.cpp)
target_link_libraries(MultiLayerSpreading PRIVATE dpm_spreading)
