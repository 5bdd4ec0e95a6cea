#pragma once
// Chains listeners onto a world's internal pre-tick callback without taking it from the caller.

#include <LinearMath/btScalar.h>

class btDynamicsWorld;

namespace flock2::detail {

/// A listener called at the start of every substep with the substep length [s].
using SubstepListener = void (*)(void* context, btScalar dt);

/// Adds a listener to `world`'s pre-tick callback. The first listener installs a trampoline that
/// first calls whatever pre-tick callback the world had (with the world user info unchanged),
/// then every listener in the order attached.
void attachPreTick(btDynamicsWorld& world, void* context, SubstepListener listener);

/// Removes a listener; the last one out restores the world's original pre-tick callback, if
/// the trampoline is still the installed one.
void detachPreTick(btDynamicsWorld& world, void* context);

}  // namespace flock2::detail
