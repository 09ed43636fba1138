/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See restingExchange.H.

  The resting networks across processors: the copies' changes to their
  owners, the owners' velocities to the copies, the sweeps' figures
  combined.
\*---------------------------------------------------------------------------*/

#include "restingExchange.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- Send toProc[q] to each other processor q with a non-empty list,
    //  receive theirs (in place of what was sent)
    void swapLists(Foam::List<Foam::scalarList>& lists)
    {
        using namespace Foam;
        trajectoryCollisionDetail::exchangeTime timing;
        static PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        forAll(lists, q)
        {
            if (q == Pstream::myProcNo() || lists[q].empty()) continue;
            UOPstream os(q, buffers);
            os << lists[q];
        }
        labelList sizes;
        buffers.finishedSends(sizes);
        forAll(lists, q)
        {
            lists[q].clear();
            if (q == Pstream::myProcNo() || sizes[q] == 0) continue;
            UIPstream is(q, buffers);
            is >> lists[q];
        }
        buffers.clear();
    }

    //- Six scalars a body from processor q, for each of n bodies
    void checkSize(const Foam::scalarList& list, const Foam::label n, const Foam::label q)
    {
        if (list.size() != 6*n)
        {
            FatalErrorInFunction
                << "resting exchange: " << list.size()/6 << " bodies from processor "
                << q << ", " << n << " held" << Foam::abort(Foam::FatalError);
        }
    }

    //- values[0 .. n) combined over the processors by rule
    void combineAll
    (
        double* values,
        const int n,
        const Foam::trajectoryCollisionDetail::combined rule
    )
    {
        using namespace Foam;
        scalarList list(n);
        for (int k = 0; k < n; ++k) list[k] = values[k];
        trajectoryCollisionDetail::reduceTogether(list, List<trajectoryCollisionDetail::combined>(n, rule));
        for (int k = 0; k < n; ++k) values[k] = list[k];
    }

    //- Six scalars k of list, as velocity and spin
    void take
    (
        const Foam::scalarList& list,
        const Foam::label k,
        hardSphere::Vector& velocity,
        hardSphere::Vector& spin
    )
    {
        for (int d = 0; d < 3; ++d)
        {
            velocity[d] = list[6*k + d];
            spin[d] = list[6*k + 3 + d];
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryCollisionDetail::restingExchange::put
(
    const hardSphere::BodyState& s,
    scalarList& list,
    const label k
)
{
    for (int d = 0; d < 3; ++d)
    {
        list[6*k + d] = s.sphere.velocity[d];
        list[6*k + 3 + d] = s.sphere.angularVelocity[d];
    }
}


Foam::trajectoryCollisionDetail::restingExchange::restingExchange
(
    const haloStep& halo
)
:
    halo_(halo),
    base_(Pstream::nProcs())
{}


void Foam::trajectoryCollisionDetail::restingExchange::rebase
(
    const std::vector<hardSphere::BodyState>& states
)
{
    forAll(halo_.receivedFrom, q)
    {
        const labelList& copies = halo_.receivedFrom[q];
        base_[q].setSize(6*copies.size());
        forAll(copies, k)
        {
            put(states[copies[k]], base_[q], k);
        }
    }
}


void Foam::trajectoryCollisionDetail::restingExchange::settle
(
    std::vector<hardSphere::BodyState>& states
)
{
    // The changes made here to the copies, to their owners
    List<scalarList> lists(Pstream::nProcs());
    forAll(halo_.receivedFrom, q)
    {
        const labelList& copies = halo_.receivedFrom[q];
        lists[q].setSize(6*copies.size());
        forAll(copies, k)
        {
            put(states[copies[k]], lists[q], k);
        }
        forAll(lists[q], j)
        {
            lists[q][j] -= base_[q][j];
        }
    }
    swapLists(lists);
    forAll(halo_.sentTo, q)
    {
        const labelList& sent = halo_.sentTo[q];
        checkSize(lists[q], sent.size(), q);
        forAll(sent, k)
        {
            hardSphere::Vector dv, dw;
            take(lists[q], k, dv, dw);
            hardSphere::Sphere& s = states[sent[k]].sphere;
            s.velocity += dv;
            s.angularVelocity += dw;
        }
    }

    // The owners' velocities and spins, to the copies
    forAll(halo_.sentTo, q)
    {
        const labelList& sent = halo_.sentTo[q];
        lists[q].setSize(6*sent.size());
        forAll(sent, k)
        {
            put(states[sent[k]], lists[q], k);
        }
    }
    swapLists(lists);
    forAll(halo_.receivedFrom, q)
    {
        const labelList& copies = halo_.receivedFrom[q];
        checkSize(lists[q], copies.size(), q);
        forAll(copies, k)
        {
            hardSphere::Sphere& s = states[copies[k]].sphere;
            take(lists[q], k, s.velocity, s.angularVelocity);
        }
        base_[q] = lists[q];
    }
}


void Foam::trajectoryCollisionDetail::restingExchange::largest
(
    double* values,
    int n
)
{
    combineAll(values, n, combined::max);
}


void Foam::trajectoryCollisionDetail::restingExchange::total
(
    double* values,
    int n
)
{
    combineAll(values, n, combined::sum);
}


// ************************************************************************* //
