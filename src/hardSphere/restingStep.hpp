// hardSphere: resting contacts within the step resolver: which contacts
// rest at the start of a step (touching, or closing within it, approaching
// slower than the resting speed; a wall contact as restingWalls.hpp
// decides), which touching pairs are impacts solved with them (approaching
// faster; StepSettings::networkImpacts), their
// solution network by network (restingNetworks.hpp, restingContacts.hpp)
// on the velocities v + a dt, started from the impulses carried from the
// previous step (warmStart.hpp), and what it leaves: a body whose
// velocity changes moves straight with it for the step.
#pragma once

#include "arrayRoom.hpp"
#include "restingContacts.hpp"
#include "restingImpacts.hpp"
#include "restingCoupling.hpp"
#include "restingNetworks.hpp"
#include "restingWalls.hpp"
#include "stepScene.hpp"
#include "warmStart.hpp"

#include <cmath>
#include <vector>

namespace hardSphere {

class RestingStep
{
    StepScene& scene_;
    std::vector<RestingContact> contacts_;
    std::vector<int> begin_;     //!< body i's contacts: [begin_i, end_i)
    std::vector<int> end_;
    std::vector<RestingContact> found_;   //!< (work array of solve)
    WarmStartCache cache_;
    RestingWalls walls_;
    RestingExchange* exchange_ = nullptr;   //!< shared networks: with whom
    std::vector<RestingContact> shared_;    //!< their contacts held here
    std::vector<RestingContact> owned_;     //!< of which this one updates
    std::vector<int> ownedAt_;              //!< where owned_ are in contacts_

    //- The resting contacts of body i at the start of the step: partners
    //  of higher rank, and walls, within the distance a resting approach
    //  closes in the step (or overlapping), approaching slower than
    //  restingSpeed (or separating: the solution may press them too);
    //  pairs approaching faster are impacts (networkImpacts).
    void find(int i)
    {
        const BodyState& a = scene_.states[i];
        const double reach = scene_.settings->restingSpeed*scene_.dt;
        Box near;
        near.include(a.position);
        near.grow(a.reach() + reach);

        scene_.queryImages(near, [&](int j, int k)
        {
            if (!scene_.after(j, i)) return;
            const BodyState& b = scene_.states[j];
            RestingContact c;
            c.partner = j;
            c.image = k;
            c.friction = scene_.settings->pairLaw.friction;
            consider
            (
                i,
                b.position + scene_.shifts[k] - a.position,
                a.sphere.radius + b.sphere.radius,
                b.sphere.velocity,
                c,
                &b
            );
        });

        scene_.queryFaces(near, [&](int f)
        {
            const WallFace& face = scene_.faces[f];
            if ((a.position - face.centre).dot(face.normal) <= 0) return;
            RestingContact c;
            c.partner = -f - 1;
            c.wallVelocity = face.velocity;
            c.friction = scene_.settings->wallLaws.at(face.law).friction;
            consider
            (
                i,
                closestPointOnFace(face, a.position) - a.position,
                a.wallRadius,
                face.velocity,
                c
            );
        });
    }

    //- Contact c of body i with a partner at d from i's centre (the
    //  partner's centre, or the nearest point of a wall face), touching
    //  when |d| = radii, the partner moving with v: resting if its gap is
    //  within reach and it approaches no faster than the resting speed
    //  (faster: an impact, see impact(); a wall's: a collision). The most approach the solution
    //  allows then: a gap may close within the step (a speculative
    //  contact, as Box2D's), an overlap is cleared within the step by a
    //  separation never faster than the contact approached (no energy
    //  added).
    void consider
    (
        int i,
        const Vector& d,
        double radii,
        const Vector& v,
        RestingContact c,
        const BodyState* partner = nullptr
    )
    {
        const BodyState& a = scene_.states[i];
        const double speed = scene_.settings->restingSpeed;
        const double reach = speed*scene_.dt;
        const double distance = d.norm();
        const double gap = distance - radii;
        if (!(distance > 0) || gap > reach) return;
        c.body = i;
        c.normal = d/distance;
        const double approach = c.normal.dot(a.sphere.velocity - v);
        const double plastic = gap > 0 ? gap/scene_.dt
          : approach > 0 ? -std::min(-gap/scene_.dt, approach) : 0.0;
        if (approach > speed)
        {
            c.plasticTarget = plastic;
            if (partner && scene_.settings->networkImpacts)
            {
                if (impacts::asImpact(*scene_.settings, a, *partner, gap, approach, scene_.dt, c))
                {
                    contacts_.push_back(c);
                }
            }
            return;
        }
        c.targetApproach = plastic;
        if (c.wall() && !RestingWalls::restsAlone(scene_, a, c, gap, v))
        {
            walls_.defer(c);
            return;
        }
        contacts_.push_back(c);
    }

    //- The contacts put in their networks (RestingNetworks::group), begin_
    //  and end_ the bodies' contacts anew
    void inNetworks(int n)
    {
        networks_.group(contacts_, n, found_);
        assignWithRoom(begin_, n, 0);
        assignWithRoom(end_, n, 0);
        for (int m = int(contacts_.size()) - 1; m >= 0; --m)
        {
            begin_[contacts_[m].body] = m;
        }
        for (std::size_t m = 0; m < contacts_.size(); ++m)
        {
            end_[contacts_[m].body] = m + 1;
        }
    }

    RestingNetworks networks_;
    std::vector<int> touching_;         //!< (impacts::keepInNetworks's)
    detail::GuardWork guardWork_;       //!< the energy guard's memory
    std::vector<std::pair<int, int>> pairs_;    //!< (pairs)

    //- Network k's bodies: does it hold a counted one (StepScene::counted:
    //  a halo's own), an uncounted one (a copy)?
    std::pair<bool, bool> countedIn(int k) const
    {
        bool counted = false, uncounted = false;
        for (int m = networks_.first(k); m < networks_.last(k); ++m)
        {
            const RestingContact& c = contacts_[m];
            for (const int i : {c.body, c.wall() ? c.body : c.partner})
            {
                (scene_.counts(i) ? counted : uncounted) = true;
            }
        }
        return {counted, uncounted};
    }

public:
    explicit RestingStep(StepScene& scene) : scene_(scene) {}

    //- The impulses carried to the next step (read out, or put back at a
    //  restart)
    WarmStartCache& carried() { return cache_; }
    const WarmStartCache& carried() const { return cache_; }

    //- The resolvers that hold parts of this one's resting networks (the
    //  counted bodies are this one's own, StepScene::counted; null: none,
    //  every network is held whole, or solved on the copies held)
    void shareWith(RestingExchange* exchange) { exchange_ = exchange; }

    //- No resting contacts in this step (and none carried when off)
    void reset(bool on)
    {
        begin_.clear();
        end_.clear();
        contacts_.clear();
        networks_.clear();
        if (!on) cache_.clear();
    }

    //- Body i's resting network in this step (-1: it has no resting
    //  contact)
    int networkOf(int i) const
    {
        return networks_.networkOf(i);
    }

    //- The pairs (body, partner) of the step's resting contacts (valid
    //  until the next call; their memory kept)
    const std::vector<std::pair<int, int>>& pairs()
    {
        pairs_.clear();
        for (const RestingContact& c : contacts_)
        {
            if (c.partner >= 0) pairs_.emplace_back(c.body, c.partner);
        }
        return pairs_;
    }

    //- Contacts [first, last) of one body in the order of their partners:
    //  pairs by the partner's rank and image, then walls by the face's
    //  centre
    void inCanonicalOrder(int first, int last)
    {
        if (last - first < 2) return;
        auto before = [this](const RestingContact& a, const RestingContact& b)
        {
            if (a.wall() != b.wall()) return b.wall();
            if (!a.wall())
            {
                const int ra = scene_.rank[a.partner], rb = scene_.rank[b.partner];
                return ra != rb ? ra < rb : a.image < b.image;
            }
            const Vector& ca = scene_.faces[-a.partner - 1].centre;
            const Vector& cb = scene_.faces[-b.partner - 1].centre;
            return std::lexicographical_compare(ca.data(), ca.data() + 3, cb.data(), cb.data() + 3);
        };
        std::sort(contacts_.begin() + first, contacts_.begin() + last, before);
    }

    //- The contact of body i with partner (image k) if it is a resting
    //  contact (found as one at the start of this step), else null
    const RestingContact* restingContact(int i, int partner, int k) const
    {
        if (begin_.empty()) return nullptr;
        for (int m = begin_[i]; m < end_[i]; ++m)
        {
            const RestingContact& c = contacts_[m];
            if (c.partner == partner && c.image == k)
            {
                return &c;
            }
        }
        return nullptr;
    }

    //- Is the approach of pair (i, j, image k), seen at time now with
    //  separation d = x_i - x_j and relative velocity G, left to the resting
    //  solution of the next step instead of being a collision? Only for a
    //  resting contact of this step (see restingContact), as
    //  impacts::knockLeft decides. (Pairs only: a wall contact always
    //  collides.)
    bool leftToRest
    (
        int i,
        int j,
        int k,
        const Vector& d,
        const Vector& G,
        double now
    ) const
    {
        const RestingContact* c =
            scene_.after(j, i) ? restingContact(i, j, k) : restingContact(j, i, k);
        return c && impacts::knockLeft
        (
            *scene_.settings, scene_.states[i], scene_.states[j], d, G,
            scene_.dt - now, *c
        );
    }

    //- Resolve the resting contacts; true when a velocity changed.
    //  They are solved on the velocities the step's free motion gives,
    //  v + a dt (with drag: v + a phi(dt)); a body they change moves
    //  straight with its new velocity for the step (its contacts carry
    //  it), the others keep theirs.
    bool solve(StepStatistics& stats)
    {
        for (BodyState& s : scene_.states)
        {
            s.startVelocity = s.sphere.velocity;
            s.sphere.velocity += velocityChange(s, scene_.dt);
        }
        const int n = scene_.states.size();
        findAll(n);
        cache_.warmStart(contacts_, scene_.states, scene_.faces);
        inNetworks(n);
        solveNetworks(stats);
        if (exchange_)
        {
            // a contact is carried by the resolver of its body (the smaller
            // identity), which alone updates it
            found_.clear();
            for (const RestingContact& c : contacts_)
            {
                if (scene_.counts(c.body)) found_.push_back(c);
            }
            cache_.carry(found_, scene_.states, scene_.faces);
        }
        else
        {
            cache_.carry(contacts_, scene_.states, scene_.faces);
        }
        return endVelocities();
    }

private:
    //- The resting contacts of the n bodies: body by body in the order of
    //  their identities, each body's contacts in an order of the partners'
    //  identities (pairs by rank and image, then walls by the faces'
    //  centres): the sweeps go in the same order however the bodies and
    //  faces came in (found in the order the bodies came in, near ones near
    //  in memory, then laid out by rank)
    void findAll(int n)
    {
        contacts_.clear();
        assignWithRoom(begin_, n, 0);
        assignWithRoom(end_, n, 0);
        walls_.clear(n);
        for (int i = 0; i < n; ++i)
        {
            begin_[i] = contacts_.size();
            find(i);
            end_[i] = contacts_.size();
        }
        impacts::keepInNetworks(contacts_, begin_, end_, walls_, touching_);
        walls_.markLoaded(contacts_);
        found_.swap(contacts_);
        contacts_.clear();
        for (const int i : scene_.byRank)
        {
            const int first = contacts_.size();
            contacts_.insert(contacts_.end(), found_.begin() + begin_[i], found_.begin() + end_[i]);
            walls_.appendLoaded(i, contacts_);
            begin_[i] = first;
            end_[i] = contacts_.size();
            inCanonicalOrder(begin_[i], end_[i]);
        }
    }

    //- Each network solved on its own; the statistics of the counted ones
    //  (a halo's resolver: the networks with an own body; those with
    //  copies too are not known whole here). Shared with other resolvers
    //  (shareWith): the networks with an own body and a copy are solved
    //  together with theirs (solveShared), those of copies only by their
    //  owners.
    void solveNetworks(StepStatistics& stats)
    {
        stats.restingContacts = 0;
        stats.restingImpacts = 0;
        stats.restingSweeps = 0;
        stats.restingRedone = 0;
        stats.restingUnsolved = 0;
        stats.plasticImpacts = 0;
        stats.restingAcross = 0;
        shared_.clear();
        owned_.clear();
        ownedAt_.clear();
        for (int k = 0; k < networks_.size(); ++k)
        {
            const std::pair<bool, bool> held = countedIn(k);
            if (exchange_ && held.second)
            {
                if (held.first) holdShared(k, stats);
                continue;
            }
            found_.assign(contacts_.begin() + networks_.first(k), contacts_.begin() + networks_.last(k));
            const RestingSolution solution = solveRestingContacts
            (
                found_,
                [this](int i) -> Sphere& { return scene_.states[i].sphere; },
                scene_.settings->rotation,
                scene_.restingFloor,
                scene_.settings->restingSweeps,
                &guardWork_
            );
            std::copy(found_.begin(), found_.end(), contacts_.begin() + networks_.first(k));
            if (!held.first) continue;
            stats.restingAcross += held.second;
            add(solution, stats);
        }
        if (exchange_)
        {
            solveShared(stats);
        }
    }

    //- The solution's figures added to the step's
    static void add(const RestingSolution& solution, StepStatistics& stats)
    {
        stats.restingContacts += solution.contacts;
        stats.restingImpacts += solution.impacts;
        stats.restingSweeps = std::max(stats.restingSweeps, solution.iterations);
        stats.restingRedone += solution.plain;
        stats.restingUnsolved += solution.unsolved;
        stats.plasticImpacts += solution.plasticImpacts;
        stats.energyDissipated += solution.energyDissipated;
    }

    //- Network k, shared with other resolvers: its contacts held here, and
    //  those this one updates (of its own bodies)
    void holdShared(int k, StepStatistics& stats)
    {
        ++stats.restingAcross;
        for (int m = networks_.first(k); m < networks_.last(k); ++m)
        {
            shared_.push_back(contacts_[m]);
            if (scene_.counts(contacts_[m].body))
            {
                owned_.push_back(contacts_[m]);
                ownedAt_.push_back(m);
            }
        }
    }

    //- The networks shared with other resolvers, solved with them (every
    //  resolver calls this alike, with or without any); every copy ends
    //  with its owner's velocity
    void solveShared(StepStatistics& stats)
    {
        Shared coupling{*exchange_, scene_.states};
        if (coupling.largest(shared_.empty() ? 0.0 : 1.0) == 0)
        {
            coupling.rebase();
            coupling.settle();      // the copies as their owners left them
            return;
        }
        const RestingSolution solution = solveSharedContacts
        (
            owned_,
            shared_,
            *scene_.counted,
            [this](int i) -> Sphere& { return scene_.states[i].sphere; },
            coupling,
            scene_.settings->rotation,
            scene_.restingFloor,
            scene_.settings->restingSweeps,
            guardWork_
        );
        for (std::size_t k = 0; k < owned_.size(); ++k)
        {
            contacts_[ownedAt_[k]] = owned_[k];
        }
        add(solution, stats);
    }

    //- The bodies' velocities after the solution: a body whose velocity it
    //  changed moves straight with it, the others keep their start
    //  velocity; true if any changed.
    //  (A velocity may change with no contact pressed at the end: by the
    //  round-off of impulses applied and taken back in the sweeps. Its
    //  path changes all the same.)
    bool endVelocities()
    {
        bool changed = false;
        for (BodyState& s : scene_.states)
        {
            if (s.acceleration == Vector::Zero())
            {
                changed = changed || s.sphere.velocity != s.startVelocity;
                s.startVelocity = s.sphere.velocity;
            }
            else if (s.sphere.velocity != s.startVelocity + velocityChange(s, scene_.dt))
            {
                changed = true;
                s.acceleration = Vector::Zero();
                s.drag = 0;
                s.motion = Motion::straight;
                s.startVelocity = s.sphere.velocity;
            }
            else
            {
                s.sphere.velocity = s.startVelocity;
            }
        }
        return changed;
    }
};

} // namespace hardSphere
