/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryCollision.H.

Class
    Foam::trajectoryCollisionDetail::distributedWarmStart

Description
    Where the carried resting impulses (the warm start, warmStart.hpp) are
    kept in a decomposed run.

    A replicated step leaves every processor with every carried contact
    (each resolves the whole step), as does the start of a run or a
    restart. A step the halo resolved (haloExchange.H) is accepted with
    resting contacts only when each resting network with an own parcel
    holds only own parcels (hardSphere::StepStatistics::restingAcross): it
    was then solved whole on this processor, as in the serial step. Its
    processor then keeps only the contacts of its own parcels (keepOwn):
    memory that shrinks with the processors. It also writes them at a
    write time, even for a parcel that the step's tracking took to another
    processor (keptFor).

    A parcel that the tracking takes to another processor leaves its
    contacts behind: before the next halo step, each processor sends the
    parcels of its last step that are no longer its own (their identities
    and contacts) to the processors whose parcels' box holds their end
    position (forward). The next halo step can start a network from this
    processor's contacts only if every own parcel in it was own here in
    the previous step, or arrived so (startsHere). Otherwise the step goes
    replicated, and every processor first gets every processor's contacts
    (gather): the serial warm start, whatever the step before was.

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

//- A carried resting contact as it travels between the processors (the
//  identities as labels)
struct packedCarried
{
    hardSphere::CarriedContact contact;

    template<class Record, class Visitor>
    static void visit(Record& r, Visitor& v)
    {
        v(r.contact.key.first.origin);
        v(r.contact.key.first.index);
        v(r.contact.key.second.origin);
        v(r.contact.key.second.index);
        v(r.contact.key.face);
        v(r.contact.key.image);
        v(r.contact.normalImpulse);
        v(r.contact.tangentImpulse);
    }
};


class distributedWarmStart
{
    //- Does every processor hold every carried contact?
    bool whole_ = true;

    //- This processor's own parcels of the last step (sorted identities),
    //  and each one's position at its end, while whole_ is false
    std::vector<hardSphere::BodyId> ownBefore_;
    std::vector<hardSphere::Vector> endBefore_;

    //- Parcels that arrived from another processor with their contacts
    //  (forward; sorted identities)
    std::vector<hardSphere::BodyId> arrived_;

public:

    //- Can the last step's resting networks of own bodies (the first nMine
    //  of bodies; their networks from resolver) have started from this
    //  processor's carried contacts? (Every processor holds every one, or
    //  each such own body was own here in the previous step.)
    bool startsHere
    (
        const hardSphere::StepResolver& resolver,
        const std::vector<hardSphere::Body>& bodies,
        const label nMine
    ) const;

    //- After an accepted halo step: keep the contacts of own bodies only
    //  (outcomes: the bodies' of the step, for their end positions)
    void keepOwn
    (
        hardSphere::WarmStartCache& carried,
        const std::vector<hardSphere::Body>& bodies,
        const std::vector<hardSphere::BodyOutcome>& outcomes,
        const label nMine
    );

    //- Before a halo step (boxes: every processor's box of its parcels'
    //  centres, haloStep::boxes): the parcels of the last step that are
    //  no longer own (the first nMine of bodies are) go, with their
    //  contacts, to the processors whose box holds their end position;
    //  those that came here are noted as arrived. On every processor
    //  alike (a point-to-point exchange); nothing while whole.
    void forward
    (
        hardSphere::WarmStartCache& carried,
        const std::vector<hardSphere::Body>& bodies,
        const label nMine,
        const std::vector<hardSphere::Box>& boxes
    );

    //- Before a replicated step: every processor's contacts to all (when
    //  they are not all held everywhere already)
    void gather(hardSphere::WarmStartCache& carried);

    //- The parcels whose contacts this processor writes (of which it holds
    //  the contacts): its own parcels of the last step, when it keeps
    //  those only (true); false when every processor holds every contact
    //  (then each writes those of the parcels it holds at the write)
    bool keptFor(std::vector<hardSphere::BodyId>& ids) const
    {
        if (whole_)
        {
            return false;
        }
        ids = ownBefore_;
        return true;
    }
};

} // End namespace trajectoryCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
