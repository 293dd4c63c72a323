add_library(dpm_walls STATIC PlaneWall.cpp ConvexPolyhedronWall.cpp CylinderWall.cpp)
target_include_directories(dpm_walls PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpm_walls PUBLIC dpm_species)
