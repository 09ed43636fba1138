/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryErosionModel.H.

  The erosion model ecrc: the E/CRC eroded mass [kg] of an impact
  (hardSphere::ECRCErosion), coefficients C, n, Fs, BH (ecrcCoeffs).
\*---------------------------------------------------------------------------*/

#include "trajectoryErosionModel.H"
#include "addToRunTimeSelectionTable.H"
#include "erosion.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The E/CRC eroded mass of an impact: its particles' mass times the ratio
class trajectoryECRCErosion
:
    public trajectoryErosionModel
{
    //- The correlation's coefficients
    hardSphere::ECRCErosion coeffs_;

public:

    //- Runtime type information
    TypeName("ecrc");

    //- Read the optional ecrcCoeffs of the erosion sub-dictionary ed
    trajectoryECRCErosion(const dictionary& ed, const word& context)
    {
        const dictionary c
        (
            coeffsOf(ed, "ecrcCoeffs", wordList({"C", "n", "Fs", "BH"}), context)
        );
        positive(c, "ecrcCoeffs", "C", context, coeffs_.C);
        positive(c, "ecrcCoeffs", "n", context, coeffs_.n);
        positive(c, "ecrcCoeffs", "Fs", context, coeffs_.Fs);
        positive(c, "ecrcCoeffs", "BH", context, coeffs_.BH);
    }

    virtual word fieldName() const
    {
        return "ErosionECRC";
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
        return b.mass*coeffs_.ratio(U, alpha);
    }
};

defineTypeNameAndDebug(trajectoryECRCErosion, 0);
addToRunTimeSelectionTable(trajectoryErosionModel, trajectoryECRCErosion, dictionary);

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// ************************************************************************* //
