add_library(dpm_species STATIC SpeciesParameters.cpp SpeciesTable.cpp)
target_include_directories(dpm_species PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpm_species PUBLIC Eigen3::Eigen)
