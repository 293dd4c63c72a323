// The spreading drivers' wall friction (--tool-mu-s, --tool-mu-r, --substrate-mu-s,
// --substrate-mu-r): the pair constants the force loop reads for the powder against the tool and
// against the substrate, with and without the options, for the real blade and roller drivers
// (set up with --check on the tiny scene: nothing runs, nothing is written).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "Drivers/Spreading/BladeSpreading.h"
#include "Drivers/Spreading/RollerSpreading.h"
#include "Walls/PlaneWall.h"

namespace {

using namespace dpm;

const std::vector<std::string> tinyScene = {"--width", "0.2e-3", "--length", "1.6e-3", "--powder-volume", "0.016e-9",
                                            "--heap-x-min", "0.2e-3", "--heap-x-max", "0.6e-3", "--layer-x-min",
                                            "0.6e-3", "--layer-x-max", "1.5e-3"};
const std::vector<std::string> tinyPowder = {"--mu-s", "0.1", "--mu-r", "0.005"};  // the tiny tests' friction

// Parses the tiny scene's options with the powder's friction and these, and sets the scene up.
template <class Driver>
std::unique_ptr<Driver> setUp(const std::vector<std::string>& extra,
                              const std::vector<std::string>& powder = tinyPowder) {
  auto driver = std::make_unique<Driver>();
  std::vector<std::string> args{"test", "--quiet", "--check"};
  args.insert(args.end(), tinyScene.begin(), tinyScene.end());
  args.insert(args.end(), powder.begin(), powder.end());
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  EXPECT_TRUE(driver->configure(int(argv.size()), argv.data()));
  driver->solve();
  return driver;
}

// What the force loop reads for a particle of the powder against itself, the substrate and the tool.
struct Pairs {
  PairParameters powder, substrate, tool;
};

Pairs pairsOf(Simulation& s) {
  const ParticleStore& p = s.particles();
  EXPECT_GT(p.size(), 100u);
  for (std::uint32_t species : p.species) EXPECT_EQ(species, p.species[0]) << "the powder is one species";
  EXPECT_EQ(s.walls().size(), 2u) << "the substrate and the tool";
  const Wall* substrate = nullptr;
  const Wall* tool = nullptr;
  for (const auto& w : s.walls()) (dynamic_cast<const PlaneWall*>(w.get()) ? substrate : tool) = w.get();
  EXPECT_TRUE(substrate && tool);
  const std::uint32_t powder = p.species[0];
  EXPECT_NE(substrate->species, powder);
  EXPECT_NE(tool->species, powder);
  EXPECT_NE(tool->species, substrate->species);
  const SpeciesTable& t = s.species();
  return {t.pair(powder, powder), t.pair(powder, substrate->species), t.pair(powder, tool->species)};
}

bool sameBits(const PairParameters& a, const PairParameters& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

PairParameters withFriction(PairParameters p, double muS, double muR) {
  p.slidingFriction = muS;
  p.rollingFriction = muR;
  return p;
}

template <class Driver>
void defaultsAreThePowders() {
  auto d = setUp<Driver>({});
  const Pairs pairs = pairsOf(*d);
  EXPECT_TRUE(sameBits(pairs.powder, PairParameters::from(d->scene().species())));
  EXPECT_EQ(pairs.powder.slidingFriction, 0.1);
  EXPECT_EQ(pairs.powder.rollingFriction, 0.005);
  // exactly the powder's constants, as every wall had before the options existed
  EXPECT_TRUE(sameBits(pairs.substrate, pairs.powder));
  EXPECT_TRUE(sameBits(pairs.tool, pairs.powder));
  EXPECT_EQ(d->scene().toolMuS, 0.1);
  EXPECT_EQ(d->scene().toolMuR, 0.005);
  EXPECT_EQ(d->scene().substrateMuS, 0.1);
  EXPECT_EQ(d->scene().substrateMuR, 0.005);
}

TEST(SpreadingWallFriction, DefaultsAreThePowdersConstantsBitForBitBlade) { defaultsAreThePowders<BladeSpreading>(); }
TEST(SpreadingWallFriction, DefaultsAreThePowdersConstantsBitForBitRoller) { defaultsAreThePowders<RollerSpreading>(); }

TEST(SpreadingWallFriction, DefaultsFollowMuSAndMuR) {
  auto d = setUp<BladeSpreading>({}, {"--mu-s", "0.2", "--mu-r", "0.04"});
  const Pairs pairs = pairsOf(*d);
  EXPECT_EQ(pairs.powder.slidingFriction, 0.2);
  EXPECT_TRUE(sameBits(pairs.tool, pairs.powder));
  EXPECT_TRUE(sameBits(pairs.substrate, pairs.powder));
  EXPECT_EQ(d->scene().toolMuS, 0.2);
  EXPECT_EQ(d->scene().substrateMuR, 0.04);
}

template <class Driver>
void toolFrictionOnlyOnTheTool() {
  auto d = setUp<Driver>({"--tool-mu-s", "0.3", "--tool-mu-r", "0.05"});
  const Pairs pairs = pairsOf(*d);
  EXPECT_EQ(pairs.powder.slidingFriction, 0.1);
  EXPECT_EQ(pairs.powder.rollingFriction, 0.005);
  EXPECT_TRUE(sameBits(pairs.tool, withFriction(pairs.powder, 0.3, 0.05)));  // the rest is the powder's
  EXPECT_TRUE(sameBits(pairs.substrate, pairs.powder));
}

TEST(SpreadingWallFriction, ToolOptionsSetThePowderToolPairOnlyBlade) { toolFrictionOnlyOnTheTool<BladeSpreading>(); }
TEST(SpreadingWallFriction, ToolOptionsSetThePowderToolPairOnlyRoller) { toolFrictionOnlyOnTheTool<RollerSpreading>(); }

template <class Driver>
void substrateFrictionOnlyOnTheSubstrate() {
  auto d = setUp<Driver>({"--substrate-mu-s", "0.7", "--substrate-mu-r", "0"});
  const Pairs pairs = pairsOf(*d);
  EXPECT_TRUE(sameBits(pairs.substrate, withFriction(pairs.powder, 0.7, 0.0)));
  EXPECT_TRUE(sameBits(pairs.tool, pairs.powder));
}

TEST(SpreadingWallFriction, SubstrateOptionsSetThePowderSubstratePairOnlyBlade) {
  substrateFrictionOnlyOnTheSubstrate<BladeSpreading>();
}
TEST(SpreadingWallFriction, SubstrateOptionsSetThePowderSubstratePairOnlyRoller) {
  substrateFrictionOnlyOnTheSubstrate<RollerSpreading>();
}

TEST(SpreadingWallFriction, WallFrictionAloneSwitchesTheFrictionLawsOn) {
  // a friction coefficient of 0 on every pair compiles the frictionless law: the walls' count too
  auto none = setUp<BladeSpreading>({}, {"--mu-s", "0", "--mu-r", "0"});
  EXPECT_FALSE(none->species().usesSliding());
  EXPECT_FALSE(none->species().usesRolling());
  auto tool = setUp<BladeSpreading>({"--tool-mu-s", "0.3"}, {"--mu-s", "0", "--mu-r", "0"});
  const Pairs pairs = pairsOf(*tool);
  EXPECT_EQ(pairs.powder.slidingFriction, 0.0);
  EXPECT_EQ(pairs.substrate.slidingFriction, 0.0);
  EXPECT_EQ(pairs.tool.slidingFriction, 0.3);
  EXPECT_TRUE(tool->species().usesSliding());
  EXPECT_FALSE(tool->species().usesRolling());
  auto substrate = setUp<RollerSpreading>({"--substrate-mu-r", "0.05"}, {"--mu-s", "0", "--mu-r", "0"});
  EXPECT_EQ(pairsOf(*substrate).substrate.rollingFriction, 0.05);
  EXPECT_FALSE(substrate->species().usesSliding());
  EXPECT_TRUE(substrate->species().usesRolling());
}

TEST(SpreadingWallFriction, OutOfRangeValuesAreRefusedWithTheOptionAndItsRange) {
  for (const std::string name : {"tool-mu-s", "tool-mu-r", "substrate-mu-s", "substrate-mu-r"})
    for (const std::string value : {"-0.1", "10.5", "nan", "inf"}) {
      BladeSpreading d;
      const std::vector<std::string> args{"test", "--quiet", "--check", "--" + name, value};
      std::vector<const char*> argv;
      for (const auto& a : args) argv.push_back(a.c_str());
      try {
        d.configure(int(argv.size()), argv.data());
        ADD_FAILURE() << "--" << name << " " << value << " was accepted";
      } catch (const OptionError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("--" + name), std::string::npos) << message;
        EXPECT_NE(message.find("0 <= " + name + " <= 10"), std::string::npos) << message;
      }
    }
}

}  // namespace
