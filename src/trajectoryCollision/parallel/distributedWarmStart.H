/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryCollisionDetail::distributedWarmStart

Description
    Where the carried resting impulses (the warm start, warmStart.hpp) are
    kept in a decomposed run.

    A replicated step leaves every processor with every carried contact
    (each resolves the whole step), as does the start of a run. A restart
    leaves each with those of its own parcels (restarted), as after an
    accepted halo step. A step the halo resolved (haloExchange.H) is accepted with
    resting contacts only when each resting network with an own parcel
    holds only own parcels (hardSphere::StepStatistics::restingAcross): it
    was then solved whole on this processor, as in the serial step. Its
    processor then keeps only the contacts of its own parcels (keepOwn):
    memory that shrinks with the processors. It also writes them at a
    write time, even for a parcel that the step's tracking took to another
    processor (keptFor).

    The contacts of a step are those of its resting networks' parcels,
    and only those parcels can carry any into the next. A parcel of them
    that the tracking takes to another processor leaves its contacts
    behind: before the next halo step, each processor sends those of its
    resting parcels that are no longer its own (identities and contacts)
    to the processors whose parcels' box, grown by the halo width, holds
    their end position (forward), and each processor takes those that are
    its own now. Each leaver must be taken once: when one is not (sent
    where it is not, or gone from the cloud), the next step goes
    replicated (complete), and every processor first gets every
    processor's contacts (gather): the serial warm start, whatever the
    step before was. The work is a pass over the own parcels with a
    search among the resting ones (nothing without resting contacts), a
    sum, and the exchange only in a step where a resting parcel left a
    processor.

SourceFiles
    distributedWarmStart.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryCollisionDistributedWarmStart_H
#define trajectoryCollisionDistributedWarmStart_H

#include "parcelExchange.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace trajectoryCollisionDetail
{

class distributedWarmStart
{
    //- Does every processor hold every carried contact?
    bool whole_ = true;

    //- Have the contacts of every parcel gone where it is (forward)?
    bool complete_ = true;

    //- This processor's own parcels in resting networks in the last step
    //  (sorted identities), and each one's position at its end, while
    //  whole_ is false
    std::vector<hardSphere::BodyId> resting_;
    std::vector<hardSphere::Vector> end_;

    //- Take the bodies of indices resting (own) as this processor's
    //  resting parcels, in the order of their identities, each ending at
    //  endOf(index)
    template<class EndOf>
    void remember
    (
        const std::vector<hardSphere::Body>& bodies,
        std::vector<label>& resting,
        const EndOf& endOf
    );

    //- The resting parcels of the last step (indices into resting_) that
    //  are no longer own here (the first nMine of bodies are)
    std::vector<label> leftHere
    (
        const std::vector<hardSphere::Body>& bodies,
        const label nMine
    ) const;

    //- The parcels that left (left), and their contacts, addressed to the
    //  processors whose box (grown by H) holds their end position
    void address
    (
        const std::vector<label>& left,
        const hardSphere::WarmStartCache& carried,
        const std::vector<hardSphere::Box>& boxes,
        const scalar H,
        List<std::vector<packedIdentity>>& idsTo,
        List<std::vector<packedCarried>>& contactsTo
    ) const;

public:

    //- Can the halo step's resting networks have started from the carried
    //  contacts held here? (Every processor holds every one, or every
    //  parcel's contacts went where it is; the same on every processor.)
    bool complete() const
    {
        return whole_ || complete_;
    }

    //- After an accepted halo step: keep the contacts of own bodies only
    //  (the first nMine of bodies, their resting networks from resolver,
    //  outcomes: the step's, for their end positions)
    void keepOwn
    (
        hardSphere::WarmStartCache& carried,
        const hardSphere::StepResolver& resolver,
        const std::vector<hardSphere::Body>& bodies,
        const std::vector<hardSphere::BodyOutcome>& outcomes,
        const label nMine
    );

    //- Before a halo step (boxes: every processor's box of its parcels'
    //  centres, H: the halo width, haloStep): the resting parcels of the
    //  last step that are no longer own (the first nMine of bodies are)
    //  go, with their contacts, to the processors whose box grown by H
    //  holds their end position; each takes those own there. On every
    //  processor alike (point to point, and a sum); nothing while whole.
    void forward
    (
        hardSphere::WarmStartCache& carried,
        const std::vector<hardSphere::Body>& bodies,
        const label nMine,
        const std::vector<hardSphere::Box>& boxes,
        const scalar H
    );

    //- After a restart's load (trajectoryRestart.H), which leaves each
    //  processor with the contacts of its own parcels (the first nMine of
    //  bodies) only: those parcels are its resting ones
    void restarted
    (
        const hardSphere::WarmStartCache& carried,
        const std::vector<hardSphere::Body>& bodies,
        const label nMine
    );

    //- Before a replicated step: every processor's contacts to all (when
    //  they are not all held everywhere already)
    void gather(hardSphere::WarmStartCache& carried);

    //- The parcels whose contacts this processor writes (of which it holds
    //  the contacts): its own resting parcels of the last step, when it
    //  keeps those only (true); false when every processor holds every
    //  contact (then each writes those of the parcels it holds at the
    //  write)
    bool keptFor(std::vector<hardSphere::BodyId>& ids) const
    {
        if (whole_)
        {
            return false;
        }
        ids = resting_;
        return true;
    }
};

} // End namespace trajectoryCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
