/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryErosion.H.

  The erosion sub-dictionary read (patches, models), the fields
  accumulated from the wall impacts, the log line.
\*---------------------------------------------------------------------------*/

#include "trajectoryErosion.H"
#include "trajectoryWallFaces.H"
#include "dictionaryChecks.H"
#include "wordRes.H"
#include "erosion.hpp"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::trajectoryErosion::trajectoryErosion
(
    const dictionary& coeffDict,
    const word& context,
    const word& cloudName,
    const fvMesh& mesh,
    const List<Pair<label>>& wallPatches
)
:
    cloudName_(cloudName),
    // (a size known >= 0: spares gcc's false alloc-size warning on List)
    erosionPatch_(max(mesh.boundaryMesh().size(), label(0)), false),
    models_()
{
    using namespace trajectoryCollisionDetail;

    if (!coeffDict.found("erosion"))
    {
        return;
    }

    const dictionary& ed = coeffDict.subDict("erosion");
    wordList keys({"patches", "models"});
    for (const word& model : trajectoryErosionModel::names())
    {
        keys.append(model + "Coeffs");
    }
    checkKeywords(ed, keys, context);

    readPatches(ed, mesh.boundaryMesh(), wallPatches);
    readModels(ed, context);

    impactsPtr_.reset
    (
        new volScalarField
        (
            IOobject
            (
                cloudName_ + "Impacts",
                mesh.time().timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar(dimless, Zero)
        )
    );
    forAll(models_, k)
    {
        models_[k].createField(mesh, cloudName_);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::trajectoryErosion::readPatches
(
    const dictionary& ed,
    const polyBoundaryMesh& patches,
    const List<Pair<label>>& wallPatches
)
{
    // (a size known >= 0: spares gcc's false alloc-size warning on List)
    boolList isWall(max(erosionPatch_.size(), label(0)), false);
    for (const Pair<label>& wp : wallPatches)
    {
        isWall[wp.first()] = true;
    }

    for (const wordRe& name : ed.get<wordRes>("patches"))
    {
        const labelList matched(patches.indices(name, false));
        if (matched.empty())
        {
            FatalIOErrorInFunction(ed)
                << "erosion patch '" << name << "' matches no patch." << nl
                << "    Patches of the mesh: " << patches.names()
                << exit(FatalIOError);
        }
        for (const label patchi : matched)
        {
            if (!isWall[patchi])
            {
                FatalIOErrorInFunction(ed)
                    << "erosion patch '" << patches[patchi].name()
                    << "' is not handled by the model: erosion is"
                    << " accumulated from the model's wall impacts, so the"
                    << " patch must be in 'walls'" << exit(FatalIOError);
            }
            erosionPatch_[patchi] = true;
        }
    }
}


void Foam::trajectoryErosion::readModels
(
    const dictionary& ed,
    const word& context
)
{
    wordList selected;
    for (const word& model : ed.get<wordList>("models"))
    {
        if (!trajectoryErosionModel::known(model))
        {
            FatalIOErrorInFunction(ed)
                << "Unknown erosion model '" << model << "' in " << context
                << nl << "    Allowed models: " << trajectoryErosionModel::names()
                << exit(FatalIOError);
        }
        if (!selected.found(model))
        {
            selected.append(model);
        }
    }
    models_.setSize(selected.size());
    forAll(selected, k)
    {
        models_.set(k, trajectoryErosionModel::New(selected[k], ed, context));
    }
    // The coefficients given for a model not selected are checked all the
    // same (a mistake there is one)
    for (const word& model : trajectoryErosionModel::names())
    {
        if (!selected.found(model) && ed.found(model + "Coeffs"))
        {
            trajectoryErosionModel::New(model, ed, context);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryErosion::accumulate
(
    const std::vector<hardSphere::WallImpact>& impacts,
    const std::vector<hardSphere::Body>& bodies,
    const trajectoryWallFaces& faces
)
{
    for (const hardSphere::WallImpact& impact : impacts)
    {
        const Pair<label>* fPtr = faces.localFace(impact.face);
        if (!fPtr || !erosionPatch_[fPtr->first()])
        {
            continue;   // another processor's face, or not eroded
        }
        const Pair<label>& f = *fPtr;
        const hardSphere::Body& b = bodies[impact.body];
        const scalar U = impact.velocity.norm();
        const scalar alpha =
            hardSphere::impactAngle(impact.velocity, impact.normal);
        impactsPtr_->boundaryFieldRef()[f.first()][f.second()] += b.particles;
        forAll(models_, k)
        {
            models_[k].add(f, b, U, alpha);
        }
    }
}


void Foam::trajectoryErosion::log(const polyBoundaryMesh& patches) const
{
    if (!active())
    {
        return;
    }
    Info<< "    trajectory erosion:";
    forAll(models_, k)
    {
        Info<< ' ' << models_[k].type();
    }
    Info<< " on patches";
    for (const label patchi : findIndices(erosionPatch_, true))
    {
        Info<< ' ' << patches[patchi].name();
    }
    Info<< nl;
}


// ************************************************************************* //
