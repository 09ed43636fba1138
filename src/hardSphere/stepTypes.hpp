// hardSphere: what a step is given and what it gives back: the bodies at
// its start (Body), the settings (StepSettings), the bodies at its end
// (BodyOutcome), the wall impacts for erosion (WallImpact) and the counts
// (StepStatistics).
#pragma once

#include "closure.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace hardSphere {

//- A body's identity across steps: where it was made and its number there
//  (OpenFOAM: origProc, origId). Kept and compared as two 64-bit integers,
//  never packed into one, so that two bodies never share an identity
//  (whatever the label size or the values); ordered by origin, then index.
struct BodyId
{
    std::int64_t origin = -1;
    std::int64_t index = -1;

    //- Has the body an identity (both parts >= 0)?
    bool valid() const { return origin >= 0 && index >= 0; }

    friend bool operator==(const BodyId& a, const BodyId& b)
    {
        return a.origin == b.origin && a.index == b.index;
    }
    friend bool operator!=(const BodyId& a, const BodyId& b) { return !(a == b); }
    friend bool operator<(const BodyId& a, const BodyId& b)
    {
        return a.origin < b.origin || (a.origin == b.origin && a.index < b.index);
    }
    friend bool operator<=(const BodyId& a, const BodyId& b) { return !(b < a); }

    std::string str() const
    {
        return "origin " + std::to_string(origin) + ", index " + std::to_string(index);
    }
};

//- A sphere at the start of the step.
struct Body
{
    Vector position = Vector::Zero();
    Vector velocity = Vector::Zero();
    Vector angularVelocity = Vector::Zero();
    double radius = 0;   //!< radius against the other bodies
    double mass = 0;
    BodyId id;           //!< identity across steps, for the warm start of
                         //   resting contacts; default: none

    //- A parcel of particles (coarse graining): its radius at walls, the
    //  particles' r (0: radius), and how many particles it carries (for
    //  the pair restitution of coarse spheres, StepSettings::
    //  scaleRestitution). A single sphere: 0 and 1.
    double wallRadius = 0;
    double particles = 1;

    //- Acceleration at the start of the step (gravity with buoyancy, and
    //  what the fluid's forces add); uniform during the step without drag
    Vector acceleration = Vector::Zero();

    //- How fast drag relaxes its velocity [1/s]: during the step
    //      dU/dt = acceleration - drag (U - velocity),
    //  the exact solution of a parcel's linearised motion (bodyState.hpp);
    //  0: a parabola
    double drag = 0;

    //- How far its written path may stray from the predicted one when no
    //  event touches it and no other body's path or wall face comes near
    //  (a parcel left to the tracker): its swept box grows by it. A body
    //  whose box meets another's or a face is noted (BodyOutcome::near)
    double slack = 0;

    //- Dynamic viscosity of the liquid around it, for the lubrication of
    //  its impacts (ContactLaw::lubrication); 0: none
    double viscosity = 0;
};

//- How far body b can travel in a step of dt at a speed: its acceleration
//  at the start (drag only relaxes it) and its slack added
inline double pathLength(const Body& b, double speed, double dt)
{
    return speed*dt + 0.5*b.acceleration.norm()*(dt*dt) + b.slack;
}

//- A body at the end of the step.
struct BodyOutcome
{
    Vector displacement = Vector::Zero();  //!< D, along the collided path
    Vector velocity = Vector::Zero();
    Vector angularVelocity = Vector::Zero();
    int events = 0;                        //!< collisions it took part in
    bool changed = false;                  //!< by collisions or resting contacts
                                           //   (false: the free ballistic path)
    bool near = false;                     //!< its swept box met another
                                           //   body's or a wall face's
};

//- What the step resolver is asked to do.
struct StepSettings
{
    ContactLaw pairLaw;
    std::vector<ContactLaw> wallLaws;   //!< indexed by WallFace::law
    bool rotation = true;
    bool ordered = true;

    //- Lower the pair restitution of parcels of particles so that their
    //  collisions dissipate, per unit mass, what those of their particles
    //  would (see pairRestitution)
    bool scaleRestitution = false;

    int maxEventsPerBody = 1000;
    double contactDuration = 0;         //!< TC rule time; 0 switches it off

    //- Contacts approaching slower than this are resting: resolved together
    //  as plastic contacts before the collisions; 0 switches it off
    double restingSpeed = 0;
    int restingSweeps = 50;             //!< most sweeps of their solution

    //- Touching pairs approaching faster than restingSpeed are impacts
    //  resolved together with the resting contacts (Moreau's impact law,
    //  restitution as the collision's), and a knock of any speed on a
    //  resting pair is left to the next step's solution (within
    //  restingOverlap); off: they collide, as binary collisions
    bool networkImpacts = true;

    //- A knock on a resting pair is left to the next step's solution while
    //  the overlap it leaves is within this fraction of the smaller radius
    //  (otherwise it collides); without networkImpacts only knocks slower
    //  than restingSpeed are
    double restingOverlap = 1e-3;

    //- Translations of periodic (cyclic) boundaries: a body also meets the
    //  images of the others shifted by any sum of +-1 of each
    std::vector<Vector> periodicShifts;
};

//- A wall impact, for erosion accounting.
struct WallImpact
{
    int body;
    std::int64_t face;        //!< the face's identity (WallFace::id)
    double time;              //!< within the step
    Vector velocity;          //!< impact velocity relative to the wall
    Vector normal;            //!< from the body's centre to the wall
};

//- One event of a body's history in the step (a pair collision or a wall
//  impact that happened), with its state after it. Two resolvers that hold
//  the same body (its owner, and another that holds a copy of it) agree on
//  its path in the step when they agree on its history.
struct HistoryEntry
{
    int body = -1;                  //!< index among the resolver's bodies
    int partnerBody = -1;           //!< the partner's index there (walls: -1)
    double time = 0;
    BodyId partner;                 //!< the pair partner; a wall face f:
                                    //   {wallOrigin, f}
    int image = 0;                  //!< partner's periodic image (pairs)
    Vector velocity = Vector::Zero();          //!< after the event
    Vector angularVelocity = Vector::Zero();

    //- The origin of a wall face's identity
    static constexpr std::int64_t wallOrigin = -2;
    bool wall() const { return partner.origin == wallOrigin; }
};

//- Counts of one step.
//- How a count of the step combines with another's (over the steps of a
//  run, over the processors of a decomposed step)
enum class Combined { sum, max };

struct StepStatistics
{
    long pairCollisions = 0;
    long wallCollisions = 0;
    long cappedEvents = 0;        //!< dropped because a body hit the cap
    long elasticByTC = 0;         //!< made elastic by the TC rule
    long overlapBias = 0;         //!< overlapping contacts given a larger e
    long wallOverlaps = 0;        //!< bodies inside a wall at the step's start
    long restingContacts = 0;     //!< resolved as resting (plastic) contacts
                                  //   or impacts together with them
    long restingImpacts = 0;      //!< of which impacts (networkImpacts)
    long plasticImpacts = 0;      //!< solutions whose impacts the energy
                                  //   guard made plastic
    int restingSweeps = 0;        //!< most sweeps they needed in a step
    long restingRedone = 0;       //!< solutions the energy guard redid plainly
    long restingUnsolved = 0;     //!< solutions the guard left to the collisions
    long restingAcross = 0;       //!< networks of counted bodies that hold
                                  //   uncounted ones (a halo's: own with copies)
    long settled = 0;             //!< bounce series ended within the step
    int maxEventsOfOneBody = 0;
    int largestCluster = 0;       //!< bodies joined by the step's pair
                                  //   collisions and resting contacts
    double energyDissipated = 0;  //!< kinetic, translational + rotational

    //- The one list of the counts: visit(v, s...) calls v(name, rule,
    //  s.count...) for each count, with the same count of every s (one or
    //  more statistics); name: the count's column in the plugin's report
    //  (collisions.dat), rule: how it combines. +=, the sum over the
    //  processors and the report all go through it.
    template<class Visitor, class... Stats>
    static void visit(Visitor&& v, Stats&... s)
    {
        const Combined sum = Combined::sum, max = Combined::max;
        v("pair", sum, s.pairCollisions...);
        v("wall", sum, s.wallCollisions...);
        v("capped", sum, s.cappedEvents...);
        v("tc", sum, s.elasticByTC...);
        v("bias", sum, s.overlapBias...);
        v("wallOverlaps", sum, s.wallOverlaps...);
        v("resting", sum, s.restingContacts...);
        v("impacts", sum, s.restingImpacts...);
        v("plasticImpacts", sum, s.plasticImpacts...);
        v("sweeps", max, s.restingSweeps...);
        v("redone", sum, s.restingRedone...);
        v("unsolved", sum, s.restingUnsolved...);
        v("restingAcross", sum, s.restingAcross...);
        v("settled", sum, s.settled...);
        v("maxEvents", max, s.maxEventsOfOneBody...);
        v("cluster", max, s.largestCluster...);
        v("dissipated", sum, s.energyDissipated...);
    }

    StepStatistics& operator+=(const StepStatistics& s)
    {
        visit
        (
            [](const char*, Combined rule, auto& a, const auto& b)
            {
                a = rule == Combined::sum ? a + b : std::max(a, b);
            },
            *this, s
        );
        return *this;
    }
};

} // namespace hardSphere
