add_library(dpm_species STATIC SpeciesParameters.cpp SpeciesTable.cpp)
target_link_libraries(dpm_species PUBLIC dpm_base)
