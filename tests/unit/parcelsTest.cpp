// Parcels of several particles in the step resolver: the pair restitution
// of coarse spheres (pairRestitution) and the wall contact at the
// particles' radius.
#include "stepResolver.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

//- A parcel of n particles of radius r and mass m: equivalent volume.
Body parcel(Vector x, Vector u, double n, double r = 0.001, double m = 1e-6)
{
    Body b = makeBody(x, u, r*std::cbrt(n), n*m);
    b.wallRadius = r;
    b.particles = n;
    return b;
}

double scaledE(double e, double s) { return std::sqrt(std::max(0.0, 1 - s*(1 - e*e))); }

} // namespace

TEST(Parcels, SingleParticlesKeepTheirRestitutionExactly)
{
    for (double e : {0.0, 0.3, 0.9, 1.0})
    {
        EXPECT_EQ(pairRestitution(e, 1e-3, 1e-3, 2e-6, 1, 2e-3, 2e-3, 5e-6, 1), e);
    }
}

TEST(Parcels, EqualParcelsScaleByTheirDiameterRatio)
{
    // 1 - e_p^2 = (d_p/d)(1 - e^2), d_p/d = n^(1/3) (doc/theory.md, "Parcels")
    const double r = 1e-3, m = 4e-6, e = 0.9;
    for (double n : {0.5, 2.0, 8.0, 27.0, 100.0})
    {
        const double R = r*std::cbrt(n);
        EXPECT_NEAR(pairRestitution(e, r, R, n*m, n, r, R, n*m, n),
                    scaledE(e, std::cbrt(n)), 1e-14) << n;
    }
    // floored at 0: (1/0.19)^3 = 146 particles and more
    EXPECT_EQ(pairRestitution(e, r, r*10, 1000*m, 1000, r, r*10, 1000*m, 1000), 0.0);
}

TEST(Parcels, UnequalParcelsRuleIsSymmetricAndMatchesTheFormula)
{
    const double r = 1e-3, m = 4e-6, e = 0.8, n1 = 3.5, n2 = 40;
    const double R1 = r*std::cbrt(n1), R2 = r*std::cbrt(n2);
    const double a = pairRestitution(e, r, R1, n1*m, n1, r, R2, n2*m, n2);
    const double b = pairRestitution(e, r, R2, n2*m, n2, r, R1, n1*m, n1);
    EXPECT_EQ(a, b);
    // s = 4 r^2 n1 n2 (m/2) / ((R1 + R2)^2 M1 M2/(M1 + M2)) = 2 (n1 + n2)/(c1 + c2)^2
    const double s = 2*(n1 + n2)/std::pow(std::cbrt(n1) + std::cbrt(n2), 2);
    EXPECT_NEAR(a, scaledE(e, s), 1e-14);
}

TEST(Parcels, WallContactAtTheParticlesRadiusAndPairsAtTheParcels)
{
    // A parcel of 8 particles (R = 2 r) falling on the floor touches it
    // when its centre is at r, with the patch's e; another parcel ahead of
    // it is met at 2 R.
    const double r = 0.001, dt = 1e-3, v = 1, e = 0.7;
    StepResolver resolver;
    resolver.setWalls(boxWalls(Vector(-1, -1, 0), Vector(1, 1, 1)));
    StepSettings s;
    s.pairLaw = {0.9, 0};
    s.wallLaws = {{e, 0}};
    s.scaleRestitution = true;
    std::vector<Body> bodies = {parcel(Vector(0, 0, r + 0.4*v*dt), Vector(0, 0, -v), 8)};
    std::vector<BodyOutcome> out;
    std::vector<WallImpact> impacts;
    auto stats = resolver.resolve(bodies, dt, s, out, &impacts);
    ASSERT_EQ(stats.wallCollisions, 1);
    EXPECT_NEAR(impacts[0].time, 0.4*dt, 1e-15);
    EXPECT_NEAR(out[0].velocity.z(), e*v, 1e-14);

    // head-on pair of two such parcels: contact at distance 2 R = 4 r, with
    // the scaled e (s = 2)
    bodies = {parcel(Vector(0.1, 0.5, 0.5), Vector(v, 0, 0), 8),
              parcel(Vector(0.1 + 4*r + 0.5*2*v*dt, 0.5, 0.5), Vector(-v, 0, 0), 8)};
    stats = resolver.resolve(bodies, dt, s, out);
    ASSERT_EQ(stats.pairCollisions, 1);
    EXPECT_NEAR(out[0].velocity.x(), -scaledE(0.9, 2)*v, 1e-12);
    EXPECT_NEAR(out[1].velocity.x(), scaledE(0.9, 2)*v, 1e-12);
    EXPECT_NEAR(out[0].displacement.x(), 0.5*v*dt - 0.5*scaledE(0.9, 2)*v*dt, 1e-15);
}
