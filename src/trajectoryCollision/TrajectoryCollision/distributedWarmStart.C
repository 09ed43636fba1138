/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See distributedWarmStart.H.
\*---------------------------------------------------------------------------*/

#include "distributedWarmStart.H"
#include "Pstream.H"

#include <algorithm>
#include <numeric>

// * * * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::trajectoryCollisionDetail;

//- A parcel that left a processor, as it travels: its identity (its
//  contacts travel beside it as packedCarried)
struct packedLeaver
{
    hardSphere::BodyId id;

    template<class Record, class Visitor>
    static void visit(Record& r, Visitor& v)
    {
        v(r.id.origin);
        v(r.id.index);
    }
};

//- Is x in box, grown by a relative margin for the round-off of the
//  tracked position against the core's end position?
bool inBox(const hardSphere::Vector& x, const hardSphere::Box& box)
{
    if ((box.upper.array() < box.lower.array()).any()) return false;   // empty
    hardSphere::Box grown = box;
    grown.grow(1e-9*(1 + (box.upper - box.lower).norm()));
    return (x.array() >= grown.lower.array()).all()
        && (x.array() <= grown.upper.array()).all();
}

} // End anonymous namespace



// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::trajectoryCollisionDetail::distributedWarmStart::startsHere
(
    const hardSphere::StepResolver& resolver,
    const std::vector<hardSphere::Body>& bodies,
    const label nMine
) const
{
    if (whole_)
    {
        return true;
    }
    for (label k = 0; k < nMine; ++k)
    {
        const hardSphere::BodyId& id = bodies[k].id;
        if
        (
            resolver.restingNetworkOf(k) >= 0
         && !std::binary_search(ownBefore_.begin(), ownBefore_.end(), id)
         && !std::binary_search(arrived_.begin(), arrived_.end(), id)
        )
        {
            return false;
        }
    }
    return true;
}


void Foam::trajectoryCollisionDetail::distributedWarmStart::keepOwn
(
    hardSphere::WarmStartCache& carried,
    const std::vector<hardSphere::Body>& bodies,
    const std::vector<hardSphere::BodyOutcome>& outcomes,
    const label nMine
)
{
    std::vector<label> order(nMine);
    std::iota(order.begin(), order.end(), label(0));
    std::sort
    (
        order.begin(), order.end(),
        [&](label a, label b) { return bodies[a].id < bodies[b].id; }
    );
    ownBefore_.resize(nMine);
    endBefore_.resize(nMine);
    for (label k = 0; k < nMine; ++k)
    {
        const label i = order[k];
        ownBefore_[k] = bodies[i].id;
        endBefore_[k] = bodies[i].position + outcomes[i].displacement;
    }
    arrived_.clear();
    whole_ = false;
    const auto own = [this](const hardSphere::BodyId& id)
    {
        return std::binary_search(ownBefore_.begin(), ownBefore_.end(), id);
    };
    carried.keepOnly([&](const hardSphere::ContactKey& key)
    {
        return own(key.first) || (!key.wall() && own(key.second));
    });
}


void Foam::trajectoryCollisionDetail::distributedWarmStart::forward
(
    hardSphere::WarmStartCache& carried,
    const std::vector<hardSphere::Body>& bodies,
    const label nMine,
    const std::vector<hardSphere::Box>& boxes
)
{
    if (whole_)
    {
        return;
    }
    // The parcels of the last step no longer own here, and their contacts
    std::vector<hardSphere::BodyId> own(nMine);
    for (label k = 0; k < nMine; ++k)
    {
        own[k] = bodies[k].id;
    }
    std::sort(own.begin(), own.end());
    std::vector<label> left;
    for (label k = 0; k < label(ownBefore_.size()); ++k)
    {
        if (!std::binary_search(own.begin(), own.end(), ownBefore_[k]))
        {
            left.push_back(k);
        }
    }
    std::vector<hardSphere::CarriedContact> theirContacts;
    if (!left.empty())
    {
        for (const hardSphere::CarriedContact& c : carried.entries())
        {
            const auto gone = [&](const hardSphere::BodyId& id)
            {
                return id.valid()
                    && !std::binary_search(own.begin(), own.end(), id)
                    && std::binary_search(ownBefore_.begin(), ownBefore_.end(), id);
            };
            if (gone(c.key.first) || (!c.key.wall() && gone(c.key.second)))
            {
                theirContacts.push_back(c);
            }
        }
    }

    // Each to the processors whose box holds its end position
    const label nProcs = Pstream::nProcs();
    List<DynamicList<label>> leaversTo(nProcs);
    for (const label k : left)
    {
        for (label q = 0; q < nProcs; ++q)
        {
            if (q != Pstream::myProcNo() && inBox(endBefore_[k], boxes[q]))
            {
                leaversTo[q].append(k);
            }
        }
    }
    List<packedRecords> idsTo(nProcs), contactsTo(nProcs);
    forAll(leaversTo, q)
    {
        const DynamicList<label>& ks = leaversTo[q];
        setSize<packedLeaver>(idsTo[q], ks.size());
        std::vector<hardSphere::BodyId> sent(ks.size());
        forAll(ks, m)
        {
            sent[m] = ownBefore_[ks[m]];
            pack(packedLeaver{sent[m]}, idsTo[q], m);
        }
        std::vector<hardSphere::CarriedContact> mine;
        for (const hardSphere::CarriedContact& c : theirContacts)
        {
            if
            (
                std::binary_search(sent.begin(), sent.end(), c.key.first)
             || (!c.key.wall() && std::binary_search(sent.begin(), sent.end(), c.key.second))
            )
            {
                mine.push_back(c);
            }
        }
        setSize<packedCarried>(contactsTo[q], mine.size());
        for (label m = 0; m < label(mine.size()); ++m)
        {
            pack(packedCarried{mine[m]}, contactsTo[q], m);
        }
    }
    label bytes = 0;
    const List<packedRecords> ids = exchangeRecords(idsTo, bytes);
    const List<packedRecords> contacts = exchangeRecords(contactsTo, bytes);

    // Those own here now arrived with all their contacts
    std::vector<hardSphere::CarriedContact> arriving;
    forAll(ids, q)
    {
        for (label m = 0; m < nRecords<packedLeaver>(ids[q]); ++m)
        {
            const hardSphere::BodyId id = unpack<packedLeaver>(ids[q], m).id;
            if (std::binary_search(own.begin(), own.end(), id))
            {
                arrived_.push_back(id);
            }
        }
        for (label m = 0; m < nRecords<packedCarried>(contacts[q]); ++m)
        {
            arriving.push_back(unpack<packedCarried>(contacts[q], m).contact);
        }
    }
    std::sort(arrived_.begin(), arrived_.end());
    const auto arrivedHere = [this](const hardSphere::BodyId& id)
    {
        return std::binary_search(arrived_.begin(), arrived_.end(), id);
    };
    std::vector<hardSphere::CarriedContact> kept;
    for (const hardSphere::CarriedContact& c : arriving)
    {
        if (arrivedHere(c.key.first) || (!c.key.wall() && arrivedHere(c.key.second)))
        {
            kept.push_back(c);
        }
    }
    carried.add(kept);
}


void Foam::trajectoryCollisionDetail::distributedWarmStart::gather
(
    hardSphere::WarmStartCache& carried
)
{
    if (whole_)
    {
        return;
    }
    whole_ = true;
    ownBefore_ = std::vector<hardSphere::BodyId>();
    endBefore_ = std::vector<hardSphere::Vector>();
    arrived_.clear();

    exchangeTime timing;
    const std::vector<hardSphere::CarriedContact> mine = carried.entries();
    List<packedRecords> all(Pstream::nProcs());
    packedRecords& packed = all[Pstream::myProcNo()];
    setSize<packedCarried>(packed, mine.size());
    for (label k = 0; k < label(mine.size()); ++k)
    {
        pack(packedCarried{mine[k]}, packed, k);
    }
    allGather(all);

    std::vector<hardSphere::CarriedContact> theirs;
    forAll(all, proc)
    {
        if (proc == Pstream::myProcNo())
        {
            continue;
        }
        for (label k = 0; k < nRecords<packedCarried>(all[proc]); ++k)
        {
            theirs.push_back(unpack<packedCarried>(all[proc], k).contact);
        }
    }
    carried.add(theirs);
}


// ************************************************************************* //
