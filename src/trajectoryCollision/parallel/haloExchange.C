/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See haloExchange.H.

Description
    The halo of a decomposed step: the halo's width, the processors near
    each other, the copies of the parcels each needs, sent and received.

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

#include <numeric>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::trajectoryCollisionDetail;
using namespace Foam::trajectoryCollisionDetail::halo;

//- The halo's width H and the travel the check allows, from the largest
//  radius and path of the step over all processors, and the box of this
//  processor's parcels (one pass over them, which also finds their need
//  of wall faces at the first reach)
hardSphere::Box haloWidth
(
    const std::vector<hardSphere::Body>& mine,
    const scalar dt,
    haloStep& h
)
{
    scalar r = 0, s = 0;
    hardSphere::Box box;
    for (const hardSphere::Body& b : mine)
    {
        r = max(r, max(b.radius, b.wallRadius));
        s = max(s, startPath(b, dt));
        box.include(b.position);
        includeWallNeed(h.ownWallNeed, b, dt, firstWallReach);
    }
    scalarList largest({r, s});
    reduceTogether(largest, {combined::max, combined::max});
    r = largest[0];
    s = largest[1];
    h.halo = 2*r + 2*max(haloMargin*s, h.restingReach);
    h.reach = haloMargin*s;
    h.longestPath = s;
    return box;
}

//- Every processor's box of its parcels' centres (mine: box), into h.boxes
void gatherBoxes(const hardSphere::Box& box, haloStep& h)
{
    List<packedBox> boxes(Pstream::nProcs());
    boxes[Pstream::myProcNo()] = pack(box);
    {
        exchangeTime timing;
        Pstream::gatherList(boxes);
        Pstream::scatterList(boxes);
    }
    h.boxes.resize(Pstream::nProcs());
    forAll(boxes, q)
    {
        h.boxes[q] = unpackBox(boxes[q]);
    }
}

//- The processors whose box is within H of an image of mine (box), with
//  those images' shifts, and my parcels within H of each one's box (by
//  any of those images), found in one pass. (A processor's work grows
//  with its neighbours, not with all.)
void findNeighbours
(
    const std::vector<hardSphere::Body>& mine,
    const hardSphere::Box& box,
    const std::vector<hardSphere::Vector>& periodic,
    const scalar H,
    haloStep& h
)
{
    const label me = Pstream::myProcNo();
    gatherBoxes(box, h);

    const std::vector<hardSphere::Vector> images = hardSphere::periodicImages(periodic);
    h.shiftsTo.setSize(Pstream::nProcs());
    h.nearTo.setSize(Pstream::nProcs());
    h.neighbours.clear();
    forAll(h.shiftsTo, q)
    {
        h.shiftsTo[q].clear();
        h.nearTo[q].clear();
        if (q == me) continue;
        hardSphere::Box near = h.boxes[q];  // (empty boxes meet none)
        near.grow(H);
        for (const hardSphere::Vector& s : images)
        {
            hardSphere::Box shifted = box;
            shifted.lower += s;
            shifted.upper += s;
            if (shifted.meets(near))
            {
                h.shiftsTo[q].push_back(s);
            }
        }
        if (!h.shiftsTo[q].empty()) h.neighbours.append(q);
    }

    List<DynamicList<label>> nearTo(Pstream::nProcs());
    for (label i = 0; i < label(mine.size()); ++i)
    {
        const hardSphere::Vector& p = mine[i].position;
        for (const label q : h.neighbours)
        {
            for (const hardSphere::Vector& s : h.shiftsTo[q])
            {
                if (nearBox(p + s, h.boxes[q], H))
                {
                    nearTo[q].append(i);
                    break;
                }
            }
        }
    }
    for (const label q : h.neighbours)
    {
        h.nearTo[q].transfer(nearTo[q]);
    }
}


//- To each processor: the indices (into mine) of the parcels it needs:
//  those within reach of one of its parcels (the pair's reaches summed,
//  pairReach, centre to centre), periodic images included. Found through
//  the processors' boxes (gathered: six scalars a processor) and the
//  positions and reaches of the parcels near each neighbour's box (sent
//  to that neighbour only). The relation is symmetric: of two parcels
//  within reach, each is copied to the other's processor.
List<labelList> whoNeeds
(
    const std::vector<hardSphere::Body>& mine,
    const hardSphere::Box& myBox,
    const std::vector<hardSphere::Vector>& periodic,
    const scalar dt,
    haloStep& h,
    label& bytes
)
{
    findNeighbours(mine, myBox, periodic, h.halo, h);

    List<packedRecords> toProc(Pstream::nProcs());
    for (const label q : h.neighbours)
    {
        DynamicList<scalar> near(4*h.nearTo[q].size());
        for (const label i : h.nearTo[q])
        {
            appendPoint(near, mine[i].position, pairReach(mine[i], dt, h));
        }
        toProc[q].scalars.transfer(near);
        if (toProc[q].scalars.size()) toProc[q].labels.setSize(1, 0);
    }
    const List<packedRecords> theirs = exchangeRecords(toProc, bytes);

    List<labelList> result(Pstream::nProcs());
    for (const label q : h.neighbours)
    {
        if (theirs[q].scalars.empty()) continue;
        const pointGrid grid(theirs[q].scalars, h.halo);
        DynamicList<label> send;
        for (const label i : h.nearTo[q])
        {
            if (nearGrid(h, mine[i].position, q, pairReach(mine[i], dt, h), grid))
            {
                send.append(i);
            }
        }
        result[q].transfer(send);
    }
    return result;
}


//- The halo's bodies: after the own (in the cloud's order, by cell), the
//  copies received from each processor, each record unpacked once. (The
//  core orders by identity where order matters.)
void appendCopies
(
    const List<packedRecords>& received,
    std::vector<hardSphere::Body>& bodies,
    haloStep& h
)
{
    const label nMine = bodies.size();
    label n = nMine;
    forAll(received, proci)
    {
        n += nRecords<packedParcel>(received[proci]);
    }
    hardSphere::resizeWithRoom(bodies, n);
    h.own.assign(n, 0);
    std::fill(h.own.begin(), h.own.begin() + nMine, 1);
    h.receivedFrom.setSize(Pstream::nProcs());
    label i = nMine;
    forAll(received, proci)
    {
        const label nCopies = nRecords<packedParcel>(received[proci]);
        h.receivedFrom[proci].setSize(nCopies);
        for (label k = 0; k < nCopies; ++k, ++i)
        {
            bodies[i] = unpack<packedParcel>(received[proci], k).body;
            h.receivedFrom[proci][k] = i;
        }
    }
}


} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryCollisionDetail::buildHalo
(
    const std::vector<hardSphere::Vector>& periodic,
    const scalar dt,
    const scalar restingSpeed,
    std::vector<hardSphere::Body>& bodies,
    haloStep& h
)
{
    const label nMine = bodies.size();
    h.restingReach = 0.5*restingSpeed*dt;
    const hardSphere::Box myBox = haloWidth(bodies, dt, h);
    label positionBytes = 0;
    const List<labelList> needs =
        whoNeeds(bodies, myBox, periodic, dt, h, positionBytes);

    List<packedRecords> toProc(Pstream::nProcs());
    forAll(needs, proci)
    {
        setSize<packedParcel>(toProc[proci], needs[proci].size());
        forAll(needs[proci], k)
        {
            pack(packedParcel{bodies[needs[proci][k]]}, toProc[proci], k);
        }
    }
    const List<packedRecords> received = exchangeRecords(toProc, h.bytesSent);
    h.bytesSent += positionBytes;

    appendCopies(received, bodies, h);
    h.copies = label(bodies.size()) - nMine;
    h.sentTo = needs;      // own bodies keep their indices
}


// ************************************************************************* //
