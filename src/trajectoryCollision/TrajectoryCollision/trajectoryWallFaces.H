/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryCollision.H.

Class
    Foam::trajectoryWallFaces

Description
    The wall faces the model's spheres hit: the faces of the patches of the
    walls entries (wall, symmetry and symmetryPlane patches) of all
    processors, as the physics core's hardSphere::WallFace list (every
    processor resolves the whole step, so every processor holds every
    face), and where this processor's own faces stand in that list (for
    the erosion fields, which are boundary values of its own patches).

SourceFiles
    trajectoryWallFaces.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryWallFaces_H
#define trajectoryWallFaces_H

#include "fvMesh.H"
#include "Pair.H"
#include "stepResolver.hpp"

#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class trajectoryWallFaces Declaration
\*---------------------------------------------------------------------------*/

class trajectoryWallFaces
{
    // Private data

        //- Index of this processor's first face in the global list
        label myFaceStart_;

        //- Index of each processor's first face (and, last, the total)
        labelList faceStarts_;

        //- (patch, patch face) of each of this processor's faces
        List<Pair<label>> myFaces_;


    // Private Member Functions

        //- The global list, from every processor's faces (in processor
        //  order), and myFaceStart_
        std::vector<hardSphere::WallFace> gather
        (
            const UList<point>& facePoints,
            const UList<label>& faceSizes,
            const UList<vector>& normals,
            const UList<label>& laws
        );


public:

    // Constructors

        //- Empty: no faces
        trajectoryWallFaces();

        //- The faces of wallPatches ((patch, law index) pairs) of all
        //  processors, handed to resolver
        trajectoryWallFaces
        (
            const fvMesh& mesh,
            const List<Pair<label>>& wallPatches,
            hardSphere::StepResolver& resolver
        );


    // Member Functions

        //- Can the model handle the faces of this patch: a wall, or a
        //  symmetry plane (the sphere surface bounces off it with its walls
        //  entry's law)?
        static bool handled(const polyPatch& pp);

        //- The processor whose face this face of the global list is
        label processorOf(const label globalFace) const
        {
            return label
            (
                std::upper_bound(faceStarts_.begin(), faceStarts_.end(), globalFace)
              - faceStarts_.begin()
            ) - 1;
        }

        //- (patch, patch face) of a face of the global list, or nullptr if
        //  it is another processor's
        const Pair<label>* localFace(const label globalFace) const
        {
            const label local = globalFace - myFaceStart_;
            if (local < 0 || local >= myFaces_.size())
            {
                return nullptr;
            }
            return &myFaces_[local];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
