// hardSphere: the binary collision closure of the trajectory (direct)
// collision model: restitution e in the normal direction and Coulomb
// friction f in the tangential one, with the sliding and the sticking
// (ends in rolling) regimes (Crowe, Sommerfeld & Tsuji, "Multiphase Flows
// with Droplets and Particles", section on inter-particle collisions).
//
// Conventions (doc/theory.md, "The collision closure"):
//   n   unit contact normal pointing from sphere 1 to sphere 2
//   G0  = u1 - u2, relative velocity of the centres; approach: n.G0 > 0
//   Gc  = G0 + r1 w1 x n + r2 w2 x n, relative velocity of the contact point
//   Gct = Gc - (Gc.n) n,  t = Gct/|Gct|
//
//   sliding when (n.G0)/|Gct| < (2/7)(1+beta0)/(f (1+e)):
//     u1 -= (n + f t)(n.G0)(1+e) m2/(m1+m2)
//     w1 -= (5/(2 r1))(n.G0)(n x t) f (1+e) m2/(m1+m2)
//   otherwise (sticking):
//     u1 -= ((1+e)(n.G0) n + (2/7)(1+beta0)|Gct| t) m2/(m1+m2)
//     w1 -= (5/(7 r1))(1+beta0) |Gct| (n x t) m2/(m1+m2)
//
//   beta0 is Walton's tangential restitution of the sticking regime (the
//   three-parameter closure: e, f, beta0): a sticking impact leaves the
//   tangential contact velocity at -beta0 Gct. beta0 = 0 (the default) is
//   the seed's closure above, where a sticking impact ends in rolling
//   (Gct = 0); beta0 in [-1, 1], -1 a smooth contact (no tangential
//   impulse), 1 a perfectly rough elastic one. The regimes meet where the
//   sticking impulse (2/7)(1+beta0)|Gct| equals the Coulomb limit
//   f (1+e)(n.G0), so the outcome is continuous; with |beta0| <= 1 the
//   kinetic energy never rises.
//   sphere 2: u2 gets the opposite impulse (weight m1/(m1+m2)), w2 the same
//   sign as w1 with r2 and m1/(m1+m2).
//
// A wall is the limit m2, r2 -> infinity: its weight m1/(m1+m2) is zero,
// sphere 1's weight is one, and its contact point moves with the wall
// velocity. Both cases go through the one function impactOf() below.
#pragma once

#include "inputCheck.hpp"

namespace hardSphere {

//- The state of one sphere that a collision changes, with its constants.
struct Sphere
{
    double radius = 0;
    double mass = 0;
    Vector velocity = Vector::Zero();
    Vector angularVelocity = Vector::Zero();

    //- Moment of inertia of a solid sphere, (2/5) m r^2
    double momentOfInertia() const { return 0.4*mass*radius*radius; }
};

//- Restitution e (normal), Coulomb friction f and tangential restitution
//  beta0 (sticking regime) of a contact.
struct ContactLaw
{
    double restitution = 1;
    double friction = 0;
    double tangentialRestitution = 0;   //!< beta0; 0 = the seed's closure

    //- Lubrication of impacts in a liquid: e/e_dry = exp(-lubrication/St)
    //  (lubrication.hpp); 0 = dry impacts
    double lubrication = 0;
};

//- Which branch of the closure applied.
enum class Regime
{
    separating,   //!< n.G0 <= 0: not approaching, nothing changed
    sliding,      //!< Coulomb limit reached: slides throughout the contact
    sticking      //!< tangential contact velocity brought to zero (rolling)
};

inline void checkSphere(const Sphere& s, const char* which)
{
    // Cheap test first: the messages are only built for bad input
    if
    (
        std::isfinite(s.radius) && s.radius > 0
     && std::isfinite(s.mass) && s.mass > 0
     && s.velocity.allFinite() && s.angularVelocity.allFinite()
    )
    {
        return;
    }
    const std::string w(which);
    requirePositive(s.radius, (w + " radius").c_str());
    requirePositive(s.mass, (w + " mass").c_str());
    requireFinite(s.velocity, (w + " velocity").c_str());
    requireFinite(s.angularVelocity, (w + " angular velocity").c_str());
}

inline void checkLaw(const ContactLaw& law)
{
    requireInRange(law.restitution, 0.0, 1.0, "restitution coefficient e");
    requireNonNegative(law.friction, "friction coefficient f (mu)");
    requireInRange
    (
        law.tangentialRestitution, -1.0, 1.0,
        "tangential restitution coefficient beta0"
    );
    requireNonNegative(law.lubrication, "lubrication coefficient");
}

//- The velocity changes of a collision, per unit weight of each body.
//  du1 = -weight1*linear, du2 = +weight2*linear,
//  dw1 = -weight1*angular/r1, dw2 = -weight2*angular/r2.
struct Impact
{
    Regime regime = Regime::separating;
    Vector linear = Vector::Zero();
    Vector angular = Vector::Zero();
};

//- The closure itself, for any pair (sphere-sphere or sphere-wall).
//  centreVelocity: G0; contactVelocity: Gc; normal: n from 1 to 2.
inline Impact impactOf
(
    const Vector& centreVelocity,
    const Vector& contactVelocity,
    const Vector& normal,
    const ContactLaw& law
)
{
    Impact impact;
    const double approach = normal.dot(centreVelocity);     // n.G0
    if (!(approach > 0))
    {
        return impact;
    }

    const double e = law.restitution;
    const double f = law.friction;
    const double stick = 1 + law.tangentialRestitution;   // 1 + beta0

    // Tangential slip of the contact point; t is only formed where needed,
    // so a zero slip (t undefined) produces no NaN.
    const Vector slip =
        contactVelocity - normal.dot(contactVelocity)*normal;     // Gct
    const double slipSpeed = slip.norm();                         // |Gct|

    const double normalImpulse = (1 + e)*approach;   // per unit weight
    const double coulombLimit = f*normalImpulse;      // f (1+e) (n.G0)
    const double stickingNeed =
        (2.0/7.0)*stick*slipSpeed;                    // (2/7)(1+beta0)|Gct|

    impact.linear = normalImpulse*normal;

    if (coulombLimit < stickingNeed)
    {
        // Sliding: slipSpeed > 0 here, so t is defined.
        impact.regime = Regime::sliding;
        const Vector t = slip/slipSpeed;
        impact.linear += coulombLimit*t;
        impact.angular = 2.5*coulombLimit*normal.cross(t);
    }
    else
    {
        // Sticking: |Gct| t = Gct, also when it is zero.
        impact.regime = Regime::sticking;
        impact.linear += (2.0/7.0)*stick*slip;
        impact.angular = (5.0/7.0)*stick*normal.cross(slip);
    }
    return impact;
}

//- Weight of body 1 in a pair, m2/(m1+m2), without overflow for any ratio.
inline double weightOf(double m1, double m2)
{
    return 1.0/(1.0 + m1/m2);
}

//- Collide two spheres touching along n (from 1 to 2). Spins are used and
//  changed only when withSpin is true. Returns the regime that applied.
inline Regime collide
(
    Sphere& s1,
    Sphere& s2,
    const Vector& n,
    const ContactLaw& law,
    bool withSpin = true
)
{
    checkSphere(s1, "sphere 1");
    checkSphere(s2, "sphere 2");
    checkLaw(law);
    requireUnit(n, "contact normal n");

    const Vector G0 = s1.velocity - s2.velocity;
    Vector Gc = G0;
    if (withSpin)
    {
        Gc += s1.radius*s1.angularVelocity.cross(n)
            + s2.radius*s2.angularVelocity.cross(n);
    }

    const Impact impact = impactOf(G0, Gc, n, law);
    if (impact.regime == Regime::separating)
    {
        return impact.regime;
    }

    const double w1 = weightOf(s1.mass, s2.mass);   // m2/(m1+m2)
    const double w2 = weightOf(s2.mass, s1.mass);   // m1/(m1+m2)

    s1.velocity -= w1*impact.linear;
    s2.velocity += w2*impact.linear;
    if (withSpin)
    {
        s1.angularVelocity -= (w1/s1.radius)*impact.angular;
        s2.angularVelocity -= (w2/s2.radius)*impact.angular;
    }
    return impact.regime;
}

//- Collide a sphere with a wall (the limit m2, r2 -> infinity). n points
//  from the sphere centre to the wall; the wall surface moves with
//  wallVelocity (a translating, non-rotating wall).
inline Regime collideWithWall
(
    Sphere& s,
    const Vector& n,
    const Vector& wallVelocity,
    const ContactLaw& law,
    bool withSpin = true
)
{
    checkSphere(s, "sphere");
    checkLaw(law);
    requireUnit(n, "wall normal n");
    requireFinite(wallVelocity, "wall velocity");

    const Vector G0 = s.velocity - wallVelocity;
    Vector Gc = G0;
    if (withSpin)
    {
        Gc += s.radius*s.angularVelocity.cross(n);
    }

    const Impact impact = impactOf(G0, Gc, n, law);
    if (impact.regime == Regime::separating)
    {
        return impact.regime;
    }

    s.velocity -= impact.linear;
    if (withSpin)
    {
        s.angularVelocity -= impact.angular/s.radius;
    }
    return impact.regime;
}

//- Kinetic energy, translational plus rotational.
inline double kineticEnergy(const Sphere& s)
{
    return 0.5*s.mass*s.velocity.squaredNorm()
         + 0.5*s.momentOfInertia()*s.angularVelocity.squaredNorm();
}

} // namespace hardSphere
