/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryCollision.H.

\*---------------------------------------------------------------------------*/

#include "tetTriangles.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryCollisionDetail::tetTriangles::build(const polyMesh& mesh)
{
    const faceList& faces = mesh.faces();
    const labelList& base = mesh.tetBasePtIs();
    start_.setSize(faces.size() + 1);
    label size = 0;
    forAll(faces, facei)
    {
        start_[facei] = size;
        size += faces[facei].size() + 1;
    }
    start_[faces.size()] = size;
    points_.setSize(size);
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const label b = max(base[facei], label(0));
        label* p = points_.data() + start_[facei];
        forAll(f, m)
        {
            p[m] = f[(b + m) % f.size()];
        }
        p[f.size()] = f[b];
    }
    owner_ = &mesh.faceOwner();
    mesh_ = &mesh;
}


// ************************************************************************* //
