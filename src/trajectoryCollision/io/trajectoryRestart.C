/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryRestart.H.

  The restart file: read (checked) and written; the contacts read are
  routed to their parcels' processors by restartRouting.C.
\*---------------------------------------------------------------------------*/

#include "trajectoryRestart.H"
#include "foamEigen.H"
#include "cloud.H"
#include "vectorList.H"
#include "FixedList.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(trajectoryRestart, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;
    using namespace Foam::trajectoryCollisionDetail;

    //- A contact of the file: its line of bodies, of impulses, its centre
    restartContact recordOf
    (
        const FixedList<label, 6>& b,
        const FixedList<scalar, 4>& J,
        const vector& centre
    )
    {
        restartContact r;
        hardSphere::ContactKey& k = r.contact.key;
        k.first = {b[0], b[1]};
        k.second = {b[2], b[3]};
        k.face = b[4];
        k.image = int(b[5]);
        r.contact.normalImpulse = J[0];
        r.contact.tangentImpulse = hardSphere::Vector(J[1], J[2], J[3]);
        r.faceCentre = centre;
        return r;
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
    const label contacts = dict.get<label>("contacts");
    if (bodies.size() != n || impulses.size() != n || contacts != n)
    {
        FatalIOErrorInFunction(dict)
            << "contacts, bodies, impulses and faceCentres of " << objectPath()
            << " do not agree: " << contacts << ", " << bodies.size() << ", "
            << impulses.size() << ", " << n << " contacts." << nl
            << "    The file is written by the trajectory collision model"
            << " with every time; remove it to restart without the carried"
            << " resting impulses" << exit(FatalIOError);
    }
    for (label i = 0; i < n; ++i)
    {
        const FixedList<scalar, 4>& J = impulses[i];
        const bool finite =
            std::isfinite(J[0]) && std::isfinite(J[1]) && std::isfinite(J[2])
         && std::isfinite(J[3]) && J[0] >= 0
         && std::isfinite(centres[i].x()) && std::isfinite(centres[i].y())
         && std::isfinite(centres[i].z());
        if (!finite)
        {
            FatalIOErrorInFunction(dict)
                << "contact " << i << " of " << objectPath() << ": impulses "
                << J << ", faceCentre " << centres[i] << nl
                << "    The impulses must be finite, the normal one >= 0;"
                << " remove the file to restart without the carried resting"
                << " impulses" << exit(FatalIOError);
        }
    }
    setSize<restartContact>(read_, n);
    for (label i = 0; i < n; ++i)
    {
        pack(recordOf(bodies[i], impulses[i], centres[i]), read_, i);
    }
    return true;
}


std::vector<Foam::trajectoryCollisionDetail::restartContact>
Foam::trajectoryRestart::written() const
{
    using namespace trajectoryCollisionDetail;

    std::vector<restartContact> records;
    if (!loaded_)
    {
        // Written before the first step (no step has taken them): as read
        for (label i = 0; i < nRecords<restartContact>(read_); ++i)
        {
            records.push_back(unpack<restartContact>(read_, i));
        }
        return records;
    }
    std::vector<hardSphere::BodyId> mine;
    local_(mine);
    std::sort(mine.begin(), mine.end());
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
        records.push_back
        ({
            c, face ? toFoam(face->centre) : vector(Zero)
        });
    }
    return records;
}


bool Foam::trajectoryRestart::writeData(Ostream& os) const
{
    using namespace trajectoryCollisionDetail;

    DynamicList<FixedList<label, 6>> bodies;
    DynamicList<FixedList<scalar, 4>> impulses;
    DynamicList<vector> centres;
    for (const restartContact& r : written())
    {
        const hardSphere::ContactKey& k = r.contact.key;
        bodies.append
        ({
            label(k.first.origin), label(k.first.index),
            label(k.second.origin), label(k.second.index),
            label(k.face), label(k.image)
        });
        const hardSphere::Vector& Jt = r.contact.tangentImpulse;
        impulses.append({r.contact.normalImpulse, Jt.x(), Jt.y(), Jt.z()});
        centres.append(r.faceCentre);
    }

    // Every digit of the impulses: the restart's warm start is exact
    const int precision = os.precision(17);
    os  << "// Impulses of the resting contacts carried into the next step"
        << nl << "// (the trajectory collision model's warm start), see"
        << " doc/reference.md, Restart files" << nl;
    os.writeEntry("contacts", centres.size());
    os.writeEntry("bodies", bodies);
    os.writeEntry("impulses", impulses);
    os.writeEntry("faceCentres", centres);
    os.precision(precision);
    return os.good();
}

#if OPENFOAM >= 2006
bool Foam::trajectoryRestart::writeObject
(
    IOstreamOption streamOpt,
    const bool writeOnProc
) const
{
    streamOpt.format(IOstream::ASCII);
    streamOpt.compression(IOstream::UNCOMPRESSED);
    return regIOobject::writeObject(streamOpt, writeOnProc);
}
#else
bool Foam::trajectoryRestart::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber ver,
    IOstream::compressionType,
    const bool valid
) const
{
    return regIOobject::writeObject
    (
        IOstream::ASCII, ver, IOstream::UNCOMPRESSED, valid
    );
}
#endif


// ************************************************************************* //
