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
#include <unordered_map>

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

//- The halo's allowance for parcels that speed up in the step: a parcel
//  may travel this many times the longest path of the step's start
static const scalar haloMargin = 1.5;

//- Halo width and the travel the check allows, from the largest radius
//  and path of the step over all processors
void haloWidth
(
    const std::vector<hardSphere::Body>& mine,
    const scalar dt,
    haloStep& h
)
{
    scalar r = 0, s = 0;
    for (const hardSphere::Body& b : mine)
    {
        r = max(r, max(b.radius, b.wallRadius));
        s = max(s, b.velocity.norm()*dt + 0.5*b.acceleration.norm()*sqr(dt));
    }
    {
        exchangeTime timing;
        reduce(r, maxOp<scalar>());
        reduce(s, maxOp<scalar>());
    }
    h.halo = 2*r + 2*haloMargin*s;
    h.reach = haloMargin*s;
}

//- Points in cells of size h (a hash grid): does one lie within H of x
//  (H <= h)?
class pointGrid
{
    scalar h_;
    std::unordered_map<std::int64_t, std::vector<hardSphere::Vector>> cells_;

    static constexpr std::int64_t bias = std::int64_t(1) << 20;

    std::int64_t index(const scalar a) const
    {
        const scalar q = std::floor(a/h_);
        return std::int64_t(max(scalar(1 - bias), min(scalar(bias - 1), q)));
    }

    static std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k)
    {
        return ((i + bias) << 42) | ((j + bias) << 21) | (k + bias);
    }

public:
    explicit pointGrid(const scalar h) : h_(h) {}

    void insert(const hardSphere::Vector& x)
    {
        cells_[key(index(x.x()), index(x.y()), index(x.z()))].push_back(x);
    }

    bool near(const hardSphere::Vector& x, const scalar H) const
    {
        const std::int64_t i = index(x.x()), j = index(x.y()), k = index(x.z());
        for (std::int64_t a = i - 1; a <= i + 1; ++a)
            for (std::int64_t b = j - 1; b <= j + 1; ++b)
                for (std::int64_t c = k - 1; c <= k + 1; ++c)
                {
                    const auto it = cells_.find(key(a, b, c));
                    if (it == cells_.end()) continue;
                    for (const hardSphere::Vector& y : it->second)
                    {
                        if ((x - y).squaredNorm() <= H*H) return true;
                    }
                }
        return false;
    }
};

//- Is x within H of the box [lo, hi] along every axis?
bool nearBox
(
    const hardSphere::Vector& x,
    const hardSphere::Vector& lo,
    const hardSphere::Vector& hi,
    const scalar H
)
{
    return (x.array() >= lo.array() - H).all() && (x.array() <= hi.array() + H).all();
}

//- To each processor: the indices (into mine) of the parcels it needs: those
//  within H of one of its parcels (centre to centre), periodic images
//  included. Found through the processors' boxes (gathered: six scalars a
//  processor) and the positions of the parcels near each neighbour's box
//  (sent to that neighbour only).
List<labelList> whoNeeds
(
    const std::vector<hardSphere::Body>& mine,
    const std::vector<hardSphere::Vector>& periodic,
    const scalar H,
    label& bytes
)
{
    const label nMine = mine.size();
    const label me = Pstream::myProcNo();
    std::vector<hardSphere::Vector> x(nMine);
    hardSphere::Box myBox;
    for (label i = 0; i < nMine; ++i)
    {
        x[i] = mine[i].position;
        myBox.include(x[i]);
    }
    const hardSphere::Vector& lo = myBox.lower;
    const hardSphere::Vector& hi = myBox.upper;
    List<scalarField> boxes(Pstream::nProcs());
    boxes[me] = scalarField({lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()});
    {
        exchangeTime timing;
        Pstream::gatherList(boxes);
        Pstream::scatterList(boxes);
    }
    auto lower = [&](label q) { return hardSphere::Vector(boxes[q][0], boxes[q][1], boxes[q][2]); };
    auto upper = [&](label q) { return hardSphere::Vector(boxes[q][3], boxes[q][4], boxes[q][5]); };

    // My parcels (by any image) within H of each neighbour's box, to it.
    // Neighbours: the processors whose box is within H of an image of
    // mine (a processor's work grows with its neighbours, not with all)
    const std::vector<hardSphere::Vector> images = hardSphere::periodicImages(periodic);
    List<std::vector<hardSphere::Vector>> shiftsTo(Pstream::nProcs());
    forAll(boxes, q)
    {
        if (q == me) continue;
        hardSphere::Box near;           // (empty boxes meet none)
        near.lower = lower(q);
        near.upper = upper(q);
        near.grow(H);
        for (const hardSphere::Vector& s : images)
        {
            hardSphere::Box shifted = myBox;
            shifted.lower += s;
            shifted.upper += s;
            if (shifted.meets(near))
            {
                shiftsTo[q].push_back(s);
            }
        }
    }
    List<packedRecords> toProc(Pstream::nProcs());
    forAll(boxes, q)
    {
        const std::vector<hardSphere::Vector>& shifts = shiftsTo[q];
        if (shifts.empty()) continue;
        DynamicList<scalar> near;
        for (const hardSphere::Vector& p : x)
        {
            for (const hardSphere::Vector& s : shifts)
            {
                if (nearBox(p + s, lower(q), upper(q), H))
                {
                    near.append(p.x()); near.append(p.y()); near.append(p.z());
                    break;
                }
            }
        }
        toProc[q].scalars.transfer(near);
        if (toProc[q].scalars.size()) toProc[q].labels.setSize(1, 0);
    }
    const List<packedRecords> theirs = exchangeRecords(toProc, bytes);

    // Mine that one of theirs is within H of: to them
    List<labelList> result(Pstream::nProcs());
    forAll(theirs, q)
    {
        const scalarField& y = theirs[q].scalars;
        const std::vector<hardSphere::Vector>& shifts = shiftsTo[q];
        if (y.empty() || shifts.empty()) continue;
        pointGrid grid(H);
        for (label k = 0; k + 2 < y.size(); k += 3)
        {
            grid.insert(hardSphere::Vector(y[k], y[k + 1], y[k + 2]));
        }
        DynamicList<label> send;
        for (label i = 0; i < nMine; ++i)
        {
            for (const hardSphere::Vector& s : shifts)
            {
                if
                (
                    nearBox(x[i] + s, lower(q), upper(q), H)
                 && grid.near(x[i] + s, H)
                )
                {
                    send.append(i);
                    break;
                }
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
    bodies.resize(n);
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
    std::vector<hardSphere::Body>& bodies,
    haloStep& h
)
{
    const label nMine = bodies.size();
    haloWidth(bodies, dt, h);
    label positionBytes = 0;
    const List<labelList> needs = whoNeeds(bodies, periodic, h.halo, positionBytes);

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


bool Foam::trajectoryCollisionDetail::haloHolds
(
    haloStep& h,
    const std::vector<hardSphere::Body>& bodies,
    const std::vector<hardSphere::HistoryEntry>& log,
    const scalar dt,
    label& tainted
)
{
    const int n = bodies.size();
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
    const List<packedRecords> received = exchangeRecords(toProc, bytes);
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
    for (int i = 0; i < n; ++i) ids[i] = bodies[i].id;
    std::vector<double> taint;
    tainted = hardSphere::taintedOwnBodies(log, local, ids, h.own, owners, dt, taint);

    // The farthest an own parcel went: within the halo's allowance?
    scalar travel = 0;
    for (int i = 0; i < n; ++i)
    {
        if (!h.own[i]) continue;
        scalar speed = bodies[i].velocity.norm();
        for (int e = 0; e < local.size(i); ++e)
        {
            speed = max(speed, scalar(local.of(i)[e].velocity.norm()));
        }
        travel = max(travel, speed*dt + 0.5*bodies[i].acceleration.norm()*sqr(dt));
    }
    label bad = tainted + (travel > h.reach);
    exchangeTime timing;
    reduce(bad, sumOp<label>());
    return bad == 0;
}


// ************************************************************************* //
