#include <gtest/gtest.h>

#include <memory>

#include "shield/follower_shield.hpp"
#include "world/formation_env.hpp"
#include "world/map_generator.hpp"

namespace fb {
namespace {

/// A leader that drives straight ahead whatever it sees, with no alternatives and no copy.
class Straight final : public Controller {
 public:
  void reset(const Map&, const Pose2&, uint64_t) override {}
  ControlOutput command(const LeaderView&) override { return {{0.4, 0.0}, ControlStatus::kOk}; }
};

struct Tally {
  int collisions = 0, decisions = 0;
  ControllerStats stats;
};

Tally drive(Controller& c, const Map& map, int episodes) {
  FormationEnv env;
  Tally t;
  for (int e = 0; e < episodes; ++e) {
    env.reset(map, 100 + e);
    fb::startEpisode(c, env, 100 + e);
    StepResult r;
    do {
      r = env.step(c.command(env.view()).command);
      ++t.decisions;
    } while (!r.terminated && !r.truncated);
    t.collisions += r.outcome != Outcome::kSuccess && r.outcome != Outcome::kTimeout;
    t.stats.shielded += c.stats().shielded;
    t.stats.interventions += c.stats().interventions;
  }
  return t;
}

/// Any leader can wear the shield: a leader without alternatives gets the action table nearest
/// to its command as candidates. Driving straight into the room's walls collides in most
/// episodes; behind the shield it never does, and the shield vets every decision but changes
/// only some.
TEST(Shield, KeepsALeaderWithoutAlternativesFromCollidingAndChangesOnlySomeDecisions) {
  const Map hard = buildRoom(fixedRoom("hard"));
  Straight alone;
  const Tally a = drive(alone, hard, 8);
  EXPECT_GE(a.collisions, 6);
  ShieldSettings s;
  s.on = true;
  ShieldedController shielded(std::make_unique<Straight>(), s);
  const Tally b = drive(shielded, hard, 8);
  EXPECT_EQ(b.collisions, 0);
  EXPECT_EQ(b.stats.shielded, b.decisions);
  EXPECT_GT(b.stats.interventions, 0);
  EXPECT_LT(b.stats.interventions, b.decisions);
}

TEST(Shield, OffItPassesTheLeaderThroughAndBadSettingsAreRefused) {
  const Map hard = buildRoom(fixedRoom("hard"));
  Straight alone;
  ShieldedController off(std::make_unique<Straight>(), ShieldSettings{});
  const Tally a = drive(alone, hard, 2), b = drive(off, hard, 2);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_EQ(b.stats.shielded, 0);
  ShieldSettings bad;
  bad.on = true;
  bad.horizon = 0;
  EXPECT_THROW(ShieldedController(std::make_unique<Straight>(), bad), std::invalid_argument);
  EXPECT_THROW(ShieldedController(nullptr, ShieldSettings{}), std::invalid_argument);
}

}  // namespace
}  // namespace fb
