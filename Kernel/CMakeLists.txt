add_library(dpm_kernel STATIC
  AtomicFile.cpp
  DeletionBoundary.cpp
  InsertionBoundary.cpp
  ParticleSizeDistribution.cpp
  Hdf5Writer.cpp
  JsonWriter.cpp
  NeighbourList.cpp
  Options.cpp
  ParticleStore.cpp
  RestartFile.cpp
  Simulation.cpp
  SimulationRestart.cpp
  SnapshotReader.cpp
  ThreadPool.cpp
  WallContacts.cpp
  XdmfWriter.cpp)
target_include_directories(dpm_kernel PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(dpm_kernel PUBLIC dpm_species dpm_walls Eigen3::Eigen Boost::program_options
                      ${HDF5_C_LIBRARIES} Threads::Threads)
