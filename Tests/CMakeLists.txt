find_package(GTest REQUIRED)
include(GoogleTest)

function(dpm_add_unit_test NAME)
  add_executable(${NAME} ${ARGN})
  target_link_libraries(${NAME} PRIVATE dpm_kernel GTest::gtest_main)
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60)
endfunction()

dpm_add_unit_test(OutputTests OutputTests.cpp)
