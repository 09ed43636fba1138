/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryRestart.H.
\*---------------------------------------------------------------------------*/

#include "trajectoryRestart.H"
#include "foamEigen.H"
#include "cloud.H"
#include "vectorList.H"
#include "FixedList.H"
#include "Pstream.H"

#include <algorithm>
#include <map>
#include <tuple>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(trajectoryRestart, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;
    using trajectoryCollisionDetail::packedContact;

    typedef std::tuple<scalar, scalar, scalar> centreKey;

    centreKey keyOf(const hardSphere::Vector& c)
    {
        return centreKey(c.x(), c.y(), c.z());
    }

    //- The identity of contact r's wall face if it is one of own (this
    //  processor's faces, identities start on): by its identity when the
    //  face of that identity has its centre, else by its centre (byCentre
    //  built when first needed); -1 when not found
    label findFace
    (
        const packedContact& r,
        const std::vector<hardSphere::WallFace>& own,
        const label start,
        std::map<centreKey, label>& byCentre
    )
    {
        const centreKey c(r.faceCentre.x(), r.faceCentre.y(), r.faceCentre.z());
        const label local = r.face - start;
        if (local >= 0 && local < label(own.size()) && keyOf(own[local].centre) == c)
        {
            return r.face;
        }
        if (byCentre.empty())
        {
            for (const hardSphere::WallFace& f : own)
            {
                byCentre.emplace(keyOf(f.centre), label(f.id));
            }
        }
        const auto found = byCentre.find(c);
        return found == byCentre.end() ? -1 : found->second;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::trajectoryRestart::trajectoryRestart
(
    const polyMesh& mesh,
    const word& cloudName,
    hardSphere::StepResolver& resolver,
    const localIdentities& local,
    const trajectoryWallFaces& faces
)
:
    regIOobject
    (
        IOobject
        (
            cloudName + "RestingContacts",     // one a cloud on the mesh
            mesh.time().timeName(),
            "uniform"/cloud::prefix/cloudName,
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    resolver_(resolver),
    local_(local),
    faces_(faces)
{
    if (headerOk())
    {
        readData(readStream(typeName));
        close();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryRestart::load()
{
    using namespace trajectoryCollisionDetail;

    List<packedRecords> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = read_;
    allGather(all);
    read_ = packedRecords();

    std::vector<packedContact> records;
    for (const packedRecords& q : all)
    {
        for (label i = 0; i < nRecords<packedContact>(q); ++i)
        {
            records.push_back(unpack<packedContact>(q, i));
        }
    }

    // Each wall face found by its processor (every processor has the
    // same records)
    std::map<centreKey, label> byCentre;
    labelList faceIds(records.size(), label(-1));
    forAll(faceIds, k)
    {
        if (records[k].face >= 0)
        {
            faceIds[k] =
                findFace(records[k], faces_.own(), faces_.myFaceStart(), byCentre);
        }
    }
    Pstream::listCombineGather(faceIds, maxEqOp<label>());
    Pstream::listCombineScatter(faceIds);

    std::vector<hardSphere::CarriedContact> carried;
    label dropped = 0;
    forAll(faceIds, k)
    {
        const packedContact& r = records[k];
        hardSphere::CarriedContact c;
        c.key.first = {r.firstProc, r.firstId};
        c.key.second = {r.secondProc, r.secondId};
        c.key.face = r.face < 0 ? -1 : faceIds[k];
        c.key.image = r.image;
        c.normalImpulse = r.normalImpulse;
        c.tangentImpulse = toEigen(r.tangentImpulse);
        if (r.face >= 0 && c.key.face < 0)
        {
            ++dropped;
            continue;
        }
        carried.push_back(c);
    }
    resolver_.carried().load(carried);
    if (carried.size() || dropped)
    {
        Info<< "    trajectory restart: " << resolver_.carried().size()
            << " resting contacts carried from "
            << fileName(instance()/local()/name()).c_str();
        if (dropped)
        {
            Info<< ", " << dropped << " dropped (wall face not found)";
        }
        Info<< nl;
    }
}


bool Foam::trajectoryRestart::readData(Istream& is)
{
    using namespace trajectoryCollisionDetail;

    const dictionary dict(is);
    const List<FixedList<label, 6>> bodies
    (
        dict.get<List<FixedList<label, 6>>>("bodies")
    );
    const List<FixedList<scalar, 4>> impulses
    (
        dict.get<List<FixedList<scalar, 4>>>("impulses")
    );
    const vectorList centres(dict.get<vectorList>("faceCentres"));
    const label n = centres.size();
    if (bodies.size() != n || impulses.size() != n)
    {
        FatalIOErrorInFunction(dict)
            << "bodies, impulses and faceCentres of " << objectPath()
            << " do not agree: " << bodies.size() << ", " << impulses.size()
            << ", " << n << " contacts" << exit(FatalIOError);
    }
    setSize<packedContact>(read_, n);
    for (label i = 0; i < n; ++i)
    {
        const FixedList<label, 6>& b = bodies[i];
        const FixedList<scalar, 4>& J = impulses[i];
        const packedContact r
        {
            b[0], b[1], b[2], b[3], b[4], b[5],
            J[0], vector(J[1], J[2], J[3]), centres[i]
        };
        pack(r, read_, i);
    }
    return true;
}


bool Foam::trajectoryRestart::writeData(Ostream& os) const
{
    using trajectoryCollisionDetail::toFoam;

    std::vector<hardSphere::BodyId> mine;
    local_(mine);
    std::sort(mine.begin(), mine.end());

    DynamicList<FixedList<label, 6>> bodies;
    DynamicList<FixedList<scalar, 4>> impulses;
    DynamicList<vector> centres;
    const std::vector<hardSphere::WallFace>& held = resolver_.walls();
    for (const hardSphere::CarriedContact& c : resolver_.carried().entries())
    {
        if (!std::binary_search(mine.begin(), mine.end(), c.key.first))
        {
            continue;   // another processor's parcel, or one gone
        }
        const hardSphere::ContactKey& k = c.key;
        const hardSphere::WallFace* face =
            k.wall() ? trajectoryWallFaces::heldFace(held, label(k.face)) : nullptr;
        if (k.wall() && !face)
        {
            continue;   // (not held: not touched in the last step)
        }
        FixedList<label, 6> b;
        b[0] = label(k.first.origin);
        b[1] = label(k.first.index);
        b[2] = label(k.second.origin);
        b[3] = label(k.second.index);
        b[4] = label(k.face);
        b[5] = k.image;
        bodies.append(b);
        FixedList<scalar, 4> J;
        J[0] = c.normalImpulse;
        for (int d = 0; d < 3; ++d) J[d + 1] = c.tangentImpulse[d];
        impulses.append(J);
        centres.append(face ? toFoam(face->centre) : vector(Zero));
    }

    // Every digit of the impulses: the restart's warm start is exact
    const int precision = os.precision(17);
    os  << "// Impulses of the resting contacts carried into the next step"
        << nl << "// (the trajectory collision model's warm start), see"
        << " README: restart" << nl;
    os.writeEntry("contacts", centres.size());
    os.writeEntry("bodies", bodies);
    os.writeEntry("impulses", impulses);
    os.writeEntry("faceCentres", centres);
    os.precision(precision);
    return os.good();
}


// ************************************************************************* //
