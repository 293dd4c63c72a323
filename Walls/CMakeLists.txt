add_library(dpm_walls STATIC PlaneWall.cpp ConvexPolyhedronWall.cpp CylinderWall.cpp)
target_link_libraries(dpm_walls PUBLIC dpm_base)
