/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Description
    The strategies of resolution: this processor's bodies alone (serial),
    with copies of the neighbours' within reach (halo), every processor's
    (replicated); the wall faces held around them; erosion.

\*---------------------------------------------------------------------------*/

#include "trajectoryStep.H"
#include "haloExchange.H"
#include "restingExchange.H"
#include "foamEigen.H"
#include "arrayRoom.hpp"
#include "Pstream.H"

#include <numeric>

// * * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * * //

namespace Foam
{
namespace trajectoryCollisionDetail
{

//- The box the wall faces are searched in for bodies[from ...] in a step
//  of dt (includeWallNeed), with need (of the others) included
inline hardSphere::Box wallNeed
(
    const std::vector<hardSphere::Body>& bodies,
    const scalar dt,
    const scalar reach,
    const std::size_t from = 0,
    hardSphere::Box need = hardSphere::Box()
)
{
    for (std::size_t i = from; i < bodies.size(); ++i)
    {
        includeWallNeed(need, bodies[i], dt, reach);
    }
    return need;
}

//- The halo check's verdict over the processors, and the step's figures,
//  with its counts, in one reduction (faults, tainted: this processor's;
//  held: its wall faces): true when no processor found a fault
inline bool haloVerdict
(
    const label faults,
    const label tainted,
    const haloStep& h,
    const label held,
    const label nMine,
    hardSphere::StepStatistics& stats,
    parallelFigures& figures
)
{
    labelList verdict
    ({
        faults, h.copies, h.copies, h.bytesSent, tainted, held, nMine, nMine
    });
    const combined sum = combined::sum, max = combined::max, min = combined::min;
    sumOverProcessors(stats, verdict, {sum, sum, max, max, sum, max, min, max});
    figures.copies = verdict[1];
    figures.copiesMax = verdict[2];
    figures.bytesMax = verdict[3];
    figures.tainted = verdict[4];
    figures.facesMax = verdict[5];
    figures.ownMin = verdict[6];
    figures.ownMax = verdict[7];
    figures.restingAcross = stats.restingAcross;
    return verdict[0] == 0;
}

} // End namespace trajectoryCollisionDetail
} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //


template<class CloudType>
::hardSphere::StepStatistics Foam::trajectoryStep<CloudType>::resolve
(
    const scalar dt,
    const hardSphere::StepResolver::Share* share
)
{
    const bool erosion = erosion_->active();
    try
    {
        impacts_.clear();
        return resolver_.resolve
        (
            bodies_, dt, settings_, outcomes_,
            erosion ? &impacts_ : nullptr, share
        );
    }
    catch (const hardSphere::InputError& err)
    {
        FatalErrorInFunction
            << "trajectory collision model: " << err.what()
            << exit(FatalError);
    }
    return hardSphere::StepStatistics();
}


template<class CloudType>
::hardSphere::StepStatistics
Foam::trajectoryStep<CloudType>::resolveCovered
(
    const scalar dt,
    const bool replicated,
    const hardSphere::StepResolver::Share* share,
    const ownWallNeed* own
)
{
    using namespace trajectoryCollisionDetail;

    if (wallFaces_.holdsAll())
    {
        return resolve(dt, share);
    }
    // Twice each body's free path, then wider while a body's search goes
    // beyond the faces held (collisions can speed a body up); at the last,
    // every face. A step resolved again starts from the impulses carried
    // into it: the caller's attempt (the halo's), or one opened here.
    const bool mine = !resolver_.attempting();
    if (mine)
    {
        resolver_.attempt();
    }
    for (scalar reach = firstWallReach; ; reach *= 4)
    {
        if (reach > 128)
        {
            wallFaces_.holdAll(resolver_);
        }
        else
        {
            // the first search's need of the own bodies may be known
            const bool known = own && reach == firstWallReach;
            const hardSphere::Box need =
                known
              ? wallNeed(bodies_, dt, reach, own->nOwn, own->need)
              : wallNeed(bodies_, dt, reach);
            wallFaces_.cover(need, replicated, resolver_);
        }
        const hardSphere::StepStatistics stats = resolve(dt, share);
        label left = resolver_.leftWallRegion();
        {
            exchangeTime timing;
            reduce(left, sumOp<label>());
        }
        if (left == 0)
        {
            if (mine)
            {
                resolver_.commit();
            }
            return stats;
        }
        resolver_.rollBack();
    }
}


template<class CloudType>
::hardSphere::StepStatistics
Foam::trajectoryStep<CloudType>::resolveReplicated
(
    const scalar dt,
    const label nMine,
    std::vector<label>& bodyOf
)
{
    using namespace trajectoryCollisionDetail;

    // Every processor's parcels, in processor order, each processor's in
    // its cloud's order (by cell): near parcels near in memory. The core
    // orders by identity where order matters.
    warmStarts_.gather(resolver_.carried());
    const label myStart = gatherBodies(bodies_, nMine);
    hardSphere::resizeWithRoom(bodyOf, nMine);
    std::iota(bodyOf.begin(), bodyOf.end(), myStart);
    return resolveShared(dt);
}


template<class CloudType>
::hardSphere::StepStatistics
Foam::trajectoryStep<CloudType>::resolveShared(const scalar dt)
{
    using namespace trajectoryCollisionDetail;

    // In parallel, each processor predicts the first contacts of its slice
    // of the bodies, and the predictions are exchanged
    const label n = bodies_.size();
    hardSphere::StepResolver::Share share;
    share.first = label(n*Pstream::myProcNo()/Pstream::nProcs());
    share.last = label(n*(Pstream::myProcNo() + 1)/Pstream::nProcs());
    share.exchange = exchangePredictions;
    resolver_.observe(nullptr, nullptr);
    return resolveCovered(dt, true, Pstream::parRun() ? &share : nullptr);
}


template<class CloudType>
bool Foam::trajectoryStep<CloudType>::resolveHalo
(
    const scalar dt,
    const label nMine,
    std::vector<label>& bodyOf,
    hardSphere::StepStatistics& stats,
    parallelFigures& figures
)
{
    using namespace trajectoryCollisionDetail;

    haloStep h;
    buildHalo(settings_.periodicShifts, dt, settings_.restingSpeed, bodies_, h);
    if (settings_.restingSpeed > 0)
    {
        // the carried impulses of parcels that came from a neighbour
        warmStarts_.forward(resolver_.carried(), bodies_, nMine, h.boxes, h.halo);
    }

    // The resting impulses carried into the step, put back if the check
    // rejects it (the resolver's transaction)
    // (resting networks across processors solved with them, restingExchange)
    resolver_.attempt();
    resolver_.observe(&h.own, &haloWork_.log);
    restingExchange shared(h);
    resolver_.shareResting(&shared);
    const ownWallNeed own{h.ownWallNeed, nMine};
    stats = resolveCovered(dt, false, nullptr, &own);
    resolver_.shareResting(nullptr);
    resolver_.observe(nullptr, nullptr);

    label tainted = 0;
    const label faults =
        haloFaults(h, bodies_, resolver_.bodiesByIdentity(), haloWork_, dt, tainted);

    // Resting contacts are solved network by network: here, those whose
    // parcels are all own, with the other processors those across them
    // (restingExchange.H); each from the impulses carried into the step,
    // which are here when every processor holds every one, or they came
    // with their parcels (distributedWarmStart.H)
    const bool impulsesElsewhere = !warmStarts_.complete();  // (all alike)
    const bool holds =
        haloVerdict(faults, tainted, h, wallFaces_.held(), nMine, stats, figures)
     && !impulsesElsewhere;

    if (!holds)
    {
        resolver_.rollBack();
        resolver_.commit();
        return false;
    }
    resolver_.commit();
    if (settings_.restingSpeed > 0)
    {
        warmStarts_.keepOwn(resolver_.carried(), resolver_, bodies_, outcomes_, nMine);
    }
    hardSphere::resizeWithRoom(bodyOf, nMine);  // the own bodies come first,
    std::iota(bodyOf.begin(), bodyOf.end(), 0);  // in order
    return true;
}


template<class CloudType>
void Foam::trajectoryStep<CloudType>::accumulateErosion
(
    const bool halo
)
{
    if (!erosion_->active())
    {
        return;
    }
    // Each face's processor accumulates its impacts: replicated, every
    // processor has them all; with the halo, the own parcels' impacts on
    // other processors' faces go there
    erosion_->accumulate(impacts_, bodies_, wallFaces_);
    if (halo)
    {
        std::vector<hardSphere::WallImpact> theirs;
        std::vector<hardSphere::Body> theirBodies;
        trajectoryCollisionDetail::exchangeImpacts
        (
            impacts_, bodies_, wallFaces_, theirs, theirBodies
        );
        erosion_->accumulate(theirs, theirBodies, wallFaces_);
    }
}


// ************************************************************************* //
