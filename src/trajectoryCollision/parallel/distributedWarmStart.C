/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See distributedWarmStart.H.
\*---------------------------------------------------------------------------*/

#include "distributedWarmStart.H"
#include "haloExchange.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::trajectoryCollisionDetail;

bool among(const std::vector<hardSphere::BodyId>& sorted, const hardSphere::BodyId& id)
{
    return std::binary_search(sorted.begin(), sorted.end(), id);
}

//- Does the contact of key involve one of the (sorted) ids?
bool involves(const hardSphere::ContactKey& key, const std::vector<hardSphere::BodyId>& ids)
{
    return among(ids, key.first) || (!key.wall() && among(ids, key.second));
}

bool involves(const hardSphere::CarriedContact& c, const std::vector<hardSphere::BodyId>& ids)
{
    return involves(c.key, ids);
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class EndOf>
void Foam::trajectoryCollisionDetail::distributedWarmStart::remember
(
    const std::vector<hardSphere::Body>& bodies,
    std::vector<label>& resting,
    const EndOf& endOf
)
{
    std::sort
    (
        resting.begin(), resting.end(),
        [&](label a, label b) { return bodies[a].id < bodies[b].id; }
    );
    resting_.resize(resting.size());
    end_.resize(resting.size());
    for (label m = 0; m < label(resting.size()); ++m)
    {
        resting_[m] = bodies[resting[m]].id;
        end_[m] = endOf(resting[m]);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryCollisionDetail::distributedWarmStart::keepOwn
(
    hardSphere::WarmStartCache& carried,
    const hardSphere::StepResolver& resolver,
    const std::vector<hardSphere::Body>& bodies,
    const std::vector<hardSphere::BodyOutcome>& outcomes,
    const label nMine
)
{
    std::vector<label> inNetworks;
    for (label k = 0; k < nMine; ++k)
    {
        if (resolver.restingNetworkOf(k) >= 0)
        {
            inNetworks.push_back(k);
        }
    }
    remember(bodies, inNetworks, [&](label k)
    {
        return hardSphere::Vector(bodies[k].position + outcomes[k].displacement);
    });
    whole_ = false;
    complete_ = true;
    // (the step's contacts are those of its networks: of own parcels, or
    // of copies only)
    carried.keepOnly([this](const hardSphere::ContactKey& key)
    {
        return involves(key, resting_);
    });
}


std::vector<Foam::label>
Foam::trajectoryCollisionDetail::distributedWarmStart::leftHere
(
    const std::vector<hardSphere::Body>& bodies,
    const label nMine
) const
{
    std::vector<char> present(resting_.size(), 0);
    if (!resting_.empty())
    {
        for (label k = 0; k < nMine; ++k)
        {
            const auto at =
                std::lower_bound(resting_.begin(), resting_.end(), bodies[k].id);
            if (at != resting_.end() && *at == bodies[k].id)
            {
                present[at - resting_.begin()] = 1;
            }
        }
    }
    std::vector<label> left;
    for (label m = 0; m < label(present.size()); ++m)
    {
        if (!present[m]) left.push_back(m);
    }
    return left;
}


void Foam::trajectoryCollisionDetail::distributedWarmStart::address
(
    const std::vector<label>& left,
    const hardSphere::WarmStartCache& carried,
    const std::vector<hardSphere::Box>& boxes,
    const scalar H,
    List<std::vector<packedIdentity>>& idsTo,
    List<std::vector<packedCarried>>& contactsTo
) const
{
    const label nProcs = Pstream::nProcs();
    std::vector<hardSphere::BodyId> leavers;
    for (const label m : left) leavers.push_back(resting_[m]);
    std::vector<hardSphere::CarriedContact> theirs;
    carried.forEach([&](const hardSphere::CarriedContact& c)
    {
        if (involves(c, leavers)) theirs.push_back(c);
    });
    std::sort
    (
        theirs.begin(), theirs.end(),
        [](const hardSphere::CarriedContact& a, const hardSphere::CarriedContact& b)
        { return a.key < b.key; }
    );
    List<std::vector<hardSphere::BodyId>> sentTo(nProcs);
    for (const label m : left)
    {
        for (label q = 0; q < nProcs; ++q)
        {
            if (q != Pstream::myProcNo() && nearBox(end_[m], boxes[q], H))
            {
                sentTo[q].push_back(resting_[m]);   // (in order)
            }
        }
    }
    forAll(sentTo, q)
    {
        const std::vector<hardSphere::BodyId>& sent = sentTo[q];
        if (sent.empty()) continue;
        for (const hardSphere::BodyId& id : sent) idsTo[q].push_back({id});
        for (const hardSphere::CarriedContact& c : theirs)
        {
            if (involves(c, sent)) contactsTo[q].push_back({c});
        }
    }
}


void Foam::trajectoryCollisionDetail::distributedWarmStart::forward
(
    hardSphere::WarmStartCache& carried,
    const std::vector<hardSphere::Body>& bodies,
    const label nMine,
    const std::vector<hardSphere::Box>& boxes,
    const scalar H
)
{
    if (whole_)
    {
        return;
    }
    // The resting parcels of the last step that are no longer own here
    const std::vector<label> left = leftHere(bodies, nMine);
    label anyLeft = left.size();
    {
        exchangeTime timing;
        reduce(anyLeft, sumOp<label>());
    }
    if (anyLeft == 0)
    {
        complete_ = true;
        return;     // (no exchange: the common step)
    }

    // Each, with its contacts, to the processors whose box (grown by H)
    // holds its end position (the leavers' contacts in the order of their
    // keys: the same records whatever the hash table's order)
    const label nProcs = Pstream::nProcs();
    List<std::vector<packedIdentity>> idsTo(nProcs);
    List<std::vector<packedCarried>> contactsTo(nProcs);
    if (!left.empty())
    {
        address(left, carried, boxes, H, idsTo, contactsTo);
    }
    label bytes = 0;
    const std::vector<packedIdentity> ids = flattened(sendRecords(idsTo, bytes));
    const std::vector<packedCarried> contacts = flattened(sendRecords(contactsTo, bytes));

    // Those own here now are taken, with their contacts
    std::vector<hardSphere::BodyId> offered;
    for (const packedIdentity& p : ids) offered.push_back(p.id);
    std::sort(offered.begin(), offered.end());
    std::vector<hardSphere::BodyId> taken;
    if (!offered.empty())
    {
        for (label k = 0; k < nMine; ++k)
        {
            if (among(offered, bodies[k].id)) taken.push_back(bodies[k].id);
        }
    }
    std::sort(taken.begin(), taken.end());
    std::vector<hardSphere::CarriedContact> arriving;
    for (const packedCarried& p : contacts)
    {
        if (involves(p.contact, taken)) arriving.push_back(p.contact);
    }
    carried.add(arriving);

    // Every leaver taken once (else the step goes replicated)
    label nTaken = taken.size();
    {
        exchangeTime timing;
        reduce(nTaken, sumOp<label>());
    }
    complete_ = nTaken == anyLeft;
}


void Foam::trajectoryCollisionDetail::distributedWarmStart::restarted
(
    const hardSphere::WarmStartCache& carried,
    const std::vector<hardSphere::Body>& bodies,
    const label nMine
)
{
    if (!Pstream::parRun())
    {
        return;     // (serially, the one processor holds every contact)
    }
    std::vector<hardSphere::BodyId> involved;
    carried.forEach([&involved](const hardSphere::CarriedContact& c)
    {
        involved.push_back(c.key.first);
        if (!c.key.wall()) involved.push_back(c.key.second);
    });
    std::sort(involved.begin(), involved.end());
    std::vector<label> inContacts;
    for (label k = 0; k < nMine; ++k)
    {
        if (among(involved, bodies[k].id)) inContacts.push_back(k);
    }
    remember(bodies, inContacts, [&](label k) { return bodies[k].position; });
    whole_ = false;
    complete_ = true;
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
    complete_ = true;
    resting_ = std::vector<hardSphere::BodyId>();
    end_ = std::vector<hardSphere::Vector>();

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
