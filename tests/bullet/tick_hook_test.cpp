// The flock coexists with tick callbacks the caller installed.
#include <gtest/gtest.h>

#include "bullet/test_world.hpp"
#include "flock2/bullet/flock.hpp"

namespace flock2 {
namespace {

struct CallerState {
  int pre = 0, post = 0;
  const Flock* flock = nullptr;  // when set, the pre-tick checks it runs before the flock
  int pre_ran_before_flock = 0;  // pre-tick calls that found the flock one substep behind
};

void callerPreTick(btDynamicsWorld* world, btScalar) {
  auto* s = static_cast<CallerState*>(world->getWorldUserInfo());
  ++s->pre;
  if (s->flock && s->flock->substeps() == s->pre - 1) ++s->pre_ran_before_flock;
}
void callerPostTick(btDynamicsWorld* world, btScalar) {
  auto* s = static_cast<CallerState*>(world->getWorldUserInfo());
  ++s->post;
}

TEST(TickHook, CallersCallbacksKeepRunningWithTheirOwnUserInfo) {
  testing::TestWorld w;
  CallerState state;
  w.world.setInternalTickCallback(&callerPostTick, &state, false);
  w.world.setInternalTickCallback(&callerPreTick, &state, true);
  {
    Flock flock(w.world, FlightParams{});
    flock.addBird({});
    state.flock = &flock;
    EXPECT_EQ(w.world.getWorldUserInfo(), &state);
    for (int i = 0; i < 10; ++i) w.world.stepSimulation(0.005f, 1, 0.005f);
    EXPECT_EQ(state.pre, 10);
    EXPECT_EQ(state.post, 10);
    EXPECT_EQ(flock.substeps(), 10);
    // The caller's callback runs first: every time, the flock had not yet taken that substep.
    EXPECT_EQ(state.pre_ran_before_flock, 10);
    state.flock = nullptr;
  }
  // Detaching restores the caller's own pre-tick callback.
  for (int i = 0; i < 5; ++i) w.world.stepSimulation(0.005f, 1, 0.005f);
  EXPECT_EQ(state.pre, 15);
  EXPECT_EQ(state.post, 15);
  EXPECT_EQ(w.world.getWorldUserInfo(), &state);
}

TEST(TickHook, TwoFlocksShareOneWorld) {
  testing::TestWorld w;
  Flock a(w.world, FlightParams{});
  a.addBird({});
  {
    Flock b(w.world, FlightParams{});
    b.addBird({Vec3(0, 0, 5), Vec3(10, 0, 0)});
    for (int i = 0; i < 4; ++i) w.world.stepSimulation(0.02f, 4, 0.005f);
    EXPECT_EQ(a.substeps(), 16);
    EXPECT_EQ(b.substeps(), 16);
  }
  w.world.stepSimulation(0.005f, 1, 0.005f);
  EXPECT_EQ(a.substeps(), 17);
}

}  // namespace
}  // namespace flock2
