#include "tick_hook.hpp"

#include <BulletDynamics/Dynamics/btDynamicsWorld.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

namespace flock2::detail {
namespace {

// btDynamicsWorld keeps its pre-tick callback protected and offers no getter. A pointer to the
// member formed inside a derived class has type `btInternalTickCallback btDynamicsWorld::*`
// and may then be applied to any world, which reads the callback without casting the world.
struct PreTickAccess : btDynamicsWorld {
  static constexpr btInternalTickCallback btDynamicsWorld::*kPreTick =
      &PreTickAccess::m_internalPreTickCallback;
};

struct Hook {
  btInternalTickCallback previous = nullptr;
  std::vector<std::pair<void*, SubstepListener>> listeners;
};

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::map<btDynamicsWorld*, Hook>& registry() {
  static std::map<btDynamicsWorld*, Hook> r;
  return r;
}

void trampoline(btDynamicsWorld* world, btScalar dt) {
  const Hook* hook = nullptr;
  {
    std::lock_guard lock(registryMutex());
    auto it = registry().find(world);
    if (it == registry().end()) return;
    hook = &it->second;  // map nodes are stable; listeners do not change while stepping
  }
  if (hook->previous) hook->previous(world, dt);
  for (const auto& [context, listener] : hook->listeners) listener(context, dt);
}

}  // namespace

void attachPreTick(btDynamicsWorld& world, void* context, SubstepListener listener) {
  std::lock_guard lock(registryMutex());
  auto [it, inserted] = registry().try_emplace(&world);
  if (inserted) {
    it->second.previous = world.*PreTickAccess::kPreTick;
    world.setInternalTickCallback(&trampoline, world.getWorldUserInfo(), /*isPreTick=*/true);
  }
  it->second.listeners.emplace_back(context, listener);
}

void detachPreTick(btDynamicsWorld& world, void* context) {
  std::lock_guard lock(registryMutex());
  auto it = registry().find(&world);
  if (it == registry().end()) return;
  auto& listeners = it->second.listeners;
  listeners.erase(std::remove_if(listeners.begin(), listeners.end(),
                                 [context](const auto& l) { return l.first == context; }),
                  listeners.end());
  if (!listeners.empty()) return;
  if (world.*PreTickAccess::kPreTick == &trampoline) {
    world.setInternalTickCallback(it->second.previous, world.getWorldUserInfo(), true);
  }
  registry().erase(it);
}

}  // namespace flock2::detail
