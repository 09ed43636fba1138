/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryErosionModel.H.

  The erosion models' base: the selection table and New, the reading of a
  model's coefficients, and its field.
\*---------------------------------------------------------------------------*/

#include "trajectoryErosionModel.H"
#include "dictionaryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(trajectoryErosionModel, 0);
    defineRunTimeSelectionTable(trajectoryErosionModel, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::trajectoryErosionModel> Foam::trajectoryErosionModel::New
(
    const word& model,
    const dictionary& erosionDict,
    const word& context
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(model);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(erosionDict)
            << "Unknown erosion model '" << model << "' in " << context
            << nl << "    Allowed models: " << names()
            << exit(FatalIOError);
    }
    return autoPtr<trajectoryErosionModel>(cstrIter()(erosionDict, context));
}


bool Foam::trajectoryErosionModel::known(const word& model)
{
    return dictionaryConstructorTablePtr_->found(model);
}


Foam::wordList Foam::trajectoryErosionModel::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::dictionary Foam::trajectoryErosionModel::coeffsOf
(
    const dictionary& ed,
    const word& name,
    const wordList& keys,
    const word& context
)
{
    // The coefficients are optional, defaults from the models' papers
    const dictionary& c = ed.optionalSubDict(name);
    if (ed.found(name))
    {
        trajectoryCollisionDetail::checkKeywords(c, keys, context + "." + name);
    }
    return c;
}


void Foam::trajectoryErosionModel::positive
(
    const dictionary& c,
    const word& name,
    const word& key,
    const word& context,
    scalar& value
)
{
    // Every coefficient is a material constant, an exponent or a reference
    // scale of its correlation: finite and > 0 (p psi K = 0 would divide by
    // zero, values <= 0 give inf or NaN fields)
    value = c.getOrDefault<scalar>(key, value);
    trajectoryCollisionDetail::checkScalar
    (
        c, key, value, scalarRange::gt0(), context + "." + name,
        " must be finite and > 0"
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryErosionModel::createField
(
    const fvMesh& mesh,
    const word& cloudName
)
{
    fieldPtr_.reset
    (
        new volScalarField
        (
            IOobject
            (
                cloudName + fieldName(),
                mesh.time().timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar(dimensions(), Zero)
        )
    );
}


void Foam::trajectoryErosionModel::add
(
    const Pair<label>& f,
    const hardSphere::Body& b,
    const scalar U,
    const scalar alpha
)
{
    fieldPtr_->boundaryFieldRef()[f.first()][f.second()] += eroded(b, U, alpha);
}


// ************************************************************************* //
