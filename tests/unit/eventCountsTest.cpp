// The counts of a step (StepStatistics) are of the collisions that happen:
// the TC rule and the overlap restitution are counted only for a collision
// that took place, never for a predicted event that became stale, that the
// cap maxEventsPerBody dropped, or that was found separating at its time
// (issue 13). Small hand-built scenes whose event sequence is known in
// closed form; each expected number is derived in the comments from the
// physics of equal smooth spheres (friction 0, so no spin), not from the
// code.
//
// Equal masses m, head-on along the line of centres, restitution e: the
// centre-of-mass velocity c = (u1 + u2)/2 is kept and the relative
// velocity g = u1 - u2 becomes -e g:
//   u1' = c - e g/2,  u2' = c + e g/2,
// and the kinetic energy lost is (1 - e^2) (1/2) (m/2) g^2. A sphere
// against a resting wall: u_n' = -e u_n, loss (1/2) m (1 - e^2) u_n^2.
#include "stepResolver.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

constexpr double r = 0.001;      // radius of every sphere
constexpr double m = 1e-6;       // mass of every sphere (makeBody's default)
constexpr double mu = m/2;       // reduced mass of a pair

//- Smooth spheres (f = 0): pair and wall restitution e, TC time tc
StepSettings smooth(double e, double tc = 0, double eWall = -1)
{
    StepSettings s;
    s.pairLaw = {e, 0.0};
    s.wallLaws = {{eWall < 0 ? e : eWall, 0.0}};
    s.contactDuration = tc;
    return s;
}

//- A sphere on the x axis (y = z = 0.5: the middle of the unit box the wall
//  scenes use) at x moving with u along x
Body onLine(double x, double u)
{
    return makeBody(Vector(x, 0.5, 0.5), Vector(u, 0, 0), r, m);
}

//- Loss of a head-on collision of two equal spheres closing at g
double pairLoss(double e, double g)
{
    return (1 - e*e)*0.5*mu*g*g;
}

//- Kinetic energy (translational and rotational) of the bodies at the
//  start of the step, or at its end from the outcomes
double startEnergy(const std::vector<Body>& bodies)
{
    double E = 0;
    for (const Body& b : bodies)
    {
        E += kineticEnergy(makeSphere(b.radius, b.mass, b.velocity, b.angularVelocity));
    }
    return E;
}

double endEnergy(const std::vector<Body>& bodies, const std::vector<BodyOutcome>& out)
{
    double E = 0;
    for (std::size_t i = 0; i < bodies.size(); ++i)
    {
        E += kineticEnergy(makeSphere(bodies[i].radius, bodies[i].mass,
                                      out[i].velocity, out[i].angularVelocity));
    }
    return E;
}

//- energyDissipated is the loss of kinetic energy of the outcomes (no
//  acceleration: nothing else changes the energy), to 1e-12 relative, and
//  the analytic loss of the event sequence
void expectEnergy
(
    const StepStatistics& stats,
    const std::vector<Body>& bodies,
    const std::vector<BodyOutcome>& out,
    double analytic
)
{
    const double loss = startEnergy(bodies) - endEnergy(bodies, out);
    EXPECT_NEAR(stats.energyDissipated, loss, 1e-12*std::abs(loss) + 1e-30);
    EXPECT_NEAR(stats.energyDissipated, analytic, 1e-12*std::abs(analytic) + 1e-30);
}

//- The three-in-a-line scene of the TC and cap cases, dt = 1e-3, e = 0.5:
//  A at -2r - 1e-4 moving at 1, B at rest at 0, C at 2r + 1e-4 moving
//  at -1/8.
//   t1 = 1e-4: A meets B (gap 1e-4 closed at 1). g = 1: A -> 1/4, B -> 3/4.
//   B was at rest when the first contacts were predicted: B-C then at
//   gap/w = 1e-4/(1/8) = 8e-4 (within the step). That prediction is stale
//   after t1 (B collided); re-predicted, B (3/4) meets C (-1/8) when
//   (3/4)(t - t1) = 1e-4 - t/8: t2 = 2e-4, t2 - t1 = 1e-4.
//   A's and C's paths meet in no case within the step: A at 1/4 after t1
//   closes the 2r + 1.25e-4 to C at 3/8, far beyond 1e-3.
std::vector<Body> threeInALine()
{
    return {onLine(-2*r - 1e-4, 1.0), onLine(0, 0), onLine(2*r + 1e-4, -0.125)};
}

} // namespace

TEST(EventCounts, TwoSpheresCollideOnce)
{
    // Head-on, closing at g = 2 (each at 1), gap 4e-4: contact at 2e-4 of
    // the step 1e-3, once (they separate after it). No earlier collision
    // of either, so the TC rule (tc = dt) cannot apply; touching, not
    // overlapping, at the contact: no overlap bias. Loss (1 - e^2) mu g^2/2.
    const double e = 0.5, dt = 1e-3;
    const std::vector<Body> bodies = {onLine(-r - 2e-4, 1.0), onLine(r + 2e-4, -1.0)};
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e, dt), out);
    EXPECT_EQ(stats.pairCollisions, 1);
    EXPECT_EQ(stats.wallCollisions, 0);
    EXPECT_EQ(stats.elasticByTC, 0);
    EXPECT_EQ(stats.overlapBias, 0);
    EXPECT_EQ(stats.cappedEvents, 0);
    EXPECT_EQ(stats.settled, 0);
    EXPECT_EQ(out[0].events, 1);
    EXPECT_EQ(out[1].events, 1);
    EXPECT_NEAR(out[0].velocity.x(), -e, 1e-14);
    EXPECT_NEAR(out[1].velocity.x(), e, 1e-14);
    expectEnergy(stats, bodies, out, pairLoss(e, 2));
}

TEST(EventCounts, TCRuleCountsTheCollisionsWithinContactDuration)
{
    // threeInALine (see above): t1 = 1e-4 A-B, t2 = 2e-4 B-C (t2 - t1 =
    // 1e-4), and the stale B-C prediction at 8e-4. Then, by tc:
    const double e = 0.5, dt = 1e-3;
    const std::vector<Body> bodies = threeInALine();
    StepResolver resolver;
    std::vector<BodyOutcome> out;

    // tc = 1.2e-4 > t2 - t1: B-C at t2 is elastic (B's collision at t1 is
    // recent): B and C exchange, B -> -1/8, C -> 3/4. A (1/4) and B (3/4)
    // touched at t1: gap at t2 = (3/4 - 1/4)(t2 - t1) = 5e-5, closed at
    // 1/4 + 1/8 = 3/8: t3 = t2 + 4e-4/3 = 3.33e-4. t3 - t2 = 1.33e-4 and
    // t3 - t1 = 2.33e-4 are both >= tc: A-B at t3 has e = 0.5:
    // c = 1/16, g = 3/8: A -> -1/32, B -> 5/32 (< C's 3/4: no more).
    // Collisions 3, made elastic 1 (at t2); the stale prediction at 8e-4
    // (within tc of nothing, but popped after both) counts nothing.
    // Loss: t1 (g = 1) and t3 (g = 3/8) at e = 0.5; none at t2.
    {
        const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e, 1.2e-4), out);
        EXPECT_EQ(stats.pairCollisions, 3);
        EXPECT_EQ(stats.elasticByTC, 1);
        EXPECT_EQ(stats.overlapBias, 0);
        EXPECT_EQ(stats.cappedEvents, 0);
        EXPECT_EQ(out[0].events, 2);
        EXPECT_EQ(out[1].events, 3);
        EXPECT_EQ(out[2].events, 1);
        EXPECT_NEAR(out[0].velocity.x(), -1.0/32, 1e-14);
        EXPECT_NEAR(out[1].velocity.x(), 5.0/32, 1e-14);
        EXPECT_NEAR(out[2].velocity.x(), 0.75, 1e-14);
        expectEnergy(stats, bodies, out, pairLoss(e, 1) + pairLoss(e, 0.375));
    }

    // tc = dt: t2 elastic as above, and t3 - t2 = 1.33e-4 < tc: A-B at t3
    // elastic too, A -> -1/8, B -> 1/4 (< 3/4: no more). Collisions 3,
    // made elastic 2; loss only at t1.
    {
        const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e, dt), out);
        EXPECT_EQ(stats.pairCollisions, 3);
        EXPECT_EQ(stats.elasticByTC, 2);
        EXPECT_EQ(stats.overlapBias, 0);
        EXPECT_EQ(stats.cappedEvents, 0);
        EXPECT_NEAR(out[0].velocity.x(), -0.125, 1e-14);
        EXPECT_NEAR(out[1].velocity.x(), 0.25, 1e-14);
        EXPECT_NEAR(out[2].velocity.x(), 0.75, 1e-14);
        expectEnergy(stats, bodies, out, pairLoss(e, 1));
    }

    // tc = 0 (rule off): t2 at e = 0.5, c = 5/16, g = 7/8: B -> 3/32,
    // C -> 17/32. A (1/4) closes the 5e-5 on B at 5/32: t3 = t2 + 3.2e-4
    // = 5.2e-4, c = 11/64, g = 5/32: A -> 17/128, B -> 27/128 (< 17/32:
    // no more). Collisions 3, made elastic 0.
    {
        const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e, 0), out);
        EXPECT_EQ(stats.pairCollisions, 3);
        EXPECT_EQ(stats.elasticByTC, 0);
        EXPECT_EQ(stats.overlapBias, 0);
        EXPECT_EQ(stats.cappedEvents, 0);
        EXPECT_NEAR(out[0].velocity.x(), 17.0/128, 1e-14);
        EXPECT_NEAR(out[1].velocity.x(), 27.0/128, 1e-14);
        EXPECT_NEAR(out[2].velocity.x(), 17.0/32, 1e-14);
        expectEnergy(stats, bodies, out,
                     pairLoss(e, 1) + pairLoss(e, 0.875) + pairLoss(e, 5.0/32));
    }
}

TEST(EventCounts, TCRuleBetweenAWallAndASphere)
{
    // The wall x = 0 (the unit box), B at rest 0.75e-4 off it (centre at
    // r + 0.75e-4), A 1e-4 beyond B moving at -1 towards it; pair and wall
    // e = 0.5, dt = 1e-3, tc = 1.2e-4.
    //   t1 = 1e-4: A-B, g = 1: A -> -1/4, B -> -3/4.
    //   t2 = t1 + 0.75e-4/(3/4) = 2e-4: B at the wall, t2 - t1 = 1e-4 < tc:
    //   elastic, B -> +3/4.
    //   A-B gap at t2: (3/4 - 1/4)(t2 - t1) = 5e-5, closed at 1:
    //   t3 = 2.5e-4, t3 - t2 = 5e-5 < tc: elastic, B -> -1/4, A -> 3/4.
    //   B is 3/4 * 5e-5 = 3.75e-5 off the wall: t4 = t3 + 1.5e-4 = 4e-4,
    //   t4 - t3 = 1.5e-4 >= tc: e = 0.5, B -> +1/8 (< A's 3/4: no more).
    // A never reaches a wall (it leaves at 3/4 towards x = 1, 1 m off).
    // Pair 2, wall 2, made elastic 2 (t2, t3). Loss: t1 pair at g = 1 and
    // t4 wall at 1/4.
    const double e = 0.5, dt = 1e-3, tc = 1.2e-4;
    const std::vector<Body> bodies = {
        onLine(r + 0.75e-4 + 2*r + 1e-4, -1.0), onLine(r + 0.75e-4, 0)};
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(1)));
    std::vector<BodyOutcome> out;
    std::vector<WallImpact> impacts;
    const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e, tc), out, &impacts);
    EXPECT_EQ(stats.pairCollisions, 2);
    EXPECT_EQ(stats.wallCollisions, 2);
    EXPECT_EQ(stats.elasticByTC, 2);
    EXPECT_EQ(stats.overlapBias, 0);
    EXPECT_EQ(stats.cappedEvents, 0);
    EXPECT_EQ(stats.settled, 0);
    EXPECT_EQ(stats.wallOverlaps, 0);
    ASSERT_EQ(impacts.size(), 2u);
    EXPECT_NEAR(impacts[0].time, 2e-4, 1e-15);
    EXPECT_NEAR(impacts[1].time, 4e-4, 1e-15);
    EXPECT_NEAR(out[0].velocity.x(), 0.75, 1e-14);
    EXPECT_NEAR(out[1].velocity.x(), 0.125, 1e-14);
    expectEnergy(stats, bodies, out,
                 pairLoss(e, 1) + 0.5*m*(1 - e*e)*0.25*0.25);
}

TEST(EventCounts, CappedEventIsCountedOnlyAsCapped)
{
    // threeInALine with maxEventsPerBody = 1 and tc = dt: A-B at t1 = 1e-4
    // happens (g = 1, e = 0.5); B's next contact, with C at t2 = 2e-4,
    // would be made elastic by the TC rule (t2 - t1 < tc) but B is at the
    // cap: dropped, counted as capped once, and neither as a collision
    // nor as elastic. B's first B-C prediction (8e-4) is stale: dropped
    // without a count. B then passes through C (both unchanged after).
    // A (1/4 after t1) reaches nothing within the step.
    const double e = 0.5, dt = 1e-3;
    const std::vector<Body> bodies = threeInALine();
    StepSettings s = smooth(e, dt);
    s.maxEventsPerBody = 1;
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const StepStatistics stats = resolver.resolve(bodies, dt, s, out);
    EXPECT_EQ(stats.pairCollisions, 1);
    EXPECT_EQ(stats.cappedEvents, 1);
    EXPECT_EQ(stats.elasticByTC, 0);
    EXPECT_EQ(stats.overlapBias, 0);
    EXPECT_EQ(stats.maxEventsOfOneBody, 1);
    EXPECT_EQ(out[0].events, 1);
    EXPECT_EQ(out[1].events, 1);
    EXPECT_EQ(out[2].events, 0);
    EXPECT_NEAR(out[0].velocity.x(), 0.25, 1e-14);
    EXPECT_NEAR(out[1].velocity.x(), 0.75, 1e-14);
    EXPECT_EQ(out[2].velocity.x(), -0.125);
    expectEnergy(stats, bodies, out, pairLoss(e, 1));
}

TEST(EventCounts, CappedOverlapIsNotBiased)
{
    // X at rest between Y and Z, each overlapping it by delta = 2e-5 and
    // approaching it at 1/2 (Y from the left, Z from the right); e = 0.1,
    // dt = 1e-4, maxEventsPerBody = 1. Both contacts are due at t = 0.
    // The first resolved (by symmetry either) is biased: clearing
    // delta/(g dt) = 2e-5/(0.5e-4) = 0.4 > e, e_eff = 0.4. Say Y-X:
    // c = 1/4, g = 1/2: Y -> 0.15, X -> 0.35; X still approaches Z
    // (g = 0.35 + 0.5) and overlaps it, a contact the overlap restitution
    // would bias too (2e-5/(0.85e-4) = 0.235 > e), but X is at the cap:
    // the other contact is dropped (capped 1) and neither biased nor
    // counted. (Its first prediction is stale.) Y and Z, 3.96e-3 apart, are 1.96e-3 from
    // contact, closing at 0.65 at most: not within the step.
    // Collisions 1, bias 1, capped 1; loss (1 - 0.4^2) mu g^2/2.
    const double e = 0.1, dt = 1e-4, delta = 2e-5;
    const std::vector<Body> bodies = {
        onLine(-2*r + delta, 0.5), onLine(0, 0), onLine(2*r - delta, -0.5)};
    StepSettings s = smooth(e);
    s.maxEventsPerBody = 1;
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const StepStatistics stats = resolver.resolve(bodies, dt, s, out);
    EXPECT_EQ(stats.pairCollisions, 1);
    EXPECT_EQ(stats.overlapBias, 1);
    EXPECT_EQ(stats.cappedEvents, 1);
    EXPECT_EQ(stats.elasticByTC, 0);
    EXPECT_EQ(out[1].events, 1);
    EXPECT_EQ(out[0].events + out[2].events, 1);
    EXPECT_NEAR(std::abs(out[1].velocity.x()), 0.35, 1e-14);
    expectEnergy(stats, bodies, out, pairLoss(0.4, 0.5));
}

TEST(EventCounts, OverlappingSeparatingPairDoesNotCollide)
{
    // A pair overlapping by 5e-5 but moving apart (each at 1/2): the
    // contact ends by itself, nothing to resolve: no collision, no bias
    // (whatever the TC rule), velocities and energy unchanged.
    const double e = 0.3, dt = 1e-4, delta = 5e-5;
    const std::vector<Body> bodies = {
        onLine(-r + delta/2, -0.5), onLine(r - delta/2, 0.5)};
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e, dt), out);
    EXPECT_EQ(stats.pairCollisions, 0);
    EXPECT_EQ(stats.overlapBias, 0);
    EXPECT_EQ(stats.elasticByTC, 0);
    EXPECT_EQ(stats.cappedEvents, 0);
    EXPECT_EQ(out[0].events, 0);
    EXPECT_EQ(out[1].events, 0);
    EXPECT_EQ(out[0].velocity.x(), -0.5);
    EXPECT_EQ(out[1].velocity.x(), 0.5);
    EXPECT_EQ(stats.energyDissipated, 0);
}

TEST(EventCounts, OverlappingApproachingPairIsBiasedWhenItCollides)
{
    // A pair overlapping by delta, approaching at g = 1 (each at 1/2),
    // e = 0.3, dt = 1e-4: it collides at once (t = 0), once. The overlap
    // restitution raises e to clearing = delta/(g dt) when that is larger:
    //   delta = 5e-5: clearing 0.5 > 0.3: biased, e_eff = 0.5;
    //   delta = 1e-9: clearing 1e-5 < 0.3: not biased, e_eff = 0.3.
    const double e = 0.3, dt = 1e-4;
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    for (const double delta : {5e-5, 1e-9})
    {
        const double eEff = delta > 1e-6 ? 0.5 : e;
        const std::vector<Body> bodies = {
            onLine(-r + delta/2, 0.5), onLine(r - delta/2, -0.5)};
        const StepStatistics stats = resolver.resolve(bodies, dt, smooth(e), out);
        EXPECT_EQ(stats.pairCollisions, 1) << delta;
        EXPECT_EQ(stats.overlapBias, delta > 1e-6 ? 1 : 0) << delta;
        EXPECT_EQ(stats.elasticByTC, 0) << delta;
        EXPECT_EQ(stats.cappedEvents, 0) << delta;
        EXPECT_NEAR(out[0].velocity.x(), -eEff/2, 1e-14) << delta;
        EXPECT_NEAR(out[1].velocity.x(), eEff/2, 1e-14) << delta;
        expectEnergy(stats, bodies, out, pairLoss(eEff, 1));
    }
}

TEST(EventCounts, SinglePassEventFoundSeparatingIsNotCounted)
{
    // The single pass (ordered = false) resolves the contacts predicted at
    // the start, at their times, without re-prediction. Wall x = 0; A
    // 1e-4 off it (centre r + 1e-4) moving at +1, B 1.25e-4 beyond A
    // moving at -1/4 towards the wall; e = 0.5, dt = 1e-2, tc = dt.
    // Predicted at the start: A-B at 1.25e-4/1.25 = 1e-4, and B's wall
    // contact (through A) at (2r + 2.25e-4)/(1/4) = 8.9e-3 (A moves away
    // from x = 0 and is 1 m off x = 1: no wall contact of A).
    //   t1 = 1e-4: A-B, c = 3/8, g = 5/4: A -> 1/16, B -> 11/16: B now
    //   leaves the wall.
    //   8.9e-3: B's wall event finds B moving away (normal speed -11/16):
    //   separating, no impact. The TC rule would have made it elastic
    //   (B's last collision at t1, within tc): not counted.
    // Pair 1, wall 0, made elastic 0; loss (1 - e^2) mu g^2/2, g = 5/4.
    const double e = 0.5, dt = 1e-2;
    const std::vector<Body> bodies = {
        onLine(r + 1e-4, 1.0), onLine(r + 1e-4 + 2*r + 1.25e-4, -0.25)};
    StepSettings s = smooth(e, dt);
    s.ordered = false;
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(1)));
    std::vector<BodyOutcome> out;
    std::vector<WallImpact> impacts;
    const StepStatistics stats = resolver.resolve(bodies, dt, s, out, &impacts);
    EXPECT_EQ(stats.pairCollisions, 1);
    EXPECT_EQ(stats.wallCollisions, 0);
    EXPECT_EQ(stats.elasticByTC, 0);
    EXPECT_EQ(stats.overlapBias, 0);
    EXPECT_EQ(stats.cappedEvents, 0);
    EXPECT_TRUE(impacts.empty());
    EXPECT_EQ(out[1].events, 1);
    EXPECT_NEAR(out[0].velocity.x(), 1.0/16, 1e-14);
    EXPECT_NEAR(out[1].velocity.x(), 11.0/16, 1e-14);
    expectEnergy(stats, bodies, out, pairLoss(e, 1.25));
}
