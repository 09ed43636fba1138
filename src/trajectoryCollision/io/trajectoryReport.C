/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryReport.H.
\*---------------------------------------------------------------------------*/

#include "trajectoryReport.H"
#include "OSspecific.H"

#include <cstring>
#include <type_traits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- The legend of collisions.dat: what each column holds (the
    //  cumulative ones are columns firstSum to lastSum)
    void writeLegend
    (
        Foam::Ostream& os,
        const Foam::label firstSum,
        const Foam::label lastSum
    )
    {
        using Foam::nl;
        os  << "# trajectory collision model: counts per step and since the"
            << " start of this run" << nl
            << "# time: end of the step [s]; pair, wall: collisions in the step;"
            << " maxEvents: most collisions of one parcel in the step;" << nl
            << "# capped: collisions dropped by maxEventsPerParcel;"
            << " tc: collisions made elastic by the TC rule;" << nl
            << "# bias: contacts found overlapping, given the restitution that"
            << " clears the overlap within a step;" << nl
            << "# dissipated: kinetic energy dissipated [J];"
            << " wallOverlaps: parcels inside a wall by more than 1e-6 r at the"
            << " start of the step (the end of the previous one);"
            << nl
            << "# columns " << firstSum << '-' << lastSum
            << ": cumulative pair, wall, capped, tc, bias, dissipated" << nl
            << "# resting: contacts resolved as resting (plastic) contacts in the"
            << " step; sweeps: sweeps their solution took;" << nl
            << "# cpu: CPU time of the model's work in the step (this processor;"
            << " decomposed: less the time in its exchanges) [s]"
            << nl
            << "# redone, unsolved: resting solutions the energy guard redid by"
            << " plain Gauss-Seidel, or left to the collisions (kinetic energy"
            << " would have risen)" << nl
            << "# decomposed runs: cpuMin, cpuMax: the least and the most CPU time"
            << " of one processor [s]; replicated: 1 when every processor resolved every parcel"
            << " (the halo check rejected the step, or parallel replicated);"
            << nl
            << "# copies: copies of other processors' parcels held (all"
            << " processors; copiesMax: most on one); ownMin, ownMax: own parcels"
            << " of one processor; bytesMax: most bytes one processor sent;"
            << " facesMax: most wall faces one processor held (those near its"
            << " parcels);"
            << " tainted: own parcels the halo check found tainted (or within"
            << " reach of a sped-up parcel the halo did not hold with them)" << nl
            << "# cluster: parcels in the largest cluster of the step (joined by"
            << " its pair collisions and resting contacts; decomposed: on one"
            << " processor, its own parcels and copies);"
            << " settled: bounce series that ended in the step" << nl
            << "# exchangeMax: most CPU time one processor spent in the model's"
            << " exchanges, waiting for the others included [s]" << nl
            << "# cpuMeanMin, cpuMeanMax: each processor's mean cpu per step in"
            << " this run, over the steps after the first (at the first: its"
            << " cpu), least and most over the processors [s]" << nl
            << "# restingAcross: resting networks (parcels joined by resting"
            << " contacts) of a processor's parcels with copies of others', summed:"
            << " solved by those processors together" << nl
            << "# impacts: of the resting contacts, impacts of touching pairs"
            << " solved with them (networkImpacts); plasticImpacts: resting"
            << " solutions whose impacts the energy guard made plastic" << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::trajectoryReport::trajectoryReport
(
    const Time& time,
    const word& cloudName
)
:
    time_(time),
    cloudName_(cloudName),
    totals_(),
    cpuSum_(0),
    cpuSteps_(0),
    filePtr_()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::trajectoryReport::column Foam::trajectoryReport::statColumn
(
    const hardSphere::StepStatistics& st,
    const char* field,
    column c
)
{
    hardSphere::StepStatistics::visit
    (
        [&](const char* name, hardSphere::Combined, const auto& v)
        {
            if (std::strcmp(name, field) != 0) return;
            if constexpr (std::is_integral<std::decay_t<decltype(v)>>::value)
            {
                c.count = v;
            }
            else
            {
                c.isCount = false;
                c.value = v;
            }
        },
        st
    );
    return c;
}


std::vector<Foam::trajectoryReport::column> Foam::trajectoryReport::columns
(
    const hardSphere::StepStatistics& s,
    const scalar cpu,
    const parallelFigures& p
) const
{
    const hardSphere::StepStatistics& t = totals_;
    auto count = [](const char* name, long c, const char* label, shown when)
    {
        return column{name, true, c, 0, label, when, "", 1};
    };
    auto value = [](const char* name, scalar v, const char* label, shown when,
                    const char* unit, scalar scale)
    {
        return column{name, false, 0, v, label, when, unit, scale};
    };
    auto stat = [](const hardSphere::StepStatistics& st, const char* field,
                   const char* name, const char* label, shown when)
    {
        return statColumn(st, field, column{name, true, 0, 0, label, when, "", 1});
    };
    const shown A = shown::always, N = shown::never, R = shown::resting;
    const shown G = shown::gravity, P = shown::parallel;
    column dissipated = stat(s, "dissipated", "dissipated", "dissipated", A);
    dissipated.unit = " J";
    return
    {
        value("time", time_.value(), "", N, "", 1),
        stat(s, "pair", "pair", "pair", A),
        stat(s, "wall", "wall", "wall", A),
        stat(s, "maxEvents", "maxEvents", "most events of one parcel", A),
        stat(s, "capped", "capped", "capped", A),
        stat(s, "tc", "tc", "TC", A),
        stat(s, "bias", "bias", "overlap bias", A),
        dissipated,
        stat(s, "wallOverlaps", "wallOverlaps", "wall overlaps", A),
        stat(t, "pair", "sumPair", "", N),
        stat(t, "wall", "sumWall", "", N),
        stat(t, "capped", "sumCapped", "", N),
        stat(t, "tc", "sumTc", "", N),
        stat(t, "bias", "sumBias", "", N),
        stat(t, "dissipated", "sumDissipated", "", N),
        stat(s, "resting", "resting", "resting", R),
        stat(s, "sweeps", "sweeps", "sweeps", R),
        value("cpu", cpu, "cpu", A, " ms", 1e3),
        stat(s, "redone", "redone", "guard redone", R),
        stat(s, "unsolved", "unsolved", "unsolved", R),
        value("cpuMin", p.parallel ? p.cpuMin : cpu, "cpu min", P, " ms", 1e3),
        value("cpuMax", p.parallel ? p.cpuMax : cpu, "cpu max", P, " ms", 1e3),
        count("replicated", p.parallel && !p.halo, "replicated", P),
        count("copies", p.copies, "copies", P),
        count("copiesMax", p.copiesMax, "most copies", P),
        count("ownMin", p.ownMin, "", N),
        count("ownMax", p.ownMax, "", N),
        count("bytesMax", p.bytesMax, "", N),
        count("facesMax", p.facesMax, "most wall faces", P),
        count("tainted", p.tainted, "tainted", P),
        stat(s, "cluster", "cluster", "largest cluster", A),
        stat(s, "settled", "settled", "settled", G),
        value("exchangeMax", p.exchangeMax, "exchanges max", P, " ms", 1e3),
        value("cpuMeanMin", p.cpuMeanMin, "", N, "", 1),
        value("cpuMeanMax", p.cpuMeanMax, "", N, "", 1),
        count("restingAcross", p.restingAcross, "resting across", P),
        stat(s, "impacts", "impacts", "impacts", R),
        stat(s, "plasticImpacts", "plasticImpacts", "impacts made plastic", R)
    };
}


void Foam::trajectoryReport::logLine
(
    const std::vector<column>& cols,
    const bool resting,
    const bool gravity,
    const bool parallel
) const
{
    Info<< "    trajectory:";
    const char* separator = " ";
    for (const column& c : cols)
    {
        const bool show =
            c.when == shown::always
         || (c.when == shown::resting && resting)
         || (c.when == shown::gravity && gravity)
         || (c.when == shown::parallel && parallel);
        if (!show)
        {
            continue;
        }
        Info<< separator << c.label << ' ';
        if (c.isCount)
        {
            Info<< c.count;
        }
        else
        {
            Info<< c.logScale*c.value;
        }
        Info<< c.unit;
        separator = ", ";
    }
    Info<< nl;
}


void Foam::trajectoryReport::openFile(const std::vector<column>& cols)
{
    const fileName dir
    (
        time_.globalPath()/"postProcessing"/cloudName_
       /"trajectoryCollision"/Time::timeName(time_.startTime().value())
    );
    mkDir(dir);
    filePtr_.reset(new OFstream(dir/"collisions.dat"));

    // The cumulative columns, numbered from 1 as the file's readers do
    label firstSum = 0, lastSum = 0;
    for (size_t c = 0; c < cols.size(); ++c)
    {
        if (word(cols[c].name) == "sumPair") firstSum = c + 1;
        if (word(cols[c].name) == "sumDissipated") lastSum = c + 1;
    }

    OFstream& os = filePtr_();
    writeLegend(os, firstSum, lastSum);
    os  << "#";
    for (const column& c : cols)
    {
        os  << ' ' << c.name;
    }
    os  << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::trajectoryReport::meanCpu(const scalar cpu)
{
    if (cpuSteps_++ == 0)
    {
        return cpu;
    }
    cpuSum_ += cpu;
    return cpuSum_/(cpuSteps_ - 1);
}


void Foam::trajectoryReport::write
(
    const hardSphere::StepStatistics& step,
    const scalar cpu,
    const bool resting,
    const bool gravity,
    const parallelFigures& parallel
)
{
    totals_ += step;
    const std::vector<column> cols(columns(step, cpu, parallel));
    logLine(cols, resting, gravity, parallel.parallel);

    if (!Pstream::master())
    {
        return;
    }
    if (!filePtr_.valid())
    {
        openFile(cols);
    }
    OFstream& os = filePtr_();
    for (size_t c = 0; c < cols.size(); ++c)
    {
        if (c > 0)
        {
            os  << ' ';
        }
        if (cols[c].isCount)
        {
            os  << cols[c].count;
        }
        else
        {
            os  << cols[c].value;
        }
    }
    os  << endl;
}


// ************************************************************************* //
