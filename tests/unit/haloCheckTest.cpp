// The decomposed step (haloCheck.hpp): parts of a scene, each resolved with
// copies of the other parts' bodies within its halo, against the whole
// scene resolved at once. Where the check finds no own body tainted, every
// own body's outcome must be the whole scene's; a chain of collisions that
// carries a push into a part from beyond its halo must be found.
#include "haloCheck.hpp"
#include "stepResolver.hpp"
#include "wallFace.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace {

using namespace hardSphere;

struct Part
{
    std::vector<Body> bodies;      //!< own and copies, in the order of ids
    std::vector<int> global;       //!< each one's index in the scene
    std::vector<char> own;
    std::vector<HistoryEntry> log;
    std::vector<BodyOutcome> outcomes;
    StepStatistics stats;
    std::vector<double> taint;
    long tainted = 0;
};

//- Largest distance along any axis between two points
double chebyshev(const Vector& a, const Vector& b)
{
    return (a - b).cwiseAbs().maxCoeff();
}

//- The scene's step resolved in parts: part q holds the bodies with
//  partOf == q and copies of every other body within halo (along any axis)
//  of one of them; the histories of the copies checked against their
//  owners'
std::vector<Part> resolveInParts
(
    const std::vector<Body>& scene,
    const std::vector<int>& partOf,
    int parts,
    double halo,
    const std::vector<WallFace>& walls,
    double dt,
    const StepSettings& settings
)
{
    const int n = scene.size();
    std::vector<Part> result(parts);
    for (int q = 0; q < parts; ++q)
    {
        Part& part = result[q];
        for (int i = 0; i < n; ++i)
        {
            bool near = partOf[i] == q;
            for (int j = 0; j < n && !near; ++j)
            {
                near = partOf[j] == q
                    && chebyshev(scene[i].position, scene[j].position) <= halo;
            }
            if (near)
            {
                part.bodies.push_back(scene[i]);
                part.global.push_back(i);
                part.own.push_back(partOf[i] == q);
            }
        }
        StepResolver resolver;
        resolver.setWalls(walls);
        resolver.observe(&part.own, &part.log);
        part.stats = resolver.resolve(part.bodies, dt, settings, part.outcomes);
    }

    // Each copy's history from its owner
    std::vector<BodyHistories> histories;
    std::vector<std::vector<int>> localOf(parts, std::vector<int>(n, -1));
    for (int q = 0; q < parts; ++q)
    {
        histories.push_back(BodyHistories::of(result[q].log, result[q].bodies.size()));
        for (int k = 0; k < int(result[q].global.size()); ++k)
        {
            localOf[q][result[q].global[k]] = k;
        }
    }
    for (int q = 0; q < parts; ++q)
    {
        Part& part = result[q];
        std::vector<std::pair<int, std::vector<HistoryEntry>>> owners;
        std::vector<BodyId> ids;
        for (int k = 0; k < int(part.bodies.size()); ++k)
        {
            ids.push_back(part.bodies[k].id);
            if (part.own[k]) continue;
            const int owner = partOf[part.global[k]];
            const int there = localOf[owner][part.global[k]];
            const BodyHistories& h = histories[owner];
            owners.push_back({k, {h.of(there), h.of(there) + h.size(there)}});
        }
        part.tainted = taintedOwnBodies(part.log, ids, part.own, owners, dt, part.taint);
    }
    return result;
}

//- A random gas of n spheres of diameter 1 (mass 1) in the box [0, L]^3 at
//  solid fraction phi, Gaussian velocities of unit spread; identities 0..n-1
std::vector<Body> randomGas(int n, double phi, unsigned seed, double& L)
{
    L = std::cbrt(n*(M_PI/6)/phi);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> at(0.5, L - 0.5);
    std::normal_distribution<double> speed(0, 1);
    std::vector<Body> bodies;
    while (int(bodies.size()) < n)
    {
        const Vector x(at(rng), at(rng), at(rng));
        bool free = true;
        for (const Body& b : bodies) free = free && (b.position - x).norm() > 1.001;
        if (!free) continue;
        Body b = hardSphereTest::makeBody(x, Vector(speed(rng), speed(rng), speed(rng)), 0.5, 1.0);
        b.id = {0, std::int64_t(bodies.size())};
        bodies.push_back(b);
    }
    return bodies;
}

void expectSameOutcome(const BodyOutcome& a, const BodyOutcome& b, int i)
{
    const double tol = 1e-12;
    EXPECT_LE((a.displacement - b.displacement).norm(), tol*(1 + b.displacement.norm())) << "body " << i;
    EXPECT_LE((a.velocity - b.velocity).norm(), tol*(1 + b.velocity.norm())) << "body " << i;
    EXPECT_LE((a.angularVelocity - b.angularVelocity).norm(), tol*(1 + b.angularVelocity.norm())) << "body " << i;
    EXPECT_EQ(a.events, b.events) << "body " << i;
}

//- Steps of a gas cut into slabs along x; per step, the parts against the
//  whole scene. Returns the fraction of steps no part found tainted.
double gasInSlabs(int parts, double stepInDiameters, unsigned seed, int steps)
{
    double L;
    std::vector<Body> scene = randomGas(600, 0.1, seed, L);
    const std::vector<WallFace> walls = boxWalls(Vector::Zero(), Vector::Constant(L));
    StepSettings settings;
    settings.pairLaw = {0.9, 0.3, 0.4};
    settings.wallLaws = {{0.9, 0.3, 0.4}};
    const double dt = stepInDiameters;        // unit speed spread
    int clean = 0;
    for (int step = 0; step < steps; ++step)
    {
        StepResolver whole;
        whole.setWalls(walls);
        std::vector<BodyOutcome> truth;
        const StepStatistics all = whole.resolve(scene, dt, settings, truth);

        double vMax = 0, rMax = 0.5;
        for (const Body& b : scene) vMax = std::max(vMax, b.velocity.norm());
        const double halo = 2*(2*rMax + 2*vMax*dt);
        std::vector<int> partOf(scene.size());
        for (std::size_t i = 0; i < scene.size(); ++i)
        {
            partOf[i] = std::min(parts - 1, int(scene[i].position.x()/L*parts));
        }
        const std::vector<Part> result =
            resolveInParts(scene, partOf, parts, halo, walls, dt, settings);

        long tainted = 0, pairs = 0, wallHits = 0;
        for (const Part& p : result)
        {
            tainted += p.tainted;
            pairs += p.stats.pairCollisions;
            wallHits += p.stats.wallCollisions;
        }
        if (tainted == 0)
        {
            ++clean;
            for (const Part& p : result)
            {
                for (std::size_t k = 0; k < p.bodies.size(); ++k)
                {
                    if (p.own[k]) expectSameOutcome(p.outcomes[k], truth[p.global[k]], p.global[k]);
                }
            }
            EXPECT_EQ(pairs, all.pairCollisions) << "step " << step;
            EXPECT_EQ(wallHits, all.wallCollisions) << "step " << step;
        }
        // Untainted own bodies are right also in a step with tainted ones
        for (const Part& p : result)
        {
            for (std::size_t k = 0; k < p.bodies.size(); ++k)
            {
                if (p.own[k] && std::isinf(p.taint[k]))
                {
                    expectSameOutcome(p.outcomes[k], truth[p.global[k]], p.global[k]);
                }
            }
        }
        for (std::size_t i = 0; i < scene.size(); ++i)
        {
            scene[i].position += truth[i].displacement;
            scene[i].velocity = truth[i].velocity;
            scene[i].angularVelocity = truth[i].angularVelocity;
        }
    }
    return double(clean)/steps;
}

TEST(HaloCheck, GasInSlabsIsExactWhereUntainted)
{
    for (int parts : {2, 3})
    {
        for (double step : {0.1, 1.0})
        {
            const double clean = gasInSlabs(parts, step, 7 + parts, 10);
            std::printf("RESULT halo parts=%d step=%gd clean_steps=%.2f\n", parts, step, clean);
            // The halo here is twice what two reaches can add up to: a step
            // is tainted only by a chain of collisions through the halo
            // within the step, rare in this dilute gas (measured: no step
            // of the 40 tainted). A check that tainted every step would pass
            // the comparisons above vacuously; it fails here.
            EXPECT_GE(clean, 0.8) << parts << " parts, " << step << " d per step";
        }
    }
}

// A row of resting spheres with gaps of 1e-6 d from x = -12 to x = -1,
// hit at its far end; the push travels through it in no time and sends its
// last sphere into a sphere of the other part at x = 0.2. The other part
// holds copies only within its halo (4 d): the spheres that collide first
// are beyond it, so its copy of the last sphere stays at rest there.
TEST(HaloCheck, PushThroughARowFromBeyondTheHaloIsFound)
{
    std::vector<Body> scene;
    std::vector<int> partOf;
    auto add = [&](double x, double u, int part)
    {
        Body b = hardSphereTest::makeBody(Vector(x, 0, 0), Vector(u, 0, 0), 0.5, 1.0);
        b.id = {0, std::int64_t(scene.size())};
        scene.push_back(b);
        partOf.push_back(part);
    };
    add(-13.0, 1.0, 0);                       // the striker
    const int row = 12;
    for (int k = 0; k < row; ++k) add(-12.0 + k*(1 + 1e-6), 0.0, 0);
    add(0.2, 0.0, 1);                         // the other part's sphere
    StepSettings settings;
    settings.pairLaw = {1.0, 0.0, 0.4};
    const double dt = 0.5;                    // the push arrives at t = 0.2
    const double halo = 2*(2*0.5 + 2*1.0*dt);

    StepResolver whole;
    std::vector<BodyOutcome> truth;
    whole.resolve(scene, dt, settings, truth);
    ASSERT_GT(truth.back().velocity.x(), 0.5) << "the push reaches the other part";

    const std::vector<Part> result =
        resolveInParts(scene, partOf, 2, halo, {}, dt, settings);
    const Part& other = result[1];
    ASSERT_TRUE(other.own.back());
    EXPECT_LT(other.outcomes.back().velocity.norm(), 1e-12) << "its copies cannot know";
    EXPECT_GE(other.tainted, 1) << "and the check finds it";
    EXPECT_FALSE(std::isinf(other.taint.back()));
    // (part 0 is tainted too: its copy of that sphere was hit, its owner's
    // history says it was not; the check cannot tell which is wrong)
    EXPECT_GE(result[0].tainted, 1);
}

TEST(HaloCheck, FirstDifference)
{
    HistoryEntry a;
    a.time = 0.3;
    a.partner = {0, 4};
    a.velocity = Vector(1, 0, 0);
    HistoryEntry b = a;
    EXPECT_TRUE(std::isinf(firstDifference(&a, 1, &b, 1, 1.0)));
    b.velocity.x() += 1e-9;
    EXPECT_EQ(firstDifference(&a, 1, &b, 1, 1.0), 0.3);
    b = a;
    b.time = 0.2;
    EXPECT_EQ(firstDifference(&a, 1, &b, 1, 1.0), 0.2);
    EXPECT_EQ(firstDifference(&a, 1, &b, 0, 1.0), 0.3);
}

} // namespace
