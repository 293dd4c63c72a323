# Where particles enter and leave: the periodic box, deletion planes, insertion, the size distribution.
add_library(dpm_boundaries STATIC DeletionBoundary.cpp InsertionBoundary.cpp ParticleSizeDistribution.cpp RandomFill.cpp)
target_link_libraries(dpm_boundaries PUBLIC dpm_base dpm_io)
