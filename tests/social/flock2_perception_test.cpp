// Flock2Perception on hand-built neighbourhoods: which term acts, and toward what.
#include "flock2/social/flock2_perception.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "flock2/bullet/demand_chain.hpp"
#include "flock2/social/social_terms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace flock2 {
namespace {

// Birds level along +x at 50 m; the altitude bands and every term off unless a test sets one.
struct Fixture {
  FlockSnapshot snapshot;
  Neighbourhood neighbours;
  SocialParams params;
  PeriodicBox box;  // not wrapped

  explicit Fixture(const std::vector<Vec3>& positions) {
    snapshot.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      snapshot.position[i] = positions[i];
      snapshot.velocity[i] = Vec3(10, 0, 0);
    }
    neighbours.resize(positions.size());
    params.avoid = params.align = params.cohesion = params.boundary = 0;
    params.ground_band = params.ceiling_band = 0;
    params.targets = TargetReading::kLiteral;  // the demand is the sum itself
    params.boundary_centroid = BoundaryCentroid::kFlock;
  }
  // Bird 0's demand with the current params.
  TurnDemand demandOfBird0() {
    Flock2Perception perception(params, box, AltitudeLimits{});
    perception.resize(snapshot.size());
    std::vector<TurnDemand> demands(snapshot.size());
    perception.computeDemands({snapshot, &neighbours, 0.0, 0.005, 1}, demands);
    return demands[0];
  }
};

// Bird 0 at 50 m with `orientation`, flying as every bird does (+x unless a test changes it),
// with one neighbour at `neighbour`, its nearest; the frame and the terms are the test's.
Fixture withOneNeighbour(const Vec3& neighbour, const Quat& orientation) {
  Fixture f({Vec3(0, 50, 0), neighbour});
  f.snapshot.orientation[0] = orientation;
  f.neighbours.count[0] = 1;
  f.neighbours.nearest[0][0] = 1;
  return f;
}

// In f's bearing frame a neighbour flying as bird 0 does is straight ahead: no alignment demand.
void expectNoAlignmentBearing(Fixture& f) {
  f.params.align = 0.6;
  EXPECT_NEAR(f.demandOfBird0().pitch, 0.0, 1e-12);
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.0, 1e-12);
  f.params.align = 0.0;
}

TEST(Flock2Perception, TheDemandIsTheSumOfEveryTermOnTheSphere) {
  // Bird 0 at 8 m above the ground band's top, with 3 neighbours around it and a flock centroid
  // far behind: avoidance, alignment, cohesion, boundary and the ground band all act at once.
  std::vector<Vec3> positions = {Vec3(0, 8, 0), Vec3(1.5, 8.5, 0.5), Vec3(3, 9, -2), Vec3(2, 7, 3)};
  for (int k = 0; k < 10; ++k) positions.push_back(Vec3(-50, 20, 10));
  Fixture f(positions);
  f.snapshot.velocity[1] = Vec3(8, 1, 4);
  f.snapshot.velocity[2] = Vec3(9, -1, 3);
  f.snapshot.velocity[3] = Vec3(10, 0, 5);
  f.neighbours.count[0] = 3;
  for (int m = 0; m < 3; ++m) f.neighbours.nearest[0][m] = std::uint32_t(m + 1);
  f.neighbours.visible[0] = 3;
  f.params.avoid = 0.02;
  f.params.align = 0.5;
  f.params.cohesion = 0.1;
  f.params.boundary = 0.2;
  f.params.boundary_size = 20;
  f.params.ground_band = 10;
  f.params.ground_strength = 0.3;
  const Quat q = f.snapshot.orientation[0];
  const Vec3 p0 = positions[0];
  TurnDemand sum;
  auto add = [&sum](const TurnDemand& t) { sum.yaw += t.yaw, sum.pitch += t.pitch; };
  add(avoidanceTerm(q, positions[1] - p0, 0.02, f.params.avoid_floor));
  add(alignmentTerm(q, (Vec3(8, 1, 4) + Vec3(9, -1, 3) + Vec3(10, 0, 5)) / 3, 0.5));
  add(cohesionTerm(q, (positions[1] + positions[2] + positions[3]) / 3 - p0, 0.1));
  const Vec3 c = flockCentroid(f.snapshot.position, f.box);
  add(boundaryTermAt(q, c - p0, boundaryWeight(3, 20, 0.2)));
  add(altitudeTerm(BodyFrame::of(q), Vec3(1, 0, 0), 8.0, 150.0 - 8.0, 10, 0.3,
                   f.params.ceiling_band, f.params.ceiling_strength));
  // Every term is non-zero here, so the test would see one that was dropped.
  ASSERT_GT(std::abs(boundaryTermAt(q, c - p0, boundaryWeight(3, 20, 0.2)).yaw), 0.01);
  const TurnDemand expected = onSphere(sum);
  const TurnDemand got = f.demandOfBird0();
  EXPECT_NEAR(got.yaw, expected.yaw, 1e-12);
  EXPECT_NEAR(got.pitch, expected.pitch, 1e-12);
  EXPECT_GT(std::abs(got.pitch), 0.01);
}

TEST(Flock2Perception, TheFlockCentroidIsTheCircularMeanAlongWrappedAxes) {
  // Two birds either side of the wrapped x seam, at x = 95 and -95 of [-100, 100]: 10 m apart
  // through the seam, so their centroid is on the seam, not at x = 0 where the plain mean is.
  const std::vector<Vec3> birds = {Vec3(95, 40, 20), Vec3(-95, 60, 40)};
  PeriodicBox box;
  box.wrap_x = true;  // z is not wrapped: the plain mean there
  const Vec3 c = flockCentroid(birds, box);
  EXPECT_NEAR(std::abs(c.x()), 100.0, 1e-9);
  EXPECT_NEAR(c.y(), 50.0, 1e-12);
  EXPECT_NEAR(c.z(), 30.0, 1e-12);
  // Three birds at x = -90, -80 and 90: through the seam their mean is at -93.33.
  const std::vector<Vec3> three = {Vec3(-90, 0, 0), Vec3(-80, 0, 0), Vec3(90, 0, 0)};
  const Vec3 c3 = flockCentroid(three, box);
  const double a = 2 * std::numbers::pi / 200;  // radians per metre of x
  const double expected =
      -100 + std::atan2(std::sin(a * 10) + std::sin(a * 20) + std::sin(a * 190),
                        std::cos(a * 10) + std::cos(a * 20) + std::cos(a * 190)) /
                 a;
  EXPECT_NEAR(c3.x(), expected, 1e-9);
  EXPECT_NEAR(c3.x(), -93.3, 0.2);  // close to the mean of -90, -80 and -110
  // Unwrapped, both are the arithmetic mean.
  EXPECT_NEAR(flockCentroid(three, PeriodicBox{}).x(), -80.0 / 3, 1e-12);
  EXPECT_EQ(flockCentroid({}, box), Vec3::Zero());
}

TEST(Flock2Perception, AvoidanceActsOnlyInsideTheAvoidRadius) {
  Fixture f({Vec3(0, 50, 0), Vec3(3, 50, 1)});  // the neighbour 3.16 m away, 18.4 deg right
  f.neighbours.count[0] = 1;
  f.neighbours.nearest[0][0] = 1;
  f.params.avoid = 0.02;
  const double d = std::sqrt(10.0), bearing = std::atan2(1.0, 3.0);
  // avoid_radius 0 (the paper): at any distance, k_avoid / d times the bearing, turning away.
  EXPECT_NEAR(f.demandOfBird0().yaw, -0.02 / d * bearing, 1e-12);
  f.params.avoid_radius = 4.0;
  EXPECT_NEAR(f.demandOfBird0().yaw, -0.02 / d * bearing, 1e-12);
  f.params.avoid_radius = 3.0;  // the neighbour is outside: no avoidance
  EXPECT_EQ(f.demandOfBird0().yaw, 0.0);
  EXPECT_EQ(f.demandOfBird0().pitch, 0.0);
}

TEST(Flock2Perception, APeripheralBirdTurnsTowardTheFlockOrTheVisibleCentroid) {
  // Bird 0 sees 2 birds ahead and to the right; the flock's centroid is behind-left of it
  // (many birds far to -x, -z that it does not see).
  std::vector<Vec3> positions = {Vec3(0, 50, 0), Vec3(5, 50, 3), Vec3(5, 50, 7)};
  for (int k = 0; k < 20; ++k) positions.push_back(Vec3(-60, 50, -60));
  Fixture f(positions);
  f.neighbours.visible[0] = 2;
  f.neighbours.visible_offset[0] = Vec3(5, 0, 5);  // mean of (5, 0, 3) and (5, 0, 7)
  f.params.boundary = 0.1;
  f.params.boundary_size = 20;
  const double w = 0.1 * (20 - 2) / 20.0;
  const Vec3 c = flockCentroid(f.snapshot.position, f.box);
  const double to_flock = std::atan2(c.z(), c.x());         // bird 0 is at the origin of x-z
  ASSERT_LT(to_flock, -0.5 * std::numbers::pi);             // behind, to the left
  EXPECT_NEAR(f.demandOfBird0().yaw, w * to_flock, 1e-12);  // the paper: toward C
  f.params.boundary_centroid = BoundaryCentroid::kVisible;
  EXPECT_NEAR(f.demandOfBird0().yaw, w * std::atan2(5.0, 5.0), 1e-12);
  // A bird that sees B or more is not peripheral under either reading.
  f.neighbours.visible[0] = 20;
  EXPECT_EQ(f.demandOfBird0().yaw, 0.0);
}

TEST(Flock2Perception, WithBoundaryInViewABirdSteersOnlyToACentreItCanSee) {
  // Bird 0 flies along +x and sees nobody; the flock is first straight behind it (inside the
  // 70 degree blind cone of a 290 degree field of view), then behind and to the side, at 135
  // degrees from its forward axis (inside the field of view).
  for (const double z : {0.0, -60.0}) {
    std::vector<Vec3> positions = {Vec3(0, 50, 0)};
    for (int k = 0; k < 20; ++k) positions.push_back(Vec3(-60, 50, z));
    Fixture f(positions);
    f.params.boundary = 0.1;
    f.params.boundary_size = 20;
    const TurnDemand paper = f.demandOfBird0();
    EXPECT_GT(std::abs(paper.yaw), 0.05) << "the paper's term acts whatever the direction";
    f.params.boundary_in_view = true;
    f.params.field_of_view = 290.0 * std::numbers::pi / 180;
    const TurnDemand in_view = f.demandOfBird0();
    if (z == 0.0) {
      EXPECT_EQ(in_view.yaw, 0.0) << "the centre is in the blind cone: the bird flies on";
    } else {
      EXPECT_EQ(in_view.yaw, paper.yaw) << "the centre is in view: the paper's term";
    }
  }
}

TEST(Flock2Perception, UnderTheCentralityWeightAnEdgeBirdIsPulledAndAnInteriorOneIsNot) {
  // Bird 0 at the origin; its neighbours 1 and 2 both ahead-right (an edge bird), or 3 and 4 on
  // opposite sides (inside). The flock's centroid is far behind-left.
  std::vector<Vec3> positions = {Vec3(0, 50, 0), Vec3(5, 50, 3), Vec3(5, 50, 7), Vec3(0, 50, 4),
                                 Vec3(0, 50, -4)};
  for (int k = 0; k < 20; ++k) positions.push_back(Vec3(-60, 50, -60));
  Fixture f(positions);
  f.params.boundary = 0.1;
  f.params.boundary_weight = BoundaryWeight::kCentrality;
  f.neighbours.visible[0] = 500;  // many seen: the count reading would not act at all
  f.neighbours.count[0] = 2;
  f.neighbours.nearest[0][0] = 1;
  f.neighbours.nearest[0][1] = 2;
  const Vec3 c = flockCentroid(f.snapshot.position, f.box);
  const double to_flock = std::atan2(c.z(), c.x());
  const Vec3 unit_sum = Vec3(5, 0, 3).normalized() + Vec3(5, 0, 7).normalized();
  const double c_edge = unit_sum.norm() / 2;  // 0.96: nearly every neighbour on one side
  EXPECT_NEAR(c_edge, centrality(unit_sum, 2), 1e-15);
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.1 * c_edge * c_edge * to_flock, 1e-12);
  // With a floor, the weight rises from 0 at the floor to k_bound at C = 1.
  f.params.centrality_floor = 0.35;
  const double x = (c_edge - 0.35) / 0.65;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.1 * x * x * to_flock, 1e-12);
  f.params.centrality_floor = c_edge;  // at the floor itself: no pull
  EXPECT_EQ(f.demandOfBird0().yaw, 0.0);
  f.params.centrality_floor = 0.0;
  // Toward the centroid of its k nearest instead of the flock's: (5, 0, 5), 45 deg right.
  f.params.boundary_centroid = BoundaryCentroid::kNeighbours;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.1 * c_edge * c_edge * std::atan2(5.0, 5.0), 1e-12);
  f.params.boundary_centroid = BoundaryCentroid::kFlock;
  // Neighbours on opposite sides: C = 0, no pull.
  f.neighbours.nearest[0][0] = 3;
  f.neighbours.nearest[0][1] = 4;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.0, 1e-15);
  // A bird that sees nobody is all edge: the full k_bound.
  f.neighbours.count[0] = 0;
  f.neighbours.visible[0] = 0;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.1 * to_flock, 1e-12);
  // The count reading, for comparison: nobody seen, n_i = 0 < B, weight k_bound too.
  f.params.boundary_weight = BoundaryWeight::kCount;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.1 * to_flock, 1e-12);
}

TEST(Flock2Perception, InTheMotionFrameTheAngleOfAttackIsNotABearing) {
  // Bird 0 flies along +x with its body 0.05 rad nose-up (its angle of attack); its neighbour
  // flies parallel, 3 m to the side.
  Fixture f({Vec3(0, 50, 0), Vec3(0, 50, 3)});
  const double alpha = 0.05;
  f.snapshot.orientation[0] = Quat(Eigen::AngleAxisd(alpha, Vec3::UnitZ()));
  f.neighbours.count[0] = 1;
  f.neighbours.nearest[0][0] = 1;
  f.params.align = 0.6;
  // From the body, the parallel neighbour's velocity is alpha below the nose: a pitch-down
  // demand that the integrating targets would add up.
  EXPECT_NEAR(f.demandOfBird0().pitch, -0.6 * alpha, 1e-12);
  f.params.bearing_frame = BearingFrame::kMotion;
  EXPECT_NEAR(f.demandOfBird0().pitch, 0.0, 1e-12);
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.0, 1e-12);
}

TEST(Flock2Perception, TheFlowFrameTakesOutTheAngleOfAttackAndKeepsTheRoll) {
  // Bird 0 flies along +x, its body nose-up by alpha and then banked by phi about the flow; its
  // neighbour flies parallel, 3 m ahead and 3 m above.
  const double alpha = 0.05, phi = 0.4;
  Fixture f = withOneNeighbour(Vec3(3, 53, 0), Quat(Eigen::AngleAxisd(phi, Vec3::UnitX())) *
                                                   Quat(Eigen::AngleAxisd(alpha, Vec3::UnitZ())));
  f.params.bearing_frame = BearingFrame::kFlow;
  // The parallel velocity lies along the flow: the alpha is gone.
  expectNoAlignmentBearing(f);
  // The offset (3, 3, 0) seen from the flow rolled by phi: (3, 3 cos phi, -3 sin phi).
  f.params.cohesion = 1.0;
  const TurnDemand flow = f.demandOfBird0();
  EXPECT_NEAR(flow.yaw, std::atan2(-3 * std::sin(phi), 3.0), 1e-12);
  EXPECT_NEAR(flow.pitch, std::asin(3 * std::cos(phi) / std::sqrt(18.0)), 1e-12);
  // Wings level (the motion frame) the same neighbour is straight up the path: pitch only.
  f.params.bearing_frame = BearingFrame::kMotion;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.0, 1e-12);
  EXPECT_NEAR(f.demandOfBird0().pitch, std::numbers::pi / 4, 1e-12);
}

TEST(Flock2Perception, TheTrimmedFrameTakesOutTheSteadyAngleOfAttackOverTheTrimTime) {
  // Bird 0 flies along +x nose-up by alpha; its neighbour flies parallel, 3 m to the side.
  Fixture f({Vec3(0, 50, 0), Vec3(0, 50, 3)});
  const double alpha0 = 0.05, alpha1 = 0.08, dt = 0.005, trim_time = 1.0;
  f.snapshot.orientation[0] = Quat(Eigen::AngleAxisd(alpha0, Vec3::UnitZ()));
  f.neighbours.count[0] = 1;
  f.neighbours.nearest[0][0] = 1;
  f.params.align = 0.6;
  f.params.bearing_frame = BearingFrame::kTrimmed;
  f.params.trim_time = trim_time;
  Flock2Perception perception(f.params, f.box, AltitudeLimits{});
  perception.resize(2);
  std::vector<TurnDemand> demands(2);
  const SubstepView view{f.snapshot, &f.neighbours, 0.0, dt, 1};
  // The first substep trims by the bird's own angle of attack: the parallel velocity is ahead.
  perception.computeDemands(view, demands);
  EXPECT_NEAR(demands[0].pitch, 0.0, 1e-12);
  EXPECT_NEAR(demands[0].yaw, 0.0, 1e-12);
  // The nose comes up by 0.03 rad: at first that is a bearing, then the trim takes it out as
  // exp(-t / trim_time).
  f.snapshot.orientation[0] = Quat(Eigen::AngleAxisd(alpha1, Vec3::UnitZ()));
  const double keep = std::exp(-dt / trim_time);
  perception.computeDemands(view, demands);
  EXPECT_NEAR(demands[0].pitch, -0.6 * (alpha1 - alpha0) * keep, 1e-12);
  StateWriter out;
  perception.saveState(out);
  for (int k = 1; k < 200; ++k) perception.computeDemands(view, demands);
  EXPECT_NEAR(demands[0].pitch, -0.6 * (alpha1 - alpha0) * std::exp(-200 * dt / trim_time), 1e-9);
  // A checkpoint carries the trim: restored after the second substep, 199 more give the same.
  Flock2Perception restored(f.params, f.box, AltitudeLimits{});
  restored.resize(2);
  StateReader in(out.bytes().data(), out.bytes().size(), "test");
  restored.loadState(in);
  std::vector<TurnDemand> restored_demands(2);
  for (int k = 1; k < 200; ++k) restored.computeDemands(view, restored_demands);
  EXPECT_EQ(demands[0].pitch, restored_demands[0].pitch);
  // The body frame sees the whole angle of attack, always.
  f.params.bearing_frame = BearingFrame::kBody;
  EXPECT_NEAR(f.demandOfBird0().pitch, -0.6 * alpha1, 1e-12);
}

TEST(Flock2Perception, TheTrimmedFrameKeepsTheRoll) {
  // As the flow frame's test: nose-up by alpha, banked by phi about the flow; a neighbour 3 m
  // ahead and 3 m above. Trimmed by the whole alpha, the frame is the flow frame.
  const double alpha = 0.05, phi = 0.4;
  Fixture f = withOneNeighbour(Vec3(3, 53, 0), Quat(Eigen::AngleAxisd(phi, Vec3::UnitX())) *
                                                   Quat(Eigen::AngleAxisd(alpha, Vec3::UnitZ())));
  f.params.cohesion = 1.0;
  f.params.bearing_frame = BearingFrame::kTrimmed;
  const TurnDemand trimmed = f.demandOfBird0();
  EXPECT_NEAR(trimmed.yaw, std::atan2(-3 * std::sin(phi), 3.0), 1e-12);
  EXPECT_NEAR(trimmed.pitch, std::asin(3 * std::cos(phi) / std::sqrt(18.0)), 1e-12);
}

TEST(Flock2Perception, TheHeadFrameKeepsTheBodysHeadingAndLevelsTheWings) {
  // Bird 0 climbs at gamma along +x, its body banked by phi about its forward axis and pitched
  // nose-up by gamma + alpha (so it faces along +x); its neighbour flies parallel, 3 m ahead and
  // 3 m above.
  const double alpha = 0.05, phi = 0.4, gamma = 0.1;
  Fixture f =
      withOneNeighbour(Vec3(3, 53, 0), Quat(Eigen::AngleAxisd(gamma + alpha, Vec3::UnitZ())) *
                                           Quat(Eigen::AngleAxisd(phi, Vec3::UnitX())));
  for (Vec3& v : f.snapshot.velocity) v = 10 * Vec3(std::cos(gamma), std::sin(gamma), 0);
  f.params.bearing_frame = BearingFrame::kHead;
  // The parallel velocity lies along the head: neither the angle of attack nor the bank is a
  // bearing.
  expectNoAlignmentBearing(f);
  // The offset (3, 3, 0) seen from the level head climbing at gamma: straight up, 45 - gamma.
  f.params.cohesion = 1.0;
  EXPECT_NEAR(f.demandOfBird0().yaw, 0.0, 1e-12);
  EXPECT_NEAR(f.demandOfBird0().pitch, std::numbers::pi / 4 - gamma, 1e-12);
  // The head faces the body's heading, not the motion's: yawed by beta (a sideslip), the
  // body sees the parallel velocity beta to the side, and so does the head; wings level the
  // motion frame does not.
  const double beta = 0.2;
  Fixture g = withOneNeighbour(Vec3(0, 50, 3), Quat(Eigen::AngleAxisd(beta, Vec3::UnitY())));
  g.params.align = 1.0;
  g.params.bearing_frame = BearingFrame::kBody;
  const double body_yaw = g.demandOfBird0().yaw;
  EXPECT_NEAR(body_yaw, beta, 1e-12);
  g.params.bearing_frame = BearingFrame::kHead;
  EXPECT_NEAR(g.demandOfBird0().yaw, body_yaw, 1e-12);
  g.params.bearing_frame = BearingFrame::kMotion;
  EXPECT_NEAR(g.demandOfBird0().yaw, 0.0, 1e-12);
  // All at once: climbing at gamma along +x, the body banked by phi, nose-up by gamma + alpha
  // and yawed by beta. The head, at heading beta and elevation gamma, sees the parallel velocity
  // (cos gamma, sin gamma, 0) whatever the bank and the angle of attack.
  Fixture h =
      withOneNeighbour(Vec3(0, 50, 3), Quat(Eigen::AngleAxisd(beta, Vec3::UnitY())) *
                                           Quat(Eigen::AngleAxisd(gamma + alpha, Vec3::UnitZ())) *
                                           Quat(Eigen::AngleAxisd(phi, Vec3::UnitX())));
  for (Vec3& v : h.snapshot.velocity) v = 10 * Vec3(std::cos(gamma), std::sin(gamma), 0);
  h.params.align = 1.0;
  h.params.bearing_frame = BearingFrame::kHead;
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  EXPECT_NEAR(h.demandOfBird0().yaw,
              std::atan2(cg * std::sin(beta), cg * cg * std::cos(beta) + sg * sg), 1e-12);
  EXPECT_NEAR(h.demandOfBird0().pitch, std::asin(sg * cg * (1 - std::cos(beta))), 1e-12);
  // The body frame sees the bank and the angle of attack in the same velocity's pitch.
  h.params.bearing_frame = BearingFrame::kBody;
  EXPECT_GT(std::abs(h.demandOfBird0().pitch), 0.5 * alpha);
}

// A chain term that asks every bird for a constant right turn [rad].
class ConstantTurn final : public TurnDemandTerm {
 public:
  void addDemands(const SubstepView&, std::span<TurnDemand> demands) override {
    for (TurnDemand& d : demands) d.yaw += 0.1;
  }
};

TEST(Flock2Perception, UnderTheIntegratingReadingAChainTermIsAnIncrementOfTheTargets) {
  Fixture f({Vec3(0, 50, 0)});
  ConstantTurn turn;
  const SubstepView view{f.snapshot, &f.neighbours, 0.0, 0.005, 1};
  std::vector<TurnDemand> demands(1);
  // Literal: the term is added to the demand, the same every substep.
  Flock2Perception literal(f.params, f.box, AltitudeLimits{});
  DemandChain literal_chain(&literal);
  literal_chain.add(&turn);
  literal_chain.resize(1);
  for (int k = 0; k < 3; ++k) {
    literal_chain.computeDemands(view, demands);
    EXPECT_DOUBLE_EQ(demands[0].yaw, 0.1);
  }
  // Integrating: the bird has not moved, so its heading target gains 0.1 * dt / target_step
  // every substep and the demand (the heading error) grows with it.
  f.params.targets = TargetReading::kIntegrating;
  Flock2Perception integrating(f.params, f.box, AltitudeLimits{});
  DemandChain chain(&integrating);
  chain.add(&turn);
  chain.resize(1);
  for (int k = 1; k <= 3; ++k) {
    chain.computeDemands(view, demands);
    EXPECT_NEAR(demands[0].yaw, 0.1 * k, 1e-12) << "substep " << k;
  }
  EXPECT_NEAR(integrating.targets()[0].heading, 0.3, 1e-12);
}

TEST(Flock2Perception, UnderAVisionDelayABirdActsOnWhatItSawThatManySubstepsAgo) {
  // Bird 0 sees bird 1 ahead and to the right; from substep 3 on, bird 1 is to the left. With a
  // delay of 2 substeps, bird 0 turns to nothing for 2 substeps, then to the right for 3
  // substeps (what it saw at substeps 1-3), then to the left. A bird added later has seen
  // nothing yet either.
  Fixture f({Vec3(0, 50, 0), Vec3(5, 50, 2)});
  f.neighbours.count[0] = 1;
  f.neighbours.nearest[0][0] = 1;
  f.neighbours.visible[0] = 1;
  f.params.cohesion = 0.1;
  f.params.perception_delay_steps = 2;
  Flock2Perception perception(f.params, f.box, AltitudeLimits{});
  perception.resize(2);
  const double right = cohesionTerm(f.snapshot.orientation[0], Vec3(5, 0, 2), 0.1).yaw;
  const double left = cohesionTerm(f.snapshot.orientation[0], Vec3(5, 0, -2), 0.1).yaw;
  ASSERT_GT(right, 0.01);
  ASSERT_LT(left, -0.01);
  const std::vector<double> expected = {0, 0, right, right, right, left, left};
  std::vector<TurnDemand> demands(2);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    if (k == 3) f.snapshot.position[1] = Vec3(5, 50, -2);
    perception.computeDemands({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, demands);
    EXPECT_NEAR(demands[0].yaw, expected[k], 1e-12) << "substep " << k + 1;
  }
  // A third bird joins and sees bird 1 at once: its first two demands are zero.
  f.snapshot.resize(3);
  f.snapshot.position[2] = Vec3(0, 50, -4);
  f.snapshot.velocity[2] = Vec3(10, 0, 0);
  f.neighbours.resize(3);  // clears every bird's neighbours: set bird 0's again
  f.neighbours.count[0] = f.neighbours.count[2] = 1;
  f.neighbours.nearest[0][0] = 1;
  f.neighbours.visible[0] = 1;
  f.neighbours.nearest[2][0] = 1;
  f.neighbours.visible[2] = 1;
  perception.resize(3);
  demands.resize(3);
  for (int k = 0; k < 3; ++k) {
    perception.computeDemands({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, demands);
    if (k < 2)
      EXPECT_EQ(demands[2].yaw, 0.0) << "substep " << k + 1 << " after joining";
    else
      EXPECT_GT(demands[2].yaw, 0.01) << "it sees bird 1 to its right";
    EXPECT_NEAR(demands[0].yaw, left, 1e-12) << "bird 0 keeps its delay line";
  }
}

// Bird 0 with bird 1 as its one neighbour, only alignment on (k_align 0.6), with the lead
// `lead_time` [s], under the integrating reading (the lead's); the heading target may lead by up
// to 180 degrees, so the sums below are not clipped.
Fixture aligningPair(double lead_time) {
  Fixture f({Vec3(0, 50, 0), Vec3(5, 50, 2)});
  f.neighbours.count[0] = 1;
  f.neighbours.nearest[0][0] = 1;
  f.neighbours.visible[0] = 1;
  f.params.align = 0.6;
  f.params.align_lead_time = lead_time;
  f.params.targets = TargetReading::kIntegrating;
  f.params.integrator.max_heading_error = std::numbers::pi;
  return f;
}

// The increments bird 0 (which does not move) adds to its heading target, substep by substep:
// each demand is the target's lead over the heading, so an increment is the change of the demand.
struct IncrementProbe {
  Fixture& f;
  Flock2Perception perception;
  std::vector<TurnDemand> demands;
  double last = 0;
  explicit IncrementProbe(Fixture& fixture)
      : f(fixture), perception(fixture.params, fixture.box, AltitudeLimits{}), demands(2) {
    perception.resize(2);
  }
  double next(const Vec3& neighbour_velocity) {
    f.snapshot.velocity[1] = neighbour_velocity;
    perception.computeDemands({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, demands);
    const double increment = wrapAngle(demands[0].yaw - last);
    last = demands[0].yaw;
    return increment;
  }
};

TEST(Flock2Perception, TheLevelLeadIgnoresTheBodysOwnRoll) {
  // Bird 0 flies along +x; its one neighbour flies 20 degrees to the side and climbs. Between
  // two substeps bird 0's body rolls 30 degrees about its forward axis and nothing else moves.
  // With the level lead (social.level_lead) the neighbours' bearing seen from the direction of
  // motion has not changed, so the second term is k times the bearing in the rolled body axes,
  // no lead; the body-axis lead adds tau/dt = 2 times the change the roll made to that bearing.
  const double deg = std::numbers::pi / 180;
  const Vec3 neighbour(10 * std::cos(20 * deg), 2, 10 * std::sin(20 * deg));
  struct Seen {
    TurnDemand term, before, after;  // the second term; the body-axis bearings before and after
  };
  auto termAfterRoll = [&](bool level) {
    Fixture f = aligningPair(0.01);
    f.params.level_lead = level;
    f.snapshot.velocity[1] = neighbour;
    Flock2Perception perception(f.params, f.box, AltitudeLimits{});
    perception.resize(2);
    std::vector<TurnDemand> terms(2);
    perception.computeTerms({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, terms);
    const Quat q0 = f.snapshot.orientation[0];
    const Quat rolled(Eigen::AngleAxisd(30 * deg, BodyFrame::of(q0).forward) * q0);
    f.snapshot.orientation[0] = rolled;
    perception.computeTerms({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, terms);
    return Seen{terms[0], seenFrom(q0, neighbour), seenFrom(rolled, neighbour)};
  };
  const Seen level = termAfterRoll(true), body = termAfterRoll(false);
  ASSERT_GT(std::abs(body.after.yaw - body.before.yaw), 0.01) << "the roll moves the bearing";
  EXPECT_NEAR(level.term.yaw, 0.6 * level.after.yaw, 1e-12);
  EXPECT_NEAR(level.term.pitch, 0.6 * level.after.pitch, 1e-12);
  EXPECT_NEAR(body.term.yaw, 0.6 * body.after.yaw + 2 * 0.6 * (body.after.yaw - body.before.yaw),
              1e-12);
  EXPECT_NEAR(body.term.pitch,
              0.6 * body.after.pitch + 2 * 0.6 * (body.after.pitch - body.before.pitch), 1e-12);
  // The level lead still leads the neighbours' own turn: with the body rolled throughout, the
  // neighbour turns from 20 to 35 degrees; the lead is twice the change of the bearing seen from
  // the direction of motion (+x, wings level), the term k times the body-axis bearing.
  Fixture f = aligningPair(0.01);
  f.params.level_lead = true;
  const Quat q0 = f.snapshot.orientation[0];
  const Quat rolled(Eigen::AngleAxisd(30 * deg, BodyFrame::of(q0).forward) * q0);
  f.snapshot.orientation[0] = rolled;
  f.snapshot.velocity[1] = neighbour;
  Flock2Perception perception(f.params, f.box, AltitudeLimits{});
  perception.resize(2);
  std::vector<TurnDemand> terms(2);
  perception.computeTerms({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, terms);
  const Vec3 turned(10 * std::cos(35 * deg), 2, 10 * std::sin(35 * deg));
  f.snapshot.velocity[1] = turned;
  perception.computeTerms({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, terms);
  const Quat motion_frame = levelOrientation(Vec3::UnitX());
  const TurnDemand was = seenFrom(motion_frame, neighbour), is = seenFrom(motion_frame, turned);
  const TurnDemand in_body = seenFrom(rolled, turned);
  ASSERT_GT(std::abs(is.yaw - was.yaw), 0.1) << "the neighbour's turn moves the level bearing";
  EXPECT_NEAR(terms[0].yaw, 0.6 * in_body.yaw + 2 * 0.6 * (is.yaw - was.yaw), 1e-12);
  EXPECT_NEAR(terms[0].pitch, 0.6 * in_body.pitch + 2 * 0.6 * (is.pitch - was.pitch), 1e-12);
}

TEST(Flock2Perception, TheAlignmentLeadAddsTauOverDtTimesTheTermsChange) {
  // Bird 0's one neighbour turns from +x to 10 degrees right and back; with align_lead_time
  // 0.01 s at dt 5 ms each increment is the term plus twice its change. The first substep has
  // nothing to compare with, nor has the first substep after one without neighbours.
  Fixture f = aligningPair(0.01);
  IncrementProbe probe(f);
  const Quat& q = f.snapshot.orientation[0];
  const Vec3 straight(10, 0, 0);
  const Vec3 turned(10 * std::cos(0.1745), 0, 10 * std::sin(0.1745));
  const double a = alignmentTerm(q, straight, 0.6).yaw;  // 0
  const double b = alignmentTerm(q, turned, 0.6).yaw;
  ASSERT_GT(b, 0.1);
  EXPECT_NEAR(probe.next(straight), a, 1e-12);
  EXPECT_NEAR(probe.next(turned), b + 2 * (b - a), 1e-12);
  EXPECT_NEAR(probe.next(turned), b, 1e-12);  // steady: no lead
  EXPECT_NEAR(probe.next(straight), a + 2 * (a - b), 1e-12);
  f.neighbours.count[0] = 0;
  EXPECT_NEAR(probe.next(turned), 0.0, 1e-12);  // no neighbours, no alignment
  f.neighbours.count[0] = 1;
  EXPECT_NEAR(probe.next(turned), b, 1e-12);  // and no lead from before the gap
  // The literal reading has no loop to damp: there the term is the paper's, without the lead.
  Fixture literal = aligningPair(0.01);
  literal.params.targets = TargetReading::kLiteral;
  Flock2Perception plain(literal.params, literal.box, AltitudeLimits{});
  plain.resize(2);
  std::vector<TurnDemand> d(2);
  literal.snapshot.velocity[1] = straight;
  plain.computeDemands({literal.snapshot, &literal.neighbours, 0.0, 0.005, 1}, d);
  literal.snapshot.velocity[1] = turned;
  plain.computeDemands({literal.snapshot, &literal.neighbours, 0.0, 0.005, 1}, d);
  EXPECT_NEAR(d[0].yaw, b, 1e-12);
}

TEST(Flock2Perception, TheAlignmentLeadSeesNoJumpWhenTheNeighboursHeadingPassesBehind) {
  // The neighbour flies almost straight at bird 0, first 1 degree to one side of dead astern,
  // then 1 degree to the other: the bearing's yaw goes from +179 to -179 degrees, a change of
  // 2 degrees across the seam, not -358. The lead is 2 (tau_a / dt) times k_align times that.
  Fixture f = aligningPair(0.01);
  IncrementProbe probe(f);
  const double deg = std::numbers::pi / 180;
  const Vec3 left(10 * std::cos(179 * deg), 0, 10 * std::sin(179 * deg));
  const Vec3 right(10 * std::cos(-179 * deg), 0, 10 * std::sin(-179 * deg));
  EXPECT_NEAR(probe.next(left), 0.6 * 179 * deg, 1e-9);
  EXPECT_NEAR(probe.next(right), 0.6 * (-179 * deg) + 2 * 0.6 * (2 * deg), 1e-9);
}

TEST(Flock2Perception, TheTurnCommitKeepsTheSideWhileTheNeighboursHeadingPassesTheTail) {
  // No lead, only the commit. The neighbours' heading, seen from bird 0, moves from 179 degrees
  // (behind, to the right) past the tail to -179, -100 and -80 degrees: with the commit bird 0
  // keeps turning right by 181, 260 degrees, until the heading is more than 90 degrees past the
  // tail (280 > 270: it turns left by 80); then, in front, the bearing is the paper's again.
  // Without the commit the turn reverses at the tail.
  const double deg = std::numbers::pi / 180;
  auto heading = [](double a) { return Vec3(10 * std::cos(a), 0, 10 * std::sin(a)); };
  Fixture f = aligningPair(0.0);
  f.params.align_turn_commit = true;
  // With the commit the target's sum saturates; without a limit the probe reads each increment.
  f.params.integrator.max_heading_error = 100.0;
  IncrementProbe probe(f);
  EXPECT_NEAR(probe.next(heading(179 * deg)), 0.6 * 179 * deg, 1e-9);
  EXPECT_NEAR(probe.next(heading(-179 * deg)), 0.6 * 181 * deg, 1e-9);
  EXPECT_NEAR(probe.next(heading(-100 * deg)), 0.6 * 260 * deg, 1e-9);
  EXPECT_NEAR(probe.next(heading(-80 * deg)), 0.6 * -80 * deg, 1e-9);
  EXPECT_NEAR(probe.next(heading(-60 * deg)), 0.6 * -60 * deg, 1e-9);
  EXPECT_NEAR(probe.next(heading(30 * deg)), 0.6 * 30 * deg, 1e-9);
  Fixture plain = aligningPair(0.0);
  IncrementProbe reverses(plain);
  EXPECT_NEAR(reverses.next(heading(179 * deg)), 0.6 * 179 * deg, 1e-9);
  EXPECT_NEAR(reverses.next(heading(-179 * deg)), 0.6 * -179 * deg, 1e-9);
}

TEST(Flock2Perception, TheTurnCommitRefusesTheWrappedTargetSumAndTheLevelLead) {
  // The commit's unwrapped bearings need the saturating sum, and its unwrapping tracks the
  // term's own bearing, not the level lead's: either pair is a programmer's mistake the scene
  // refuses at its key (SceneLoader.TheTurnCommitRefusesTheWrappedTargetSumAndTheLevelLead).
  Fixture f = aligningPair(0.0);
  f.params.align_turn_commit = true;
  f.params.integrator.saturating_sum = false;
  EXPECT_THROW(Flock2Perception(f.params, f.box, AltitudeLimits{}), std::invalid_argument);
  f.params.integrator.saturating_sum = true;
  EXPECT_NO_THROW(Flock2Perception(f.params, f.box, AltitudeLimits{}));
  f.params.level_lead = true;
  EXPECT_THROW(Flock2Perception(f.params, f.box, AltitudeLimits{}), std::invalid_argument);
  // A heading leak always saturates the sum.
  f.params.level_lead = false;
  f.params.integrator.saturating_sum = false;
  f.params.integrator.heading_decay_time = 1.0;
  EXPECT_NO_THROW(Flock2Perception(f.params, f.box, AltitudeLimits{}));
}

TEST(Flock2Perception, WithTheTurnCommitAHeadingTargetAtItsLimitStaysOnItsSide) {
  // The default 90-degree limit on the heading target. The neighbours' heading goes from 179 to
  // -179 and -100 degrees. With the commit (and the saturating sum it needs) the target stays 90
  // degrees to the right (90 + 109 degrees is not -161); without it, under the author's wrapped
  // sum (social.saturating_target = false), the bird's target falls back to 90 - 107 = -17
  // degrees: it reverses.
  const double deg = std::numbers::pi / 180;
  auto heading = [](double a) { return Vec3(10 * std::cos(a), 0, 10 * std::sin(a)); };
  auto demandsFor = [&](bool commit) {
    Fixture f = aligningPair(0.0);
    f.params.integrator.max_heading_error = 0.5 * std::numbers::pi;
    f.params.integrator.saturating_sum = commit;
    f.params.align_turn_commit = commit;
    Flock2Perception perception(f.params, f.box, AltitudeLimits{});
    perception.resize(2);
    std::vector<TurnDemand> d(2);
    std::vector<double> yaw;
    for (double a : {179.0, -179.0, -100.0}) {
      f.snapshot.velocity[1] = heading(a * deg);
      perception.computeDemands({f.snapshot, &f.neighbours, 0.0, 0.005, 1}, d);
      yaw.push_back(d[0].yaw);
    }
    return yaw;
  };
  const std::vector<double> committed = demandsFor(true), plain = demandsFor(false);
  for (double y : committed) EXPECT_NEAR(y, 0.5 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(plain[0], 0.5 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(plain[1], (90 - 0.6 * 179) * deg, 1e-9);
}

// Bird 0 flies level at heading psi (0 along +x, positive toward +z), turning kinematically at
// demand / k_r; bird 1, its one neighbour, flies at heading 0. Only alignment acts, under the
// integrating reading. Returns the largest overshoot past 0 [rad] over `seconds`, starting from
// `psi0` at rest, and sets `settled` to the final heading.
double alignmentOvershoot(double lead_time, double psi0, double seconds, double& settled) {
  Fixture f = aligningPair(lead_time);
  Flock2Perception perception(f.params, f.box, AltitudeLimits{});
  perception.resize(2);
  const double dt = 0.005, k_r = 0.07;
  double psi = psi0, overshoot = 0;
  std::vector<TurnDemand> demands(2);
  for (long n = 0; n * dt < seconds; ++n) {
    const Vec3 forward(std::cos(psi), 0, std::sin(psi));
    f.snapshot.velocity[0] = 10 * forward;
    f.snapshot.orientation[0] = levelOrientation(forward);
    perception.computeDemands({f.snapshot, &f.neighbours, 0.0, dt, 1}, demands);
    psi += demands[0].yaw * dt / k_r;
    overshoot = std::max(overshoot, -psi);  // started at psi0 > 0, so overshooting is psi < 0
  }
  settled = psi;
  return overshoot;
}

TEST(Flock2Perception, TheAlignmentLeadDampsTheIntegratingAlignmentLoopAsDocumented) {
  // k_r psi'' + (1 + K tau_a) psi' + K psi = 0 with K = k_align / target_step = 120 /s and
  // k_r = 70 ms: zeta 0.175 without the lead, 0.70 with tau_a = 25.5 ms. From rest the overshoot
  // is exp(-pi zeta / sqrt(1 - zeta^2)): 57 % and 4.6 % (the 5 ms steps make the damping
  // slightly larger).
  auto overshootOf = [](double zeta) {
    return std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta));
  };
  const double step = 2 * std::numbers::pi / 180;  // small: the target stays far from its limit
  double settled = 0, settled_lead = 0;
  const double without = alignmentOvershoot(0.0, step, 5.0, settled) / step;
  const double with = alignmentOvershoot(0.0255, step, 5.0, settled_lead) / step;
  std::printf(
      "[measured] integrating alignment loop (k 0.6, k_r 70 ms), 2 degree offset: overshoot %.3f "
      "without the lead (zeta 0.175: %.3f), %.3f with 25.5 ms (zeta 0.70: %.3f)\n",
      without, overshootOf(0.175), with, overshootOf(0.70));
  EXPECT_NEAR(settled, 0.0, 1e-6);
  EXPECT_NEAR(settled_lead, 0.0, 1e-6);
  EXPECT_NEAR(without, overshootOf(0.175), 0.1 * overshootOf(0.175));
  EXPECT_LT(with, overshootOf(0.70));
  EXPECT_GT(with, overshootOf(0.85));  // damped, not dead
}

TEST(Flock2Perception, ACheckpointCarriesTheAlignmentLead) {
  // Two substeps, a checkpoint, then the neighbour turns: the restored perception leads by the
  // change from the saved term, exactly as the original does.
  Fixture f = aligningPair(0.0255);
  Flock2Perception original(f.params, f.box, AltitudeLimits{});
  original.resize(2);
  std::vector<TurnDemand> demands(2), restored_demands(2);
  const SubstepView view{f.snapshot, &f.neighbours, 0.0, 0.005, 1};
  for (int k = 0; k < 2; ++k) original.computeDemands(view, demands);
  StateWriter out;
  original.saveState(out);
  Flock2Perception restored(f.params, f.box, AltitudeLimits{});
  restored.resize(2);
  StateReader in(out.bytes().data(), out.bytes().size(), "test");
  restored.loadState(in);
  f.snapshot.velocity[1] = Vec3(9, 0, 3);
  original.computeDemands(view, demands);
  restored.computeDemands(view, restored_demands);
  EXPECT_GT(std::abs(demands[0].yaw), 0.5);  // the lead's share: without it about 0.19
  EXPECT_EQ(demands[0].yaw, restored_demands[0].yaw);
  EXPECT_EQ(demands[0].pitch, restored_demands[0].pitch);
}

}  // namespace
}  // namespace flock2
