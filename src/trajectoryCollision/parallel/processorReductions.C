/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See parcelExchange.H.

  Figures combined over the processors in one reduction (each by its rule:
  sum, max or min), the step's counts among them (sumOverProcessors).
\*---------------------------------------------------------------------------*/

#include "parcelExchange.H"
#include "PstreamReduceOps.H"
#include "DynamicList.H"

#include <type_traits>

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
    // The whole counts of the statistics (hardSphere::StepStatistics::
    // visit), each by its rule, then the extra figures
    DynamicList<label> figures;
    DynamicList<combined> how;
    hardSphere::StepStatistics::visit
    (
        [&](const char*, hardSphere::Combined rule, const auto& c)
        {
            if constexpr (std::is_integral<std::decay_t<decltype(c)>>::value)
            {
                figures.append(label(c));
                how.append
                (
                    rule == hardSphere::Combined::sum ? combined::sum : combined::max
                );
            }
        },
        s
    );
    const label n = figures.size();
    figures.append(extra);
    how.append(rules);
    labelList all(figures);
    reduceTogether(all, List<combined>(how));
    label k = 0;
    hardSphere::StepStatistics::visit
    (
        [&](const char*, hardSphere::Combined, auto& c)
        {
            if constexpr (std::is_integral<std::decay_t<decltype(c)>>::value)
            {
                c = all[k++];
            }
        },
        s
    );
    forAll(extra, m)
    {
        extra[m] = all[n + m];
    }
}


// ************************************************************************* //
