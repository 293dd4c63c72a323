#pragma once
// The exit convention of the analysis tools: 0 done, 1 a failure, 2 bad input (ToolBadInput: the
// message names the option or file); a failure is one line "PROGRAM: error: MESSAGE" on stderr.
#include <cstdio>
#include <stdexcept>

namespace dpm {

struct ToolBadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Calls run() (which returns the exit code) and turns what it throws into the exit code above.
template <class Run>
int runTool(const char* program, Run&& run) {
  try {
    return run();
  } catch (const ToolBadInput& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace dpm
