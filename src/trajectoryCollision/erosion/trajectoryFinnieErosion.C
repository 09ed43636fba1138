/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryErosionModel.H.

  The erosion model finnie: Finnie's eroded volume [m3] of an impact
  (hardSphere::FinnieErosion), coefficients p, psi, K (finnieCoeffs).
\*---------------------------------------------------------------------------*/

#include "trajectoryErosionModel.H"
#include "addToRunTimeSelectionTable.H"
#include "erosion.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Finnie's eroded volume of an impact, of its particles' mass
class trajectoryFinnieErosion
:
    public trajectoryErosionModel
{
    //- The correlation's coefficients
    hardSphere::FinnieErosion coeffs_;

public:

    //- Runtime type information
    TypeName("finnie");

    //- Read the optional finnieCoeffs of the erosion sub-dictionary ed
    trajectoryFinnieErosion(const dictionary& ed, const word& context)
    {
        const dictionary c
        (
            coeffsOf(ed, "finnieCoeffs", wordList({"p", "psi", "K"}), context)
        );
        positive(c, "finnieCoeffs", "p", context, coeffs_.p);
        positive(c, "finnieCoeffs", "psi", context, coeffs_.psi);
        positive(c, "finnieCoeffs", "K", context, coeffs_.K);
    }

    virtual word fieldName() const
    {
        return "ErosionFinnie";
    }

    virtual dimensionSet dimensions() const
    {
        return dimVolume;
    }

    virtual scalar eroded
    (
        const hardSphere::Body& b,
        const scalar U,
        const scalar alpha
    ) const
    {
        return coeffs_.volume(b.mass, U, alpha);
    }
};

defineTypeNameAndDebug(trajectoryFinnieErosion, 0);
addToRunTimeSelectionTable(trajectoryErosionModel, trajectoryFinnieErosion, dictionary);

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// ************************************************************************* //
