// Erosion models against what their sources publish: OpenFOAM's stock
// ParticleErosion (Finnie), Finnie's own form and flow stress, Oka et al.'s
// hardness laws and reference point, the E/CRC constants and polynomial.
// The expected numbers come from the sources named at each test, not from
// erosion.hpp; where a source gives only the formula, the tests check its
// published properties (normalisation, zeros, peak, exponents) and values
// worked out by hand from it.
#include "erosion.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace hardSphere;

namespace {
constexpr double deg = M_PI/180;

//- Angle [deg] of the maximum of f over (0, 90] on a 0.1 deg grid
template <class F>
double peakAngleDeg(F&& f)
{
    double best = 0, bestAngle = 0;
    for (int i = 1; i <= 900; ++i)
    {
        const double a = 0.1*i;
        if (f(a*deg) > best) { best = f(a*deg); bestAngle = a; }
    }
    return bestAngle;
}
}

TEST(Erosion, ImpactAngleFromTheSurface)
{
    const Vector n = -Vector::UnitZ();   // into the floor
    EXPECT_NEAR(impactAngle(Vector(0, 0, -3), n), M_PI/2, 1e-15);
    EXPECT_NEAR(impactAngle(Vector(1, 0, -1), n), M_PI/4, 1e-15);
    EXPECT_EQ(impactAngle(Vector(1, 0, 1), n), 0.0);      // leaving
    EXPECT_EQ(impactAngle(Vector::Zero(), n), 0.0);
}

// ---------------------------------------------------------------- Finnie --

// OpenFOAM v1912 ParticleErosion::postPatch
// (src/lagrangian/intermediate/submodels/CloudFunctionObjects/
// ParticleErosion/ParticleErosion.C): alpha = pi/2 - acos(nw & Udir),
// coeff = m |U|^2/(p psi K), Q += coeff (sin 2alpha - 6/K sin^2 alpha) if
// tan alpha < K/6, else coeff K cos^2 alpha/6. Our impact angle comes from
// asin, stock's from acos: random impacts and coefficients, both paths, to
// round-off (1e-12 relative; the volumes are O(coeff)).
TEST(Erosion, FinnieAsTheStockParticleErosion)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1), pos(0.5, 3);
    for (int k = 0; k < 1000; ++k)
    {
        FinnieErosion finnie;
        finnie.p = 1e9*pos(rng);
        finnie.psi = pos(rng);
        finnie.K = pos(rng);
        const Vector n = Vector(u(rng), u(rng), u(rng)).normalized();
        Vector U(u(rng), u(rng), u(rng));
        if (U.dot(n) < 0) U = -U;            // approaching the wall
        const double m = 1e-9*pos(rng);

        // stock, as written there
        const double magU = U.norm();
        const double alpha = M_PI/2 - std::acos(n.dot(U/magU));
        const double coeff = m*magU*magU/(finnie.p*finnie.psi*finnie.K);
        const double Q =
            std::tan(alpha) < finnie.K/6.0
          ? coeff*(std::sin(2.0*alpha) - 6.0/finnie.K*std::pow(std::sin(alpha), 2))
          : coeff*(finnie.K*std::pow(std::cos(alpha), 2)/6.0);

        EXPECT_NEAR(finnie.volume(m, magU, impactAngle(U, n)), Q, 1e-12*coeff) << k;
    }
}

// Finnie (Wear 3, 1960) with K = 2 in the form of Ansys CFX's theory guide
// (Finnie's model of erosive wear): f = sin 2g - 3 sin^2 g for tan g < 1/3,
// f = cos^2 g/3 otherwise; volume = m U^2 f/(p psi K). Values at round
// angles worked out by hand from it, exact to round-off (1e-12 relative):
// f(30) = 0.75/3, f(45) = 0.5/3, f(60) = 0.25/3, f(90) = 0 (Finnie's model
// predicts no erosion at normal incidence, as Hutchings, Wear 70 (1981)
// 269, recalls), f(10) = sin 20 - 3 sin^2 10 = 0.251559 (cutting branch).
// Its maximum: d/dg (sin 2g - 3 sin^2 g) = 2 cos 2g - 3 sin 2g = 0, tan 2g
// = 2/3, g = 16.85 deg, f = 0.30278 (0.1 deg grid: +-0.05 deg).
TEST(Erosion, FinniePublishedForm)
{
    const FinnieErosion finnie;     // p 2.7e9, psi 2, K 2 (stock defaults)
    const double m = 1e-8, U = 20;
    const double scale = m*U*U/(2.7e9*2*2);
    auto f = [&](double a) { return finnie.volume(m, U, a)/scale; };

    EXPECT_NEAR(f(30*deg), 0.25, 1e-12);
    EXPECT_NEAR(f(45*deg), 1.0/6, 1e-12);
    EXPECT_NEAR(f(60*deg), 1.0/12, 1e-12);
    EXPECT_NEAR(f(90*deg), 0.0, 1e-15);
    EXPECT_NEAR(f(10*deg), 0.251559, 1e-6);     // 6 digits as written
    EXPECT_NEAR(peakAngleDeg(f), 16.85, 0.05 + 1e-9);
    EXPECT_NEAR(f(0.5*std::atan(2.0/3)), 0.302776, 1e-6);
    // the branches meet at tan g = 1/3 (both 0.3): no jump
    const double a = std::atan(1.0/3);
    EXPECT_NEAR(f(a*(1 - 1e-9)), f(a*(1 + 1e-9)), 1e-8);
}

// Finnie's flow stress p: he estimated it from silicon carbide grit on
// steel at 350 000 to 400 000 psi (Finnie 1960, as summarised by ENSEEIHT's
// course notes on Finnie's model), 2.41 to 2.76 GPa; the default 2.7e9 Pa
// (the finnieCoeffs default of doc/reference.md) lies in that range.
TEST(Erosion, FinnieDefaultFlowStressInFinniesRange)
{
    const double psi = 6894.757;    // Pa per psi
    EXPECT_GE(FinnieErosion().p, 350000*psi);
    EXPECT_LE(FinnieErosion().p, 400000*psi);
}

// ------------------------------------------------------------------- Oka --

// Oka, Okamura & Yoshida, Wear 259 (2005) 95 (Part 1) and Oka & Yoshida,
// Wear 259 (2005) 102 (Part 2), for SiO2 sand, as tabulated by Altair EDEM's
// documentation of the Oka wear model: g(a) = sin(a)^n1 (1 + Hv (1 -
// sin a))^n2 with n1 = 0.71 Hv^0.14, n2 = 2.4 Hv^-0.94 (Hv in GPa), and
// E90 ~ (V/V')^k2 (D/D')^k3 with k2 = 2.3 Hv^0.038, k3 = 0.19, V' = 104 m/s,
// D' = 326 um.
namespace {
OkaErosion okaPublished(double Hv)
{
    OkaErosion oka;
    oka.Hv = Hv;
    oka.n1 = 0.71*std::pow(Hv, 0.14);
    oka.n2 = 2.4*std::pow(Hv, -0.94);
    oka.k2 = 2.3*std::pow(Hv, 0.038);
    oka.k3 = 0.19;
    oka.URef = 104;
    oka.dRef = 326e-6;
    return oka;
}
}

// E90 is, by its definition in Oka 2005, the erosion at normal impact at
// the reference speed and size: g(90) = 1, exactly (round-off, 1e-15 of
// E90 = 6.154e-4). The default E90 and reference point are Ansys Fluent's
// "Sand - Steel" constants (Fluent theory guide, Table 12.3: E90 6.154e-4,
// Hv 1.8 GPa, n1 0.8, n2 1.3, k2 2.35, k3 0.19, 326 um, 104 m/s).
TEST(Erosion, OkaNormalisationAtNinetyDegrees)
{
    const OkaErosion oka;
    EXPECT_EQ(oka.E90, 6.154e-4);
    EXPECT_EQ(oka.dRef, 326e-6);
    EXPECT_EQ(oka.URef, 104.0);
    EXPECT_NEAR(oka.ratio(326e-6, 104, M_PI/2), 6.154e-4, 1e-15*6.154e-4);
    EXPECT_EQ(oka.ratio(326e-6, 104, 0), 0.0);       // sin^n1: nothing grazing
    for (double Hv : {0.54, 1.18, 1.8})
    {
        const OkaErosion p = okaPublished(Hv);
        EXPECT_NEAR(p.ratio(326e-6, 104, M_PI/2)/p.E90, 1.0, 1e-15);
    }
}

// Carbon steel, Hv 0.54 to 1.18 GPa (Oka & Yoshida's values as tabulated by
// EDEM), with the published hardness laws: the peak lies within 20-30 deg,
// where "for nearly all metals, maximum erosion occurs" (Hutchings, Wear 70
// (1981) 269: "typically 20-30 deg from the plane of the surface"). By hand
// from g: d ln g/d sin a = 0 at sin a* = n1 (1 + Hv)/(Hv (n1 + n2)): 22.1
// deg at Hv 0.54, 28.9 deg at 1.18 (0.1 deg grid).
TEST(Erosion, OkaCarbonSteelPeaksAtShallowAngles)
{
    for (double Hv : {0.54, 0.8, 1.18})
    {
        const OkaErosion oka = okaPublished(Hv);
        const double peak = peakAngleDeg([&](double a) { return oka.ratio(150e-6, 20, a); });
        EXPECT_GE(peak, 20) << Hv;
        EXPECT_LE(peak, 30) << Hv;
        const double s = oka.n1*(1 + Hv)/(Hv*(oka.n1 + oka.n2));
        EXPECT_NEAR(peak, std::asin(s)/deg, 0.05 + 1e-9) << Hv;
    }
    EXPECT_NEAR(peakAngleDeg([&](double a) { return okaPublished(0.54).ratio(150e-6, 20, a); }),
                22.1, 0.05 + 1e-9);
    EXPECT_NEAR(peakAngleDeg([&](double a) { return okaPublished(1.18).ratio(150e-6, 20, a); }),
                28.9, 0.05 + 1e-9);
}

// The defaults (Fluent's Sand - Steel, Hv 1.8 GPa) against the published
// hardness laws at Hv 1.8 (n1 0.771, n2 1.381, k2 2.352): Fluent's n1 0.8,
// n2 1.3 are those rounded to 1-2 digits, which moves g's peak from 33.9 to
// 36.3 deg and its height from 1.431 to 1.345 (x E90). Tolerances: 3 deg and
// 10 % (covering that rounding; swapping n1 and n2 moves the peak to 74 deg,
// Hv in MPa to 22 deg); k2: 2^2.35 against 2^2.352 is 0.14 %, so 0.5 %.
TEST(Erosion, OkaDefaultsFollowThePublishedHardnessLaws)
{
    const OkaErosion def;
    const OkaErosion pub = okaPublished(1.8);
    auto g = [](const OkaErosion& o) { return [&o](double a) { return o.ratio(326e-6, 104, a)/o.E90; }; };
    const double peakDef = peakAngleDeg(g(def)), peakPub = peakAngleDeg(g(pub));
    EXPECT_NEAR(peakPub, 33.9, 0.05 + 1e-9);
    EXPECT_NEAR(peakDef, peakPub, 3.0);
    EXPECT_NEAR(g(def)(peakDef*deg)/g(pub)(peakPub*deg), 1.0, 0.10);
    // the peak is oblique and above the normal-impact value E90 (ductile)
    EXPECT_GT(g(def)(peakDef*deg), 1.0);

    // speed and size exponents against k2 = 2.3 Hv^0.038, k3 = 0.19
    EXPECT_NEAR((def.ratio(326e-6, 208, M_PI/2)/def.ratio(326e-6, 104, M_PI/2))
               /(pub.ratio(326e-6, 208, M_PI/2)/pub.ratio(326e-6, 104, M_PI/2)), 1.0, 0.005);
    EXPECT_NEAR(def.ratio(652e-6, 104, M_PI/2)/def.E90, std::pow(2.0, 0.19), 1e-12);
}

// ----------------------------------------------------------------- E/CRC --

// E/CRC (Zhang et al., Wear 263 (2007) 330): ER = C BH^-0.59 Fs V^n F(a),
// F(a) = 5.40 a - 10.11 a^2 + 10.93 a^3 - 6.33 a^4 + 1.42 a^5 (a in rad).
// Constants: C = 2.17e-7, n = 2.41 (also COMSOL's E/CRC defaults), Fs = 0.2
// rounded, 0.53 semi-rounded, 1 sharp sand, BH = 120 for carbon steel (as
// Autodesk CFD's documentation of the E/CRC model lists them).
namespace {
// The published polynomial's derivative, for its maximum
double dF(double a)
{
    return 5.40 - 2*10.11*a + 3*10.93*a*a - 4*6.33*a*a*a + 5*1.42*a*a*a*a;
}
}

TEST(Erosion, ECRCPublishedPolynomial)
{
    const ECRCErosion ecrc;
    EXPECT_EQ(ecrc.C, 2.17e-7);
    EXPECT_EQ(ecrc.n, 2.41);
    EXPECT_EQ(ecrc.Fs, 0.2);
    EXPECT_EQ(ecrc.BH, 120.0);
    const double V = 20;
    const double scale = 2.17e-7*std::pow(120, -0.59)*0.2*std::pow(V, 2.41);
    auto F = [&](double a) { return ecrc.ratio(V, a)/scale; };

    // F(0) = 0; F(1 rad) = the sum of the coefficients, 5.40 - 10.11 +
    // 10.93 - 6.33 + 1.42 = 1.31; F(pi/2) = 0.941352 (by hand, 6 digits)
    EXPECT_EQ(F(0), 0.0);
    EXPECT_NEAR(F(1.0), 1.31, 1e-12);
    EXPECT_NEAR(F(M_PI/2), 0.941352, 1e-6);

    // its maximum: the root of the published F' between 0.5 and 1.2 rad
    // (bisection, F' > 0 below, < 0 above), 0.881 rad = 50.48 deg with
    // F = 1.3246, above the normal-impact value (the code's maximum on a
    // 0.1 deg grid within 0.05 deg of it)
    double lo = 0.5, hi = 1.2;
    ASSERT_GT(dF(lo), 0);
    ASSERT_LT(dF(hi), 0);
    for (int i = 0; i < 60; ++i)
    {
        const double mid = 0.5*(lo + hi);
        (dF(mid) > 0 ? lo : hi) = mid;
    }
    const double peak = 0.5*(lo + hi);
    EXPECT_NEAR(peak/deg, 50.5, 0.1);
    EXPECT_NEAR(peakAngleDeg(F), peak/deg, 0.05 + 1e-9);
    EXPECT_NEAR(F(peak), 1.3246, 1e-4);
    EXPECT_GT(F(peak), F(M_PI/2));
    for (int i = 1; i <= 90; ++i)
    {
        EXPECT_GT(F(i*deg), 0.0) << i;      // no negative erosion in (0, 90]
    }
}

// The published constants' effects: sharp against rounded sand 1/0.2 = 5
// times; twice the Brinell hardness 2^-0.59 = 0.664 times; twice the speed
// 2^2.41 = 5.31 times (to round-off)
TEST(Erosion, ECRCPublishedDependences)
{
    ECRCErosion rounded, sharp, hard;
    sharp.Fs = 1;
    hard.BH = 240;
    const double a = 0.5;
    EXPECT_NEAR(sharp.ratio(20, a)/rounded.ratio(20, a), 5.0, 1e-12);
    EXPECT_NEAR(hard.ratio(20, a)/rounded.ratio(20, a), std::pow(2.0, -0.59), 1e-12);
    EXPECT_NEAR(rounded.ratio(40, a)/rounded.ratio(20, a), std::pow(2.0, 2.41), 1e-12);
}
