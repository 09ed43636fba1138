// Analytic checks of the closure: head-on impacts, oblique wall impacts
// against the closed forms of doc/theory.md ("Closed forms the tests use"), spinning spheres.
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

constexpr double pi = 3.14159265358979323846;
// A few ulps of the unit-order quantities compared below.
constexpr double tight = 1e-13;

} // namespace

// Head-on, unequal masses: u1' = (m1 u1 + m2 u2 - m2 e (u1 - u2))/(m1 + m2)
class HeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HeadOn, MatchesOneDimensionalRestitution)
{
    const double e = GetParam();
    const double m1 = 1.0, m2 = 3.0, v1 = 2.0, v2 = -1.0;
    Sphere a = makeSphere(0.01, m1, Vector(v1, 0, 0));
    Sphere b = makeSphere(0.03, m2, Vector(v2, 0, 0));

    const Regime regime =
        collide(a, b, Vector::UnitX(), ContactLaw{e, 0.3});

    const double u1 = (m1*v1 + m2*v2 - m2*e*(v1 - v2))/(m1 + m2);
    const double u2 = (m1*v1 + m2*v2 + m1*e*(v1 - v2))/(m1 + m2);
    EXPECT_NEAR(a.velocity.x(), u1, tight);
    EXPECT_NEAR(b.velocity.x(), u2, tight);
    EXPECT_NEAR(b.velocity.x() - a.velocity.x(), e*(v1 - v2), tight);
    // No slip, no spin
    EXPECT_EQ(regime, Regime::sticking);
    EXPECT_EQ(a.angularVelocity.norm(), 0.0);
    EXPECT_EQ(b.angularVelocity.norm(), 0.0);
    EXPECT_EQ(a.velocity.y(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Restitution, HeadOn, ::testing::Values(0.0, 0.5, 1.0),
    [](const ::testing::TestParamInfo<double>& info)
    { return "e" + std::to_string(int(100*info.param)); });

TEST(HeadOn, SeparatingPairIsLeftAlone)
{
    Sphere a = makeSphere(0.01, 1, Vector(-1, 0.3, 0), Vector(1, 2, 3));
    Sphere b = makeSphere(0.01, 1, Vector(1, 0, 0));
    const Sphere a0 = a, b0 = b;
    EXPECT_EQ(collide(a, b, Vector::UnitX(), ContactLaw{0.5, 0.3}),
              Regime::separating);
    EXPECT_EQ(a.velocity, a0.velocity);
    EXPECT_EQ(a.angularVelocity, a0.angularVelocity);
    EXPECT_EQ(b.velocity, b0.velocity);
}

// Oblique impact on a resting floor (n = -z from sphere to wall), no spin.
struct ObliqueCase
{
    double e;
    double f;
    double thetaDeg;
};

class ObliqueWallImpact : public ::testing::TestWithParam<ObliqueCase> {};

TEST_P(ObliqueWallImpact, MatchesClosedForm)
{
    const auto [e, f, thetaDeg] = GetParam();
    const double theta = thetaDeg*pi/180;
    const double v = 3.0, r = 0.002;
    const double vt = v*std::sin(theta), vn = v*std::cos(theta);

    Sphere s = makeSphere(r, 1e-5, Vector(vt, 0, -vn));
    const Regime regime =
        collideWithWall(s, -Vector::UnitZ(), Vector::Zero(), ContactLaw{e, f});

    const double thetaCritical = std::atan(3.5*f*(1 + e));
    EXPECT_NEAR(s.velocity.z(), e*vn, tight*v);
    EXPECT_EQ(s.velocity.y(), 0.0);
    EXPECT_EQ(s.angularVelocity.x(), 0.0);
    EXPECT_EQ(s.angularVelocity.z(), 0.0);
    if (theta < thetaCritical)
    {
        EXPECT_EQ(regime, Regime::sticking);
        EXPECT_NEAR(s.velocity.x()/vt, 5.0/7.0, tight);
        EXPECT_NEAR(s.angularVelocity.y()*r, 5.0*vt/7.0, tight*v);
        // ends rolling: contact point at rest
        EXPECT_NEAR(s.velocity.x() - r*s.angularVelocity.y(), 0, tight*v);
    }
    else
    {
        EXPECT_EQ(regime, Regime::sliding);
        EXPECT_NEAR(s.velocity.x()/vt, 1 - f*(1 + e)/std::tan(theta), tight);
        EXPECT_NEAR(r*s.angularVelocity.y(), 2.5*f*(1 + e)*vn, tight*v);
    }
}

std::vector<ObliqueCase> obliqueCases()
{
    std::vector<ObliqueCase> cases;
    for (const auto& [e, f] : {std::pair{0.8, 0.25}, {0.5, 0.1}, {1.0, 0.02}})
    {
        for (int deg = 5; deg <= 85; deg += 5)
        {
            cases.push_back({e, f, double(deg)});
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(
    FiveToEightyFive, ObliqueWallImpact, ::testing::ValuesIn(obliqueCases()),
    [](const ::testing::TestParamInfo<ObliqueCase>& info)
    {
        const ObliqueCase& c = info.param;
        return "e" + std::to_string(int(100*c.e)) + "_f"
             + std::to_string(int(100*c.f)) + "_theta"
             + std::to_string(int(c.thetaDeg));
    });

TEST(ObliqueWallImpact, CriticalAngleSeparatesTheRegimes)
{
    const double e = 0.7, f = 0.2, v = 1.0;
    const double thetaCritical = std::atan(3.5*f*(1 + e));
    for (const double delta : {-1e-9, 1e-9})
    {
        const double theta = thetaCritical + delta;
        Sphere s = makeSphere(0.001, 1e-6,
                              Vector(v*std::sin(theta), 0, -v*std::cos(theta)));
        const Regime regime = collideWithWall(
            s, -Vector::UnitZ(), Vector::Zero(), ContactLaw{e, f});
        EXPECT_EQ(regime, delta < 0 ? Regime::sticking : Regime::sliding);
        // Both sides of the threshold give v_t'/v_t = 5/7
        EXPECT_NEAR(s.velocity.x()/(v*std::sin(theta)), 5.0/7.0, 1e-8);
    }
}

TEST(ObliqueWallImpact, MovingWallIsTheRestingWallInItsFrame)
{
    const Vector wallVelocity(0.4, -0.2, 0.0);
    Sphere moving = makeSphere(0.001, 1e-6, Vector(1.3, 0.1, -2.0), Vector(5, -3, 1));
    Sphere resting = moving;
    resting.velocity -= wallVelocity;
    const ContactLaw law{0.6, 0.4};
    collideWithWall(moving, -Vector::UnitZ(), wallVelocity, law);
    collideWithWall(resting, -Vector::UnitZ(), Vector::Zero(), law);
    EXPECT_LT((moving.velocity - wallVelocity - resting.velocity).norm(), tight);
    EXPECT_LT((moving.angularVelocity - resting.angularVelocity).norm(), 1e-12);
}

// A sphere spinning about a horizontal axis dropped vertically on a floor.
// Contact slip Gct = -r w0 x. Sticking when f (1+e) v >= (2/7) r w0:
//   u_x' = (2/7) r w0, w' = (2/7) w0 (then it rolls);
// sliding otherwise: u_x' = f (1+e) v, w' = w0 - (5/(2r)) f (1+e) v.
TEST(SpinningDrop, StickingEndsRolling)
{
    const double r = 0.005, w0 = 200, v = 2, e = 0.5, f = 0.5;
    ASSERT_GE(f*(1 + e)*v, (2.0/7.0)*r*w0);
    Sphere s = makeSphere(r, 1e-4, Vector(0, 0, -v), Vector(0, w0, 0));
    EXPECT_EQ(collideWithWall(s, -Vector::UnitZ(), Vector::Zero(), ContactLaw{e, f}),
              Regime::sticking);
    EXPECT_NEAR(s.velocity.x(), (2.0/7.0)*r*w0, tight);
    EXPECT_NEAR(s.velocity.z(), e*v, tight);
    EXPECT_NEAR(s.angularVelocity.y(), (2.0/7.0)*w0, tight*w0);
    EXPECT_NEAR(s.velocity.x() - r*s.angularVelocity.y(), 0, tight);
}

TEST(SpinningDrop, SlidingKeepsSlipping)
{
    const double r = 0.005, w0 = 2000, v = 2, e = 0.5, f = 0.1;
    ASSERT_LT(f*(1 + e)*v, (2.0/7.0)*r*w0);
    Sphere s = makeSphere(r, 1e-4, Vector(0, 0, -v), Vector(0, w0, 0));
    EXPECT_EQ(collideWithWall(s, -Vector::UnitZ(), Vector::Zero(), ContactLaw{e, f}),
              Regime::sliding);
    EXPECT_NEAR(s.velocity.x(), f*(1 + e)*v, tight);
    EXPECT_NEAR(s.angularVelocity.y(), w0 - 2.5*f*(1 + e)*v/r, tight*w0);
}

// Two equal spheres head-on along x, both spinning about z. Slip
// Gct = r (w1 + w2) y; with W = w1 + w2, sticking gives
//   u1y' = -r W/7, u2y' = +r W/7, w1' = w1 - (5/14) W, w2' = w2 - (5/14) W.
TEST(BothSpinning, StickingHeadOn)
{
    const double r = 0.01, m = 2e-3, v = 1.0, w1 = 30, w2 = -10;
    const double W = w1 + w2;
    Sphere a = makeSphere(r, m, Vector(v/2, 0, 0), Vector(0, 0, w1));
    Sphere b = makeSphere(r, m, Vector(-v/2, 0, 0), Vector(0, 0, w2));
    const ContactLaw law{0.9, 0.5};
    ASSERT_GE(law.friction*(1 + law.restitution)*v, (2.0/7.0)*r*W);
    EXPECT_EQ(collide(a, b, Vector::UnitX(), law), Regime::sticking);
    EXPECT_NEAR(a.velocity.y(), -r*W/7, tight);
    EXPECT_NEAR(b.velocity.y(), r*W/7, tight);
    EXPECT_NEAR(a.angularVelocity.z(), w1 - 5.0*W/14, tight*w1);
    EXPECT_NEAR(b.angularVelocity.z(), w2 - 5.0*W/14, tight*w1);
    EXPECT_NEAR(a.velocity.x(), -0.9*v/2, tight);
    EXPECT_LT(contactSlip(a, b, Vector::UnitX()).norm(), tight);
}

// Equal and opposite spins (W = 0): no slip at the contact, no change.
TEST(BothSpinning, CounterRotatingPairHasNoSlip)
{
    Sphere a = makeSphere(0.01, 1, Vector(1, 0, 0), Vector(0, 0, 50));
    Sphere b = makeSphere(0.01, 1, Vector(-1, 0, 0), Vector(0, 0, -50));
    collide(a, b, Vector::UnitX(), ContactLaw{1.0, 0.5});
    EXPECT_EQ(a.angularVelocity.z(), 50);
    EXPECT_EQ(b.angularVelocity.z(), -50);
    EXPECT_EQ(a.velocity.y(), 0);
}

TEST(RotationSwitch, WithoutSpinTheSpinsAreNeitherUsedNorChanged)
{
    Sphere a = makeSphere(0.01, 1, Vector(1, 0.5, 0), Vector(0, 0, 50));
    Sphere b = makeSphere(0.01, 1, Vector(-1, 0, 0));
    collide(a, b, Vector::UnitX(), ContactLaw{1.0, 0.01}, false);
    EXPECT_EQ(a.angularVelocity, Vector(0, 0, 50));
    EXPECT_EQ(b.angularVelocity, Vector::Zero());
    // Slip from translation alone, sliding: Delta u_y = f (1+e) (n.G0)/2
    EXPECT_NEAR(a.velocity.y(), 0.5 - 0.01*2*2/2, tight);
}

// Bad input: a clear message naming the quantity.
TEST(InputChecks, RejectBadValuesWithTheirName)
{
    const Vector n = Vector::UnitX();
    auto expectError = [&](Sphere a, Sphere b, ContactLaw law, Vector normal,
                           const std::string& fragment)
    {
        try
        {
            collide(a, b, normal, law);
            FAIL() << "no error for " << fragment;
        }
        catch (const InputError& err)
        {
            EXPECT_NE(std::string(err.what()).find(fragment), std::string::npos)
                << err.what();
        }
    };
    const Sphere good = makeSphere(0.01, 1, Vector(1, 0, 0));
    const Sphere other = makeSphere(0.01, 1, Vector(-1, 0, 0));
    const ContactLaw law{0.5, 0.3};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();

    Sphere s = good; s.radius = 0;
    expectError(s, other, law, n, "sphere 1 radius");
    s = good; s.radius = -1;
    expectError(s, other, law, n, "must be > 0");
    s = good; s.mass = 0;
    expectError(other, s, law, n, "sphere 2 mass");
    s = good; s.mass = nan;
    expectError(s, other, law, n, "not finite");
    s = good; s.velocity.y() = inf;
    expectError(s, other, law, n, "sphere 1 velocity");
    s = good; s.angularVelocity.z() = nan;
    expectError(s, other, law, n, "angular velocity");
    expectError(good, other, ContactLaw{1.5, 0.3}, n, "restitution coefficient e");
    expectError(good, other, ContactLaw{-0.1, 0.3}, n, "[0, 1]");
    expectError(good, other, ContactLaw{0.5, -0.3}, n, "friction");
    expectError(good, other, ContactLaw{0.5, nan}, n, "friction");
    expectError(good, other, law, Vector(2, 0, 0), "unit vector");

    Sphere w = good;
    EXPECT_THROW(collideWithWall(w, n, Vector(nan, 0, 0), law), InputError);
}
