// Resting contacts: the plastic contact solution against the closure's
// e = 0 limit, conservation, energy, and a settled column under gravity.
#include "restingContacts.hpp"
#include "stepResolver.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

double totalEnergy(const std::vector<Sphere>& s)
{
    double E = 0;
    for (const Sphere& x : s) E += kineticEnergy(x);
    return E;
}

//- The contacts of a side^3 touching lattice of bodies i + side (j + side k),
//  normals along the lattice edges, each finished by finish(contact)
template<class Finish>
std::vector<RestingContact> latticeContacts(int side, Finish&& finish)
{
    auto index = [&](int i, int j, int k) { return i + side*(j + side*k); };
    std::vector<RestingContact> contacts;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k)
                for (int axis = 0; axis < 3; ++axis)
                {
                    int next[3] = {i, j, k};
                    if (++next[axis] == side) continue;
                    RestingContact c;
                    c.body = index(i, j, k);
                    c.partner = index(next[0], next[1], next[2]);
                    c.normal = Vector::Unit(axis);
                    finish(c);
                    contacts.push_back(c);
                }
    return contacts;
}

} // namespace

// One contact alone: the solution is the closure with e = 0 (the plastic
// limit of the same Coulomb law), in the sliding and the sticking regime,
// for a pair and for a wall.
TEST(RestingContacts, OneContactIsTheClosureWithZeroRestitution)
{
    RandomPairs random(11);
    for (int k = 0; k < 2000; ++k)
    {
        const Vector n = random.vector(1.0).normalized();
        Sphere a = makeSphere(random.uniform(1e-3, 3e-3), random.uniform(1e-5, 1e-4),
                              random.vector(0.01), random.vector(10.0));
        Sphere b = makeSphere(random.uniform(1e-3, 3e-3), random.uniform(1e-5, 1e-4),
                              random.vector(0.01), random.vector(10.0));
        if (n.dot(a.velocity - b.velocity) <= 0) continue;   // approaching only
        const ContactLaw law{0.0, random.uniform(0.0, 1.0)};
        const bool wall = k % 3 == 0;

        std::vector<Sphere> spheres = {a, b};
        RestingContact c;
        c.body = 0;
        c.partner = wall ? -1 : 1;
        c.normal = n;
        c.wallVelocity = b.velocity;
        c.friction = law.friction;
        std::vector<RestingContact> contacts = {c};
        const auto solution = solveRestingContacts(
            contacts, [&](int i) -> Sphere& { return spheres[i]; }, true, 1e-15, 50);

        if (wall)
        {
            collideWithWall(a, n, b.velocity, law);
        }
        else
        {
            collide(a, b, n, law);
            EXPECT_LT((spheres[1].velocity - b.velocity).norm(), 1e-12) << k;
            EXPECT_LT((spheres[1].angularVelocity - b.angularVelocity).norm(), 1e-9) << k;
        }
        EXPECT_LT((spheres[0].velocity - a.velocity).norm(), 1e-12) << k;
        EXPECT_LT((spheres[0].angularVelocity - a.angularVelocity).norm(), 1e-9) << k;
        if (!wall)    // (a moving wall may do work on the sphere)
        {
            EXPECT_GE(solution.energyDissipated, -1e-20) << k;
        }
    }
}

// A random cluster of contacts: momentum conserved, energy never added,
// no contact left approaching beyond the tolerance, friction within the
// Coulomb disc.
TEST(RestingContacts, ClusterConservesMomentumAndDissipates)
{
    // a 4 x 4 x 4 touching lattice, random velocities and spins, its
    // 144 lattice contacts (normals along the lattice edges)
    RandomPairs random(5);
    const int side = 4, n = side*side*side;
    std::vector<Sphere> spheres;
    for (int i = 0; i < n; ++i)
    {
        spheres.push_back(makeSphere(0.002, random.uniform(2e-5, 1e-4),
                                     random.vector(0.01), random.vector(5.0)));
    }
    std::vector<RestingContact> contacts =
        latticeContacts(side, [](RestingContact& c) { c.friction = 0.5; });
    ASSERT_EQ(contacts.size(), 144u);
    Vector p0 = Vector::Zero();
    for (const Sphere& s : spheres) p0 += s.mass*s.velocity;
    const double E0 = totalEnergy(spheres);

    const double tolerance = 1e-9;
    const auto solution = solveRestingContacts(
        contacts, [&](int i) -> Sphere& { return spheres[i]; }, true, tolerance, 5000);

    Vector p1 = Vector::Zero();
    for (const Sphere& s : spheres) p1 += s.mass*s.velocity;
    EXPECT_LT((p1 - p0).norm(), 1e-15*n);
    EXPECT_LE(totalEnergy(spheres), E0*(1 + 1e-14));
    EXPECT_NEAR(solution.energyDissipated, E0 - totalEnergy(spheres), 1e-15);
    EXPECT_LT(solution.residual, tolerance);
    EXPECT_GT(solution.pressed, 0);
    for (const RestingContact& c : contacts)
    {
        const Sphere& a = spheres[c.body];
        const Sphere& b = spheres[c.partner];
        // approach speed at most what the last sweep could still correct
        EXPECT_LT(c.normal.dot(a.velocity - b.velocity), 10*tolerance);
        EXPECT_GE(c.normalImpulse, 0);
        EXPECT_LE(c.tangentImpulse.norm(), c.friction*c.normalImpulse*(1 + 1e-12));
    }
}

// The energy guard: whatever the sweeps do (NNCG, plain Gauss-Seidel, cut
// short by the sweep cap), the solution never ends with more kinetic energy
// than the contacts began with: 300 random lattice clusters (masses,
// velocities, spins, friction 0..1, speculative and overlap targets), 1 to
// 60 sweeps, with and without a warm start.
TEST(RestingContacts, EnergyGuardNeverEndsAboveTheStart)
{
    RandomPairs random(11);
    const int side = 3, n = side*side*side;
    int plain = 0, unsolved = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        std::vector<Sphere> spheres;
        for (int i = 0; i < n; ++i)
        {
            spheres.push_back(makeSphere(0.002, random.uniform(2e-5, 1e-4),
                                         random.vector(0.01), random.vector(5.0)));
        }
        std::vector<RestingContact> contacts = latticeContacts(side, [&](RestingContact& c)
        {
            c.friction = random.uniform(0, 1);
            // a gap closing (> 0) or an overlap clearing (< 0)
            c.targetApproach = random.uniform(-0.003, 0.003);
            if (trial % 2)      // warm start: a random guess
            {
                c.normalImpulse = random.uniform(0, 1e-6);
            }
        });
        const double E0 = totalEnergy(spheres);
        const auto solution = solveRestingContacts(
            contacts, [&](int i) -> Sphere& { return spheres[i]; }, true, 1e-9,
            1 + trial % 60);
        plain += solution.plain;
        unsolved += solution.unsolved;
        EXPECT_LE(totalEnergy(spheres), E0) << "trial " << trial;
        EXPECT_NEAR(solution.energyDissipated, E0 - totalEnergy(spheres), 1e-15);
    }
    std::printf("RESULT energy guard: plain Gauss-Seidel %d, unsolved %d of 300\n",
                plain, unsolved);
}

// Impacts solved with resting contacts (networkImpacts): Moreau's impact
// law is not always dissipative when several impacts meet at a body, so
// the guard makes them plastic when the energy would rise (and leaves them
// to the collisions when even that rises). Random networks of 6 spheres
// and 9 contacts in random directions whose approaching contacts are
// impacts (e in [0, 1]): the energy never ends above the start, the
// guard's plastic step acts in some of them (without it those would be
// left to the collisions), and where the impacts are kept they separate
// at least e times as fast as they approached.
TEST(RestingContacts, ImpactsNeverEndAboveTheStart)
{
    RandomPairs random(23);
    const int n = 6, m = 9;
    int plastic = 0, unsolved = 0, kept = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
        std::vector<Sphere> spheres;
        for (int i = 0; i < n; ++i)
        {
            spheres.push_back(makeSphere(0.002, random.uniform(2e-5, 1e-4),
                                         random.vector(0.05), random.vector(5.0)));
        }
        std::vector<RestingContact> contacts;
        std::vector<double> restitution, approach;
        for (int k = 0; k < m; ++k)
        {
            RestingContact c;
            c.body = k % n;
            c.partner = (k % n + 1 + k/n) % n;
            c.normal = random.vector(1.0).normalized();
            c.friction = random.uniform(0, 1);
            const double u = c.normal.dot(spheres[c.body].velocity - spheres[c.partner].velocity);
            const double e = random.uniform(0, 1);
            if (u > 0.01)
            {
                c.impact = true;
                c.targetApproach = -e*u;
                c.plasticTarget = 0;
            }
            contacts.push_back(c);
            restitution.push_back(e);
            approach.push_back(u);
        }
        const double E0 = totalEnergy(spheres);
        const auto solution = solveRestingContacts(
            contacts, [&](int i) -> Sphere& { return spheres[i]; }, trial % 2 == 0, 1e-9, 500);
        plastic += solution.plasticImpacts;
        unsolved += solution.unsolved;
        EXPECT_LE(totalEnergy(spheres), E0) << "trial " << trial;
        EXPECT_NEAR(solution.energyDissipated, E0 - totalEnergy(spheres), 1e-15);
        if (solution.plasticImpacts || solution.unsolved || solution.residual > 1e-9) continue;
        ++kept;
        for (std::size_t k = 0; k < contacts.size(); ++k)
        {
            const RestingContact& c = contacts[k];
            if (!c.impact) continue;
            const double after =
                c.normal.dot(spheres[c.body].velocity - spheres[c.partner].velocity);
            EXPECT_LE(after, -restitution[k]*approach[k] + 1e-8) << "trial " << trial;
        }
    }
    std::printf("RESULT impacts' energy guard: made plastic %d, unsolved %d, kept %d of 2000\n",
                plastic, unsolved, kept);
    EXPECT_GT(plastic, 0);
    EXPECT_GT(kept, 1000);
}

// Without rotation the spins are left alone and the contact sticks on the
// translational slip.
TEST(RestingContacts, WithoutRotationSpinIsUntouched)
{
    std::vector<Sphere> spheres = {
        makeSphere(0.002, 8e-5, Vector(0.3, 0, -0.001), Vector(0, 50, 0))};
    RestingContact c;
    c.normal = -Vector::UnitZ();       // floor below
    c.friction = 0.4;
    std::vector<RestingContact> contacts = {c};
    solveRestingContacts(contacts, [&](int i) -> Sphere& { return spheres[i]; },
                         false, 1e-15, 10);
    EXPECT_NEAR(spheres[0].velocity.z(), 0, 1e-15);
    // sliding: the tangential speed falls by f times the normal one
    EXPECT_NEAR(spheres[0].velocity.x(), 0.3 - 0.4*0.001, 1e-15);
    EXPECT_EQ(spheres[0].angularVelocity, Vector(0, 50, 0));
}

// A column of 20 touching spheres on a floor, each given gravity's kick of
// one step: without resting contacts every step is an inelastic collapse
// carried by the guards (TC rule); with them the first step builds the
// column's contact impulses (a few residual collisions are allowed), and
// from the second on, started from the carried impulses, no collision is
// needed: the column is at rest to the tolerance, energy taken out.
TEST(RestingContacts, ColumnOnAFloorComesToRestWithoutCollisions)
{
    const double r = 0.003, m = 2.8e-4, dt = 5e-5, g = 9.81;
    const double kick = g*dt;
    std::vector<Body> column;
    for (int i = 0; i < 20; ++i)
    {
        column.push_back(makeBody(Vector(0.05, 0.05, r + 2*r*i), Vector(0, 0, -kick), r, m));
        column.back().id = {0, 100 + i};
    }
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), Vector(0.1, 0.1, 1.0)));
    StepSettings s;
    s.pairLaw = {0.85, 0.5};
    s.wallLaws = {{0.85, 0.4}};
    s.contactDuration = 1e-7;
    std::vector<BodyOutcome> out;

    const auto collapse = resolver.resolve(column, dt, s, out);
    EXPECT_GT(collapse.elasticByTC, 100);

    s.restingSpeed = 2*kick;
    std::vector<Body> bodies = column;
    for (int step = 0; step < 8; ++step)
    {
        const auto rest = resolver.resolve(bodies, dt, s, out);
        EXPECT_EQ(rest.restingContacts, 20) << step;      // 19 pairs + the floor
        EXPECT_EQ(rest.pairCollisions, 0) << step;
        EXPECT_EQ(rest.wallCollisions, 0) << step;
        EXPECT_GT(rest.energyDissipated, 0) << step;
        // The first two steps build the column's impulses (from zero, NNCG
        // needs ~70 sweeps, a Gauss-Seidel ~1000; the cap is 50); from then
        // on, started from the carried impulses, it converges within the cap
        const bool built = step >= 2;
        if (built)
        {
            EXPECT_LT(rest.restingSweeps, s.restingSweeps) << step;
        }
        // what is left: closing micro gaps, clearing micro overlaps, and
        // before that what the sweep cap cut off
        const double left = (built ? 0.02 : 0.1)*kick;
        for (const BodyOutcome& o : out)
        {
            EXPECT_LT(o.velocity.norm(), left) << step;
        }
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            bodies[i].position += out[i].displacement;
            bodies[i].velocity = out[i].velocity + Vector(0, 0, -kick);
        }
    }
    for (std::size_t i = 0; i < bodies.size(); ++i)
    {
        EXPECT_LT((bodies[i].position - column[i].position).norm(), 1e-6*r) << i;
    }

    // A real impact on the column: as a binary collision (networkImpacts
    // off, the top contact is not resting), or taken by the column at once,
    // an impact solved with the resting contacts. Converged, the column
    // below rests on the floor as one body, so the striker rebounds as
    // from a wall, at e times its approach u, the others keep still, and
    // the energy lost is the striker's m (1 - e^2 u^2)/2 (it came at 1 m/s)
    // and the column's m kick^2/2 a sphere (stopped on the floor). Within the sweep cap
    // (50) the knock reaches part of the column only, as a wave would
    // within a step: no collision, no energy gained, the column's momentum
    // taken up from the floor alone (upwards), the striker rebounding at
    // most e u.
    std::vector<Body> struck = bodies;
    struck.back().velocity.z() = -1.0;
    const double u = 1.0 - kick, e = s.pairLaw.restitution;   // its approach
    auto momentum = [&](const std::vector<Body>& b, const std::vector<BodyOutcome>* o)
    {
        double p = 0;
        for (std::size_t i = 0; i < b.size(); ++i) p += m*(o ? (*o)[i].velocity.z() : b[i].velocity.z());
        return p;
    };
    StepSettings binary = s, converged = s;
    binary.networkImpacts = false;
    converged.restingSweeps = 5000;
    for (const StepSettings* settings : {&binary, &s, &converged})
    {
        StepResolver r;
        r.setWalls(boxWalls(Vector::Zero(), Vector(0.1, 0.1, 1.0)));
        r.carried() = resolver.carried();
        const auto step = r.resolve(struck, dt, *settings, out);
        if (settings == &binary)
        {
            EXPECT_GT(step.pairCollisions, 0);
            EXPECT_EQ(step.restingContacts, 19);        // the top contact is not
            EXPECT_EQ(step.restingImpacts, 0);
            continue;
        }
        double others = 0;
        for (int i = 0; i < 19; ++i) others = std::max(others, out[i].velocity.norm());
        std::printf("RESULT column struck at 1 m/s, %d sweeps: striker %.6f m/s "
                    "(e u = %.6f), the others up to %.2e m/s\n",
                    step.restingSweeps, out.back().velocity.z(), e*u, others);
        EXPECT_EQ(step.restingContacts, 20);
        EXPECT_EQ(step.restingImpacts, 1);
        EXPECT_EQ(step.pairCollisions + step.wallCollisions, 0);
        EXPECT_GT(step.energyDissipated, 0);
        EXPECT_GT(momentum(struck, &out), momentum(struck, nullptr));
        if (settings == &converged)
        {
            EXPECT_LT(step.restingSweeps, converged.restingSweeps);
            // the sweeps stop at corrections below restingPrecision of the
            // resting speed (1e-6 m/s); 20 contacts in series leave up to
            // about 20 times that
            const double tolerance = 20*rules::restingPrecision*s.restingSpeed;
            EXPECT_NEAR(out.back().velocity.z(), e*u, tolerance);
            EXPECT_LT(others, tolerance);
            EXPECT_NEAR(step.energyDissipated, 0.5*m*(1 - e*e*u*u) + 19*0.5*m*kick*kick, m*u*tolerance);
        }
        else
        {
            EXPECT_GT(out.back().velocity.z(), 0);
            EXPECT_LE(out.back().velocity.z(), e*u*(1 + 1e-12));
        }
    }
}

// A pile at rest makes no collision: 200 spheres dropped into a slab six
// diameters thick (hard walls on every side, e = 0.9, mu = 0.3), at a step
// of a fluid (1e-4 s). A static pile of hard spheres under gravity holds
// every contact without impacts, so once it has landed a step has no
// collision (but the rare event of its creep), its parcels are at rest and
// nothing overlaps beyond restingOverlap. The bottom
// layer is pressed on the floor, and the outer spheres on the side walls,
// by the pile, not by their own weight alone: were their wall contacts
// resting only when a lone sphere's bounce series would end within the
// step, the floor and side walls would collide in every step and each
// collision echo through the pile (about 10 collisions per sphere and step
// at rest, measured before this was mended).
TEST(RestingContacts, APileAtRestMakesNoCollisions)
{
    const double r = 0.0005, dt = 1e-4, g = 9.81;
    const Vector upper(0.01, 0.006, 0.04);
    RandomPairs random(11);
    std::vector<Body> bodies;
    while (bodies.size() < 200)
    {
        const Vector u = 0.5*(random.vector(1.0) + Vector::Ones());  // in [0, 1]^3
        const Vector x(r + u.x()*(upper.x() - 2*r), r + u.y()*(upper.y() - 2*r),
                       0.005 + u.z()*(upper.z() - 0.005 - r));
        bool free = true;
        for (const Body& b : bodies) free = free && (b.position - x).norm() > 2.1*r;
        if (!free) continue;
        Body b = makeBody(x, random.vector(0.05), r, 2500*4.18879*r*r*r);
        b.id = {0, std::int64_t(bodies.size())};
        b.acceleration = Vector(0, 0, -g);
        bodies.push_back(b);
    }
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector::Zero(), upper));
    StepSettings s;
    s.pairLaw = {0.9, 0.3};
    s.wallLaws = {{0.9, 0.3}};
    s.contactDuration = 1e-7;
    s.restingSpeed = 2*g*dt;
    std::vector<BodyOutcome> out;
    long landing = 0, atRest = 0;
    // landed and settled by 0.27 s (the last avalanche of the pile's
    // creep measured ends there); at rest over the last 0.2 s
    const int steps = 5000, rest = 3000;
    for (int step = 0; step < steps; ++step)
    {
        const StepStatistics stats = resolver.resolve(bodies, dt, s, out);
        (step < rest ? landing : atRest) += stats.pairCollisions + stats.wallCollisions;
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            bodies[i].position += out[i].displacement;
            bodies[i].velocity = out[i].velocity;
            bodies[i].angularVelocity = out[i].angularVelocity;
        }
    }
    std::printf("RESULT pile of 200: %ld collisions while landing, %ld at rest\n",
                landing, atRest);
    EXPECT_GT(landing, 1000);       // it did land through collisions
    // at rest: no collision but the rare event of the pile's creep (a
    // sphere settling onto a wall; measured 0 to 1 over the 2000 steps),
    // against about 10 per sphere and step without the resting contacts'
    // hold on walls and pairs
    EXPECT_LE(atRest, 1e-4*landing);
    double fastest = 0, overlap = 0;
    for (std::size_t i = 0; i < bodies.size(); ++i)
    {
        fastest = std::max(fastest, out[i].velocity.norm());
        for (std::size_t j = i + 1; j < bodies.size(); ++j)
        {
            overlap = std::max(overlap, 2*r - (bodies[i].position - bodies[j].position).norm());
        }
        for (int a = 0; a < 3; ++a)
        {
            overlap = std::max(overlap, r - bodies[i].position[a]);
            overlap = std::max(overlap, r - (upper[a] - bodies[i].position[a]));
        }
    }
    // at rest: the written velocities are what the resting solution leaves,
    // micro gaps closed and micro overlaps cleared within the step (gap/dt,
    // measured up to 0.12 g dt), far below the speed of any impact; the
    // overlaps within what a knock left to the next step may leave
    // (restingOverlap, 1e-3 r; measured 3.9e-4 r)
    EXPECT_LT(fastest, 0.2*g*dt);
    EXPECT_LT(overlap, s.restingOverlap*r);
}

// An overlapping resting pair is pushed apart no faster than it approached:
// the overlap clears over the steps, energy never rises.
TEST(RestingContacts, OverlapClearsWithoutAddingEnergy)
{
    const double r = 0.001, m = 1e-5, dt = 1e-4, depth = 1e-7, u = 1e-4;
    std::vector<Body> pair = {
        makeBody(Vector(-r + depth/2, 0, 0), Vector(u/2, 0, 0), r, m),
        makeBody(Vector(r - depth/2, 0, 0), Vector(-u/2, 0, 0), r, m)};
    StepResolver resolver;
    StepSettings s;
    s.pairLaw = {0.5, 0.3};
    s.restingSpeed = 2*u;
    std::vector<BodyOutcome> out;
    const auto stats = resolver.resolve(pair, dt, s, out);
    EXPECT_EQ(stats.restingContacts, 1);
    EXPECT_EQ(stats.pairCollisions, 0);
    // separation at min(depth/dt, u) = 1e-3 > u: limited to u
    EXPECT_NEAR(out[1].velocity.x() - out[0].velocity.x(), std::min(depth/dt, u), 1e-12);
    EXPECT_GE(stats.energyDissipated, -1e-22);
}
