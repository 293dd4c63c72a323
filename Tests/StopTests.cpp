// Runs that cannot start: a guard that stops the run in its first force computation writes the
// same summary and HDF5 status as a stop at any later step, and names the initial state as the
// cause; a time step that comes out 0, subnormal, infinite or NaN is refused before any output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "Tests/TestScene.h"

namespace {

using namespace dpm;
using dpm::test::Scene;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string runFolder(const std::string& name) { return "dpm-tests/stop/" + name; }

void configureAndSolve(Scene& scene, const std::string& name, const std::string& timeMax = "1e-4") {
  std::filesystem::remove_all(runFolder(name));
  std::vector<std::string> args{"test", "--out", runFolder(name), "--quiet", "--time-max", timeMax};
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  ASSERT_TRUE(scene.configure(int(argv.size()), argv.data()));
  scene.solve();
}

TEST(StopAtStepZero, WritesTheSummaryAndTheStatusAndNamesTheInitialState) {
  Scene scene;
  scene.setup = [](Scene& s) {
    s.species().add(SpeciesParameters{});
    s.particles().add(Vec3(0, 0, 0), Vec3::Zero(), 20e-6, test::density, 0);
    s.particles().add(Vec3(15e-6, 0, 0), Vec3::Zero(), 20e-6, test::density, 0);  // 25 um deep
  };
  try {
    configureAndSolve(scene, "overlap");
    FAIL() << "the run did not stop";
  } catch (const RunStopped& e) {
    EXPECT_NE(std::string(e.what()).find("in the initial state"), std::string::npos) << e.what();
  }
  const std::string summary = readFile(runFolder("overlap") + "/summary.json");
  EXPECT_NE(summary.find("\"finished\": false"), std::string::npos) << summary;
  EXPECT_NE(summary.find("in the initial state"), std::string::npos);
  EXPECT_NE(summary.find("\"steps\": 0"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(runFolder("overlap") + "/run.h5"));
  EXPECT_FALSE(std::filesystem::exists(runFolder("overlap") + "/run.h5.part"));
}

// One particle above a plane with a species whose stiffness leaves no usable time step.
void refusedTimeStep(const std::string& name, double stiffness, double density, double radius,
                     const std::string& timeMax = "1e-4") {
  Scene scene;
  scene.setup = [=](Scene& s) {
    SpeciesParameters species;
    species.density = density;
    species.setNormal(stiffness, 0.0);
    s.species().add(species);
    s.addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    s.particles().add(Vec3(0, 0, 2.0 * radius), Vec3::Zero(), radius, density, 0);
  };
  try {
    configureAndSolve(scene, name, timeMax);
    FAIL() << name << ": the run was not refused";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("option --time-"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(runFolder(name))) << name << ": output left behind";
}

TEST(DegenerateTimeStep, IsRefusedBeforeAnyOutput) {
  refusedTimeStep("huge-stiffness", 1e300, 4430.0, 20e-6);  // t_c about 1e-156 s: subnormal steps
  refusedTimeStep("tiny-particle", 2.2, 4430.0, 1e-160);    // a mass of 1e-476: t_c = 0
  refusedTimeStep("huge-density", 2.2, 1e308, 1e5);         // an infinite mass: t_c infinite
  refusedTimeStep("too-many-steps", 2.2, 4430.0, 20e-6, "1e9");
}

}  // namespace
