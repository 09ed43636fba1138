// hardSphere: exact hard-sphere collisions within one time step.
//
// Each body moves from its start-of-step position and velocity under its
// uniform acceleration (gravity with buoyancy; zero: a straight line), on
// its exact ballistic path. Contacts (pair and wall) are predicted along
// these paths over [0, dt] (parabolas: polynomialRoots.hpp) and resolved,
// each with the velocities at its instant, in time order from a priority queue
// of predicted events; every body carries an event counter, and an event
// whose bodies have collided since it was predicted is stale and dropped
// (the invalidation scheme of event-driven codes such as DynamO). After an
// event only the bodies involved are re-predicted. Each body ends the step
// with a piecewise-ballistic path: its net displacement D, and its final
// velocity and spin.
//
// Under an acceleration a bounce series ends in finite time (Zeno): a
// contact approaching at u with the acceleration pressing it on (normal
// component A) rebounds e u and comes back after 2 e u/A; the whole series
// lasts 2 e u/(A (1 - e)). When that fits in the rest of the step, the
// contact settles instead: a plastic collision, and the pressing part of
// the acceleration removed for the rest of the step (a wall: the normal
// part; a pair: both bodies take a common acceleration). The series then
// ends within the step in which it would have ended.
//
// Guards against inelastic collapse (infinitely many collisions in finite
// time) and stalls, all counted:
//   - TC rule (Luding & McNamara 1998): a body that collides again within
//     contactDuration of its previous collision does so elastically, e = 1;
//   - a cap of maxEventsPerBody events per body per step: further events of
//     a capped body are dropped and counted.
//
// Resting contacts (restingSpeed > 0): contacts touching at the start of the
// step and approaching slower than restingSpeed (what gravity adds in a
// step) are first resolved together as plastic contacts with Coulomb
// friction (restingContacts.hpp), on the velocities the step's acceleration
// gives, v + a dt; a wall contact pressed by the acceleration only if its
// bounce series would end within the step. A body whose velocity that
// changes moves straight with it for the step (its supports carry it); the
// binary collisions of the step follow. A bed at rest then costs a few
// sweeps instead of an inelastic collapse in every step.
//
// The single-pass ("explicit") variant, ordered = false, predicts all
// contacts once at the start of the step and resolves each at most once,
// in time order, with no re-prediction.
#pragma once

#include "arrayRoom.hpp"
#include "contactPrediction.hpp"
#include "eventClusters.hpp"
#include "eventQueue.hpp"
#include "eventResolution.hpp"
#include "restingStep.hpp"
#include "stepScene.hpp"
#include "stepStart.hpp"
#include "stepTypes.hpp"

#include <functional>
#include <vector>

namespace hardSphere {

class StepResolver
{
public:
    using Event = hardSphere::Event;

    //- Resolvers that resolve the same step side by side (one per MPI
    //  rank, each with all the bodies) may share the start of the step:
    //  this one predicts the first contacts of the bodies of ranks [first,
    //  last) only (StepScene::rank: in the order of their identities), and
    //  counts those bodies' overlaps with walls, and
    //  exchange() must replace its events by those of all the bodies, in
    //  the order of the ranks (the shares' events concatenated in the order
    //  of their ranges), and
    //  its count by the sum. The step's result is then the same, bit for
    //  bit, as without sharing.
    struct Share
    {
        int first = 0;
        int last = 0;
        std::function<void(std::vector<Event>& events, long& wallOverlaps)> exchange;
    };

private:
    StepScene scene_;
    EventQueue queue_;
    Clusters clusters_;     //!< the step's clusters (kept: no allocation)
    WarmStartCache savedCarried_;   //!< an attempt's impulses (attempt())
    bool attempting_ = false;
    std::vector<Event> sorted_;       // (work arrays of inRankOrder)
    std::vector<int> rankStart_;
    RestingStep resting_{scene_};
    StepStatistics stats_;
    std::vector<WallImpact>* impacts_ = nullptr;
    std::vector<HistoryEntry> history_;   //!< when none is asked for
    ContactPrediction predict_{scene_, resting_, queue_};
    EventResolution resolveEvent_{scene_, stats_, impacts_};

    //- After an event, the paths of its bodies change: predicted anew
    void repredict(int i)
    {
        scene_.moved(i);
        // A body at the cap is still predicted, so that the contacts it
        // misses are popped, dropped and counted (and not re-predicted).
        predict_(i, scene_.states[i].time, false);
    }

    void runOrdered()
    {
        while (!queue_.empty())
        {
            const Event e = queue_.pop();
            if (EventQueue::stale(e, scene_.states) || !resolveEvent_(e))
            {
                continue;
            }
            repredict(e.body);
            if (e.partner >= 0)
            {
                repredict(e.partner);
            }
        }
    }

    void runSinglePass()
    {
        for (const Event& e : queue_.takeSinglePass())
        {
            resolveEvent_(e);
        }
    }

    //- The first predictions of the bodies of ranks [first, last):
    //  collected in the order of the ranks (and exchanged with the other
    //  shares), then queued in that order
    void predictFirst(int first, int last, const Share* share)
    {
        // Predicted in the order the bodies came in (near ones near in
        // memory), then put in the order of the ranks, as if predicted body
        // by body in that order
        queue_.startCollecting();
        const int n = scene_.states.size();
        for (int i = 0; i < n; ++i)
        {
            const int r = scene_.rank[i];
            if (r >= first && r < last)
            {
                predict_(i, 0, true);
            }
        }
        std::vector<Event>& collected = queue_.stopCollecting();
        inRankOrder(collected);
        if (share)
        {
            share->exchange(collected, stats_.wallOverlaps);
        }
        for (const Event& e : collected)
        {
            queue_.push(e);
        }
    }

    //- Events stably reordered by the ranks of their bodies (a counting
    //  sort; the events of one body keep their order)
    void inRankOrder(std::vector<Event>& events)
    {
        const int n = scene_.states.size();
        std::vector<int>& start = rankStart_;
        assignWithRoom(start, n + 1, 0);
        for (const Event& e : events) ++start[scene_.rank[e.body] + 1];
        for (int r = 0; r < n; ++r) start[r + 1] += start[r];
        sorted_.resize(events.size());
        for (const Event& e : events) sorted_[start[scene_.rank[e.body]]++] = e;
        events.swap(sorted_);
    }

    void finish(const std::vector<Body>& bodies, std::vector<BodyOutcome>& outcomes) const
    {
        const int n = bodies.size();
        resizeWithRoom(outcomes, n);
        for (int i = 0; i < n; ++i)
        {
            const BodyState& s = scene_.states[i];
            outcomes[i].displacement = positionAt(s, scene_.dt) - bodies[i].position;
            outcomes[i].velocity = velocityAt(s, scene_.dt);
            outcomes[i].angularVelocity = s.sphere.angularVelocity;
            outcomes[i].events = s.events;
            outcomes[i].near = s.near;
            outcomes[i].changed = s.events > 0
                || s.motion != Motion::ballistic
                || s.startVelocity != bodies[i].velocity
                || s.sphere.angularVelocity != bodies[i].angularVelocity;
        }
    }

public:
    StepResolver() = default;

    //- Not copied: its parts refer to each other
    StepResolver(const StepResolver&) = delete;
    StepResolver& operator=(const StepResolver&) = delete;

    //- Set the wall faces (once per mesh); their search grid is built here.
    void setWalls(std::vector<WallFace> faces)
    {
        scene_.setWalls(std::move(faces));
    }

    const std::vector<WallFace>& walls() const { return scene_.faces; }

    //- The faces held cover region (every face that overlaps it is among
    //  walls()); null: every face is held. The steps then note whether a
    //  body's search went beyond it (leftWallRegion).
    void setWallRegion(const Box* region)
    {
        scene_.wallRegionLimited = region != nullptr;
        if (region) scene_.wallRegion = *region;
    }

    //- Did the last step search for faces beyond the wall region? Its
    //  outcome may then have missed a face: resolve it again with more.
    bool leftWallRegion() const { return scene_.wallRegionLeft; }

    //- The last step's bodies' indices in the order of their identities
    //  (StepScene::byRank)
    const std::vector<int>& bodiesByIdentity() const { return scene_.byRank; }

    //- The resting impulses carried to the next step (warm start): read
    //  out to be written, put back at a restart
    WarmStartCache& carried() { return resting_.carried(); }
    const WarmStartCache& carried() const { return resting_.carried(); }

    //- A transaction on the carried resting impulses, for a caller that may
    //  resolve a step again (with more wall faces, or another strategy):
    //  attempt() keeps them as they are now, rollBack() puts them back (the
    //  attempt stays open, for another try), commit() closes it. The copy's
    //  memory is kept: nothing is allocated once it has grown.
    void attempt()
    {
        savedCarried_ = resting_.carried();
        attempting_ = true;
    }
    bool attempting() const { return attempting_; }
    void rollBack() { resting_.carried() = savedCarried_; }
    void commit() { attempting_ = false; }

    //- Body i's resting network in the last step (-1: it had no resting
    //  contact); those of a halo's own bodies with copies are counted as
    //  StepStatistics::restingAcross
    int restingNetworkOf(int i) const { return resting_.networkOf(i); }

    //- Is the sphere (centre x, radius r) inside a wall face by more than
    //  tolerance*r?
    bool insideWall(const Vector& x, double r, double tolerance) const
    {
        return scene_.insideWall(x, r, tolerance);
    }

    //- A resolver that holds copies of other resolvers' bodies (a halo):
    //  count only the events of the counted bodies (counted[i] != 0; null:
    //  all), and record the history of every body in history (null: none;
    //  cleared by each step). Both stay until changed.
    void observe(const std::vector<char>* counted, std::vector<HistoryEntry>* history)
    {
        scene_.counted = counted;
        scene_.history = history;
    }

    //- The other resolvers that hold parts of this one's resting networks
    //  (restingCoupling.hpp; with observe's counted bodies as this one's
    //  own): the networks across them are solved with them, sweep by sweep,
    //  instead of on the copies held here. null: none. Stays until changed.
    void shareResting(RestingExchange* exchange) { resting_.shareWith(exchange); }

    //- Resolve the collisions of one step of length dt (the start of the
    //  step shared with other resolvers when share is given, see Share).
    StepStatistics resolve
    (
        const std::vector<Body>& bodies,
        double dt,
        const StepSettings& settings,
        std::vector<BodyOutcome>& outcomes,
        std::vector<WallImpact>* impacts = nullptr,
        const Share* share = nullptr
    )
    {
        checkStepSettings(dt, settings, scene_.faces);
        scene_.dt = dt;
        scene_.settings = &settings;
        scene_.restingFloor = rules::restingPrecision*settings.restingSpeed;
        impacts_ = impacts;
        stats_ = StepStatistics();
        scene_.wallRegionLeft = false;
        std::vector<HistoryEntry>* const asked = scene_.history;
        scene_.history = asked ? asked : &history_;
        scene_.history->clear();
        if (scene_.counted && scene_.counted->size() != bodies.size())
        {
            throw InputError("counted bodies: one flag per body needed");
        }
        queue_.reset(settings.ordered, &scene_.rank);
        startBodies(bodies, scene_);

        // This resolver's share of the start of the step: all, or a range
        const int n = bodies.size();
        const int first = share ? std::max(0, share->first) : 0;
        const int last = share ? std::min(n, share->last) : n;

        scene_.setImages(settings.periodicShifts);
        scene_.buildBodyGrid(bodies);
        const bool restingOn = settings.restingSpeed > 0;
        resting_.reset(restingOn);
        if (restingOn && resting_.solve(stats_))
        {
            scene_.buildBodyGrid(bodies);   // new velocities, new paths
        }

        // The first predictions also count the bodies the previous step
        // left inside a wall (its end-of-step check)
        predict_.countStartOverlaps(&stats_.wallOverlaps);
        predictFirst(first, last, share);
        predict_.countStartOverlaps(nullptr);
        if (settings.ordered)
        {
            runOrdered();
        }
        else
        {
            runSinglePass();
        }
        finish(bodies, outcomes);
        stats_.largestCluster =
            largestCluster(*scene_.history, resting_.pairs(), n, clusters_);
        scene_.history = asked;
        scene_.settings = nullptr;
        impacts_ = nullptr;
        return stats_;
    }
};

} // namespace hardSphere
