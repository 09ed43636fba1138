/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryCollisionDetail::restingExchange

Description
    The resting networks across processors, solved together
    (hardSphere/restingCoupling.hpp): each processor sweeps the resting
    contacts of its own parcels; after each sweep the velocity changes it
    made to its copies of other processors' parcels go to their owners, who
    add them, and every copy then takes its owner's velocity and spin. Two
    point-to-point exchanges with the halo's neighbours a sweep (the copies
    of the halo, haloExchange.H, in the order they were sent), and a
    reduction of the sweep's largest correction (and of the conjugate
    step's factor).

SourceFiles
    restingExchange.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryCollisionRestingExchange_H
#define trajectoryCollisionRestingExchange_H

#include "haloExchange.H"
#include "restingCoupling.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace trajectoryCollisionDetail
{

class restingExchange
:
    public hardSphere::RestingExchange
{
    //- The step's halo (who holds a copy of which own body)
    const haloStep& halo_;

    //- The copies' velocities and spins at the base, copy by copy in the
    //  order received (six scalars each)
    List<scalarList> base_;

    //- Velocity and spin of body i into list at k
    static void put(const hardSphere::BodyState& s, scalarList& list, const label k);

public:
    explicit restingExchange(const haloStep& halo);

    void rebase(const std::vector<hardSphere::BodyState>& states) override;
    void settle(std::vector<hardSphere::BodyState>& states) override;
    void largest(double* values, int n) override;
    void total(double* values, int n) override;
};

} // End namespace trajectoryCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
