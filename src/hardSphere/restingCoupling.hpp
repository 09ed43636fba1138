// hardSphere: how the resting contacts' sweeps are coupled to other
// resolvers that hold parts of the same networks (the processors of a
// decomposed run): the interface a caller implements (RestingExchange),
// and the two couplings the sweeps are written for: Alone (one resolver
// holds the network whole: nothing to share, the sweeps as they always
// were, bit for bit) and Shared (the network spans resolvers: after each
// sweep the changes made to copies go to their owners, every copy takes
// its owner's velocity, and the sweeps' figures are combined over all).
//
// Each resolver updates the contacts it owns (those of its own bodies,
// RestingContact::body: the body of the smaller identity), with its copies
// of the other resolvers' bodies as they were after the last exchange: a
// Gauss-Seidel sweep within each resolver, Jacobi across their boundary.
// The solution it converges to is the serial one; the sweeps' path to it is
// not, so a decomposed solution agrees with the serial one within the
// sweeps' tolerance, not bit for bit.
#pragma once

#include "bodyState.hpp"
#include "restingSweeps.hpp"

#include <limits>
#include <vector>

namespace hardSphere {

//- What a resolver that shares resting networks with others provides
//  (implemented by the caller: the plugin's processors)
class RestingExchange
{
public:
    virtual ~RestingExchange() = default;

    //- The velocities of the copies now are the base of the changes this
    //  resolver makes to them
    virtual void rebase(const std::vector<BodyState>& states) = 0;

    //- The changes made here to copies (since the base) added at their
    //  owners, then every copy given its owner's velocity and spin; those
    //  are the new base. Called by every resolver alike.
    virtual void settle(std::vector<BodyState>& states) = 0;

    //- values[0 .. n) combined over the resolvers, entry by entry: the
    //  largest, or the sum. Called by every resolver alike.
    virtual void largest(double* values, int n) = 0;
    virtual void total(double* values, int n) = 0;
};

//- One resolver holds the network whole
struct Alone
{
    void settle() {}
    void rebase() {}
    double largest(double x) { return x; }
    double total(double x) { return x; }

    //- The frame of the walls, in which the energy guard compares the
    //  kinetic energy (pair contacts conserve momentum: their energy change
    //  is the same in any frame); guarded false when walls move apart (they
    //  may do work, and then there is no guard)
    Vector wallFrame(const std::vector<RestingContact>& contacts, bool& guarded)
    {
        Vector frame = Vector::Zero();
        guarded = true;
        bool firstWall = true;
        for (const RestingContact& c : contacts)
        {
            if (!c.wall()) continue;
            if (firstWall) frame = c.wallVelocity;
            guarded = guarded && c.wallVelocity == frame;
            firstWall = false;
        }
        return frame;
    }
};

//- The network spans resolvers: exchange (the caller's) over states
struct Shared
{
    RestingExchange& exchange;
    std::vector<BodyState>& states;

    void settle() { exchange.settle(states); }
    void rebase() { exchange.rebase(states); }
    double largest(double x) { exchange.largest(&x, 1); return x; }
    double total(double x) { exchange.total(&x, 1); return x; }

    //- The walls' common velocity over all resolvers' contacts (guarded
    //  false when they differ: walls moving apart may do work)
    Vector wallFrame(const std::vector<RestingContact>& contacts, bool& guarded)
    {
        const double none = -std::numeric_limits<double>::max();
        // the largest of each component and of its negative, and of the
        // local verdict: min == max everywhere when all walls move alike
        double v[7] = {none, none, none, none, none, none, 0};
        for (const RestingContact& c : contacts)
        {
            if (!c.wall()) continue;
            for (int d = 0; d < 3; ++d)
            {
                v[d] = std::max(v[d], c.wallVelocity[d]);
                v[3 + d] = std::max(v[3 + d], -c.wallVelocity[d]);
            }
        }
        exchange.largest(v, 7);
        guarded = true;
        Vector frame = Vector::Zero();
        if (v[0] == none) return frame;          // no walls anywhere
        for (int d = 0; d < 3; ++d)
        {
            guarded = guarded && v[d] == -v[3 + d];
            frame[d] = v[d];
        }
        return frame;
    }
};

} // namespace hardSphere
