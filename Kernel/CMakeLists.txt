add_library(dpm_kernel STATIC
  ForceEngine.cpp
  KickSweep.cpp
  LinearPairPassAvx2.cpp
  NeighbourList.cpp
  Options.cpp
  Simulation.cpp
  SimulationContactLaw.cpp
  SimulationOutput.cpp
  SimulationParticles.cpp
  SimulationRestart.cpp
  ThreadPool.cpp
  VectorPath.cpp)
target_link_libraries(dpm_kernel PUBLIC dpm_base dpm_species dpm_walls dpm_io dpm_boundaries
                      Boost::program_options Threads::Threads)
