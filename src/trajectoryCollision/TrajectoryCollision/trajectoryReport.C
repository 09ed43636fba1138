/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryReport.H.
\*---------------------------------------------------------------------------*/

#include "trajectoryReport.H"
#include "OSspecific.H"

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
    filePtr_()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::vector<Foam::trajectoryReport::column> Foam::trajectoryReport::columns
(
    const hardSphere::StepStatistics& s,
    const scalar cpu,
    const parallelFigures& p
) const
{
    const hardSphere::StepStatistics& t = totals_;
    auto count = [](const char* name, long c) { return column{name, true, c, 0}; };
    auto value = [](const char* name, scalar v) { return column{name, false, 0, v}; };
    return
    {
        value("time", time_.value()),
        count("pair", s.pairCollisions),
        count("wall", s.wallCollisions),
        count("maxEvents", s.maxEventsOfOneBody),
        count("capped", s.cappedEvents),
        count("tc", s.elasticByTC),
        count("bias", s.overlapBias),
        value("dissipated", s.energyDissipated),
        count("wallOverlaps", s.wallOverlaps),
        count("sumPair", t.pairCollisions),
        count("sumWall", t.wallCollisions),
        count("sumCapped", t.cappedEvents),
        count("sumTc", t.elasticByTC),
        count("sumBias", t.overlapBias),
        value("sumDissipated", t.energyDissipated),
        count("resting", s.restingContacts),
        count("sweeps", s.restingSweeps),
        value("cpu", cpu),
        count("redone", s.restingRedone),
        count("unsolved", s.restingUnsolved),
        value("cpuMin", p.parallel ? p.cpuMin : cpu),
        value("cpuMax", p.parallel ? p.cpuMax : cpu),
        count("replicated", p.parallel && !p.halo),
        count("copies", p.copies),
        count("copiesMax", p.copiesMax),
        count("ownMin", p.ownMin),
        count("ownMax", p.ownMax),
        count("bytesMax", p.bytesMax),
        count("tainted", p.tainted),
        count("cluster", s.largestCluster)
    };
}


void Foam::trajectoryReport::logLine
(
    const hardSphere::StepStatistics& s,
    const scalar cpu,
    const bool resting,
    const bool gravity,
    const parallelFigures& p
) const
{
    Info<< "    trajectory: pair " << s.pairCollisions
        << ", wall " << s.wallCollisions
        << ", most events of one parcel " << s.maxEventsOfOneBody
        << ", capped " << s.cappedEvents
        << ", TC " << s.elasticByTC
        << ", overlap bias " << s.overlapBias
        << ", dissipated " << s.energyDissipated << " J"
        << ", wall overlaps " << s.wallOverlaps
        << ", cpu " << 1e3*cpu << " ms"
        << ", largest cluster " << s.largestCluster;
    if (resting)
    {
        Info<< ", resting " << s.restingContacts
            << " (sweeps " << s.restingSweeps
            << ", guard redone " << s.restingRedone
            << ", unsolved " << s.restingUnsolved << ')';
    }
    if (gravity)
    {
        Info<< ", settled " << s.settled;
    }
    if (p.parallel)
    {
        Info<< ", cpu max " << 1e3*p.cpuMax << " ms, "
            << (p.halo ? "halo" : "replicated")
            << " (copies " << p.copies << ", most " << p.copiesMax
            << ", tainted " << p.tainted << ')';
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
        << "# cpu: CPU time of the model in the step (this processor) [s]"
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
        << " tainted: own parcels the halo check found tainted" << nl
        << "# cluster: parcels in the largest cluster of the step (joined by"
        << " its pair collisions and resting contacts; decomposed: on one"
        << " processor, its own parcels and copies)" << nl
        << "#";
    for (const column& c : cols)
    {
        os  << ' ' << c.name;
    }
    os  << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    logLine(step, cpu, resting, gravity, parallel);

    if (!Pstream::master())
    {
        return;
    }
    const std::vector<column> cols(columns(step, cpu, parallel));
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
