/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See haloExchange.H.

Description
    The check of a halo step: every copy followed its owner's history, and
    no parcel the step sped up left the reach the halo allowed it.

\*---------------------------------------------------------------------------*/

#include "haloExchange.H"
#include "foamEigen.H"
#include "arrayRoom.hpp"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "UIPstream.H"
#include "UOPstream.H"

#include <numeric>
#include "haloReach.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::trajectoryCollisionDetail;
using namespace Foam::trajectoryCollisionDetail::halo;

//- One entry of a parcel's history in the step, as it travels
struct packedHistory
{
    hardSphere::HistoryEntry e;

    template<class Record, class Visitor>
    static void visit(Record& r, Visitor& v)
    {
        v(r.e.time);
        v(r.e.partner.origin);
        v(r.e.partner.index);
        v(r.e.image);
        v(r.e.velocity);
        v(r.e.angularVelocity);
    }
};


//- Did the step speed up own parcels near a neighbour beyond their
//  allowance (travel > allowance) towards a parcel
//  of the neighbour's that one of the two processors does not hold? Two
//  parcels on two processors within reach of each other (pairReach) are
//  each copied to the other's; others cannot touch unless one of them
//  went further than its allowance. Each processor sends its own such
//  parcels near a neighbour (with their reach on the travel they made,
//  and whether it copied them there) and checks those it receives
//  against its own parcels near the sender. The count of such pairs
//  found here.
template<class Travel>
label spedUpPairs
(
    const haloStep& h,
    const std::vector<hardSphere::Body>& bodies,
    const Travel& travel,
    const scalar dt,
    label& bytes
)
{
    // Each own parcel's reach on the travel it made (travel(i): at most
    // how far it went; its reach at least its allowance)
    auto reachMade = [&](const label i)
    {
        return bodies[i].radius + max(allowance(bodies[i], dt, h), travel(i));
    };
    auto spedUp = [&](const label i)
    {
        return travel(i) > allowance(bodies[i], dt, h);
    };

    std::vector<char> copied(bodies.size(), 0);
    List<packedRecords> toProc(Pstream::nProcs());
    for (const label q : h.neighbours)
    {
        for (const label i : h.sentTo[q]) copied[i] = 1;
        DynamicList<scalar> notCopied, alsoCopied;
        for (const label i : h.nearTo[q])
        {
            if (!spedUp(i)) continue;
            appendPoint(copied[i] ? alsoCopied : notCopied, bodies[i].position, reachMade(i));
        }
        for (const label i : h.sentTo[q]) copied[i] = 0;
        // The sped-up parcels not copied to q, then those copied
        toProc[q].labels = labelList({notCopied.size()/4, alsoCopied.size()/4});
        toProc[q].scalars.transfer(notCopied);
        toProc[q].scalars.append(alsoCopied);
    }
    const List<packedRecords> theirs = exchangeRecords(toProc, bytes);

    // Theirs that I do not hold: against all my parcels near them; theirs
    // that I hold: against mine near them that they do not hold
    label pairs = 0;
    for (const label q : h.neighbours)
    {
        const packedRecords& r = theirs[q];
        if (r.labels.size() != 2) continue;
        const label nNotCopied = r.labels[0];
        const pointGrid notHeld(SubField<scalar>(r.scalars, 4*nNotCopied), h.halo);
        const pointGrid held
        (
            SubField<scalar>(r.scalars, r.scalars.size() - 4*nNotCopied, 4*nNotCopied),
            h.halo
        );
        for (const label i : h.sentTo[q]) copied[i] = 1;
        for (const label i : h.nearTo[q])
        {
            const hardSphere::Vector& x = bodies[i].position;
            const scalar R = reachMade(i);
            pairs +=
                nearGrid(h, x, q, R, notHeld)
             || (!copied[i] && nearGrid(h, x, q, R, held));
        }
        for (const label i : h.sentTo[q]) copied[i] = 0;
    }
    return pairs;
}


//- The owners' histories of the copies held here: (copy, history)
typedef std::vector<std::pair<int, std::vector<hardSphere::HistoryEntry>>>
    ownerHistories;

//- The histories of the own parcels copied elsewhere, packed for where
//  they went: all entries, then per parcel its number of entries and the
//  number of parcels (labels)
List<packedRecords> sentHistories
(
    const haloStep& h,
    const hardSphere::BodyHistories& local
)
{
    List<packedRecords> toProc(Pstream::nProcs());
    List<labelList> counts(Pstream::nProcs());
    forAll(h.sentTo, proci)
    {
        const labelList& sent = h.sentTo[proci];
        if (sent.empty()) continue;
        label total = 0;
        for (const label i : sent) total += local.size(i);
        setSize<packedHistory>(toProc[proci], total);
        counts[proci].setSize(sent.size());
        label k = 0;
        forAll(sent, m)
        {
            counts[proci][m] = local.size(sent[m]);
            for (int e = 0; e < local.size(sent[m]); ++e)
            {
                pack(packedHistory{local.of(sent[m])[e]}, toProc[proci], k++);
            }
        }
        toProc[proci].labels.append(counts[proci]);
        toProc[proci].labels.append(label(sent.size()));
    }
    return toProc;
}

//- The histories received of the copies held here, from their owners
ownerHistories receivedHistories
(
    const haloStep& h,
    const List<packedRecords>& received
)
{
    ownerHistories owners;
    forAll(received, proci)
    {
        const labelList& copies = h.receivedFrom[proci];
        if (copies.empty()) continue;
        const packedRecords& r = received[proci];
        const label nCopies = r.labels.last();
        const label countStart = r.labels.size() - 1 - nCopies;
        packedRecords entries;
        entries.scalars = r.scalars;
        entries.labels = SubList<label>(r.labels, countStart);
        label next = 0;
        for (label m = 0; m < nCopies; ++m)
        {
            std::vector<hardSphere::HistoryEntry> truth;
            for (label e = 0; e < r.labels[countStart + m]; ++e)
            {
                truth.push_back(unpack<packedHistory>(entries, next++).e);
            }
            owners.push_back({int(copies[m]), std::move(truth)});
        }
    }
    return owners;
}


} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::trajectoryCollisionDetail::haloFaults
(
    haloStep& h,
    const std::vector<hardSphere::Body>& bodies,
    const std::vector<int>& byIdentity,
    haloWork& work,
    const scalar dt,
    label& tainted
)
{
    const int n = bodies.size();
    const std::vector<hardSphere::HistoryEntry>& log = work.log;
    work.histories.sort(log, n);
    const hardSphere::BodyHistories& local = work.histories;

    // The histories of the own parcels copied elsewhere, to where they went
    const List<packedRecords> toProc = sentHistories(h, local);
    label bytes = 0;
    const List<packedRecords> received = exchangeRecords(toProc, bytes);
    h.bytesSent += bytes;

    ownerHistories owners = receivedHistories(h, received);

    tainted = hardSphere::taintedOwnBodies
    (
        log, local, n, [&](int i) { return bodies[i].id; }, byIdentity,
        h.own, owners, dt, work.taint
    );

    // How far an own parcel went at most: at the fastest of its speeds in
    // the step (one without events: its start's path)
    auto travelOf = [&](const label i)
    {
        scalar speed = bodies[i].velocity.norm();
        for (int e = 0; e < local.size(i); ++e)
        {
            speed = max(speed, scalar(local.of(i)[e].velocity.norm()));
        }
        return pathAt(speed, bodies[i], dt);
    };

    // The farthest one went: within the halo's allowance? (One without
    // events went its start's path, within it by the halo's width.) Those
    // with events through the log: each entry's speed and its body's
    // start's, as travelOf takes them.
    scalar travel = 0;
    for (const hardSphere::HistoryEntry& e : log)
    {
        if (!h.own[e.body]) continue;
        const hardSphere::Body& b = bodies[e.body];
        const scalar speed = max(b.velocity.norm(), scalar(e.velocity.norm()));
        travel = max(travel, pathAt(speed, b, dt));
    }
    // And no two parcels on two processors met that the halo did not hold
    // together
    label bytesSpedUp = 0;
    const label pairs = spedUpPairs(h, bodies, travelOf, dt, bytesSpedUp);
    h.bytesSent += bytesSpedUp;
    tainted += pairs;
    return tainted + (travel > h.reach);
}


// ************************************************************************* //
