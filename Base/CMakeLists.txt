# The bottom layer: the vector type, physical constants, the particle store. Includes nothing else
# of the project.
add_library(dpm_base STATIC ParticleStore.cpp)
target_include_directories(dpm_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpm_base PUBLIC Eigen3::Eigen)
