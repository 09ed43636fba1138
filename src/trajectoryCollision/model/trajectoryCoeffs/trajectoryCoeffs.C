/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryCoeffs.H.

  The trajectoryCoeffs dictionary read and checked; the settings as the
  log reports them: trajectoryCoeffsLog.C.
\*---------------------------------------------------------------------------*/

#include "trajectoryCoeffs.H"
#include "Pstream.H"
#include "trajectoryWallFaces.H"
#include "dictionaryChecks.H"
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::trajectoryCoeffs::trajectoryCoeffs
(
    const dictionary& dict,
    const word& context,
    const polyBoundaryMesh& patches
)
:
    settings(),
    automaticRestingSpeed(true),
    wallPatches(),
    wallLawNames(),
    sortInterval(10),
    equivalentVolume(true),
    halo(true)
{
    using namespace trajectoryCollisionDetail;

    checkKeywords
    (
        dict,
        wordList
        ({
            "e", "mu", "beta0", "lubrication", "walls", "rotation", "ordered",
            "maxEventsPerParcel", "contactDuration", "restingSpeed",
            "restingOverlap", "sortInterval", "erosion", "parcels",
            "scaleRestitution", "parallel", "networkImpacts"
        }),
        context
    );

    readParcels(dict, context);
    settings.pairLaw = readLaw(dict, context);
    settings.rotation = dict.lookupOrDefault<bool>("rotation", true);
    settings.ordered = dict.lookupOrDefault<bool>("ordered", true);
    const word parallel = dict.lookupOrDefault<word>("parallel", "halo");
    if (parallel != "halo" && parallel != "replicated")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown parallel '" << parallel << "' in " << context << nl
            << "    Allowed: halo (each processor resolves its parcels with"
            << " copies of those within reach; default) or replicated (every"
            << " processor resolves every parcel)" << exit(FatalIOError);
    }
    halo = parallel == "halo";
    readGuards(dict, context);
    readWalls(dict, context, patches);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

::hardSphere::ContactLaw Foam::trajectoryCoeffs::readLaw
(
    const dictionary& dict,
    const word& context
)
{
    using namespace trajectoryCollisionDetail;

    hardSphere::ContactLaw law;
    law.restitution = dict.get<scalar>("e");
    law.friction = dict.get<scalar>("mu");
    law.tangentialRestitution = dict.lookupOrDefault<scalar>("beta0", 0);
    law.lubrication = dict.lookupOrDefault<scalar>("lubrication", 0);

    checkScalar
    (
        dict, "e", law.restitution, scalarRange::zero_one(), context,
        " is out of range: the restitution coefficient must lie in [0, 1]"
    );
    checkScalar
    (
        dict, "mu", law.friction, scalarRange::ge0(), context,
        " is out of range: the Coulomb friction coefficient must be"
        " finite and >= 0"
    );
    checkScalar
    (
        dict, "beta0", law.tangentialRestitution, scalarRange(-1, 1), context,
        " is out of range: the tangential restitution coefficient of"
        " the sticking regime must lie in [-1, 1] (leave it out for"
        " the seed's closure, beta0 = 0)"
    );
    checkScalar
    (
        dict, "lubrication", law.lubrication, scalarRange::ge0(), context,
        " is out of range: the lubrication coefficient beta of impacts in a"
        " liquid, e/e_dry = exp(-beta/St), must be finite and >= 0 (about"
        " 35 for spheres in liquids, Legendre et al. 2006; 0 or left out:"
        " dry impacts)"
    );
    return law;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::trajectoryCoeffs::readParcels
(
    const dictionary& dict,
    const word& context
)
{
    using namespace trajectoryCollisionDetail;

    const wordList allowed({"equivalentVolume", "particle"});
    word treatment("equivalentVolume");
    if (dict.found("parcels"))
    {
        ITstream& is = dict.lookup("parcels");
        const token t(is);
        if (!t.isWord() || !is.eof() || !allowed.found(t.wordToken()))
        {
            FatalIOErrorInFunction(dict)
                << "parcels = " << t << " in "
                << context << " is not a parcel treatment." << nl
                << "    Allowed: equivalentVolume or particle"
                << " (equivalentVolume: a parcel collides with parcels"
                << " as one sphere of its particles' volume; particle:"
                << " as one particle)" << exit(FatalIOError);
        }
        treatment = t.wordToken();
    }
    equivalentVolume = treatment == "equivalentVolume";
    settings.scaleRestitution =
        readSwitch(dict, "scaleRestitution", equivalentVolume, context);
    if (!equivalentVolume && settings.scaleRestitution)
    {
        FatalIOErrorInFunction(dict)
            << "scaleRestitution true in " << context << " needs"
            << " 'parcels equivalentVolume'." << nl
            << "    With 'parcels particle' a parcel collides as one"
            << " particle of diameter d: its collisions are nParticle"
            << " times too rare, which no restitution can make up for"
            << " beyond nParticle = 1/(1 - e^2)." << nl
            << "    Allowed with 'parcels particle': scaleRestitution"
            << " false (or leave it out)" << exit(FatalIOError);
    }
}


void Foam::trajectoryCoeffs::readGuards
(
    const dictionary& dict,
    const word& context
)
{
    using namespace trajectoryCollisionDetail;

    // Read as a label, kept as an int by the core: checked before narrowing
    const label intMax = std::numeric_limits<int>::max();
    const label maxEvents =
        dict.lookupOrDefault<label>("maxEventsPerParcel", 1000);
    checkValue
    (
        dict, "maxEventsPerParcel", maxEvents,
        maxEvents >= 1 && maxEvents <= intMax, context,
        (" must lie in [1, " + Foam::name(intMax) + "]").c_str()
    );
    settings.maxEventsPerBody = static_cast<int>(maxEvents);

    settings.contactDuration =
        dict.lookupOrDefault<scalar>("contactDuration", 1e-7);

    automaticRestingSpeed = !dict.found("restingSpeed");
    if (!automaticRestingSpeed)
    {
        settings.restingSpeed = dict.get<scalar>("restingSpeed");
        checkScalar
        (
            dict, "restingSpeed", settings.restingSpeed, scalarRange::ge0(),
            context,
            " must be finite and >= 0 [m/s] (0 switches resting contacts"
            " off; leave it out for 2 |g| deltaT)"
        );
    }

    settings.networkImpacts =
        readSwitch(dict, "networkImpacts", true, context);

    settings.restingOverlap =
        dict.lookupOrDefault<scalar>("restingOverlap", 1e-3);
    checkScalar
    (
        dict, "restingOverlap", settings.restingOverlap, scalarRange::ge0(),
        context, " must be finite and >= 0 (a fraction of the radius)"
    );

    sortInterval = dict.lookupOrDefault<label>("sortInterval", 10);
    checkValue
    (
        dict, "sortInterval", sortInterval, sortInterval >= 0, context,
        " must be >= 0 (steps between reorderings of the cloud by cell;"
        " 0 switches it off)"
    );

    checkScalar
    (
        dict, "contactDuration", settings.contactDuration, scalarRange::ge0(),
        context, " must be finite and >= 0 [s] (0 switches the TC rule off)"
    );
}


void Foam::trajectoryCoeffs::readWalls
(
    const dictionary& dict,
    const word& context,
    const polyBoundaryMesh& patches
)
{
    settings.wallLaws.clear();
    wallPatches.clear();
    wallLawNames.clear();

    if (!dict.found("walls"))
    {
        return;
    }
    if (!dict.isDict("walls"))
    {
        FatalIOErrorInFunction(dict)
            << "'walls' in " << context << " must be a dictionary of"
            << " patch entries, e.g. walls { \"wall.*\" { e 0.8; mu 0.25; } }"
            << exit(FatalIOError);
    }

    const dictionary& wallsDict = dict.subDict("walls");
    checkWallEntries(wallsDict, context, patches);

    // Each handled patch takes the entry that the dictionary's own matching
    // picks (exact name first, then the last matching regex)
    forAll(patches, patchi)
    {
        if (!trajectoryWallFaces::handled(patches[patchi]))
        {
            continue;
        }
        const entry* ePtr =
            wallsDict.findEntry(patches[patchi].name(), keyType::REGEX);
        if (!ePtr)
        {
            continue;
        }
        const word where(context + ".walls." + ePtr->keyword());
        wallPatches.append(Pair<label>(patchi, settings.wallLaws.size()));
        settings.wallLaws.push_back(readLaw(ePtr->dict(), where));
        wallLawNames.append(patches[patchi].name());
    }
}


void Foam::trajectoryCoeffs::checkWallEntries
(
    const dictionary& wallsDict,
    const word& context,
    const polyBoundaryMesh& patches
)
{
    using namespace trajectoryCollisionDetail;

    // Every entry must be a dictionary. A literal patch name must be a patch
    // the model can handle (a wall or a symmetry plane); a regex selects
    // among those patches (so that ".*" runs decomposed as it runs serially:
    // processor and other patches are not candidates) and must select one.
    for (const entry& e : wallsDict)
    {
        const word where(context + ".walls." + e.keyword());
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wallsDict)
                << "walls entry '" << e.keyword() << "' must be a dictionary"
                << " { e <0..1>; mu <>=0>; beta0 <-1..1>; lubrication <>=0>; }"
                << exit(FatalIOError);
        }
        checkKeywords
        (
            e.dict(), wordList({"e", "mu", "beta0", "lubrication"}), where
        );

        if (e.keyword().isPattern())
        {
            bool any = false;
            for (const label patchi : patches.indices(e.keyword(), false))
            {
                any = any || trajectoryWallFaces::handled(patches[patchi]);
            }
            if (!any)
            {
                FatalIOErrorInFunction(wallsDict)
                    << "walls entry '" << e.keyword() << "' matches no wall,"
                    << " symmetry or symmetryPlane patch." << nl
                    << "    Patches of the mesh: " << patches.names()
                    << exit(FatalIOError);
            }
            continue;
        }

        const label patchi = patches.findPatchID(e.keyword());
        if (patchi < 0)
        {
            FatalIOErrorInFunction(wallsDict)
                << "walls entry '" << e.keyword() << "' matches no patch."
                << nl << "    Patches of the mesh: " << patches.names()
                << exit(FatalIOError);
        }
        if (!trajectoryWallFaces::handled(patches[patchi]))
        {
            FatalIOErrorInFunction(wallsDict)
                << "walls entry '" << e.keyword() << "' names patch '"
                << patches[patchi].name() << "' of type "
                << patches[patchi].type() << "; only wall, symmetry and"
                << " symmetryPlane patches can be handled by the trajectory"
                << " model" << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
