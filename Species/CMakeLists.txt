add_library(dpm_species STATIC PairParameters.cpp SpeciesParameters.cpp SpeciesTable.cpp HertzCollision.cpp)
target_link_libraries(dpm_species PUBLIC dpm_base)
