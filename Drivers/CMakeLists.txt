add_subdirectory(SelfTests)
add_subdirectory(Spreading)
add_subdirectory(Examples)
add_subdirectory(Benchmarks)
