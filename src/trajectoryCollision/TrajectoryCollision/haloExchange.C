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

//- The halo's allowance for parcels that speed up in the step: a parcel
//  may travel this many times the longest path of the step's start
static const scalar haloMargin = 1.5;

//- Halo width and the travel the check allows, from the largest radius
//  and path of the step over all processors, and the box of this
//  processor's parcels (one pass over them)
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
        s = max(s, b.velocity.norm()*dt + 0.5*b.acceleration.norm()*sqr(dt));
        box.include(b.position);
    }
    {
        exchangeTime timing;
        reduce(r, maxOp<scalar>());
        reduce(s, maxOp<scalar>());
    }
    h.halo = 2*r + 2*haloMargin*s;
    h.reach = haloMargin*s;
    return box;
}

//- Points in cells of size at least H (a dense grid over their box, the
//  points sorted by cell): does one lie within H of x?
class pointGrid
{
    hardSphere::Vector lower_;
    scalar h_ = 1;
    Eigen::Array3i dims_ = Eigen::Array3i::Zero();
    std::vector<int> start_;                    //!< of each cell's points
    std::vector<hardSphere::Vector> points_;    //!< by cell

    int cellIndex(const Eigen::Array3i& c) const
    {
        return (c(2)*dims_(1) + c(1))*dims_(0) + c(0);
    }

    Eigen::Array3i cellOf(const hardSphere::Vector& x) const
    {
        const Eigen::Array3d q = ((x - lower_).array()/h_).floor();
        return q.max(0.0).min((dims_ - 1).cast<double>()).cast<int>();
    }

public:
    pointGrid(const std::vector<hardSphere::Vector>& points, const scalar H)
    {
        const int n = points.size();
        if (n == 0) return;
        hardSphere::Box box;
        for (const hardSphere::Vector& p : points) box.include(p);
        lower_ = box.lower;
        // Cells of H, coarser where their count would exceed the points'
        h_ = H > 0 ? H : 1;
        for (;;)
        {
            const Eigen::Array3d d = ((box.upper - box.lower).array()/h_).floor() + 1;
            if (d.prod() <= 4.0*n + 64)
            {
                dims_ = d.cast<int>();
                break;
            }
            h_ *= 2;
        }
        std::vector<int> cell(n);
        start_.assign(dims_.prod() + 1, 0);
        for (int k = 0; k < n; ++k)
        {
            cell[k] = cellIndex(cellOf(points[k]));
            ++start_[cell[k] + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        points_.resize(n);
        std::vector<int> next(start_.begin(), start_.end() - 1);
        for (int k = 0; k < n; ++k) points_[next[cell[k]]++] = points[k];
    }

    bool near(const hardSphere::Vector& x, const scalar H) const
    {
        if (points_.empty()) return false;
        const hardSphere::Vector e = hardSphere::Vector::Constant(H);
        const Eigen::Array3i lo = cellOf(x - e), hi = cellOf(x + e);
        for (int k = lo(2); k <= hi(2); ++k)
            for (int j = lo(1); j <= hi(1); ++j)
                for (int i = lo(0); i <= hi(0); ++i)
                {
                    const int c = cellIndex(Eigen::Array3i(i, j, k));
                    for (int m = start_[c]; m < start_[c + 1]; ++m)
                    {
                        if ((x - points_[m]).squaredNorm() <= H*H) return true;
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
    const hardSphere::Box& myBox,
    const std::vector<hardSphere::Vector>& periodic,
    const scalar H,
    label& bytes
)
{
    const label nMine = mine.size();
    const label me = Pstream::myProcNo();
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

    // Neighbours: the processors whose box is within H of an image of
    // mine (a processor's work grows with its neighbours, not with all)
    const std::vector<hardSphere::Vector> images = hardSphere::periodicImages(periodic);
    List<std::vector<hardSphere::Vector>> shiftsTo(Pstream::nProcs());
    DynamicList<label> neighbours;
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
        if (!shiftsTo[q].empty()) neighbours.append(q);
    }

    // My parcels (by any image) within H of each neighbour's box, in one
    // pass: their positions to it
    List<DynamicList<label>> nearTo(Pstream::nProcs());
    for (label i = 0; i < nMine; ++i)
    {
        const hardSphere::Vector& p = mine[i].position;
        for (const label q : neighbours)
        {
            for (const hardSphere::Vector& s : shiftsTo[q])
            {
                if (nearBox(p + s, lower(q), upper(q), H))
                {
                    nearTo[q].append(i);
                    break;
                }
            }
        }
    }
    List<packedRecords> toProc(Pstream::nProcs());
    for (const label q : neighbours)
    {
        scalarField& near = toProc[q].scalars;
        near.setSize(3*nearTo[q].size());
        forAll(nearTo[q], k)
        {
            const hardSphere::Vector& p = mine[nearTo[q][k]].position;
            near[3*k] = p.x(); near[3*k + 1] = p.y(); near[3*k + 2] = p.z();
        }
        if (near.size()) toProc[q].labels.setSize(1, 0);
    }
    const List<packedRecords> theirs = exchangeRecords(toProc, bytes);

    // Mine (of those near its box) that one of theirs is within H of: to
    // them
    List<labelList> result(Pstream::nProcs());
    for (const label q : neighbours)
    {
        const scalarField& y = theirs[q].scalars;
        if (y.empty()) continue;
        std::vector<hardSphere::Vector> points(y.size()/3);
        for (std::size_t k = 0; k < points.size(); ++k)
        {
            points[k] = hardSphere::Vector(y[3*k], y[3*k + 1], y[3*k + 2]);
        }
        const pointGrid grid(points, H);
        DynamicList<label> send;
        for (const label i : nearTo[q])
        {
            for (const hardSphere::Vector& s : shiftsTo[q])
            {
                const hardSphere::Vector x = mine[i].position + s;
                if (nearBox(x, lower(q), upper(q), H) && grid.near(x, H))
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
    const hardSphere::Box myBox = haloWidth(bodies, dt, h);
    label positionBytes = 0;
    const List<labelList> needs =
        whoNeeds(bodies, myBox, periodic, h.halo, positionBytes);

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
    const std::vector<int>& byIdentity,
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

    std::vector<double> taint;
    tainted = hardSphere::taintedOwnBodies
    (
        log, local, n, [&](int i) { return bodies[i].id; }, byIdentity,
        h.own, owners, dt, taint
    );

    // The farthest an own parcel went: within the halo's allowance? (One
    // without events went its start's path, within it by the halo's width.)
    scalar travel = 0;
    for (int i = 0; i < n; ++i)
    {
        if (!h.own[i] || local.size(i) == 0) continue;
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
