#pragma once
// The state of a Bullet world that a checkpoint keeps: every dynamic rigid body's transform and
// velocities, and the contact points Bullet carries from one substep to the next (docs/design.md,
// "Checkpoints and Bullet's hidden state").

#include "flock2/io/state_stream.hpp"

class btDiscreteDynamicsWorld;

namespace flock2 {

/// Makes a world's results independent of what its broadphase tree and its pair and manifold
/// arrays looked like in the past, so a world rebuilt from a checkpoint steps like the original:
/// sets btDispatcherInfo::m_deterministicOverlappingPairs, which has the narrowphase visit pairs
/// in order of their proxies' ids and the island solver see only manifolds with contact points,
/// sorted by island and by the ids of both bodies. Results change only where a body touches two
/// or more objects at once (the order its contacts are solved in becomes fixed).
void makeWorldOrderIndependent(btDiscreteDynamicsWorld& world);

/// Writes every dynamic (non-static, non-kinematic) rigid body of `world`, in the order of the
/// world's collision object array: its index there, the transform, linear and angular velocity
/// (all four lanes of Bullet's vectors, bit for bit), activation state and deactivation time;
/// then every contact manifold that holds points, with each point's every field (positions,
/// normal, distance, friction, the impulses that warm-start the solver, lifetime). Throws
/// CheckpointError when a dynamic body is asleep (Bullet skips a sleeping body's contacts, so a
/// rebuilt world could not recreate them): bodies must have DISABLE_DEACTIVATION, as birds do.
void saveWorldState(const btDiscreteDynamicsWorld& world, StateWriter& out);

/// Puts what saveWorldState() wrote into `world`, which must have been built the same way (same
/// objects, added in the same order; the checkpoint's scene hash checks that): sets each body's
/// velocities and transform (which also resets the transform Bullet interpolates from) and its
/// AABB, runs the collision detection once so every overlapping pair has its algorithm and
/// manifold, empties every manifold and refills those the checkpoint lists with their points in
/// their order. With `contacts` false the manifolds are left empty (only for showing that the
/// contact points matter). Throws CheckpointError when a body or a manifold of the checkpoint has
/// no counterpart in `world`.
void restoreWorldState(btDiscreteDynamicsWorld& world, StateReader& in, bool contacts = true);

}  // namespace flock2
