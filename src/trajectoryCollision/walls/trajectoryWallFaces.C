/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryWallFaces.H.

  The wall faces read from the mesh and numbered over the processors, the
  core's faces made of them (errors naming the face), and the look-ups of
  held faces; the region of faces a processor holds: wallFaceRegion.C.
\*---------------------------------------------------------------------------*/

#include "trajectoryWallFaces.H"
#include "foamEigen.H"
#include "wallPolyPatch.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::trajectoryWallFaces::trajectoryWallFaces()
:
    myFaceStart_(0),
    faceStarts_(2, Zero),
    myFaces_(),
    oversized_(0),
    holdsAll_(true),
    held_(0)
{}


Foam::trajectoryWallFaces::trajectoryWallFaces
(
    const fvMesh& mesh,
    const List<Pair<label>>& wallPatches,
    hardSphere::StepResolver& resolver
)
:
    myFaceStart_(0),
    myFaces_(),
    oversized_(0),
    holdsAll_(!Pstream::parRun()),
    held_(0)
{
    readOwnFaces(mesh, wallPatches);
    numberFaces();

    if (holdsAll_)
    {
        held_ = own_.size();
        setWalls(resolver, own_);
        resolver.setWallRegion(nullptr);
    }
    else
    {
        resolver.setWalls({});
        resolver.setWallRegion(&region_);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::trajectoryWallFaces::readOwnFaces
(
    const fvMesh& mesh,
    const List<Pair<label>>& wallPatches
)
{
    using trajectoryCollisionDetail::toEigen;
    const pointField& points = mesh.points();

    for (const Pair<label>& wp : wallPatches)
    {
        const polyPatch& pp = mesh.boundaryMesh()[wp.first()];
        forAll(pp, i)
        {
            const face& f = pp[i];
            // OpenFOAM orders boundary faces with the area vector pointing
            // out of the domain; reversed, they are counter-clockwise seen
            // from inside, as the core expects
            std::vector<hardSphere::Vector> polygon;
            hardSphere::Box box;
            forAllReverse(f, k)
            {
                polygon.push_back(toEigen(points[f[k]]));
                box.include(polygon.back());
            }
            own_.push_back(wallFaceOf(pp, i, polygon, wp.second()));
            ownBoxes_.push_back(box);
            myFaces_.append(Pair<label>(wp.first(), i));
        }
    }
}


void Foam::trajectoryWallFaces::numberFaces()
{
    using namespace trajectoryCollisionDetail;

    // Identities: the processors' faces numbered in processor order (one
    // count and one box per processor travel)
    labelList counts(Pstream::nProcs(), Zero);
    counts[Pstream::myProcNo()] = own_.size();
    Pstream::gatherList(counts);
    Pstream::scatterList(counts);
    faceStarts_.setSize(Pstream::nProcs() + 1, Zero);
    forAll(counts, proci)
    {
        faceStarts_[proci + 1] = faceStarts_[proci] + counts[proci];
    }
    myFaceStart_ = faceStarts_[Pstream::myProcNo()];
    hardSphere::Box mine;
    for (std::size_t f = 0; f < own_.size(); ++f)
    {
        own_[f].id = myFaceStart_ + label(f);
        mine.include(ownBoxes_[f]);
    }

    List<packedBox> boxes(Pstream::nProcs());
    boxes[Pstream::myProcNo()] = pack(mine);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    for (const packedBox& b : boxes)
    {
        processorBoxes_.push_back(unpackBox(b));
    }
}


::hardSphere::WallFace Foam::trajectoryWallFaces::wallFaceOf
(
    const polyPatch& pp,
    const label i,
    const std::vector<hardSphere::Vector>& polygon,
    const label law
)
{
    // A face the sphere surface cannot meet (no area, so no normal) stops
    // the run where it is found, naming it (FatalError ends every rank)
    const vector& Sf = pp.faceAreas()[i];
    if (!(mag(Sf) > VSMALL))
    {
        const string where =
            Pstream::parRun()
          ? " on processor " + Foam::name(Pstream::myProcNo())
          : "";
        FatalErrorInFunction
            << "Wall face " << i << " of patch " << pp.name() << where.c_str()
            << " (mesh face " << pp.start() + i << ", centre "
            << pp.faceCentres()[i] << ") has zero area: the trajectory"
            << " collision model cannot find where a sphere meets it." << nl
            << "    Repair the mesh (checkMesh lists such faces) or leave"
            << " patch " << pp.name() << " out of trajectoryCoeffs.walls"
            << exit(FatalError);
    }
    try
    {
        hardSphere::WallFace face = hardSphere::makeWallFace
        (
            polygon, trajectoryCollisionDetail::toEigen(-Sf/mag(Sf)), law
        );
        hardSphere::requireUnit(face.normal, "wall face normal");
        return face;
    }
    catch (const hardSphere::InputError& err)
    {
        FatalErrorInFunction
            << "Wall face " << i << " of patch " << pp.name()
            << " (mesh face " << pp.start() + i << ", centre "
            << pp.faceCentres()[i] << "): " << err.what() << exit(FatalError);
    }
    return hardSphere::WallFace();
}


void Foam::trajectoryWallFaces::setWalls
(
    hardSphere::StepResolver& resolver,
    std::vector<hardSphere::WallFace> faces
)
{
    try
    {
        resolver.setWalls(std::move(faces));
    }
    catch (const hardSphere::InputError& err)
    {
        FatalErrorInFunction
            << "trajectory collision model, wall faces: " << err.what()
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const hardSphere::WallFace* Foam::trajectoryWallFaces::heldFace
(
    const std::vector<hardSphere::WallFace>& heldFaces,
    const label id
)
{
    const auto found = std::lower_bound
    (
        heldFaces.begin(), heldFaces.end(), id,
        [](const hardSphere::WallFace& f, const label i)
        {
            return f.id < i;
        }
    );
    return found != heldFaces.end() && found->id == id ? &*found : nullptr;
}


bool Foam::trajectoryWallFaces::handled(const polyPatch& pp)
{
    return
        isA<wallPolyPatch>(pp)
     || isA<symmetryPolyPatch>(pp)
     || isA<symmetryPlanePolyPatch>(pp);
}


// ************************************************************************* //
