/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryErosion

Description
    Erosion from the trajectory model's wall impacts (as stock keeps erosion
    in its own class, ParticleErosion): the erosion sub-dictionary of
    trajectoryCoeffs read and checked, its models selected by name
    (trajectoryErosionModel::New), and the fields they accumulate, as
    boundary values on the erosion patches, read back on restart:
    <cloud>Impacts [-], <cloud>ErosionFinnie [m3, eroded volume],
    <cloud>ErosionOka and <cloud>ErosionECRC [kg, eroded mass].

    A parcel's impact is nParticle impacts of its particles: their
    diameter, and the eroded amounts per unit mass times the parcel's mass.

Usage
    \verbatim
    erosion                   // in trajectoryCoeffs
    {
        patches (elbowWall);        // patch names or regexes (in walls)
        models  (finnie oka ecrc);  // any of these (trajectoryErosionModel)
        finnieCoeffs { p 2.7e9; psi 2; K 2; }  // optional, all > 0
        okaCoeffs { E90 6.154e-4; Hv 1.8; n1 0.8; n2 1.3; k2 2.35;
                    k3 0.19; dRef 326e-6; URef 104; }  // optional, all > 0
        ecrcCoeffs { C 2.17e-7; n 2.41; Fs 0.2; BH 120; } // optional, > 0
    }
    \endverbatim

SourceFiles
    trajectoryErosion.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryErosion_H
#define trajectoryErosion_H

#include "volFields.H"
#include "Pair.H"
#include "PtrList.H"
#include "trajectoryErosionModel.H"
#include "stepResolver.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class trajectoryWallFaces;

/*---------------------------------------------------------------------------*\
                     Class trajectoryErosion Declaration
\*---------------------------------------------------------------------------*/

class trajectoryErosion
{
    // Private data

        //- The cloud's name, the fields' prefix
        const word cloudName_;

        //- Patches that accumulate erosion, flag per patch
        boolList erosionPatch_;

        //- The models selected (in the order of the models entry), each
        //  with its coefficients and field
        PtrList<trajectoryErosionModel> models_;

        //- Accumulated impacts (boundary values on the erosion patches)
        autoPtr<volScalarField> impactsPtr_;


    // Private Member Functions

        //- The patches entry: names or regexes of patches in walls
        void readPatches
        (
            const dictionary& ed,
            const polyBoundaryMesh& patches,
            const List<Pair<label>>& wallPatches
        );

        //- The models entry: each model named once, with its optional
        //  coefficients (those of a model not named are checked if given)
        void readModels(const dictionary& ed, const word& context);


public:

    // Constructors

        //- Read the optional erosion sub-dictionary of coeffDict (context:
        //  its name, for the messages) and create its fields; wallPatches:
        //  the (patch, law) pairs of the walls entries
        trajectoryErosion
        (
            const dictionary& coeffDict,
            const word& context,
            const word& cloudName,
            const fvMesh& mesh,
            const List<Pair<label>>& wallPatches
        );

        //- No copy: the fields are registered with the mesh
        trajectoryErosion(const trajectoryErosion&) = delete;

        //- No copy assignment
        void operator=(const trajectoryErosion&) = delete;


    // Member Functions

        //- Is erosion accumulated (an erosion sub-dictionary given)?
        bool active() const
        {
            return impactsPtr_.valid();
        }

        //- Add the step's impacts on this processor's faces to the fields
        void accumulate
        (
            const std::vector<hardSphere::WallImpact>& impacts,
            const std::vector<hardSphere::Body>& bodies,
            const trajectoryWallFaces& faces
        );

        //- The start-up log line (models and patches), if active
        void log(const polyBoundaryMesh& patches) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
