/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See parcelExchange.H.

  The records' exchanges between the processors (every processor's to all,
  point to point, wall impacts to their faces' processors) and the time
  spent in them; the figures combined over the processors:
  processorReductions.C.
\*---------------------------------------------------------------------------*/

#include "parcelExchange.H"
#include "foamEigen.H"
#include "arrayRoom.hpp"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"

#include <ctime>

namespace
{

using namespace Foam;
using namespace Foam::trajectoryCollisionDetail;

//- A wall impact on another processor's face, as it travels
struct packedImpact
{
    label face = -1;
    scalar time = 0;
    hardSphere::Vector velocity = hardSphere::Vector::Zero();
    hardSphere::Vector normal = hardSphere::Vector::Zero();
    scalar mass = 0;
    scalar particles = 1;
    scalar wallRadius = 0;

    template<class Record, class Visitor>
    static void visit(Record& r, Visitor& v)
    {
        v(r.face);
        v(r.time);
        v(r.velocity);
        v(r.normal);
        v(r.mass);
        v(r.particles);
        v(r.wallRadius);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::trajectoryCollisionDetail::threadCpuTime()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9*t.tv_nsec;
}


Foam::scalar Foam::trajectoryCollisionDetail::exchangeTime::total_ = 0;
int Foam::trajectoryCollisionDetail::exchangeTime::depth_ = 0;


Foam::trajectoryCollisionDetail::exchangeTime::exchangeTime()
:
    start_(depth_++ == 0 ? threadCpuTime() : 0)
{}


Foam::trajectoryCollisionDetail::exchangeTime::~exchangeTime()
{
    if (--depth_ == 0)
    {
        total_ += threadCpuTime() - start_;
    }
}


namespace
{
    //- Field all[me] to every other processor, theirs into all
    template<class Type>
    void allGatherField(Foam::List<Foam::Field<Type>>& all)
    {
        using namespace Foam;
        const label me = Pstream::myProcNo();
        List<Field<Type>> send(Pstream::nProcs());
        forAll(send, proci)
        {
            if (proci != me)
            {
                send[proci] = all[me];
            }
        }
        List<Field<Type>> received;
        Pstream::exchange<Field<Type>, Type>(send, received);
        forAll(received, proci)
        {
            if (proci != me)
            {
                all[proci].transfer(received[proci]);
            }
        }
    }
}


void Foam::trajectoryCollisionDetail::allGather(List<packedRecords>& all)
{
    exchangeTime timing;
    if (!Pstream::parRun())
    {
        return;
    }
    List<scalarField> scalars(all.size());
    List<labelField> labels(all.size());
    forAll(all, proci)
    {
        scalars[proci].transfer(all[proci].scalars);
        labels[proci].transfer(all[proci].labels);
    }
    allGatherField(scalars);
    allGatherField(labels);
    forAll(all, proci)
    {
        all[proci].scalars.transfer(scalars[proci]);
        all[proci].labels.transfer(labels[proci]);
    }
}


Foam::label Foam::trajectoryCollisionDetail::gatherBodies
(
    std::vector<hardSphere::Body>& bodies,
    const label nMine
)
{
    bodies.resize(nMine);
    if (!Pstream::parRun())
    {
        return 0;
    }
    List<packedRecords> allPacked(Pstream::nProcs());
    packedRecords& mine = allPacked[Pstream::myProcNo()];
    setSize<packedParcel>(mine, nMine);
    for (label i = 0; i < nMine; ++i)
    {
        pack(packedParcel{bodies[i]}, mine, i);
    }
    allGather(allPacked);

    bodies.clear();
    {
        label total = 0;
        for (const packedRecords& q : allPacked)
        {
            total += nRecords<packedParcel>(q);
        }
        hardSphere::makeRoom(bodies, total);
    }
    label myStart = 0;
    forAll(allPacked, proci)
    {
        if (proci == Pstream::myProcNo())
        {
            myStart = bodies.size();
        }
        const packedRecords& q = allPacked[proci];
        for (label i = 0; i < nRecords<packedParcel>(q); ++i)
        {
            bodies.push_back(unpack<packedParcel>(q, i).body);
        }
    }
    return myStart;
}


void Foam::trajectoryCollisionDetail::exchangePredictions
(
    std::vector<hardSphere::StepResolver::Event>& events,
    long& wallOverlaps
)
{
    List<packedRecords> all(Pstream::nProcs());
    packedRecords& mine = all[Pstream::myProcNo()];
    setSize<packedEvent>(mine, label(events.size()));
    label k = 0;
    for (const hardSphere::StepResolver::Event& e : events)
    {
        pack(packedEvent{e}, mine, k++);
    }
    allGather(all);

    events.clear();
    for (const packedRecords& q : all)
    {
        for (label i = 0; i < nRecords<packedEvent>(q); ++i)
        {
            events.push_back(unpack<packedEvent>(q, i).event);
        }
    }

    label count = wallOverlaps;
    {
        exchangeTime timing;
        reduce(count, sumOp<label>());
    }
    wallOverlaps = count;
}


Foam::List<Foam::trajectoryCollisionDetail::packedRecords>
Foam::trajectoryCollisionDetail::exchangeRecords
(
    const List<packedRecords>& toProc,
    label& bytes
)
{
    exchangeTime timing;
    // One set of buffers for all these exchanges, kept from call to call
    // (cleared once read, their memory kept): fresh ones would be
    // allocated and touched anew in every exchange of every step
    static PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    bytes = 0;
    forAll(toProc, proci)
    {
        if (proci == Pstream::myProcNo() || toProc[proci].labels.empty()) continue;
        UOPstream os(proci, buffers);
        os << toProc[proci].scalars << toProc[proci].labels;
        bytes += toProc[proci].scalars.byteSize() + toProc[proci].labels.byteSize();
    }
    labelList sizes;
    buffers.finishedSends(sizes);
    List<packedRecords> received(Pstream::nProcs());
    forAll(sizes, proci)
    {
        if (proci == Pstream::myProcNo() || sizes[proci] == 0) continue;
        UIPstream is(proci, buffers);
        is >> received[proci].scalars >> received[proci].labels;
    }
    buffers.clear();        // all read: empty for the next call
    return received;
}


void Foam::trajectoryCollisionDetail::exchangeImpacts
(
    const std::vector<hardSphere::WallImpact>& impacts,
    const std::vector<hardSphere::Body>& bodies,
    const trajectoryWallFaces& faces,
    std::vector<hardSphere::WallImpact>& received,
    std::vector<hardSphere::Body>& receivedBodies
)
{
    List<DynamicList<packedImpact>> toSend(Pstream::nProcs());
    for (const hardSphere::WallImpact& i : impacts)
    {
        const label proci = faces.processorOf(i.face);
        if (proci == Pstream::myProcNo()) continue;
        const hardSphere::Body& b = bodies[i.body];
        toSend[proci].append
        ({
            label(i.face), i.time, i.velocity, i.normal, b.mass, b.particles,
            b.wallRadius > 0 ? b.wallRadius : b.radius
        });
    }
    List<packedRecords> toProc(Pstream::nProcs());
    forAll(toSend, proci)
    {
        setSize<packedImpact>(toProc[proci], toSend[proci].size());
        forAll(toSend[proci], k) pack(toSend[proci][k], toProc[proci], k);
    }
    label bytes = 0;
    const List<packedRecords> theirs = exchangeRecords(toProc, bytes);

    received.clear();
    receivedBodies.clear();
    for (const packedRecords& r : theirs)
    {
        for (label k = 0; k < nRecords<packedImpact>(r); ++k)
        {
            const packedImpact i = unpack<packedImpact>(r, k);
            hardSphere::Body b;
            b.mass = i.mass;
            b.particles = i.particles;
            b.radius = b.wallRadius = i.wallRadius;
            received.push_back
            (
                {int(receivedBodies.size()), int(i.face), i.time, i.velocity, i.normal}
            );
            receivedBodies.push_back(b);
        }
    }
}


// ************************************************************************* //
