// Invariants of the closure over many random cases, and at the extremes.
//
// Tolerances are relative to the natural scale of each quantity (the sum of
// the magnitudes that enter it), so 1e-12 is a few thousand ulps: room for
// the round-off of a dozen operations, far below any modelling error.
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cctype>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

constexpr int nRandomCases = 100000;
constexpr double relTol = 1e-12;

double momentumScale(const Sphere& a, const Sphere& b)
{
    return a.mass*a.velocity.norm() + b.mass*b.velocity.norm();
}

double angularMomentumScale(const Sphere& a, const Sphere& b)
{
    return a.mass*a.radius*a.velocity.norm()
         + b.mass*b.radius*b.velocity.norm()
         + a.momentOfInertia()*a.angularVelocity.norm()
         + b.momentOfInertia()*b.angularVelocity.norm();
}

double slipScale(const Sphere& a, const Sphere& b)
{
    return (a.velocity - b.velocity).norm()
         + a.radius*a.angularVelocity.norm()
         + b.radius*b.angularVelocity.norm();
}

struct Outcome
{
    Sphere a, b;
    Regime regime;
};

Outcome collided(Sphere a, Sphere b, const Vector& n, const ContactLaw& law)
{
    const Regime regime = collide(a, b, n, law);
    return {a, b, regime};
}

//- Every invariant of one collision, as gtest expectations.
void expectInvariants
(
    const Sphere& a0, const Sphere& b0, const Vector& n,
    const ContactLaw& law, const char* label
)
{
    const Outcome out = collided(a0, b0, n, law);
    const Sphere& a = out.a;
    const Sphere& b = out.b;

    ASSERT_TRUE(a.velocity.allFinite() && b.velocity.allFinite()
             && a.angularVelocity.allFinite() && b.angularVelocity.allFinite())
        << label;

    const double pScale = std::max(momentumScale(a0, b0), momentumScale(a, b));
    EXPECT_LE((momentum(a, b) - momentum(a0, b0)).norm(), relTol*pScale)
        << label << ": linear momentum";

    const double lScale =
        std::max(angularMomentumScale(a0, b0), angularMomentumScale(a, b));
    EXPECT_LE(
        (angularMomentumAboutContact(a, b, n)
       - angularMomentumAboutContact(a0, b0, n)).norm(),
        relTol*lScale) << label << ": angular momentum about the contact";

    const double E0 = energy(a0, b0);
    EXPECT_LE(energy(a, b), E0*(1 + relTol)) << label << ": energy rose";

    if (out.regime == Regime::sticking)
    {
        // ends at -beta0 of the slip before (0 for the seed's closure)
        EXPECT_LE
        (
            (contactSlip(a, b, n)
           + law.tangentialRestitution*contactSlip(a0, b0, n)).norm(),
            relTol*slipScale(a0, b0)
        ) << label << ": slip after sticking is not -beta0 of the slip before";
    }
}

//- Just below and just above the friction at which the regimes meet, the
//  outcomes agree to the step in friction (continuity)
void expectRegimesMeet(RandomPairs& random, double beta0)
{
    Sphere a, b;
    Vector n;
    random.approachingPair(a, b, n);
    const double e = random.uniform(0, 1);
    const double approach = n.dot(a.velocity - b.velocity);
    const double slip = contactSlip(a, b, n).norm();
    // f at which f (1+e) (n.G0) = (2/7)(1+beta0)|Gct|
    const double fThreshold = (2.0/7.0)*(1 + beta0)*slip/((1 + e)*approach);
    const double eps = 1e-9;
    const Outcome below = collided(a, b, n, ContactLaw{e, fThreshold*(1 - eps), beta0});
    const Outcome above = collided(a, b, n, ContactLaw{e, fThreshold*(1 + eps), beta0});
    ASSERT_EQ(below.regime, Regime::sliding);
    ASSERT_EQ(above.regime, Regime::sticking);
    const double scale = slipScale(a, b);
    ASSERT_LE((below.a.velocity - above.a.velocity).norm(), 10*eps*scale);
    ASSERT_LE((below.b.velocity - above.b.velocity).norm(), 10*eps*scale);
    ASSERT_LE(a.radius*(below.a.angularVelocity - above.a.angularVelocity).norm(),
              10*eps*scale);
}

} // namespace

TEST(ClosureProperties, RandomCasesConserveAndDissipate)
{
    RandomPairs random(20261214);
    int nSliding = 0, nSticking = 0;
    for (int i = 0; i < nRandomCases; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        const ContactLaw law{random.uniform(0, 1), random.uniform(0, 1)};
        expectInvariants(a, b, n, law, "random case");
        const Regime r = collided(a, b, n, law).regime;
        (r == Regime::sliding ? nSliding : nSticking)++;
        if (HasFailure())
        {
            FAIL() << "case " << i << " failed";
        }
    }
    // Both regimes were exercised in earnest
    EXPECT_GT(nSliding, nRandomCases/10);
    EXPECT_GT(nSticking, nRandomCases/10);
}

TEST(ClosureProperties, SwappingLabelsMirrorsTheResult)
{
    RandomPairs random(7);
    for (int i = 0; i < nRandomCases; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        const ContactLaw law{random.uniform(0, 1), random.uniform(0, 1)};
        const Outcome one = collided(a, b, n, law);
        const Outcome two = collided(b, a, -n, law);
        const double scale = slipScale(a, b);
        ASSERT_EQ(one.regime, two.regime);
        ASSERT_LE((one.a.velocity - two.b.velocity).norm(), relTol*scale);
        ASSERT_LE((one.b.velocity - two.a.velocity).norm(), relTol*scale);
        ASSERT_LE(a.radius*(one.a.angularVelocity - two.b.angularVelocity).norm(),
                  relTol*scale);
        ASSERT_LE(b.radius*(one.b.angularVelocity - two.a.angularVelocity).norm(),
                  relTol*scale);
    }
}

TEST(ClosureProperties, RegimesAgreeAtTheThreshold)
{
    RandomPairs random(11);
    for (int i = 0; i < 10000; ++i)
    {
        expectRegimesMeet(random, 0.0);
    }
}

TEST(ClosureProperties, TangentialRestitutionConservesAndDissipates)
{
    // Walton's beta0 in [-1, 1]: the same invariants, the sticking slip
    // reversed to -beta0 of itself
    RandomPairs random(20261215);
    int nSliding = 0, nSticking = 0;
    for (int i = 0; i < nRandomCases; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        const ContactLaw law
        {
            random.uniform(0, 1), random.uniform(0, 1), random.uniform(-1, 1)
        };
        expectInvariants(a, b, n, law, "random case with beta0");
        (collided(a, b, n, law).regime == Regime::sliding ? nSliding : nSticking)++;
        if (HasFailure())
        {
            FAIL() << "case " << i << " failed";
        }
    }
    EXPECT_GT(nSliding, nRandomCases/10);
    EXPECT_GT(nSticking, nRandomCases/10);
}

TEST(ClosureProperties, RegimesAgreeAtTheThresholdWithTangentialRestitution)
{
    RandomPairs random(29);
    for (int i = 0; i < 10000; ++i)
    {
        expectRegimesMeet(random, random.uniform(-0.99, 1));
    }
}

TEST(ClosureProperties, FrictionlessLeavesSpinsUntouched)
{
    RandomPairs random(13);
    for (int i = 0; i < nRandomCases; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        const Outcome out = collided(a, b, n, ContactLaw{random.uniform(0, 1), 0.0});
        ASSERT_EQ(out.a.angularVelocity, a.angularVelocity);
        ASSERT_EQ(out.b.angularVelocity, b.angularVelocity);
        // and the tangential velocities too
        const Vector dua = out.a.velocity - a.velocity;
        ASSERT_LE((dua - n.dot(dua)*n).norm(), relTol*slipScale(a, b));
    }
}

TEST(ClosureProperties, ElasticFrictionlessConservesEnergy)
{
    RandomPairs random(17);
    for (int i = 0; i < nRandomCases; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        const double E0 = energy(a, b);
        const Outcome out = collided(a, b, n, ContactLaw{1.0, 0.0});
        ASSERT_NEAR(energy(out.a, out.b), E0, relTol*E0);
    }
}

// Extremes: every combination stays finite and conserving.
struct Extreme
{
    const char* label;
    double e, f, massRatio, radiusRatio, speed;
};

class ClosureExtremes : public ::testing::TestWithParam<Extreme> {};

TEST_P(ClosureExtremes, FiniteAndConserving)
{
    const Extreme x = GetParam();
    RandomPairs random(23);
    for (int i = 0; i < 2000; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        a.mass = 1e-3;
        b.mass = a.mass*x.massRatio;
        a.radius = 1e-3;
        b.radius = a.radius*x.radiusRatio;
        const double scale = x.speed/(a.velocity - b.velocity).norm();
        a.velocity *= scale; b.velocity *= scale;
        // spins of the order of speed/radius: slip from spin and translation
        a.angularVelocity = random.vector(x.speed/a.radius);
        b.angularVelocity = random.vector(x.speed/b.radius);
        expectInvariants(a, b, n, ContactLaw{x.e, x.f}, x.label);
        if (HasFailure()) FAIL() << x.label << " case " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Parameters, ClosureExtremes, ::testing::Values(
    Extreme{"e=0", 0.0, 0.3, 1, 1, 1},
    Extreme{"e=1", 1.0, 0.3, 1, 1, 1},
    Extreme{"f=0", 0.5, 0.0, 1, 1, 1},
    Extreme{"f=1e3", 0.5, 1e3, 1, 1, 1},
    Extreme{"mass ratio 1e-12", 0.5, 0.3, 1e-12, 1, 1},
    Extreme{"mass ratio 1e12", 0.5, 0.3, 1e12, 1, 1},
    Extreme{"radius ratio 1e-6", 0.5, 0.3, 1, 1e-6, 1},
    Extreme{"radius ratio 1e6", 0.5, 0.3, 1, 1e6, 1},
    Extreme{"speed 1e-12", 0.5, 0.3, 1, 1, 1e-12},
    Extreme{"speed 1e6", 0.5, 0.3, 1, 1, 1e6},
    Extreme{"all extreme", 0.0, 1e3, 1e12, 1e-6, 1e6},
    Extreme{"all extreme, other way", 1.0, 0.0, 1e-12, 1e6, 1e-12}
), [](const ::testing::TestParamInfo<Extreme>& info)
{
    std::string name;
    for (const char c : std::string(info.param.label))
    {
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    }
    return name;
});

TEST(ClosureExtremes, GrazingContact)
{
    // n almost perpendicular to G0: a tiny normal impulse, no NaN
    const Vector G0(1, 0, 0);
    for (const double grazing : {1e-15, 1e-12, 1e-8})
    {
        const Vector n = Vector(grazing, 1, 0).normalized();
        Sphere a, b;
        a.radius = b.radius = 1e-3;
        a.mass = b.mass = 1e-6;
        a.velocity = G0;
        a.angularVelocity = Vector(0, 0, 300);
        expectInvariants(a, b, n, ContactLaw{0.9, 0.3}, "grazing");
        const Outcome out = collided(a, b, n, ContactLaw{0.9, 0.3});
        EXPECT_LT((out.a.velocity - a.velocity).norm(), 10*grazing);
    }
}

TEST(ClosureExtremes, ZeroTangentialVelocityGivesNoNaN)
{
    Sphere a, b;
    a.radius = 1e-3; b.radius = 2e-3;
    a.mass = 1e-6; b.mass = 8e-6;
    a.velocity = Vector(0, 0, 1);
    b.velocity = Vector(0, 0, -1);
    for (const double f : {0.0, 0.3, 1e3})
    {
        const Outcome out = collided(a, b, Vector::UnitZ(), ContactLaw{0.5, f});
        EXPECT_TRUE(out.a.velocity.allFinite() && out.a.angularVelocity.allFinite());
        EXPECT_EQ(out.a.angularVelocity, Vector::Zero());
        EXPECT_EQ(out.a.velocity.x(), 0.0);
        EXPECT_EQ(out.a.velocity.y(), 0.0);
        expectInvariants(a, b, Vector::UnitZ(), ContactLaw{0.5, f}, "zero slip");
    }
    Sphere s = a;
    EXPECT_EQ(collideWithWall(s, Vector::UnitZ(), Vector::Zero(), ContactLaw{0.5, 0.3}),
              Regime::sticking);
    EXPECT_NEAR(s.velocity.z(), -0.5, 1e-15);
    EXPECT_EQ(s.angularVelocity, Vector::Zero());
}
