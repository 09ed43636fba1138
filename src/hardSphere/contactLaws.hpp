// hardSphere: the contact law of a pair collision or of a wall impact as
// the step's settings give it for two bodies: the pairs' law with its
// restitution scaled for parcels (scaleRestitution) and wet (lubrication),
// a face's law wet. Shared by the collisions (eventResolution.hpp) and the
// impacts the resting contacts resolve together (restingStep.hpp).
#pragma once

#include "bodyState.hpp"
#include "lubrication.hpp"
#include "parcelRestitution.hpp"
#include "stepTypes.hpp"
#include "wallFace.hpp"

namespace hardSphere {

//- The law of a pair collision of a and b approaching at approach
inline ContactLaw pairLaw
(
    const StepSettings& settings,
    const BodyState& a,
    const BodyState& b,
    double approach
)
{
    ContactLaw law = settings.pairLaw;
    if (settings.scaleRestitution)
    {
        law.restitution = pairRestitution
        (
            law.restitution,
            a.wallRadius, a.sphere.radius, a.sphere.mass, a.particles,
            b.wallRadius, b.sphere.radius, b.sphere.mass, b.particles
        );
    }
    if (law.lubrication > 0)
    {
        // the impacts of their particles (of a parcel: of one of them)
        const double ma = a.sphere.mass/a.particles, mb = b.sphere.mass/b.particles;
        const double ra = a.wallRadius, rb = b.wallRadius;
        law.restitution = wetRestitution
        (
            law.restitution, law.lubrication,
            impactStokes
            (
                ma*mb/(ma + mb), ra*rb/(ra + rb), approach,
                0.5*(a.viscosity + b.viscosity)
            )
        );
    }
    return law;
}

//- The law of a's impact on face at approach: the face's law, its
//  restitution wet (lubrication; a parcel's: one of its particles')
inline ContactLaw wallLaw
(
    const StepSettings& settings,
    const BodyState& a,
    const WallFace& face,
    double approach
)
{
    ContactLaw law = settings.wallLaws.at(face.law);
    if (law.lubrication > 0)
    {
        law.restitution = wetRestitution
        (
            law.restitution, law.lubrication,
            impactStokes
            (
                a.sphere.mass/a.particles, a.wallRadius, approach,
                a.viscosity
            )
        );
    }
    return law;
}

} // namespace hardSphere
