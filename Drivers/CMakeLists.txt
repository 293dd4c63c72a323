add_subdirectory(SelfTests)
add_subdirectory(Spreading)
