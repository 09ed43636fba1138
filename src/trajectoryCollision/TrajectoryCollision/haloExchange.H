/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryCollision.H.

Description
    The decomposed step's exchanges between processors (the halo): each
    processor resolves its own parcels with copies of the other processors'
    parcels that can reach them within the step, then checks that every
    copy followed its owner's history (hardSphere/haloCheck.hpp).

    Who needs a parcel: every processor one of whose parcels (or their
    periodic images) is within H of it (centre to centre). The processors'
    boxes are gathered (six scalars a processor); each sends the
    positions of its parcels within H of a neighbour's box (along every
    axis) to that neighbour, which sends back, as copies, its parcels
    within H of one of them. Only positions, parcels and histories travel,
    and only to the processors that need them.

    The halo width: H = 2 r + 2 f s, with r the largest radius, s the
    longest path of the step's start (|U| dt + |a| dt^2/2, over all
    parcels) and f = 1.5. A parcel beyond the halo of a processor's parcels
    can then touch one of them within the step only if the two travel more
    than 2 f s together: the check of the step asks that no parcel went
    further than f s (on the speeds the step reached; collisions can speed
    a parcel up). Longer chains of collisions that reach into the halo
    from beyond it are found by the histories.

SourceFiles
    haloExchange.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryCollisionHaloExchange_H
#define trajectoryCollisionHaloExchange_H

#include "parcelExchange.H"
#include "haloCheck.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace trajectoryCollisionDetail
{

//- The bodies of a decomposed step: this processor's own parcels and the
//  copies of others' (own first, in the cloud's order)
struct haloStep
{
    std::vector<char> own;              //!< of the step's bodies

    //- Own bodies sent as copies to each processor, in the order sent
    List<labelList> sentTo;

    //- Copies received from each processor, in the order received
    List<labelList> receivedFrom;

    scalar halo = 0;         //!< width H
    scalar reach = 0;        //!< most travel the check allows, r + 2 s
    label copies = 0;
    label bytesSent = 0;
};

//- Build the step's bodies: this processor's own (on entry, all of
//  bodies), then the copies (the periodic translations of the case
//  given), exchanging the copies
void buildHalo
(
    const std::vector<hardSphere::Vector>& periodic,
    const scalar dt,
    std::vector<hardSphere::Body>& bodies,
    haloStep& h
);

//- After the step of bodies (the halo's, resolved; byIdentity: their
//  indices in the order of their identities): is the decomposed step the
//  whole scene's step? Sends the histories of the copies to where they
//  were copied, checks the copies received, and the speeds reached
//  (reach). True on all processors, or false on all. tainted: own parcels
//  found tainted here.
bool haloHolds
(
    haloStep& h,
    const std::vector<hardSphere::Body>& bodies,
    const std::vector<int>& byIdentity,
    const std::vector<hardSphere::HistoryEntry>& log,
    const scalar dt,
    label& tainted
);

} // End namespace trajectoryCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
