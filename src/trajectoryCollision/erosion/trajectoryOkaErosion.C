/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryErosionModel.H.

  The erosion model oka: Oka et al.'s eroded mass [kg] of an impact
  (hardSphere::OkaErosion), coefficients E90 ... URef (okaCoeffs).
\*---------------------------------------------------------------------------*/

#include "trajectoryErosionModel.H"
#include "addToRunTimeSelectionTable.H"
#include "erosion.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Oka et al.'s eroded mass of an impact: its particles' mass times the
//  ratio at their diameter
class trajectoryOkaErosion
:
    public trajectoryErosionModel
{
    //- The correlation's coefficients
    hardSphere::OkaErosion coeffs_;

public:

    //- Runtime type information
    TypeName("oka");

    //- Read the optional okaCoeffs of the erosion sub-dictionary ed
    trajectoryOkaErosion(const dictionary& ed, const word& context)
    {
        const dictionary c
        (
            coeffsOf
            (
                ed, "okaCoeffs",
                wordList({"E90", "Hv", "n1", "n2", "k2", "k3", "dRef", "URef"}),
                context
            )
        );
        positive(c, "okaCoeffs", "E90", context, coeffs_.E90);
        positive(c, "okaCoeffs", "Hv", context, coeffs_.Hv);
        positive(c, "okaCoeffs", "n1", context, coeffs_.n1);
        positive(c, "okaCoeffs", "n2", context, coeffs_.n2);
        positive(c, "okaCoeffs", "k2", context, coeffs_.k2);
        positive(c, "okaCoeffs", "k3", context, coeffs_.k3);
        positive(c, "okaCoeffs", "dRef", context, coeffs_.dRef);
        positive(c, "okaCoeffs", "URef", context, coeffs_.URef);
    }

    virtual word fieldName() const
    {
        return "ErosionOka";
    }

    virtual dimensionSet dimensions() const
    {
        return dimMass;
    }

    virtual scalar eroded
    (
        const hardSphere::Body& b,
        const scalar U,
        const scalar alpha
    ) const
    {
        return b.mass*coeffs_.ratio(2*b.wallRadius, U, alpha);
    }
};

defineTypeNameAndDebug(trajectoryOkaErosion, 0);
addToRunTimeSelectionTable(trajectoryErosionModel, trajectoryOkaErosion, dictionary);

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// ************************************************************************* //
