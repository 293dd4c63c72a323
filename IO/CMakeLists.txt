# Files: HDF5, XDMF, JSON, restart files, atomic writes, the snapshot reader.
add_library(dpm_io STATIC AtomicFile.cpp Hdf5Writer.cpp JsonWriter.cpp ParticleStoreRestart.cpp RestartFile.cpp
            SnapshotReader.cpp XdmfWriter.cpp)
target_include_directories(dpm_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(dpm_io PUBLIC dpm_base ${HDF5_C_LIBRARIES})
