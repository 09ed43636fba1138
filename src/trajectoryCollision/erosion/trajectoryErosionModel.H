/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryErosionModel

Description
    An erosion model of the trajectory model's wall impacts, selected by
    its name in the models entry of the erosion sub-dictionary (New, from
    a run-time selection table, as OpenFOAM's submodels are): finnie
    (trajectoryFinnieErosion.C), oka (trajectoryOkaErosion.C), ecrc
    (trajectoryECRCErosion.C). Each reads its optional <name>Coeffs
    sub-dictionary (every coefficient finite and > 0) and gives the amount
    one impact erodes; trajectoryErosion accumulates it into the model's
    field <cloud><fieldName> on the erosion patches.

SourceFiles
    trajectoryErosionModel.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryErosionModel_H
#define trajectoryErosionModel_H

#include "volFields.H"
#include "Pair.H"
#include "runTimeSelectionTables.H"
#include "stepResolver.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class trajectoryErosionModel Declaration
\*---------------------------------------------------------------------------*/

class trajectoryErosionModel
{
    // Private data

        //- The accumulated field (boundary values on the erosion patches)
        autoPtr<volScalarField> fieldPtr_;


protected:

    // Protected Member Functions

        //- The model's coefficients sub-dictionary name of ed (empty when
        //  not given), its keywords checked against keys when given
        static dictionary coeffsOf
        (
            const dictionary& ed,
            const word& name,
            const wordList& keys,
            const word& context
        );

        //- Read coefficient key of c (coefficients name) into value (its
        //  default), checked finite and > 0
        static void positive
        (
            const dictionary& c,
            const word& name,
            const word& key,
            const word& context,
            scalar& value
        );


public:

    //- Runtime type information
    TypeName("trajectoryErosionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            trajectoryErosionModel,
            dictionary,
            (
                const dictionary& erosionDict,
                const word& context
            ),
            (erosionDict, context)
        );


    // Constructors

        trajectoryErosionModel() = default;

        //- No copy: the field is registered with the mesh
        trajectoryErosionModel(const trajectoryErosionModel&) = delete;
        void operator=(const trajectoryErosionModel&) = delete;


    // Selectors

        //- The model of name model, its coefficients read from the erosion
        //  sub-dictionary erosionDict (context: its name, for the messages)
        static autoPtr<trajectoryErosionModel> New
        (
            const word& model,
            const dictionary& erosionDict,
            const word& context
        );

        //- Is model the name of an erosion model?
        static bool known(const word& model);

        //- The names of the erosion models
        static wordList names();


    //- Destructor
    virtual ~trajectoryErosionModel() = default;


    // Member Functions

        //- The field's name after the cloud's (e.g. ErosionFinnie)
        virtual word fieldName() const = 0;

        //- The field's dimensions
        virtual dimensionSet dimensions() const = 0;

        //- What one impact of body b (its particles') erodes at speed U
        //  and angle alpha [rad] to the surface
        virtual scalar eroded
        (
            const hardSphere::Body& b,
            const scalar U,
            const scalar alpha
        ) const = 0;

        //- Create the field <cloudName><fieldName> (zero, or read if
        //  present: a restart)
        void createField(const fvMesh& mesh, const word& cloudName);

        //- Add an impact of b on face f (patch, face of the patch)
        void add
        (
            const Pair<label>& f,
            const hardSphere::Body& b,
            const scalar U,
            const scalar alpha
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
