/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See haloExchange.H.
\*---------------------------------------------------------------------------*/

#include "haloExchange.H"
#include "foamEigen.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "UIPstream.H"
#include "UOPstream.H"

#include <numeric>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::trajectoryCollisionDetail;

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

//- The coarse cells of the parcels' box, one bit a cell
struct cellMap
{
    static constexpr int most = 16;
    hardSphere::Vector lower, size;
    int n[3] = {1, 1, 1};

    cellMap(const hardSphere::Vector& lo, const hardSphere::Vector& hi, scalar H)
    :
        lower(lo)
    {
        for (int c = 0; c < 3; ++c)
        {
            const scalar L = hi[c] - lo[c];
            n[c] = std::max(1, std::min(most, int(L/std::max(H, VSMALL))));
            size[c] = std::max(L/n[c], VSMALL);
        }
    }

    int cells() const { return n[0]*n[1]*n[2]; }

    int at(int i, int j, int k) const { return i + n[0]*(j + n[1]*k); }

    //- The cell index range along c of [a, b] (empty: lo > hi)
    void range(int c, scalar a, scalar b, int& lo, int& hi) const
    {
        lo = std::max(0, int(std::floor((a - lower[c])/size[c])));
        hi = std::min(n[c] - 1, int(std::floor((b - lower[c])/size[c])));
    }

    int cellOf(const hardSphere::Vector& x) const
    {
        int ijk[3];
        for (int c = 0; c < 3; ++c)
        {
            int lo, hi;
            range(c, x[c], x[c], lo, hi);
            ijk[c] = std::min(std::max(lo, 0), n[c] - 1);
        }
        return at(ijk[0], ijk[1], ijk[2]);
    }

    //- Visit every cell the box [x - H, x + H] overlaps
    template<class Visit>
    void near(const hardSphere::Vector& x, scalar H, Visit&& visit) const
    {
        int lo[3], hi[3];
        for (int c = 0; c < 3; ++c)
        {
            range(c, x[c] - H, x[c] + H, lo[c], hi[c]);
            if (lo[c] > hi[c]) return;
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i)
                    visit(at(i, j, k));
    }
};

//- The bits as labels (31 a label, whatever the label's size)
labelList packBits(const std::vector<char>& bits)
{
    labelList packed((bits.size() + 30)/31, 0);
    for (std::size_t b = 0; b < bits.size(); ++b)
    {
        if (bits[b]) packed[b/31] |= label(1) << (b % 31);
    }
    return packed;
}

bool bitOf(const labelList& packed, int b)
{
    return (packed[b/31] >> (b % 31)) & 1;
}

//- All sums of -1, 0, +1 times each periodic translation
std::vector<hardSphere::Vector> images(const std::vector<hardSphere::Vector>& periodic)
{
    std::vector<hardSphere::Vector> shifts(1, hardSphere::Vector::Zero());
    for (const hardSphere::Vector& T : periodic)
    {
        const std::size_t n = shifts.size();
        for (std::size_t k = 0; k < n; ++k)
        {
            shifts.push_back(shifts[k] + T);
            shifts.push_back(shifts[k] - T);
        }
    }
    return shifts;
}

//- Halo width and the travel the check allows, from the largest radius
//  and path of the step over all processors
void haloWidth(const packedRecords& mine, const scalar dt, haloStep& h)
{
    scalar r = 0, s = 0;
    for (label i = 0; i < nRecords<packedParcel>(mine); ++i)
    {
        const packedParcel p = unpack<packedParcel>(mine, i);
        r = max(r, max(p.radius, p.wallRadius));
        s = max(s, mag(p.velocity)*dt + 0.5*mag(p.acceleration)*sqr(dt));
    }
    reduce(r, maxOp<scalar>());
    reduce(s, maxOp<scalar>());
    h.halo = 4*r + 4*s;
    h.reach = r + 2*s;
}

//- To each processor: the indices (into mine) of the parcels it needs
List<labelList> whoNeeds
(
    const packedRecords& mine,
    const std::vector<hardSphere::Vector>& periodic,
    const scalar H
)
{
    const label nMine = nRecords<packedParcel>(mine);
    std::vector<hardSphere::Vector> x(nMine);
    hardSphere::Vector lo = hardSphere::Vector::Constant(GREAT);
    hardSphere::Vector hi = -lo;
    for (label i = 0; i < nMine; ++i)
    {
        x[i] = toEigen(unpack<packedParcel>(mine, i).position);
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
    }
    vector foamLo(lo.x(), lo.y(), lo.z()), foamHi(hi.x(), hi.y(), hi.z());
    reduce(foamLo, minOp<vector>());
    reduce(foamHi, maxOp<vector>());
    const cellMap map(toEigen(foamLo), toEigen(foamHi), H);

    std::vector<char> bits(map.cells(), 0);
    for (const hardSphere::Vector& p : x) bits[map.cellOf(p)] = 1;
    List<labelList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = packBits(bits);
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    // The other processors with a parcel in each cell
    std::vector<std::vector<label>> holders(map.cells());
    forAll(all, proci)
    {
        if (proci == Pstream::myProcNo()) continue;
        for (int c = 0; c < map.cells(); ++c)
        {
            if (bitOf(all[proci], c)) holders[c].push_back(proci);
        }
    }

    const std::vector<hardSphere::Vector> shifts = images(periodic);
    List<DynamicList<label>> send(Pstream::nProcs());
    labelList lastSent(Pstream::nProcs(), -1);
    for (label i = 0; i < nMine; ++i)
    {
        for (const hardSphere::Vector& shift : shifts)
        {
            map.near(x[i] + shift, H, [&](int c)
            {
                for (const label proci : holders[c])
                {
                    if (lastSent[proci] != i)
                    {
                        lastSent[proci] = i;
                        send[proci].append(i);
                    }
                }
            });
        }
    }
    List<labelList> result(Pstream::nProcs());
    forAll(send, proci) result[proci].transfer(send[proci]);
    return result;
}

//- Send records to processors (toProc[proci]) and receive theirs
List<packedRecords> exchange(const List<packedRecords>& toProc, label& bytes)
{
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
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
    return received;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryCollisionDetail::buildHalo
(
    const packedRecords& mine,
    const std::vector<hardSphere::Vector>& periodic,
    const scalar dt,
    haloStep& h
)
{
    haloWidth(mine, dt, h);
    const List<labelList> needs = whoNeeds(mine, periodic, h.halo);

    List<packedRecords> toProc(Pstream::nProcs());
    forAll(needs, proci)
    {
        setSize<packedParcel>(toProc[proci], needs[proci].size());
        forAll(needs[proci], k)
        {
            pack(unpack<packedParcel>(mine, needs[proci][k]), toProc[proci], k);
        }
    }
    const List<packedRecords> received = exchange(toProc, h.bytesSent);

    // Own and copies, then in the order of identities
    struct entry { hardSphere::Body body; label proc; label k; };
    std::vector<entry> all;
    for (label i = 0; i < nRecords<packedParcel>(mine); ++i)
    {
        all.push_back({unpack<packedParcel>(mine, i).body(), -1, i});
    }
    forAll(received, proci)
    {
        for (label k = 0; k < nRecords<packedParcel>(received[proci]); ++k)
        {
            all.push_back({unpack<packedParcel>(received[proci], k).body(), proci, k});
        }
    }
    std::sort(all.begin(), all.end(), [](const entry& a, const entry& b)
    {
        return a.body.id < b.body.id;
    });

    const label n = all.size();
    h.bodies.resize(n);
    h.own.assign(n, 0);
    h.packedIndex.assign(n, -1);
    h.receivedFrom.setSize(Pstream::nProcs());
    forAll(received, proci)
    {
        h.receivedFrom[proci].setSize(nRecords<packedParcel>(received[proci]));
    }
    labelList localOf(nRecords<packedParcel>(mine), -1);
    for (label i = 0; i < n; ++i)
    {
        h.bodies[i] = all[i].body;
        if (all[i].proc < 0)
        {
            h.own[i] = 1;
            h.packedIndex[i] = all[i].k;
            localOf[all[i].k] = i;
        }
        else
        {
            h.receivedFrom[all[i].proc][all[i].k] = i;
        }
    }
    h.copies = n - nRecords<packedParcel>(mine);
    h.sentTo.setSize(Pstream::nProcs());
    forAll(needs, proci)
    {
        h.sentTo[proci].setSize(needs[proci].size());
        forAll(needs[proci], k) h.sentTo[proci][k] = localOf[needs[proci][k]];
    }
}


bool Foam::trajectoryCollisionDetail::haloHolds
(
    haloStep& h,
    const std::vector<hardSphere::HistoryEntry>& log,
    const scalar dt,
    label& tainted
)
{
    const int n = h.bodies.size();
    const hardSphere::BodyHistories local = hardSphere::BodyHistories::of(log, n);

    // The histories of the own parcels copied elsewhere, to where they went:
    // per parcel its number of entries (labels), then all entries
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
    label bytes = 0;
    const List<packedRecords> received = exchange(toProc, bytes);
    h.bytesSent += bytes;

    std::vector<std::pair<int, std::vector<hardSphere::HistoryEntry>>> owners;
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

    std::vector<hardSphere::BodyId> ids(n);
    for (int i = 0; i < n; ++i) ids[i] = h.bodies[i].id;
    std::vector<double> taint;
    tainted = hardSphere::taintedOwnBodies(log, ids, h.own, owners, dt, taint);

    // The farthest an own parcel went: within the halo's allowance?
    scalar travel = 0;
    for (int i = 0; i < n; ++i)
    {
        if (!h.own[i]) continue;
        scalar speed = h.bodies[i].velocity.norm();
        for (int e = 0; e < local.size(i); ++e)
        {
            speed = max(speed, scalar(local.of(i)[e].velocity.norm()));
        }
        travel = max(travel, speed*dt + 0.5*h.bodies[i].acceleration.norm()*sqr(dt));
    }
    label bad = tainted + (travel > h.reach);
    reduce(bad, sumOp<label>());
    return bad == 0;
}


void Foam::trajectoryCollisionDetail::sumOverProcessors(hardSphere::StepStatistics& s)
{
    labelList counts
    ({
        label(s.pairCollisions), label(s.wallCollisions), label(s.cappedEvents),
        label(s.elasticByTC), label(s.overlapBias), label(s.wallOverlaps),
        label(s.restingContacts), label(s.restingRedone),
        label(s.restingUnsolved), label(s.settled)
    });
    reduce(counts, sumOp<labelList>());
    label most = s.maxEventsOfOneBody, sweeps = s.restingSweeps;
    reduce(most, maxOp<label>());
    reduce(sweeps, maxOp<label>());
    reduce(s.energyDissipated, sumOp<scalar>());
    s.pairCollisions = counts[0];
    s.wallCollisions = counts[1];
    s.cappedEvents = counts[2];
    s.elasticByTC = counts[3];
    s.overlapBias = counts[4];
    s.wallOverlaps = counts[5];
    s.restingContacts = counts[6];
    s.restingRedone = counts[7];
    s.restingUnsolved = counts[8];
    s.settled = counts[9];
    s.maxEventsOfOneBody = most;
    s.restingSweeps = sweeps;
}


// ************************************************************************* //
