/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See parcelExchange.H.

  Figures combined over the processors in one reduction (each by its rule:
  sum, max or min), the step's counts among them (sumOverProcessors).
\*---------------------------------------------------------------------------*/

#include "parcelExchange.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- The figures of two processors combined, entry by entry
    template<class T>
    struct eachCombined
    {
        const Foam::List<Foam::trajectoryCollisionDetail::combined>& rules;

        Foam::List<T> operator()(const Foam::List<T>& a, const Foam::List<T>& b) const
        {
            using Foam::trajectoryCollisionDetail::combined;
            Foam::List<T> c(a.size());
            forAll(c, k)
            {
                c[k] =
                    rules[k] == combined::sum ? T(a[k] + b[k])
                  : rules[k] == combined::max ? Foam::max(a[k], b[k])
                  : Foam::min(a[k], b[k]);
            }
            return c;
        }
    };

    template<class T>
    void reduceEach
    (
        Foam::List<T>& values,
        const Foam::List<Foam::trajectoryCollisionDetail::combined>& rules
    )
    {
        if (values.size() != rules.size())
        {
            FatalErrorInFunction
                << values.size() << " figures, " << rules.size() << " rules"
                << Foam::abort(Foam::FatalError);
        }
        Foam::trajectoryCollisionDetail::exchangeTime timing;
        Foam::reduce(values, eachCombined<T>{rules});
    }
}


void Foam::trajectoryCollisionDetail::reduceTogether
(
    labelList& values,
    const List<combined>& rules
)
{
    reduceEach(values, rules);
}


void Foam::trajectoryCollisionDetail::reduceTogether
(
    scalarList& values,
    const List<combined>& rules
)
{
    reduceEach(values, rules);
}


void Foam::trajectoryCollisionDetail::sumOverProcessors
(
    hardSphere::StepStatistics& s,
    labelList& extra,
    const List<combined>& rules
)
{
    const combined sum = combined::sum, max = combined::max;
    labelList figures
    ({
        label(s.pairCollisions), label(s.wallCollisions), label(s.cappedEvents),
        label(s.elasticByTC), label(s.overlapBias), label(s.wallOverlaps),
        label(s.restingContacts), label(s.restingRedone),
        label(s.restingUnsolved), label(s.settled),
        label(s.maxEventsOfOneBody), label(s.restingSweeps),
        label(s.largestCluster)
    });
    List<combined> how
    ({
        sum, sum, sum, sum, sum, sum, sum, sum, sum, sum, max, max, max
    });
    const label n = figures.size();
    figures.append(extra);
    how.append(rules);
    reduceTogether(figures, how);
    s.pairCollisions = figures[0];
    s.wallCollisions = figures[1];
    s.cappedEvents = figures[2];
    s.elasticByTC = figures[3];
    s.overlapBias = figures[4];
    s.wallOverlaps = figures[5];
    s.restingContacts = figures[6];
    s.restingRedone = figures[7];
    s.restingUnsolved = figures[8];
    s.settled = figures[9];
    s.maxEventsOfOneBody = figures[10];
    s.restingSweeps = figures[11];
    s.largestCluster = figures[12];
    forAll(extra, k)
    {
        extra[k] = figures[n + k];
    }
}


// ************************************************************************* //
