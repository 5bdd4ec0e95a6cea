#pragma once
// A minimal Bullet world for the adapter tests, built the way a caller would.

#include <btBulletDynamicsCommon.h>

#include <span>

#include "flock2/bullet/turn_demand_source.hpp"

namespace flock2::testing {

/// A dynamics world with the default dispatcher, a dbvt broadphase and the sequential solver.
struct TestWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

/// The same turn demand for every bird, every substep.
class ConstantDemand final : public TurnDemandSource {
 public:
  explicit ConstantDemand(TurnDemand demand) : demand_(demand) {}
  void computeDemands(const SubstepView&, std::span<TurnDemand> d) override {
    for (TurnDemand& x : d) x = demand_;
  }

 private:
  TurnDemand demand_;
};

}  // namespace flock2::testing
