/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryRestart.H.

  The contacts read at a restart routed to the processors of their parcels
  (trajectoryRestart::load): through directories (the processor of a
  parcel identity's hash, of a wall face centre's hash), whatever the
  decomposition was at the write.
\*---------------------------------------------------------------------------*/

#include "trajectoryRestart.H"
#include "foamEigen.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <algorithm>
#include <cstring>
#include <map>
#include <tuple>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;
    using namespace Foam::trajectoryCollisionDetail;

    typedef std::tuple<scalar, scalar, scalar> centreKey;

    centreKey keyOf(const hardSphere::Vector& c)
    {
        return centreKey(c.x(), c.y(), c.z());
    }

    //- The processor that collects what concerns a parcel (a directory:
    //  the same on every processor, whatever the decomposition)
    label directoryOf(const hardSphere::BodyId& id)
    {
        typedef hardSphere::ContactKeyHash h;
        return label
        (
            h::mix(h::mix(0, std::uint64_t(id.origin)), std::uint64_t(id.index))
          % std::uint64_t(Pstream::nProcs())
        );
    }

    //- The processor that collects what concerns a wall face's centre
    label directoryOf(const centreKey& c)
    {
        typedef hardSphere::ContactKeyHash h;
        std::uint64_t hash = 0;
        for (const scalar x : {std::get<0>(c), std::get<1>(c), std::get<2>(c)})
        {
            std::uint64_t bits = 0;
            if (x != 0)     // (-0 and 0 are the same centre)
            {
                std::memcpy(&bits, &x, sizeof bits);
            }
            hash = h::mix(hash, bits);
        }
        return label(hash % std::uint64_t(Pstream::nProcs()));
    }

    //- A wall face as it travels to the directory of its centre
    struct packedFace
    {
        label id;
        vector centre;

        template<class Record, class Visitor>
        static void visit(Record& r, Visitor& v)
        {
            v(r.id); v(r.centre);
        }
    };

    //- A contact as it travels to the directory of one of its parcels
    //  (role 0: its first, 1: its second)
    struct routedContact
    {
        restartContact record;
        label role;

        template<class Record, class Visitor>
        static void visit(Record& r, Visitor& v)
        {
            restartContact::visit(r.record, v);
            v(r.role);
        }
    };

    const hardSphere::ContactKey& keyOf(const restartContact& r)
    {
        return r.contact.key;
    }

    //- Records to their processors (sendRecords), the bytes not counted
    template<class Record>
    List<std::vector<Record>> route(const List<std::vector<Record>>& to)
    {
        label bytes = 0;
        return sendRecords(to, bytes);
    }

    //- The wall contacts (each on the directory of its face's centre) with
    //  their faces' identities on this mesh: the face of the contact's
    //  identity if it has the contact's centre, else the lowest of those
    //  with that centre (another decomposition numbers the faces
    //  otherwise); dropped when no face has it
    std::vector<restartContact> locatedWalls
    (
        const std::vector<restartContact>& walls,
        const std::vector<hardSphere::WallFace>& own,
        label& dropped
    )
    {
        List<std::vector<restartContact>> contactsTo(Pstream::nProcs());
        for (const restartContact& r : walls)
        {
            contactsTo[directoryOf(keyOf(toEigen(r.faceCentre)))].push_back(r);
        }
        List<std::vector<packedFace>> facesTo(Pstream::nProcs());
        for (const hardSphere::WallFace& f : own)
        {
            facesTo[directoryOf(keyOf(f.centre))].push_back
            (
                {label(f.id), toFoam(f.centre)}
            );
        }
        std::map<centreKey, std::vector<label>> byCentre;
        for (const packedFace& f : flattened(route(facesTo)))
        {
            byCentre[keyOf(toEigen(f.centre))].push_back(f.id);
        }
        std::vector<restartContact> located;
        for (restartContact r : flattened(route(contactsTo)))
        {
            const auto found = byCentre.find(keyOf(toEigen(r.faceCentre)));
            if (found == byCentre.end())
            {
                ++dropped;
                continue;
            }
            const std::vector<label>& ids = found->second;
            std::int64_t& face = r.contact.key.face;
            if (std::find(ids.begin(), ids.end(), face) == ids.end())
            {
                face = *std::min_element(ids.begin(), ids.end());
            }
            located.push_back(r);
        }
        return located;
    }

    //- The contacts read, the wall contacts' faces found on this mesh
    //  (dropped: those whose face is not found)
    std::vector<restartContact> locatedContacts
    (
        const packedRecords& read,
        const std::vector<hardSphere::WallFace>& own,
        label& dropped
    )
    {
        std::vector<restartContact> located, walls;
        for (label i = 0; i < nRecords<restartContact>(read); ++i)
        {
            const restartContact r = unpack<restartContact>(read, i);
            (r.contact.key.wall() ? walls : located).push_back(r);
        }
        label anyWalls = walls.size();
        reduce(anyWalls, sumOp<label>());
        if (anyWalls)
        {
            const std::vector<restartContact> w =
                locatedWalls(walls, own, dropped);
            located.insert(located.end(), w.begin(), w.end());
        }
        return located;
    }

    //- The directory's look-up: where each parcel registered with it is
    class parcelDirectory
    {
        std::vector<std::pair<hardSphere::BodyId, label>> where_;

    public:
        //- The identities registered, by the processor that sent them
        explicit parcelDirectory
        (
            const List<std::vector<packedIdentity>>& registered
        )
        {
            forAll(registered, q)
            {
                for (const packedIdentity& p : registered[q])
                {
                    where_.push_back({p.id, q});
                }
            }
            std::sort(where_.begin(), where_.end());
        }

        //- The processor of parcel id (-1: none holds it)
        label processorOf(const hardSphere::BodyId& id) const
        {
            const auto at = std::lower_bound
            (
                where_.begin(), where_.end(), std::make_pair(id, label(-1))
            );
            return at != where_.end() && at->first == id ? at->second : -1;
        }
    };

    //- The directory's work: each contact routed to it (once: decomposePar
    //  copies a serial case's file to every processor, and duplicates are
    //  the same contact) to the processor of its parcel, if any holds it;
    //  counted: the contacts of which it is the first parcel's directory
    List<std::vector<restartContact>> delivered
    (
        const parcelDirectory& directory,
        std::vector<routedContact>& routed,
        label& counted
    )
    {
        const auto before = [](const routedContact& a, const routedContact& b)
        {
            const hardSphere::ContactKey ka = keyOf(a.record), kb = keyOf(b.record);
            return ka < kb || (ka == kb && a.role < b.role);
        };
        std::stable_sort(routed.begin(), routed.end(), before);
        List<std::vector<restartContact>> deliverTo(Pstream::nProcs());
        for (std::size_t i = 0; i < routed.size(); ++i)
        {
            if (i > 0 && !before(routed[i - 1], routed[i]))
            {
                continue;   // (a duplicate)
            }
            const routedContact& r = routed[i];
            const hardSphere::ContactKey& k = keyOf(r.record);
            counted += r.role == 0;
            const label proc =
                directory.processorOf(r.role == 0 ? k.first : k.second);
            if (proc >= 0)
            {
                deliverTo[proc].push_back(r.record);
            }
        }
        return deliverTo;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryRestart::load
(
    const std::vector<hardSphere::Body>& bodies,
    const label nOwn
)
{
    using namespace trajectoryCollisionDetail;

    loaded_ = true;
    const label nProcs = Pstream::nProcs();

    // The contacts read here, the wall contacts' faces found on this mesh
    label dropped = 0;
    const std::vector<restartContact> located =
        locatedContacts(read_, faces_.own(), dropped);
    read_ = packedRecords();

    // Each parcel registered with its directory, each contact sent to the
    // directories of its parcels
    List<std::vector<packedIdentity>> idsTo(nProcs);
    for (label k = 0; k < nOwn; ++k)
    {
        idsTo[directoryOf(bodies[k].id)].push_back({bodies[k].id});
    }
    List<std::vector<routedContact>> contactsTo(nProcs);
    for (const restartContact& r : located)
    {
        const hardSphere::ContactKey k = keyOf(r);
        contactsTo[directoryOf(k.first)].push_back({r, 0});
        if (!k.wall())
        {
            contactsTo[directoryOf(k.second)].push_back({r, 1});
        }
    }
    const parcelDirectory directory(route(idsTo));
    std::vector<routedContact> routed = flattened(route(contactsTo));
    label counted = 0;
    const List<std::vector<restartContact>> deliverTo =
        delivered(directory, routed, counted);

    // This processor's: the contacts of its parcels (a pair of two of them
    // comes twice)
    std::vector<hardSphere::CarriedContact> carried;
    for (const restartContact& r : flattened(route(deliverTo)))
    {
        carried.push_back(r.contact);
    }
    resolver_.carried().load(carried);     // (by key: a pair once)
    report(counted, dropped);
}


void Foam::trajectoryRestart::report(label counted, label dropped) const
{
    label heldMax = resolver_.carried().size();
    reduce(counted, sumOp<label>());
    reduce(dropped, sumOp<label>());
    reduce(heldMax, maxOp<label>());
    if (counted || dropped)
    {
        Info<< "    trajectory restart: " << counted
            << " resting contacts carried from "
            << fileName(instance()/local()/name()).c_str();
        if (Pstream::parRun())
        {
            Info<< " (at most " << heldMax << " held by one processor)";
        }
        if (dropped)
        {
            Info<< ", " << dropped << " dropped (wall face not found)";
        }
        Info<< nl;
    }
}


// ************************************************************************* //
