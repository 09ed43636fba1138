// hardSphere: resolving one predicted event of the step: a pair collision
// or a wall impact, at its time, with the velocities there, through the
// closure (closure.hpp) shaped by the collision rules (collisionRules.hpp:
// TC rule, overlap restitution, settling). A parcel's wall impact is that of
// its particles. What happened is counted, and wall impacts are recorded
// for erosion.
#pragma once

#include "collisionRules.hpp"
#include "contactLaws.hpp"
#include "eventQueue.hpp"
#include "stepScene.hpp"

#include <vector>

namespace hardSphere {

class EventResolution
{
    StepScene& scene_;
    StepStatistics& allStats_;
    std::vector<WallImpact>*& impacts_;
    StepStatistics uncounted_;
    StepStatistics* stats_ = &allStats_;   //!< where this event counts

    //- An event counts where the body of the smaller identity among its
    //  bodies is counted (StepScene::counted)
    void countFor(int i, int j = -1)
    {
        int owner = i;
        if (j >= 0 && scene_.states[j].id < scene_.states[i].id) owner = j;
        stats_ = scene_.counts(owner) ? &allStats_ : &uncounted_;
    }

    //- Count the rules that shaped a collision that happened
    void countRules(bool elastic, bool biased)
    {
        stats_->elasticByTC += elastic;
        stats_->overlapBias += biased;
    }

    //- The body's history: the event and its state after it
    void record(int i, int j, double t, const BodyId& partner, int image)
    {
        if (!scene_.history) return;
        const BodyState& s = scene_.states[i];
        scene_.history->push_back
        (
            {i, j, t, partner, image, s.sphere.velocity, s.sphere.angularVelocity}
        );
    }

    //- What the collision rules make of a contact at time t approaching at
    //  approach, pressed on by A (of an acceleration of the given size):
    //  true when its bounce series settles (law made plastic); otherwise
    //  the TC rule and the overlap restitution (depth: its overlap) shape
    //  law, and elastic and biased say which applied
    template<class Depth>
    bool applyRules
    (
        ContactLaw& law, double t, double approach, double A, double size,
        const Depth& depth,
        const BodyState& a, const BodyState* b, bool& elastic, bool& biased
    ) const
    {
        elastic = biased = false;
        const bool settles =
            rules::pressing(A, size)
         && t + rules::seriesDuration(approach, law.restitution, A, scene_.restingFloor, scene_.dt) <= scene_.dt;
        if (settles)
        {
            law.restitution = 0;
            return true;
        }
        law.restitution = rules::tcRestitution
        (
            law.restitution, t, scene_.settings->contactDuration, a, b, elastic
        );
        law.restitution = rules::overlapRestitution
        (
            law.restitution, depth(), approach, scene_.dt, biased
        );
        return false;
    }

    void finishEvent(BodyState& s, double t)
    {
        s.lastCollision = t;
        ++s.count;
        ++s.events;
        stats_->maxEventsOfOneBody = std::max(stats_->maxEventsOfOneBody, s.events);
    }

    //- After a pair collision: the pair settles (its bounce series ends
    //  within the step), or both bodies move free again
    void settlePair(BodyState& a, BodyState& b, bool settles)
    {
        rules::refreshDrag(a);
        rules::refreshDrag(b);
        if (settles)
        {
            rules::settlePair(a, b);
            ++stats_->settled;
        }
        else
        {
            rules::unsettle(a);
            rules::unsettle(b);
        }
    }

    //- After a wall impact (normal n, the wall moving with v): the body
    //  settles on the wall, or moves free again
    void settleOnWall(BodyState& a, const Vector& n, const Vector& v, bool settles)
    {
        rules::refreshDrag(a);
        if (settles)
        {
            rules::settleOnWall(a, n, v);
            ++stats_->settled;
        }
        else
        {
            rules::unsettle(a);
        }
    }

    //- A pair collision; false when dropped (cap) or separating
    bool pair(const Event& e)
    {
        BodyState& a = scene_.states[e.body];
        const int cap = scene_.settings->maxEventsPerBody;
        BodyState& b = scene_.states[e.partner];
        countFor(e.body, e.partner);
        if (a.events >= cap || b.events >= cap)
        {
            ++stats_->cappedEvents;
            return false;
        }
        advance(a, e.time);
        advance(b, e.time);
        const Vector d = b.position + scene_.shifts[e.image] - a.position;
        const double distance = d.norm();
        if (!(distance > 0))
        {
            return false;      // coincident centres: no normal defined
        }
        const Vector n = d/distance;
        const double approach = n.dot(a.sphere.velocity - b.sphere.velocity);
        ContactLaw law = pairLaw(*scene_.settings, a, b, approach);
        const double A = n.dot(a.acceleration - b.acceleration);
        bool elastic, biased;
        const bool settles = applyRules
        (
            law, e.time, approach, A,
            std::max(a.acceleration.norm(), b.acceleration.norm()),
            [&]() { return a.sphere.radius + b.sphere.radius - distance; },
            a, &b, elastic, biased
        );
        const double before = kineticEnergy(a.sphere) + kineticEnergy(b.sphere);
        const Regime regime =
            collide(a.sphere, b.sphere, n, law, scene_.settings->rotation);
        const bool collided = regime != Regime::separating;
        if (!collided && !settles)
        {
            return false;
        }
        if (collided)
        {
            countRules(elastic, biased);
            stats_->energyDissipated +=
                before - kineticEnergy(a.sphere) - kineticEnergy(b.sphere);
            ++stats_->pairCollisions;
        }
        settlePair(a, b, settles);
        finishEvent(a, e.time);
        finishEvent(b, e.time);
        record(e.body, e.partner, e.time, b.id, e.image);
        record(e.partner, e.body, e.time, a.id, scene_.inverseImage(e.image));
        return true;
    }

    //- A wall impact; false when dropped (cap) or separating
    bool wall(const Event& e)
    {
        BodyState& a = scene_.states[e.body];
        const int cap = scene_.settings->maxEventsPerBody;
        countFor(e.body);
        if (a.events >= cap)
        {
            ++stats_->cappedEvents;
            return false;
        }
        const int f = -e.partner - 1;
        const WallFace& face = scene_.faces[f];
        advance(a, e.time);
        const Vector impactVelocity = a.sphere.velocity - face.velocity;
        const double approach = e.normal.dot(impactVelocity);
        ContactLaw law = wallLaw(*scene_.settings, a, face, approach);
        const double A = e.normal.dot(a.acceleration);
        bool elastic, biased;
        const bool settles = applyRules
        (
            law, e.time, approach, A, a.acceleration.norm(),
            [&]() { return a.wallRadius - distanceToFace(face, a.position); },
            a, nullptr, elastic, biased
        );
        // A parcel's wall impact is that of its particles: their radius
        // (the lever arm of the spin and the moment of inertia), the
        // patch's law as it is
        Sphere particle = a.sphere;
        particle.radius = a.wallRadius;
        const double before = kineticEnergy(particle);
        const Regime regime = collideWithWall(
            particle, e.normal, face.velocity, law, scene_.settings->rotation);
        const bool collided = regime != Regime::separating;
        if (!collided && !settles)
        {
            return false;
        }
        if (collided)
        {
            countRules(elastic, biased);
            a.sphere.velocity = particle.velocity;
            a.sphere.angularVelocity = particle.angularVelocity;
            stats_->energyDissipated += before - kineticEnergy(particle);
            ++stats_->wallCollisions;
            if (impacts_ && scene_.counts(e.body))
            {
                impacts_->push_back({e.body, face.id, e.time, impactVelocity, e.normal});
            }
        }
        settleOnWall(a, e.normal, face.velocity, settles);
        finishEvent(a, e.time);
        record(e.body, -1, e.time, {HistoryEntry::wallOrigin, face.id}, 0);
        return true;
    }

public:
    EventResolution
    (
        StepScene& scene,
        StepStatistics& stats,
        std::vector<WallImpact>*& impacts
    )
    :
        scene_(scene), allStats_(stats), impacts_(impacts)
    {}

    //- Resolve one event; false when it was dropped by the cap (or found
    //  separating at its time)
    bool operator()(const Event& e)
    {
        return e.partner >= 0 ? pair(e) : wall(e);
    }
};

} // namespace hardSphere
