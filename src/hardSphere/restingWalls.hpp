// hardSphere: which wall contacts rest at the start of a step. A body
// alone on a wall rests there only if its bounce series would end within
// the step (otherwise it bounces, as the collisions resolve it, and the
// series ends when it would: the exact bounces of a free sphere). A body
// that also rests on a partner is pressed on the wall by its network, not
// by its own acceleration alone: the series of a lone sphere says nothing
// about it, and its slow wall contacts rest as its pair contacts do.
// Without that, the bottom layer of a pile or a bed collides with the
// floor (and the side walls) in every step, and each collision echoes
// through the resting network as chains of collisions.
#pragma once

#include "arrayRoom.hpp"
#include "collisionRules.hpp"
#include "restingContacts.hpp"
#include "stepScene.hpp"

#include <cmath>
#include <vector>

namespace hardSphere {

class RestingWalls
{
    std::vector<RestingContact> deferred_;   //!< wall contacts resting only if loaded
    std::vector<int> begin_;                 //!< body i's: [begin_i, end_i)
    std::vector<int> end_;
    std::vector<char> loaded_;               //!< body rests on a partner

public:
    //- Would body a, alone on the wall of contact c (its gap, the wall
    //  moving with v), end its bounce series within the step? Always true
    //  when its acceleration does not press it on.
    static bool restsAlone
    (
        const StepScene& scene,
        const BodyState& a,
        const RestingContact& c,
        double gap,
        const Vector& v
    )
    {
        const double A = c.normal.dot(a.acceleration);
        if (!rules::pressing(A, a.acceleration.norm())) return true;
        const double u = c.normal.dot(a.startVelocity - v);     // approach
        double landing = 0, impact = std::max(u, 0.0);
        if (gap > 0)
        {
            impact = std::sqrt(u*u + 2*A*gap);
            landing = (impact - u)/A;
        }
        const double e = scene.settings->wallLaws.at(scene.faces[-c.partner - 1].law).restitution;
        return landing + rules::seriesDuration(impact, e, A, scene.restingFloor, scene.dt) <= scene.dt;
    }

    //- A new step of n bodies
    void clear(int n)
    {
        deferred_.clear();
        assignWithRoom(begin_, n, 0);
        assignWithRoom(end_, n, 0);
        assignWithRoom(loaded_, n, 0);
    }

    //- Keep wall contact c, resting if its body turns out loaded (the
    //  bodies' contacts come body by body)
    void defer(const RestingContact& c)
    {
        if (begin_[c.body] == end_[c.body]) begin_[c.body] = deferred_.size();
        deferred_.push_back(c);
        end_[c.body] = deferred_.size();
    }

    //- How many wall contacts of body i wait for its network
    int deferredOf(int i) const { return end_[i] - begin_[i]; }

    //- The bodies of the step's resting pair contacts are loaded
    void markLoaded(const std::vector<RestingContact>& contacts)
    {
        for (const RestingContact& c : contacts)
        {
            if (c.wall()) continue;
            loaded_[c.body] = loaded_[c.partner] = 1;
        }
    }

    //- Append body i's deferred wall contacts to out if it is loaded; how
    //  many
    int appendLoaded(int i, std::vector<RestingContact>& out) const
    {
        if (!loaded_[i]) return 0;
        out.insert(out.end(), deferred_.begin() + begin_[i], deferred_.begin() + end_[i]);
        return end_[i] - begin_[i];
    }
};

} // namespace hardSphere
