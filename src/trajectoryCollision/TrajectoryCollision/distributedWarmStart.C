/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See distributedWarmStart.H.
\*---------------------------------------------------------------------------*/

#include "distributedWarmStart.H"
#include "Pstream.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

std::vector<hardSphere::BodyId> ownIdentities
(
    const std::vector<hardSphere::Body>& bodies,
    const label nMine
)
{
    std::vector<hardSphere::BodyId> ids(nMine);
    for (label k = 0; k < nMine; ++k)
    {
        ids[k] = bodies[k].id;
    }
    std::sort(ids.begin(), ids.end());
    return ids;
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
        if
        (
            resolver.restingNetworkOf(k) >= 0
         && !std::binary_search(ownBefore_.begin(), ownBefore_.end(), bodies[k].id)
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
    const label nMine
)
{
    ownBefore_ = ownIdentities(bodies, nMine);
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
    ownBefore_.clear();
    ownBefore_.shrink_to_fit();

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
