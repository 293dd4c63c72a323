add_subdirectory(SelfTests)
