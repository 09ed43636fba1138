/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryWallFaces.H.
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
    myFaces_()
{}


Foam::trajectoryWallFaces::trajectoryWallFaces
(
    const fvMesh& mesh,
    const List<Pair<label>>& wallPatches,
    hardSphere::StepResolver& resolver
)
:
    myFaceStart_(0),
    myFaces_()
{
    const pointField& points = mesh.points();

    // This processor's faces, packed: points, sizes, normals, law of each
    DynamicList<point> facePoints;
    DynamicList<label> faceSizes;
    DynamicList<vector> normals;
    DynamicList<label> laws;

    for (const Pair<label>& wp : wallPatches)
    {
        const polyPatch& pp = mesh.boundaryMesh()[wp.first()];
        forAll(pp, i)
        {
            const face& f = pp[i];
            // OpenFOAM orders boundary faces with the area vector pointing
            // out of the domain; reversed, they are counter-clockwise seen
            // from inside, as the core expects
            forAllReverse(f, k)
            {
                facePoints.append(points[f[k]]);
            }
            faceSizes.append(f.size());
            normals.append(-normalised(pp.faceAreas()[i]));
            laws.append(wp.second());
            myFaces_.append(Pair<label>(wp.first(), i));
        }
    }

    resolver.setWalls(gather(facePoints, faceSizes, normals, laws));
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::vector<::hardSphere::WallFace> Foam::trajectoryWallFaces::gather
(
    const UList<point>& facePoints,
    const UList<label>& faceSizes,
    const UList<vector>& normals,
    const UList<label>& laws
)
{
    using trajectoryCollisionDetail::toEigen;

    // All processors see all wall faces: gather and scatter
    List<pointField> allPoints(Pstream::nProcs());
    List<labelList> allSizes(Pstream::nProcs());
    List<vectorField> allNormals(Pstream::nProcs());
    List<labelList> allLaws(Pstream::nProcs());
    allPoints[Pstream::myProcNo()] = facePoints;
    allSizes[Pstream::myProcNo()] = faceSizes;
    allNormals[Pstream::myProcNo()] = normals;
    allLaws[Pstream::myProcNo()] = laws;
    Pstream::gatherList(allPoints);
    Pstream::scatterList(allPoints);
    Pstream::gatherList(allSizes);
    Pstream::scatterList(allSizes);
    Pstream::gatherList(allNormals);
    Pstream::scatterList(allNormals);
    Pstream::gatherList(allLaws);
    Pstream::scatterList(allLaws);

    faceStarts_.setSize(Pstream::nProcs() + 1, 0);
    forAll(allSizes, proci)
    {
        faceStarts_[proci + 1] = faceStarts_[proci] + allSizes[proci].size();
    }
    myFaceStart_ = faceStarts_[Pstream::myProcNo()];

    std::vector<hardSphere::WallFace> faces;
    forAll(allSizes, proci)
    {
        label start = 0;
        forAll(allSizes[proci], facei)
        {
            std::vector<hardSphere::Vector> polygon;
            for (label k = 0; k < allSizes[proci][facei]; ++k)
            {
                polygon.push_back(toEigen(allPoints[proci][start + k]));
            }
            start += allSizes[proci][facei];
            faces.push_back
            (
                hardSphere::makeWallFace
                (
                    polygon,
                    toEigen(allNormals[proci][facei]),
                    allLaws[proci][facei]
                )
            );
        }
    }
    return faces;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::trajectoryWallFaces::handled(const polyPatch& pp)
{
    return
        isA<wallPolyPatch>(pp)
     || isA<symmetryPolyPatch>(pp)
     || isA<symmetryPlanePolyPatch>(pp);
}


// ************************************************************************* //
