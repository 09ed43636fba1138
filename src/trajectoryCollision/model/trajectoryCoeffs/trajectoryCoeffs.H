/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryCoeffs

Description
    The trajectoryCoeffs dictionary, read and checked once (the Usage block
    of TrajectoryHardSphere.H is its manual): the contact laws of the pairs
    and of the walls entries, the switches, the guards and the parcel
    treatment. Unknown keywords, values out of range and walls entries that
    select no wall, symmetry or symmetryPlane patch are FatalIOErrors naming
    the keyword and what is allowed. The erosion sub-dictionary is read by
    trajectoryErosion.

SourceFiles
    trajectoryCoeffs.C
    trajectoryCoeffsLog.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryCoeffs_H
#define trajectoryCoeffs_H

#include "dictionary.H"
#include "polyBoundaryMesh.H"
#include "Pair.H"
#include "stepResolver.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class trajectoryCoeffs Declaration
\*---------------------------------------------------------------------------*/

class trajectoryCoeffs
{
public:

    // Public data

        //- What the step resolver does: laws (the walls entries' in
        //  wallLaws), switches, guards; no periodic shifts (the mesh's)
        hardSphere::StepSettings settings;

        //- No restingSpeed given: 2 |g| deltaT, set in every step
        bool automaticRestingSpeed;

        //- Patches handled by the model, with their index in wallLaws
        List<Pair<label>> wallPatches;

        //- Names of the patches of wallPatches, for the log
        wordList wallLawNames;

        //- Steps between reorderings of the cloud by cell (0: never)
        label sortInterval;

        //- Parcels collide with parcels as one sphere of their particles'
        //  volume (true), or as one particle (false)
        bool equivalentVolume;

        //- Decomposed runs: each processor resolves its own parcels with
        //  copies of those within reach (parallel halo), or every parcel
        //  (parallel replicated)
        bool halo;


    // Constructors

        //- Read and check dict (context: its name, for the messages);
        //  patches: the mesh's, for the walls entries
        trajectoryCoeffs
        (
            const dictionary& dict,
            const word& context,
            const polyBoundaryMesh& patches
        );


    // Member Functions

        //- Read one contact law (e, mu, beta0) from dict, checking its range
        static hardSphere::ContactLaw readLaw
        (
            const dictionary& dict,
            const word& context
        );

        //- The parcel treatment, for the log
        string parcelTreatment() const;

        //- The start-up log: laws, parcels, resting contacts, cloud order,
        //  paths (gravity: the cloud's gravity force is on; fluidForces: another
        //  force is) and walls
        //  (nWallFaces: of all processors)
        void log
        (
            const bool gravity,
            const bool fluidForces,
            const label nWallFaces
        ) const;


private:

    // Private Member Functions

        //- The start-up log line of the resting contacts
        void logResting(const bool gravity) const;

        //- parcels and scaleRestitution
        void readParcels(const dictionary& dict, const word& context);

        //- maxEventsPerParcel, contactDuration, restingSpeed,
        //  networkImpacts, restingOverlap, sortInterval
        void readGuards(const dictionary& dict, const word& context);

        //- The walls entries: each handled patch with its law
        void readWalls
        (
            const dictionary& dict,
            const word& context,
            const polyBoundaryMesh& patches
        );

        //- Every walls entry is a dictionary that selects a handled patch
        static void checkWallEntries
        (
            const dictionary& wallsDict,
            const word& context,
            const polyBoundaryMesh& patches
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
