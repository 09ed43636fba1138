// The within-step event resolution against analytic answers and against
// the exact event-driven reference (applications/reference).
#include "eventDrivenBox.hpp"
#include "stepResolver.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <map>
#include <random>
#include <mutex>
#include <thread>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

StepSettings settingsWith(double e, double f)
{
    StepSettings s;
    s.pairLaw = {e, f};
    s.wallLaws = {{e, f}};
    return s;
}

//- Apply outcomes: the bodies at the end of the step.
void applyOutcomes(std::vector<Body>& bodies, const std::vector<BodyOutcome>& out)
{
    for (std::size_t i = 0; i < bodies.size(); ++i)
    {
        bodies[i].position += out[i].displacement;
        bodies[i].velocity = out[i].velocity;
        bodies[i].angularVelocity = out[i].angularVelocity;
    }
}

//- A dilute random gas in the box [0, L]^3, no overlaps.
std::vector<Body> randomGas(int n, double L, double r, unsigned seed,
                            double rMax = 0)
{
    RandomPairs random(seed);
    std::vector<Body> bodies;
    while (int(bodies.size()) < n)
    {
        const double radius = rMax > 0 ? random.uniform(r, rMax) : r;
        const Vector x = Vector::Constant(L/2) + random.vector(L/2 - radius*1.01);
        bool free = true;
        for (const Body& b : bodies)
        {
            free = free && (b.position - x).norm() > 1.01*(b.radius + radius);
        }
        if (free)
        {
            bodies.push_back(makeBody(x, random.vector(1.0), radius,
                                      2500*4.18879*radius*radius*radius,
                                      random.vector(1.0/radius)));
        }
    }
    return bodies;
}

} // namespace

// Head-on pair, e = 0.5, contact at a chosen fraction of the step.
class ContactWithinStep : public ::testing::TestWithParam<double> {};

TEST_P(ContactWithinStep, DisplacementAndVelocityAreExact)
{
    const double fraction = GetParam(), dt = 1e-3, v = 1.0, r = 0.001, e = 0.5;
    const double gap = 2*v*fraction*dt;     // closing speed 2v
    std::vector<Body> bodies = {
        makeBody(Vector(-r - gap/2, 0, 0), Vector(v, 0, 0), r),
        makeBody(Vector(r + gap/2, 0, 0), Vector(-v, 0, 0), r)};

    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const StepStatistics stats =
        resolver.resolve(bodies, dt, settingsWith(e, 0.3), out);

    const double tc = fraction*dt;
    EXPECT_EQ(stats.pairCollisions, 1);
    EXPECT_NEAR(out[0].velocity.x(), -e*v, 1e-14);
    EXPECT_NEAR(out[1].velocity.x(), e*v, 1e-14);
    EXPECT_NEAR(out[0].displacement.x(), v*tc - e*v*(dt - tc), 1e-15);
    EXPECT_NEAR(out[1].displacement.x(), -v*tc + e*v*(dt - tc), 1e-15);
    // energy dissipated: (1 - e^2) of the relative kinetic energy
    EXPECT_NEAR(stats.energyDissipated, (1 - e*e)*1e-6*v*v, 1e-18);
}

INSTANTIATE_TEST_SUITE_P(Fractions, ContactWithinStep,
                         ::testing::Values(0.1, 0.5, 0.9));

TEST(StepResolver, NewtonsCradle)
{
    // 5 touching equal spheres, the first hits at v: the last leaves at v
    const double r = 0.001, v = 0.7, dt = 1e-3;
    std::vector<Body> bodies;
    bodies.push_back(makeBody(Vector(-2*r - 0.2*v*dt, 0, 0), Vector(v, 0, 0), r));
    for (int k = 1; k < 5; ++k)
    {
        bodies.push_back(makeBody(Vector(2*r*(k - 1), 0, 0), Vector::Zero(), r));
    }
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const auto stats = resolver.resolve(bodies, dt, settingsWith(1.0, 0.0), out);
    EXPECT_EQ(stats.pairCollisions, 4);
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_LT(out[k].velocity.norm(), 1e-12*v) << k;
    }
    EXPECT_NEAR(out[4].velocity.x(), v, 1e-12*v);
    EXPECT_NEAR(out[4].displacement.x(), 0.8*v*dt, 1e-12*v*dt);
}

TEST(StepResolver, FastPairCollidesOnceAtTheRightTime)
{
    // relative displacement of 100 diameters in one step
    const double r = 0.001, dt = 1e-4, closing = 100*2*r/dt;
    const double gap = 0.37*closing*dt;
    std::vector<Body> bodies = {
        makeBody(Vector(-r - gap/2, 0, 0), Vector(closing/2, 0, 0), r),
        makeBody(Vector(r + gap/2, 0, 0), Vector(-closing/2, 0, 0), r)};
    // and a crowd of slow spheres far off the line, so the grid is busy
    for (int k = 0; k < 200; ++k)
    {
        bodies.push_back(makeBody(Vector(0.001*(k % 20), 0.05 + 0.01*(k/20), 0),
                                  Vector(0, 0.01, 0), r));
    }
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const auto stats = resolver.resolve(bodies, dt, settingsWith(1.0, 0.0), out);
    EXPECT_EQ(stats.pairCollisions, 1);
    EXPECT_EQ(out[0].events, 1);
    EXPECT_NEAR(out[0].velocity.x(), -closing/2, 1e-12*closing);
    EXPECT_NEAR(out[0].displacement.x(),
                closing/2*(0.37*dt) - closing/2*(0.63*dt), 1e-12*closing*dt);
}

TEST(StepResolver, SinglePassCollidesEachPairOnce)
{
    // Three in a row, middle at rest: ordered resolution gives the chain,
    // the single pass only collides the pairs found at the start.
    const double r = 0.001, v = 1, dt = 1e-3;
    std::vector<Body> bodies = {
        makeBody(Vector(-2*r - 0.1*v*dt, 0, 0), Vector(v, 0, 0), r),
        makeBody(Vector(0, 0, 0), Vector::Zero(), r),
        makeBody(Vector(2*r + 0.5*dt*v, 0, 0), Vector(-v, 0, 0), r)};
    StepResolver resolver;
    std::vector<BodyOutcome> ordered, single;
    StepSettings s = settingsWith(1.0, 0.0);
    const auto statsOrdered = resolver.resolve(bodies, dt, s, ordered);
    s.ordered = false;
    const auto statsSingle = resolver.resolve(bodies, dt, s, single);
    // ordered: 1 hits 2 at 0.1 dt (1 stops, 2 moves at v), 2 hits 3 at
    // 0.3 dt (exchange), 3 then... 2 moves back toward 1 and hits at 0.5 dt
    EXPECT_EQ(statsOrdered.pairCollisions, 3);
    EXPECT_EQ(statsSingle.pairCollisions, 2);   // 1-2 and 2-3, once each
    EXPECT_NEAR(ordered[0].velocity.x(), -v, 1e-12);
    EXPECT_NEAR(ordered[2].velocity.x(), v, 1e-12);
    EXPECT_NEAR(ordered[1].velocity.x(), 0, 1e-12);
}

TEST(StepResolver, WallImpactAtAngleWithSpin)
{
    // a sphere reaching the floor of a box at 30 degrees
    const double r = 0.001, dt = 1e-3, v = 1, theta = 30*M_PI/180;
    const double e = 0.8, f = 0.1;   // tan(theta_c) = 0.63 > tan(30): sticking
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector(-1, -1, 0), Vector(1, 1, 1)));
    std::vector<Body> bodies = {makeBody(
        Vector(0, 0, r + 0.4*v*std::cos(theta)*dt),
        Vector(v*std::sin(theta), 0, -v*std::cos(theta)), r)};
    std::vector<BodyOutcome> out;
    std::vector<WallImpact> impacts;
    const auto stats = resolver.resolve(bodies, dt, settingsWith(e, f), out, &impacts);
    ASSERT_EQ(stats.wallCollisions, 1);
    ASSERT_EQ(impacts.size(), 1u);
    EXPECT_NEAR(impacts[0].time, 0.4*dt, 1e-15);
    EXPECT_NEAR(out[0].velocity.z(), e*v*std::cos(theta), 1e-14);
    EXPECT_NEAR(out[0].velocity.x(), 5.0/7.0*v*std::sin(theta), 1e-14);
    EXPECT_NEAR(out[0].angularVelocity.y()*r, 5.0/7.0*v*std::sin(theta), 1e-12);
    EXPECT_NEAR(out[0].displacement.z(),
                -v*std::cos(theta)*0.4*dt + e*v*std::cos(theta)*0.6*dt, 1e-15);
}

TEST(StepResolver, EdgeAndCornerContacts)
{
    // Single square face z = 0, x,y in [0,1]; a sphere coming down outside
    // the face but within r of its edge touches the edge, not the plane.
    const WallFace face = makeWallFace(
        {Vector(0, 0, 0), Vector(1, 0, 0), Vector(1, 1, 0), Vector(0, 1, 0)},
        Vector::UnitZ(), 0);
    const double r = 0.1;
    const auto edge = wallContact(face, Vector(-0.06, 0.5, 1), Vector(0, 0, -1), r, 10);
    ASSERT_TRUE(edge);
    EXPECT_NEAR(edge->time, 1 - std::sqrt(r*r - 0.06*0.06), 1e-14);
    EXPECT_NEAR(edge->normal.x(), 0.6, 1e-12);
    const auto corner = wallContact(face, Vector(-0.06, -0.06, 1), Vector(0, 0, -1), r, 10);
    ASSERT_TRUE(corner);
    EXPECT_NEAR(corner->time, 1 - std::sqrt(r*r - 2*0.06*0.06), 1e-14);
    EXPECT_FALSE(wallContact(face, Vector(-0.11, 0.5, 1), Vector(0, 0, -1), r, 10));
    const auto plane = wallContact(face, Vector(0.5, 0.5, 1), Vector(0.2, 0, -1), r, 10);
    ASSERT_TRUE(plane);
    EXPECT_NEAR(plane->time, 0.9, 1e-14);
    EXPECT_EQ(plane->normal, -Vector::UnitZ());
}

//- nSteps steps of dt of the bodies by the resolver, and the same time of
//  the same bodies by the reference; the resolver's collision counts
void runBeside
(
    StepResolver& resolver, const StepSettings& settings, std::vector<Body>& bodies,
    hardSphereReference::EventDrivenBox& reference, int nSteps, double dt,
    long& pairs, long& walls
)
{
    for (const Body& b : bodies)
    {
        reference.add(b.position, b.velocity, b.angularVelocity, b.radius, b.mass);
    }
    std::vector<BodyOutcome> out;
    for (int step = 0; step < nSteps; ++step)
    {
        const auto stats = resolver.resolve(bodies, dt, settings, out);
        pairs += stats.pairCollisions;
        walls += stats.wallCollisions;
        applyOutcomes(bodies, out);
    }
    reference.advanceTo(nSteps*dt);
}

// Many steps of a gas in a walled box: the same states as the exact
// reference, and the same as one long step (contacts anywhere in a step).
struct GasCase
{
    double e, f;
    bool polydisperse;
};

class GasAgainstReference : public ::testing::TestWithParam<GasCase> {};

TEST_P(GasAgainstReference, StatesMatchTheExactSolution)
{
    const auto [e, f, poly] = GetParam();
    const double L = 0.02, r = 0.0005, dt = 2e-4;
    const int nSteps = 50;
    std::vector<Body> bodies = randomGas(150, L, r, 99, poly ? 2*r : 0);

    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(L)));
    StepSettings settings = settingsWith(e, f);
    settings.wallLaws = {{0.7, 0.2}};

    hardSphereReference::BoxSettings box;
    box.upper = Vector::Constant(L);
    box.pairLaw = {settings.pairLaw.restitution, settings.pairLaw.friction};
    box.wallLaw = {settings.wallLaws[0].restitution, settings.wallLaws[0].friction};
    hardSphereReference::EventDrivenBox reference(box);
    long pairs = 0, walls = 0;
    runBeside(resolver, settings, bodies, reference, nSteps, dt, pairs, walls);

    EXPECT_GT(pairs, 20);
    EXPECT_GT(walls, 20);
    EXPECT_EQ(pairs, reference.pairCollisions);
    EXPECT_EQ(walls, reference.wallCollisions);
    for (std::size_t i = 0; i < bodies.size(); ++i)
    {
        const auto& exact = reference.bodies[i];
        EXPECT_LT((bodies[i].position - exact.x0).norm(), 1e-12) << i;
        EXPECT_LT((bodies[i].velocity - exact.sphere.velocity).norm(), 1e-10) << i;
        EXPECT_LT(bodies[i].radius*(bodies[i].angularVelocity
                                    - exact.sphere.angularVelocity).norm(),
                  1e-10) << i;
    }
}

// The same gas under gravity at a long step (2 mm at 0.5 m/s, 4e-4 s):
// spheres collide with a wall and then with another sphere within one
// step, the other sphere's state still at the step's start. The pair's
// relative velocity must be taken at one instant for both (equal
// accelerations do not make it constant in time when the states are at
// different times): before that was so, spheres ended up to 1.5e-4 m/s off
// the reference here.
TEST(GasUnderGravityAgainstReference, StatesMatchTheExactSolution)
{
    const double L = 0.04, r = 0.001, dt = 4e-4, g = -9.81;
    const int nSteps = 50;
    std::vector<Body> bodies = randomGas(120, L, r, 3);
    for (Body& b : bodies)
    {
        b.velocity *= 0.5;
        b.acceleration = Vector(0, 0, g);
    }
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(L)));
    StepSettings settings = settingsWith(0.9, 0.3);

    hardSphereReference::BoxSettings box;
    box.upper = Vector::Constant(L);
    box.gravity = Vector(0, 0, g);
    box.pairLaw = {0.9, 0.3};
    box.wallLaw = {0.9, 0.3};
    hardSphereReference::EventDrivenBox reference(box);
    long pairs = 0, walls = 0;
    runBeside(resolver, settings, bodies, reference, nSteps, dt, pairs, walls);
    EXPECT_GT(pairs, 20);
    EXPECT_GT(walls, 20);
    EXPECT_EQ(pairs, reference.pairCollisions);
    EXPECT_EQ(walls, reference.wallCollisions);
    double worst = 0;
    for (std::size_t i = 0; i < bodies.size(); ++i)
    {
        const auto& exact = reference.bodies[i];
        worst = std::max(worst, (bodies[i].velocity - exact.sphere.velocity).norm());
        EXPECT_LT((bodies[i].position - exact.x0).norm(), 1e-12) << i;
        EXPECT_LT((bodies[i].velocity - exact.sphere.velocity).norm(), 1e-10) << i;
    }
    std::printf("RESULT gasUnderGravity pairs %ld walls %ld worst velocity %.2g m/s\n",
                pairs, walls, worst);
}

INSTANTIATE_TEST_SUITE_P(Laws, GasAgainstReference, ::testing::Values(
    GasCase{1.0, 0.0, false}, GasCase{0.8, 0.3, false}, GasCase{0.5, 0.5, true}),
    [](const ::testing::TestParamInfo<GasCase>& info)
    {
        return "e" + std::to_string(int(100*info.param.e)) + "_f"
             + std::to_string(int(100*info.param.f))
             + (info.param.polydisperse ? "_polydisperse" : "_monodisperse");
    });

TEST(StepResolver, InelasticCollapseIsBoundedAndCounted)
{
    // Three spheres in a row with e = 0.05 < 7 - 4 sqrt(3): without a guard
    // the collisions accumulate without end in finite time.
    const double r = 0.001, v = 1, dt = 1e-3;
    std::vector<Body> bodies = {
        makeBody(Vector(-2*r - 1e-6, 0, 0), Vector(v, 0, 0), r),
        makeBody(Vector(0, 0, 0), Vector::Zero(), r),
        makeBody(Vector(2*r + 1.3e-6, 0, 0), Vector(-v, 0, 0), r)};
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    StepSettings s = settingsWith(0.05, 0.0);
    s.maxEventsPerBody = 100;
    const auto capped = resolver.resolve(bodies, dt, s, out);
    EXPECT_LE(capped.maxEventsOfOneBody, 100);
    EXPECT_GT(capped.cappedEvents, 0);
    const Vector p = 1e-6*(out[0].velocity + out[1].velocity + out[2].velocity);
    EXPECT_LT(p.norm(), 1e-18);

    s.contactDuration = 1e-6*dt;
    const auto tc = resolver.resolve(bodies, dt, s, out);
    EXPECT_GT(tc.elasticByTC, 0);
    EXPECT_EQ(tc.cappedEvents, 0);
    EXPECT_GT(tc.energyDissipated, 0);
}

TEST(StepResolver, PeriodicImagesCollideAcrossTheBoundary)
{
    // A pair straddling x = L of a box periodic in x and y: the same
    // outcome as the unwrapped pair in open space.
    const double L = 0.01, r = 0.001, dt = 1e-3, v = 1;
    const double gap = 0.4*2*v*dt;
    const Vector w1(0, 0, 300), w2(40, 0, 0);
    std::vector<Body> open = {
        makeBody(Vector(L - r - gap/2, 0.5*L, 0.3*L), Vector(v, 0.1, 0), r, 1e-6, w1),
        makeBody(Vector(L + r + gap/2, 0.5*L + 0.3*r, 0.3*L), Vector(-v, 0, 0.2), r, 2e-6, w2)};
    std::vector<Body> wrapped = open;
    wrapped[1].position.x() -= L;

    StepSettings s = settingsWith(0.8, 0.3);
    StepResolver resolver;
    std::vector<BodyOutcome> outOpen, outWrapped;
    const auto statsOpen = resolver.resolve(open, dt, s, outOpen);
    s.periodicShifts = {Vector(L, 0, 0), Vector(0, L, 0)};
    const auto statsWrapped = resolver.resolve(wrapped, dt, s, outWrapped);
    ASSERT_EQ(statsOpen.pairCollisions, 1);
    ASSERT_EQ(statsWrapped.pairCollisions, 1);
    for (int k = 0; k < 2; ++k)
    {
        EXPECT_LT((outOpen[k].velocity - outWrapped[k].velocity).norm(), 1e-14);
        EXPECT_LT((outOpen[k].angularVelocity - outWrapped[k].angularVelocity).norm(), 1e-11);
        EXPECT_LT((outOpen[k].displacement - outWrapped[k].displacement).norm(), 1e-17);
    }
    // and without the periodic shifts they miss each other
    s.periodicShifts.clear();
    EXPECT_EQ(resolver.resolve(wrapped, dt, s, outWrapped).pairCollisions, 0);
}

TEST(StepResolver, OverlapClearingRestitution)
{
    // An approaching pair found overlapping by depth delta collides at once
    // with e_eff = min(1, max(e, delta/(v_n dt))); energy never rises.
    const double r = 0.001, dt = 1e-4, v = 0.5, e = 0.3;
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    for (const double depth : {1e-9, 2e-5, 5e-4})
    {
        std::vector<Body> bodies = {
            makeBody(Vector(-r + depth/2, 0, 0), Vector(v, 0, 0), r),
            makeBody(Vector(r - depth/2, 0, 0), Vector(-v, 0, 0), r)};
        const auto stats = resolver.resolve(bodies, dt, settingsWith(e, 0.0), out);
        const double expected = std::min(1.0, std::max(e, depth/(2*v*dt)));
        EXPECT_NEAR(out[1].velocity.x() - out[0].velocity.x(), expected*2*v, 1e-12) << depth;
        EXPECT_EQ(stats.overlapBias, expected > e ? 1 : 0) << depth;
        EXPECT_GE(stats.energyDissipated, -1e-20) << depth;
    }
}

TEST(StepResolver, EmptyStepAndRestingBodies)
{
    // no bodies (a cloud before injection), and bodies at rest: no work,
    // no error
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(1)));
    std::vector<BodyOutcome> out;
    std::vector<Body> none;
    EXPECT_EQ(resolver.resolve(none, 1e-3, settingsWith(0.5, 0.3), out).pairCollisions, 0);
    EXPECT_TRUE(out.empty());
    std::vector<Body> resting = {makeBody(Vector(0.5, 0.5, 0.5), Vector::Zero())};
    EXPECT_EQ(resolver.resolve(resting, 1e-3, settingsWith(0.5, 0.3), out).wallCollisions, 0);
    EXPECT_EQ(out[0].displacement, Vector::Zero());
}

TEST(StepResolver, SearchBeyondTheWallRegionIsNoted)
{
    // A resolver that holds only the faces near its bodies (a decomposed
    // step) is told the region they cover: a body whose path reaches
    // beyond it is noted (its step is resolved again with more faces), a
    // body whose path stays inside is not, and an unlimited resolver
    // notes nothing. The outcome inside is the one with every face held.
    const double r = 0.01, dt = 1e-3;
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(1)));
    Box region;
    region.include(Vector::Constant(0.3));
    region.include(Vector::Constant(0.7));
    resolver.setWallRegion(&region);
    std::vector<BodyOutcome> out;
    const StepSettings settings = settingsWith(0.5, 0.3);

    // inside: |v| dt = 0.01 from the centre, r = 0.01
    std::vector<Body> inside = {makeBody(Vector::Constant(0.5), Vector(10, 0, 0), r)};
    resolver.resolve(inside, dt, settings, out);
    EXPECT_FALSE(resolver.leftWallRegion());
    EXPECT_NEAR(out[0].displacement.x(), 10*dt, 1e-15);

    // reaching beyond x = 0.7 within the step
    std::vector<Body> leaving = {makeBody(Vector(0.69, 0.5, 0.5), Vector(10, 0, 0), r)};
    resolver.resolve(leaving, dt, settings, out);
    EXPECT_TRUE(resolver.leftWallRegion());

    // the note is the last step's only
    resolver.resolve(inside, dt, settings, out);
    EXPECT_FALSE(resolver.leftWallRegion());

    // every face held: nothing noted, and the body near a wall bounces
    resolver.setWallRegion(nullptr);
    std::vector<Body> atWall = {makeBody(Vector(1 - r - 0.005, 0.5, 0.5), Vector(10, 0, 0), r)};
    const StepStatistics stats = resolver.resolve(atWall, dt, settings, out);
    EXPECT_FALSE(resolver.leftWallRegion());
    EXPECT_EQ(stats.wallCollisions, 1);
}

TEST(StepResolver, TouchingLatticeWithRoundOffDoesNotChatter)
{
    // A touching lattice falling together, with relative velocities and
    // overlaps of round-off size (as the track leaves them): resting
    // contacts, no collisions. A real relative velocity still collides.
    const double r = 0.003, dt = 5e-5;
    RandomPairs random(3);
    std::vector<Body> bodies;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            for (int k = 0; k < 6; ++k)
            {
                const Vector x = 2*r*(1 - 1e-15)*Vector(i, j, k) + random.vector(1e-18);
                const Vector u = Vector(0, -4.9e-4, 0) + random.vector(1e-19);
                bodies.push_back(makeBody(x, u, r, 1.1e-4));
            }
    StepResolver resolver;
    std::vector<BodyOutcome> out;
    const auto stats = resolver.resolve(bodies, dt, settingsWith(0.85, 0.5), out);
    EXPECT_EQ(stats.pairCollisions, 0);
    bodies[0].velocity.y() += 1e-3;     // a real approach at the corner
    bodies[1].velocity.y() += 1e-3;
    bodies[6].velocity.x() -= 1e-3;
    const auto real = resolver.resolve(bodies, dt, settingsWith(0.85, 0.5), out);
    EXPECT_GT(real.pairCollisions, 0);
    EXPECT_LT(real.pairCollisions, 1000);
}

// The outcome of a step does not depend on the order the bodies come in
// (a cloud's parcels come in cell order, which changes with the layout):
// wherever order matters (simultaneous events, which side predicts a pair,
// the resting contacts' sweeps) the core goes by identity. A walled gas,
// ordered and single pass, and a pile of touching spheres on a floor
// under gravity with resting contacts and a cradle of simultaneous
// impacts (as binary collisions, and as impacts solved with the resting
// contacts, networkImpacts), each resolved for 5 steps in the given order
// and in a shuffled one: the same outcome for each identity, bit for bit.
// (A striker comes down on the pile, touching it: with networkImpacts the
// pile takes it as an impact solved with its resting contacts.)
TEST(StepResolver, OutcomeDoesNotDependOnTheOrderOfTheBodies)
{
    const double L = 0.02, r = 0.0005;
    auto withIds = [](std::vector<Body> bodies)
    {
        for (std::size_t k = 0; k < bodies.size(); ++k) bodies[k].id = {3, std::int64_t(k)};
        return bodies;
    };
    std::vector<Body> gas = withIds(randomGas(150, L, r, 11));
    std::vector<Body> pile;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 3; ++j)
            pile.push_back(makeBody(Vector(L/2 + 2*r*(i - 2), L/2, r + 2*r*j), Vector::Zero(), r, 1e-6));
    for (int k = 0; k < 4; ++k)        // a cradle: two strikers at once
        pile.push_back(makeBody(Vector(0.2*L + 2*r*k, 0.3*L, 5*r), Vector::Zero(), r, 1e-6));
    pile.push_back(makeBody(Vector(0.2*L - 2*r - 1e-4, 0.3*L, 5*r), Vector(1, 0, 0), r, 1e-6));
    pile.push_back(makeBody(Vector(0.2*L + 8*r + 1e-4, 0.3*L, 5*r), Vector(-1, 0, 0), r, 1e-6));
    // a striker touching the top of the pile, coming down on it
    pile.push_back(makeBody(Vector(L/2, L/2, 7*r), Vector(0, 0, -0.5), r, 1e-6));
    pile = withIds(pile);
    for (Body& b : pile) b.acceleration = Vector(0, 0, -9.81);

    struct Case { std::vector<Body> bodies; StepSettings settings; double dt; };
    StepSettings gasOrdered = settingsWith(0.9, 0.3), gasSingle = gasOrdered;
    gasSingle.ordered = false;
    StepSettings resting = settingsWith(0.5, 0.4);
    resting.restingSpeed = 0.05;
    resting.contactDuration = 1e-7;
    resting.networkImpacts = false;
    StepSettings impacts = resting;
    impacts.networkImpacts = true;
    for (const Case& c : {Case{gas, gasOrdered, 2e-4}, Case{gas, gasSingle, 2e-4},
                          Case{pile, resting, 1e-4}, Case{pile, impacts, 1e-4}})
    {
        std::vector<Body> a = c.bodies, b = c.bodies;
        std::shuffle(b.begin(), b.end(), std::mt19937(5));
        StepResolver ra, rb;
        ra.setWalls(boxWalls(Vector::Zero(), Vector::Constant(L)));
        rb.setWalls(boxWalls(Vector::Zero(), Vector::Constant(L)));
        long events = 0, restingContacts = 0, restingImpacts = 0;
        for (int step = 0; step < 5; ++step)
        {
            std::vector<BodyOutcome> oa, ob;
            const StepStatistics sa = ra.resolve(a, c.dt, c.settings, oa);
            const StepStatistics sb = rb.resolve(b, c.dt, c.settings, ob);
            EXPECT_EQ(sa.pairCollisions, sb.pairCollisions);
            EXPECT_EQ(sa.wallCollisions, sb.wallCollisions);
            events += sa.pairCollisions + sa.wallCollisions;
            restingContacts += sa.restingContacts;
            restingImpacts += sa.restingImpacts;
            std::map<std::int64_t, int> placeInB;
            for (std::size_t k = 0; k < b.size(); ++k) placeInB[b[k].id.index] = k;
            for (std::size_t k = 0; k < a.size(); ++k)
            {
                const int m = placeInB.at(a[k].id.index);
                ASSERT_EQ(oa[k].displacement, ob[m].displacement) << "body " << k << ", step " << step;
                ASSERT_EQ(oa[k].velocity, ob[m].velocity) << "body " << k << ", step " << step;
                ASSERT_EQ(oa[k].angularVelocity, ob[m].angularVelocity);
            }
            for (std::size_t k = 0; k < a.size(); ++k)
            {
                a[k].position += oa[k].displacement;
                a[k].velocity = oa[k].velocity;
                a[k].angularVelocity = oa[k].angularVelocity;
            }
            for (std::size_t k = 0; k < b.size(); ++k)
            {
                b[k].position += ob[k].displacement;
                b[k].velocity = ob[k].velocity;
                b[k].angularVelocity = ob[k].angularVelocity;
            }
            // Every other step the same resolver gets them in a new order
            // (it keeps the ranks of a step whose identities did not move)
            if (step % 2 == 1) std::shuffle(b.begin(), b.end(), std::mt19937(17 + step));
        }
        // the steps had work to do: collisions, or the cradle's impacts
        // solved with the resting contacts
        if (c.settings.restingSpeed > 0 && c.settings.networkImpacts)
        {
            EXPECT_GE(restingImpacts, 1);     // the striker's
            EXPECT_GT(events, 5);
        }
        else
        {
            EXPECT_GT(events, 5);
        }
        if (c.settings.restingSpeed > 0)
        {
            EXPECT_GT(restingContacts, 20);
        }
    }
}

// Resolvers sharing the start of the step (as MPI ranks do: each predicts
// the first contacts of its own bodies, the predictions are exchanged):
// every share ends the step with the states of one resolver alone, bit for
// bit, ordered and single pass, with walls, wall overlaps and gravity-free
// collisions of a gas; here three shares in three threads.
TEST(StepResolver, SharedStartGivesTheSameStepBitForBit)
{
    const double L = 0.02, r = 0.0005, dt = 2e-4;
    constexpr int nShares = 3;
    for (const bool ordered : {true, false})
    {
        std::vector<Body> bodies = randomGas(150, L, r, 7);
        bodies[0].position.x() = 0.5*r;                 // inside the wall x = 0
        bodies[1].position.z() = L - 0.7*r;             // inside the wall z = L
        StepSettings settings = settingsWith(0.8, 0.3);
        settings.ordered = ordered;
        const std::vector<WallFace> walls =
            boxWalls(Vector::Zero(), Vector::Constant(L));

        StepResolver alone;
        alone.setWalls(walls);
        std::vector<StepResolver> shared(nShares);
        for (StepResolver& s : shared) s.setWalls(walls);

        long collisions = 0, overlaps = 0;
        for (int step = 0; step < 20; ++step)
        {
            std::vector<BodyOutcome> expected;
            const StepStatistics stats = alone.resolve(bodies, dt, settings, expected);
            collisions += stats.pairCollisions + stats.wallCollisions;
            overlaps += stats.wallOverlaps;

            // The meeting point of the shares' exchange
            std::mutex mutex;
            std::condition_variable arrivedAll;
            int arrived = 0;
            std::vector<std::vector<StepResolver::Event>> events(nShares);
            std::vector<long> counts(nShares);

            std::vector<std::vector<BodyOutcome>> outcomes(nShares);
            std::vector<StepStatistics> shareStats(nShares);
            std::vector<std::thread> threads;
            const int n = bodies.size();
            for (int k = 0; k < nShares; ++k)
            {
                threads.emplace_back([&, k]
                {
                    StepResolver::Share share;
                    share.first = k*n/nShares;
                    share.last = (k + 1)*n/nShares;
                    share.exchange = [&, k](std::vector<StepResolver::Event>& mine, long& count)
                    {
                        std::unique_lock<std::mutex> lock(mutex);
                        events[k] = mine;
                        counts[k] = count;
                        if (++arrived == nShares) arrivedAll.notify_all();
                        arrivedAll.wait(lock, [&] { return arrived == nShares; });
                        mine.clear();
                        count = 0;
                        for (int s = 0; s < nShares; ++s)
                        {
                            mine.insert(mine.end(), events[s].begin(), events[s].end());
                            count += counts[s];
                        }
                    };
                    shareStats[k] = shared[k].resolve(bodies, dt, settings, outcomes[k],
                                                      nullptr, &share);
                });
            }
            for (std::thread& t : threads) t.join();

            for (int k = 0; k < nShares; ++k)
            {
                EXPECT_EQ(shareStats[k].pairCollisions, stats.pairCollisions);
                EXPECT_EQ(shareStats[k].wallCollisions, stats.wallCollisions);
                EXPECT_EQ(shareStats[k].wallOverlaps, stats.wallOverlaps);
                for (int i = 0; i < n; ++i)
                {
                    EXPECT_EQ(outcomes[k][i].displacement, expected[i].displacement);
                    EXPECT_EQ(outcomes[k][i].velocity, expected[i].velocity);
                    EXPECT_EQ(outcomes[k][i].angularVelocity, expected[i].angularVelocity);
                }
            }
            applyOutcomes(bodies, expected);
        }
        EXPECT_GT(collisions, 50) << "ordered " << ordered;
        EXPECT_GT(overlaps, 0) << "ordered " << ordered;
    }
}

// The order of identities (StepScene::orderOfIdentities): a radix sort of
// one key a body where (origin's place, index) fit in 64 bits, else a
// comparison sort; either way the order std::stable_sort gives by
// identity (equal identities by index), for identities of a few origins,
// of many, with indices beyond 2^32, repeated, and without identity (-1).
TEST(StepScene, OrderOfIdentitiesIsTheSortedOrder)
{
    std::mt19937_64 random(3);
    auto check = [](const std::vector<BodyId>& ids)
    {
        std::vector<int> expected(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) expected[i] = i;
        std::stable_sort(expected.begin(), expected.end(),
                         [&](int a, int b) { return ids[a] < ids[b]; });
        EXPECT_EQ(StepScene::orderOfIdentities(ids), expected);
    };
    check({});
    for (const std::int64_t range : {std::int64_t(50), std::int64_t(100000), std::int64_t(1) << 40, std::int64_t(1) << 62})
    {
        for (const int origins : {1, 3, 1000})
        {
            std::vector<BodyId> ids(5000);
            for (BodyId& id : ids)
            {
                id.origin = std::int64_t(random() % origins) + 7;
                id.index = std::int64_t(random() % std::uint64_t(range));
            }
            check(ids);                     // repeats where range is small
            ids[17] = BodyId();             // one without identity
            check(ids);
        }
    }
}

// The count of bodies that start a step inside a wall (the previous step's
// end-of-step check, taken with the first predictions) is the count of
// those StepResolver::insideWall finds: spheres at random depths into the
// walls of a box, some inside by more than 1e-6 r, some by less, some
// touching from outside, moving or at rest, a few of them at corners.
TEST(StepResolver, WallOverlapsAtTheStartAreThoseInsideAWall)
{
    const double L = 0.01, r = 0.0005;
    std::mt19937 random(9);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Body> bodies;
    for (int k = 0; k < 300; ++k)
    {
        Vector x = Vector(u(random), u(random), u(random))*(L - 2*r) + Vector::Constant(r);
        const int axis = k % 3;
        const double depth = r*(k % 4 == 0 ? 0.5*u(random) : k % 4 == 1 ? 1e-7*u(random)
                                 : k % 4 == 2 ? 1e-5 : -0.1*u(random));
        x[axis] = (k % 2 ? r - depth : L - r + depth);
        if (k % 17 == 0) x[(axis + 1) % 3] = r - depth;       // at an edge
        Vector v = k % 5 == 0 ? Vector::Zero() : Vector(u(random) - 0.5, u(random) - 0.5, u(random) - 0.5);
        bodies.push_back(makeBody(x, v, r, 1e-6));
    }
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(L)));
    long expected = 0;
    for (const Body& b : bodies) expected += resolver.insideWall(b.position, r, 1e-6);
    std::vector<BodyOutcome> outcomes;
    const StepStatistics stats = resolver.resolve(bodies, 1e-5, settingsWith(0.9, 0.3), outcomes);
    EXPECT_EQ(stats.wallOverlaps, expected);
    EXPECT_GT(expected, 100);
    EXPECT_LT(expected, 250);
}
