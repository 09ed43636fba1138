// Walton's tangential restitution beta0 (the sticking regime reverses the
// tangential contact velocity to -beta0 times itself): closed forms of an
// oblique wall impact, derived here from the impulse balance of a solid
// sphere, and the invariants of pair collisions for beta0 in [-1, 1].
//
// Wall impact without initial spin, theta from the normal, v_t = v sin
// theta, v_n = v cos theta. A tangential impulse J (per unit mass) changes
// v_t by -J and r w by -(5/2) J (I = 2/5 m r^2), so the contact velocity
// v_t - r w changes by -(7/2) J. Sticking asks for a contact velocity
// -beta0 v_t, that is J = (2/7)(1 + beta0) v_t, within the Coulomb limit
// f (1+e) v_n: tan(theta_c) = (7/2) f (1+e)/(1+beta0). Then
//   sticking:  v_t'/v_t = 1 - (2/7)(1+beta0),  r w' = (5/7)(1+beta0) v_t
//   sliding:   v_t'/v_t = 1 - f (1+e)/tan(theta), r w' = (5/2) f (1+e) v_n
// and the rebound angle of the contact point (Kharaz et al. 2001)
//   tan(theta_r) = (v_t' - r w')/(e v_n).
#include "testSupport.hpp"

#include <gtest/gtest.h>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double tight = 1e-13;

struct WallCase
{
    double e, f, beta0, thetaDeg;
};

class TangentialRestitutionWall : public ::testing::TestWithParam<WallCase> {};

} // namespace

TEST_P(TangentialRestitutionWall, MatchesClosedForm)
{
    const auto [e, f, beta0, thetaDeg] = GetParam();
    const double theta = thetaDeg*pi/180;
    const double v = 3.9, r = 0.0025;
    const double vt = v*std::sin(theta), vn = v*std::cos(theta);

    Sphere s = makeSphere(r, 1.4e-4, Vector(vt, 0, -vn));
    const Regime regime = collideWithWall
    (
        s, -Vector::UnitZ(), Vector::Zero(), ContactLaw{e, f, beta0}
    );

    EXPECT_NEAR(s.velocity.z(), e*vn, tight*v);
    const double contactVelocity = s.velocity.x() - r*s.angularVelocity.y();
    const double thetaCritical = std::atan(3.5*f*(1 + e)/(1 + beta0));
    if (theta < thetaCritical)
    {
        EXPECT_EQ(regime, Regime::sticking);
        EXPECT_NEAR(s.velocity.x()/vt, 1 - (2.0/7.0)*(1 + beta0), tight);
        EXPECT_NEAR(r*s.angularVelocity.y(), (5.0/7.0)*(1 + beta0)*vt, tight*v);
        EXPECT_NEAR(contactVelocity, -beta0*vt, tight*v);
    }
    else
    {
        EXPECT_EQ(regime, Regime::sliding);
        EXPECT_NEAR(s.velocity.x()/vt, 1 - f*(1 + e)/std::tan(theta), tight);
        EXPECT_NEAR(r*s.angularVelocity.y(), 2.5*f*(1 + e)*vn, tight*v);
    }
    // Energy never rises
    const double E0 = 0.5*s.mass*v*v;
    EXPECT_LE(kineticEnergy(s), E0*(1 + 1e-14));
}

namespace {

std::vector<WallCase> wallCases()
{
    std::vector<WallCase> cases;
    // Kharaz's alumina on glass (e 0.98, f 0.092) and two other materials
    for (const auto& [e, f] : {std::pair{0.98, 0.092}, {0.5, 0.3}})
    {
        for (const double beta0 : {-1.0, -0.5, 0.0, 0.4, 1.0})
        {
            for (int deg = 5; deg <= 85; deg += 10)
            {
                cases.push_back({e, f, beta0, double(deg)});
            }
        }
    }
    return cases;
}

} // namespace

INSTANTIATE_TEST_SUITE_P(
    FiveToEightyFive, TangentialRestitutionWall,
    ::testing::ValuesIn(wallCases()),
    [](const ::testing::TestParamInfo<WallCase>& info)
    {
        const WallCase& c = info.param;
        return "e" + std::to_string(int(100*c.e)) + "_f"
             + std::to_string(int(1000*c.f)) + "_beta"
             + (c.beta0 < 0 ? "m" : "") + std::to_string(int(std::abs(100*c.beta0)))
             + "_theta" + std::to_string(int(c.thetaDeg));
    });


TEST(TangentialRestitutionPairs, InvariantsForBetaInMinusOneToOne)
{
    RandomPairs random(20261215);
    int nSliding = 0, nSticking = 0;
    for (int i = 0; i < 100000; ++i)
    {
        Sphere a0, b0;
        Vector n;
        random.approachingPair(a0, b0, n);
        const ContactLaw law
        {
            random.uniform(0, 1), random.uniform(0, 1), random.uniform(-1, 1)
        };
        Sphere a = a0, b = b0;
        const Regime regime = collide(a, b, n, law);

        const double pScale = a0.mass*a0.velocity.norm() + b0.mass*b0.velocity.norm();
        ASSERT_LE((momentum(a, b) - momentum(a0, b0)).norm(), 1e-12*pScale) << i;

        const double lScale =
            (a0.mass*a0.radius + b0.mass*b0.radius)
           *(a0.velocity.norm() + b0.velocity.norm())
          + a0.momentOfInertia()*a0.angularVelocity.norm()
          + b0.momentOfInertia()*b0.angularVelocity.norm();
        ASSERT_LE
        (
            (angularMomentumAboutContact(a, b, n)
           - angularMomentumAboutContact(a0, b0, n)).norm(),
            1e-12*lScale
        ) << i;

        const double E0 = energy(a0, b0);
        ASSERT_LE(energy(a, b), E0*(1 + 1e-12)) << i << ": energy rose";

        const double slipScale =
            (a0.velocity - b0.velocity).norm()
          + a0.radius*a0.angularVelocity.norm() + b0.radius*b0.angularVelocity.norm();
        if (regime == Regime::sticking)
        {
            ++nSticking;
            // The tangential contact velocity is reversed to -beta0 of itself
            ASSERT_LE
            (
                (contactSlip(a, b, n)
               + law.tangentialRestitution*contactSlip(a0, b0, n)).norm(),
                1e-12*slipScale
            ) << i;
        }
        else
        {
            ++nSliding;
        }
    }
    EXPECT_GT(nSliding, 10000);
    EXPECT_GT(nSticking, 10000);
}

TEST(TangentialRestitutionPairs, RegimesMeetContinuously)
{
    RandomPairs random(29);
    for (int i = 0; i < 10000; ++i)
    {
        Sphere a, b;
        Vector n;
        random.approachingPair(a, b, n);
        const double e = random.uniform(0, 1);
        const double beta0 = random.uniform(-0.99, 1);
        const double approach = n.dot(a.velocity - b.velocity);
        const double slip = contactSlip(a, b, n).norm();
        // f at which f (1+e)(n.G0) = (2/7)(1+beta0)|Gct|
        const double fThreshold =
            (2.0/7.0)*(1 + beta0)*slip/((1 + e)*approach);
        const double eps = 1e-9;
        Sphere a1 = a, b1 = b, a2 = a, b2 = b;
        ASSERT_EQ
        (
            collide(a1, b1, n, ContactLaw{e, fThreshold*(1 - eps), beta0}),
            Regime::sliding
        );
        ASSERT_EQ
        (
            collide(a2, b2, n, ContactLaw{e, fThreshold*(1 + eps), beta0}),
            Regime::sticking
        );
        const double scale = (a.velocity - b.velocity).norm()
          + a.radius*a.angularVelocity.norm() + b.radius*b.angularVelocity.norm();
        ASSERT_LE((a1.velocity - a2.velocity).norm(), 10*eps*scale);
        ASSERT_LE((b1.velocity - b2.velocity).norm(), 10*eps*scale);
        ASSERT_LE(a.radius*(a1.angularVelocity - a2.angularVelocity).norm(),
                  10*eps*scale);
    }
}

TEST(TangentialRestitutionPairs, LimitsOfBeta)
{
    RandomPairs random(31);
    for (int i = 0; i < 10000; ++i)
    {
        Sphere a0, b0;
        Vector n;
        random.approachingPair(a0, b0, n);
        // beta0 = -1: a smooth contact, the normal impulse only, spins kept
        Sphere a = a0, b = b0;
        collide(a, b, n, ContactLaw{0.7, 1e6, -1.0});
        ASSERT_EQ(a.angularVelocity, a0.angularVelocity);
        const Vector dua = a.velocity - a0.velocity;
        ASSERT_LE((dua - n.dot(dua)*n).norm(), 1e-12*(a0.velocity - b0.velocity).norm());
        // beta0 = 1, e = 1, sticking: perfectly rough and elastic, energy kept
        a = a0; b = b0;
        const double E0 = energy(a0, b0);
        ASSERT_EQ(collide(a, b, n, ContactLaw{1.0, 1e6, 1.0}), Regime::sticking);
        ASSERT_NEAR(energy(a, b), E0, 1e-12*E0);
    }
}

TEST(TangentialRestitutionPairs, OutOfRangeIsAnErrorNamingBeta0)
{
    Sphere a = makeSphere(0.01, 1, Vector(1, 0, 0));
    Sphere b = makeSphere(0.01, 1, Vector(-1, 0, 0));
    for (const double beta0 : {-1.5, 1.01, std::nan("")})
    {
        try
        {
            collide(a, b, Vector::UnitX(), ContactLaw{0.5, 0.3, beta0});
            FAIL() << "no error for beta0 = " << beta0;
        }
        catch (const InputError& err)
        {
            EXPECT_NE(std::string(err.what()).find("beta0"), std::string::npos)
                << err.what();
        }
    }
}
