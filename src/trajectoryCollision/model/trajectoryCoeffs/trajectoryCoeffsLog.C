/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryCoeffs.H.

  The settings read from trajectoryCoeffs as the log reports them at the
  start of a run (laws, parcels, resting contacts, parallel, paths, walls).
\*---------------------------------------------------------------------------*/

#include "trajectoryCoeffs.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::trajectoryCoeffs::parcelTreatment() const
{
    if (!equivalentVolume)
    {
        return
            "particle (a parcel collides with parcels as one particle of"
            " diameter d, d_p = d, restitution unscaled)";
    }
    return
        string
        (
            "equivalentVolume (a parcel collides with parcels as one sphere"
            " of its particles' volume, d_p = d nParticle^(1/3)), restitution "
        )
      + (
            settings.scaleRestitution
          ? "scaled (scaleRestitution true: 1 - e_p^2 = s (1 - e^2))"
          : "unscaled (scaleRestitution false)"
        )
      + "; walls: the particles' radius and impacts, x nParticle";
}


void Foam::trajectoryCoeffs::log
(
    const bool gravity,
    const bool fluidForces,
    const label nWallFaces
) const
{
    const hardSphere::StepSettings& s = settings;
    Info<< "    trajectory collision model: e = " << s.pairLaw.restitution
        << ", mu = " << s.pairLaw.friction
        << ", beta0 = " << s.pairLaw.tangentialRestitution
        << ", lubrication " << s.pairLaw.lubrication
        << ", rotation " << (s.rotation ? "on" : "off")
        << ", " << (s.ordered ? "time-ordered" : "single pass")
        << ", maxEventsPerParcel " << s.maxEventsPerBody
        << ", TC rule "
        << (s.contactDuration > 0 ? "on" : "off");
    if (s.contactDuration > 0)
    {
        Info<< " (contactDuration " << s.contactDuration << " s)";
    }
    Info<< nl;
    Info<< "    trajectory parcels: " << parcelTreatment().c_str() << nl;
    logResting(gravity);
    if (Pstream::parRun())
    {
        Info<< "    trajectory parallel: "
            << (halo ? "halo (each processor resolves its own parcels with"
                       " copies of those within reach, checked against their"
                       " owners; replicated in a step the check rejects)"
                     : "replicated (every processor resolves every parcel)")
            << nl;
    }
    Info<< "    trajectory cloud order: ";
    if (sortInterval > 0)
    {
        Info<< "by cell, every " << sortInterval << " steps" << nl;
    }
    else
    {
        Info<< "as the cloud keeps it (sortInterval 0)" << nl;
    }
    Info<< "    trajectory paths: "
        << (gravity || fluidForces ? "each parcel's exact path under its forces, linearised"
                      " over the step (dU/dt = alpha - beta U: a parabola"
                      " under gravity with buoyancy, g (1 - rho_c/rho); with"
                      " drag, relaxing towards its terminal velocity); a"
                      " parcel with drag whose path comes near no other and"
                      " no wall is left to the tracker, the tracker moves"
                      " every other along the model's path, the contacts'"
                      " change of its velocity goes in through f"
                    : "straight, with the velocity at the start of the step")
        << nl;
    if (wallPatches.empty())
    {
        Info<< "    trajectory walls: none (no wall search; all patches"
            << " left to the patchInteractionModel)" << nl;
        return;
    }
    forAll(wallPatches, k)
    {
        const hardSphere::ContactLaw& law =
            settings.wallLaws[wallPatches[k].second()];
        Info<< "    trajectory wall patch " << wallLawNames[k]
            << ": e = " << law.restitution << ", mu = " << law.friction
            << ", beta0 = " << law.tangentialRestitution
            << ", lubrication " << law.lubrication << nl;
    }
    Info<< "    trajectory wall faces: " << nWallFaces << nl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::trajectoryCoeffs::logResting(const bool gravity) const
{
    Info<< "    trajectory resting contacts: ";
    if (automaticRestingSpeed)
    {
        Info<< (gravity ? "below 2 |g| deltaT (restingSpeed automatic)"
                        : "off (no gravity; restingSpeed to set one)");
    }
    else if (settings.restingSpeed > 0)
    {
        Info<< "below restingSpeed " << settings.restingSpeed << " m/s";
    }
    if (automaticRestingSpeed ? gravity : settings.restingSpeed > 0)
    {
        if (settings.networkImpacts)
        {
            Info<< ", touching impacts solved with them (networkImpacts on)"
                << ", knocks left to the next step up to restingOverlap ";
        }
        else
        {
            Info<< ", slow knocks left to the next step up to restingOverlap ";
        }
        Info<< settings.restingOverlap << " r";
    }
    else if (!automaticRestingSpeed)
    {
        Info<< "off (restingSpeed 0)";
    }
    Info<< nl;
}


// ************************************************************************* //
