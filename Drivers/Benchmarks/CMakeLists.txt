dpm_add_driver(HeapBenchmark HeapBenchmark.cpp)
target_link_libraries(HeapBenchmark PRIVATE dpm_spreading)
dpm_add_driver(ScalingBenchmark ScalingBenchmark.cpp)
target_link_libraries(ScalingBenchmark PRIVATE dpm_spreading)
find_package(benchmark REQUIRED)
add_executable(ContactLawMicroBenchmark ContactLawMicroBenchmark.cpp)
target_link_libraries(ContactLawMicroBenchmark PRIVATE dpm_species benchmark::benchmark)
# AccuracyCost.py (issue 5, item 3) is a Python driver (/usr/bin/python3): nothing to build; its test is benchmark.AccuracyCostTiny in Tests/CMakeLists.txt.
