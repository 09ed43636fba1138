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


// Pair invariants and the continuity of the regimes with beta0:
// closurePropertiesTest.cpp (ClosureProperties.TangentialRestitution...).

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
