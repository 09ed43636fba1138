/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | trajectoryCollision: hard-sphere collisions
   \\    /   O peration     | for OpenFOAM's lagrangian library (v1912)
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    Foam::TrajectoryHardSphere

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    Trajectory (direct) hard-sphere collision model.

    Binary collisions are found along each parcel's path within the fluid's
    time step and resolved in time order (an event queue with re-prediction
    after every collision), so that without fluid forces the states at the
    end of each step are those of an exact event-driven solution. Each
    collision applies restitution (e) and Coulomb friction (mu) with the
    sliding and the sticking (rolling) regimes, and spins the particles.
    Wall, symmetry and symmetryPlane patches listed in "walls" are hit by
    the sphere surface (face interiors, edges, corners) with their own e
    and mu (and beta0, lubrication); a regex entry selects among those
    patches only, so processor patches never match. The other patches are
    left to the patchInteractionModel. In the spray library of OpenFOAM a
    stochastic collision model of the same keyword exists
    (stochasticCollisionModel trajectory, Foam::TrajectoryCollision: an
    O'Rourke-type spray droplet model); this one is a collisionModel of
    colliding clouds, another selection table.

    Paths in a step. Each parcel's equation of motion over the step is
    that of the tracker, dU/dt = alpha - beta U, from every force of the
    case's particleForces evaluated at the parcel as the tracker evaluates
    them (drag as beta, the effective mass of virtual mass; parcelForces.H).
    Its body moves on a parabola: without drag the exact one of alpha
    (gravity with buoyancy, a = g (1 - rho_c/rho)); with drag the one whose
    velocity change over the step is the tracker's. Contacts are found on
    those paths and resolved with the velocities at their instants. A bounce
    series whose remaining duration, 2 e u/(A (1 - e)), fits in the rest of
    the step settles (plastic, the pressing part of the acceleration
    removed): the bouncing ends when it would.

    Handing back (trackerPath.H). The step is resolved at its start (in
    nSubCycles(), once per time index). A parcel that no event touches and
    that drag carries is left to the stock tracker: it moves exactly as
    with collisionModel none. Every other parcel (one an event changed, or
    a free one without drag, whose exact parabola the model knows) is given
    the start velocity with which the tracker's segments (walked through
    its cell and the cells beyond its faces, across processors alike) move
    it by the model's displacement D, and the kick of the collisions in the
    parcel's collision force f for the cloud's first velocity half-step;
    collide() applies the second kick itself and sets f = 0, so no force is
    written (a restart with another collision model finds none). The
    velocity change of the forces is the tracker's own along its path: the
    fluid receives its drag (four-way coupling conserves momentum). The
    shared gravity and every field the fluid and the other models read are
    left as they are.

    Parcels may carry any number nParticle > 0 of particles (of diameter
    d, not necessarily an integer number, different from parcel to parcel).
    With "parcels equivalentVolume" (default) a parcel collides with the
    other parcels as one sphere of its particles' volume, d_p = d
    nParticle^(1/3), with the parcel's whole mass; with "scaleRestitution
    true" (default) the pair restitution of coarse spheres is lowered,
        1 - e_ij^2 = s_ij (1 - e^2),
        s_ij = (r_i + r_j)^2 n_i n_j mu(m_i, m_j) / ((R_i + R_j)^2 mu(M_i, M_j))
    (r, m: the particles' radius and mass; R, M: the parcel's; mu: reduced
    mass; floored at e_ij = 0), so that the collisions between parcels of
    each kind dissipate per unit mass what those of their particles would
    (equal parcels: s = d_p/d). Friction mu is not scaled. With "parcels
    particle" a parcel collides as one particle of diameter d. At walls a
    parcel's impact is that of its particles: their radius, the patch's e
    and mu unscaled, and nParticle impacts for the impact and erosion
    fields. nParticle = 1 gives exactly the single-particle results.

    In parallel runs (parallel halo, the default) each processor resolves
    its own parcels with copies of the other processors' parcels within
    reach, and checks that every copy followed its owner's history
    (haloExchange.H); resting networks are solved where they lie wholly on
    one processor (distributedWarmStart.H). A step the check rejects, or
    with a resting network across processors, is resolved replicated:
    the parcels of all processors are gathered and every processor
    resolves the same step (each predicting the first contacts of a share
    of them; the predictions are exchanged). Either way decomposed runs
    give the serial answer, and each processor applies the outcome to its
    own parcels.

    Across steps the model keeps the impulses of the resting contacts
    (warm start), keyed by the parcels' (origProc, origId); they are
    written with every time and read back at a restart (trajectoryRestart).

    Every sortInterval steps the cloud is reordered by cell (each parcel is
    replaced by a copy, the copies allocated in cell order), so that the
    model and the stock tracking read the mesh and the parcels in order.

    The case around it (supportedCase.H): a static mesh (a dynamicFvMesh
    other than staticFvMesh stops the run at start-up, a mesh moved or
    changed otherwise in the step it happens); one cloud per model (other
    clouds on the mesh are named in a warning at the first step: their
    parcels do not collide with this cloud's); no copies (clone() is a
    FatalError, as for stock pairCollision: steady-state clouds, the one
    stock caller, are refused by CollidingCloud with collisions anyway).

    Log, every step (one line):
    \verbatim
    trajectory: pair 12, wall 3, most events of one parcel 2, capped 0,
        TC 0, overlap bias 0, dissipated 1.2e-07 J, wall overlaps 0
    \endverbatim
    Cumulative counts: postProcessing/<cloud>/trajectoryCollision/<t0>/
    collisions.dat (columns documented in its header).

Usage
    \verbatim
    // system/controlDict
    libs ("libtrajectoryCollision.so");

    // constant/kinematicCloudProperties, in subModels
    collisionModel  trajectory;

    trajectoryCoeffs
    {
        e         0.9;      // particle-particle restitution, 0..1
        mu        0.3;      // particle-particle Coulomb friction, >= 0
        beta0     0.4;      // optional, default 0 (the seed's closure):
                            //   Walton's tangential restitution, -1..1; a
                            //   sticking impact leaves the tangential
                            //   contact velocity at -beta0 of itself
        lubrication 35;     // optional, default 0 (dry impacts): impacts
                            //   in a liquid, e exp(-lubrication/St), St the
                            //   impact Stokes number m* u_n/(6 pi mu r*^2)
                            //   of the particles (a sphere on a wall:
                            //   rho_p d u_n/(9 mu); mu the carrier's
                            //   dynamic viscosity); about 35 (Legendre et
                            //   al. 2006)
        walls               // optional; patches handled by this model
        {
            "wall.*" { e 0.8; mu 0.25; }   // patch names or regexes;
                            //   each entry may have its own beta0 and
                            //   lubrication
            front { e 1; mu 0; }  // a symmetryPlane patch: the mirror
        }
        rotation  true;     // optional, default true: spin and friction
                            //   torque; false: spins neither used nor changed
        ordered   true;     // optional, default true: time-ordered with
                            //   re-prediction; false: single pass (each pair
                            //   found at the start collides at most once)
        maxEventsPerParcel 1000;  // optional: cap of collisions of one
                            //   parcel in one step (inelastic collapse guard)
        contactDuration 1e-7; // optional [s], default 1e-7; 0 switches it
                            //   off: TC rule, a parcel colliding again
                            //   within this time of its last collision does
                            //   so elastically (breaks inelastic collapse in
                            //   dense packings)
        restingSpeed 0.001; // optional [m/s], default 2 |a| deltaT, |a|
                            //   the largest of the parcels' accelerations
                            //   over the step (gravity with buoyancy and the
                            //   tracker's drag; 0 without forces); 0
                            //   switches it off: contacts
                            //   touching at the start of a step and
                            //   approaching slower are resting contacts,
                            //   resolved together as plastic contacts with
                            //   Coulomb friction (beds, piles, hoppers)
        networkImpacts on;  // optional, default on: pairs touching at the
                            //   start of a step and approaching faster than
                            //   restingSpeed are impacts solved together
                            //   with the resting contacts (Moreau's impact
                            //   law, the collision's restitution), so that a
                            //   bed takes a knock at once instead of as
                            //   chains of binary collisions; off: they
                            //   collide (binary, TC rule)
        restingOverlap 1e-3; // optional, default 1e-3: a resting pair
                            //   knocked during the step (networkImpacts
                            //   off: slower than restingSpeed) is left to
                            //   the next step's resting solution (no
                            //   collision) while the overlap it leaves is
                            //   within this fraction of r
        parcels   equivalentVolume; // optional, default; or particle: how a
                            //   parcel of nParticle particles collides with
                            //   the other parcels: as one sphere of its
                            //   particles' volume, d_p = d nParticle^(1/3)
                            //   (equivalentVolume), or as one particle of
                            //   diameter d (particle); both with the
                            //   parcel's whole mass. Walls: the particles'
                            //   radius, nParticle impacts
        scaleRestitution true; // optional, default true with
                            //   equivalentVolume: pair restitution of coarse
                            //   spheres lowered to keep the dissipation per
                            //   unit mass of the particles (see above);
                            //   false: the particles' e. With 'parcels
                            //   particle' only false is allowed (error)
        parallel  halo;     // optional, default halo: decomposed, each
                            //   processor resolves its parcels with copies
                            //   of those within reach; replicated: every
                            //   processor resolves every parcel
        sortInterval 10;    // optional, default 10; 0 switches it off:
                            //   every this many steps (and at the first
                            //   step of a run) the cloud's parcels are
                            //   reordered by cell, in the list and in
                            //   memory, so that the model and the stock
                            //   tracking read the mesh and the parcels in
                            //   order (large clouds; no effect on results
                            //   beyond round-off)
        erosion             // optional: erosion from this model's impacts
        {
            patches (elbowWall);      // patch names or regexes (in walls)
            models  (finnie oka ecrc); // any of these
            finnieCoeffs { p 2.7e9; psi 2; K 2; }   // as stock particleErosion
            okaCoeffs                 // Oka et al. 2005, sand on steel
            {
                E90 6.154e-4; Hv 1.8; n1 0.8; n2 1.3; k2 2.35; k3 0.19;
                dRef 326e-6; URef 104;
            }
            ecrcCoeffs { C 2.17e-7; n 2.41; Fs 0.2; BH 120; } // Zhang 2007
        }
    }
    \endverbatim

    Erosion fields (boundary values on the erosion patches, accumulated
    over the run and read back on restart): <cloud>Impacts [-],
    <cloud>ErosionFinnie [m3, eroded volume], <cloud>ErosionOka and
    <cloud>ErosionECRC [kg, eroded mass].

SourceFiles
    model/      TrajectoryHardSphere.C (this model: construction, the two
                hooks), makeTrajectoryHardSphere.C (its registration),
                trajectoryCoeffs/ (the dictionary, read and checked)
    step/       trajectoryStep (the step's state and stages: pack,
                resolve, hand back, report), tetTriangles (positions),
                cloudOrder (the cloud reordered by cell), supportedCase
                (static mesh, one cloud), foamEigen (vector conversions)
    fluid/      parcelForces (the cloud's forces on a parcel), trackerPath
                (what the tracker does with a parcel; the handover)
    walls/      trajectoryWallFaces (the wall faces held, near the parcels)
    erosion/    trajectoryErosion (erosion from the wall impacts)
    parallel/   parcelExchange (records between ranks), haloExchange (the
                halo step), distributedWarmStart (resting impulses on ranks)
    io/         trajectoryReport (the log line, collisions.dat),
                trajectoryRestart (resting impulses across a restart)

\*---------------------------------------------------------------------------*/

#ifndef TrajectoryHardSphere_H
#define TrajectoryHardSphere_H

#include "CollisionModel.H"
#include "trajectoryStep.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class TrajectoryHardSphere Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class TrajectoryHardSphere
:
    public CollisionModel<CloudType>
{
    // Private data

        //- The step: what the model keeps, and the stages of a step (the
        //  one mutable member: nSubCycles, const in the base class, is the
        //  hook where the step is resolved)
        mutable autoPtr<trajectoryStep<CloudType>> step_;


public:

    //- Runtime type information
    TypeName("trajectory");


    // Constructors

        //- Construct from dictionary
        TrajectoryHardSphere(const dictionary& dict, CloudType& owner);

        //- Construct copy: refused with a FatalError (as stock
        //  pairCollision), see the .C file
        TrajectoryHardSphere(const TrajectoryHardSphere<CloudType>& cm);

        //- Construct and return a clone (refused: FatalError)
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            return autoPtr<CollisionModel<CloudType>>
            (
                new TrajectoryHardSphere<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~TrajectoryHardSphere() = default;


    // Member Functions

        //- Resolve the step's collisions (once per time index); return 1
        virtual label nSubCycles() const;

        //- After the track: the second half-step kick of the parcels the
        //  model moved, applied here so that f is zero when written
        virtual void collide();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "TrajectoryHardSphere.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
