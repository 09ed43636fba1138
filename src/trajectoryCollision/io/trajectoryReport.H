/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryReport

Description
    What the model reports of each step: one log line, and one row of
    postProcessing/<cloud>/trajectoryCollision/<t0>/collisions.dat (master
    only), with the counts of the step and since the start of the run.

    The file is written from one column table (name, value): its header
    line of names and its rows come from the same list, so they cannot
    disagree. applications/scripts/collisionsDat.py reads the columns by
    these names.

SourceFiles
    trajectoryReport.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryReport_H
#define trajectoryReport_H

#include "Time.H"
#include "OFstream.H"
#include "stepResolver.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A decomposed step's figures (all over the processors)
struct parallelFigures
{
    bool parallel = false;   //!< a decomposed run
    bool halo = false;       //!< resolved with copies (false: replicated)
    label copies = 0;        //!< copies held, summed over processors
    label copiesMax = 0;     //!< most copies on one processor
    label ownMin = 0;        //!< fewest own parcels on one processor
    label ownMax = 0;        //!< most own parcels on one processor
    label bytesMax = 0;      //!< most bytes one processor sent (copies and
                             //   their histories)
    label tainted = 0;       //!< own parcels the check found tainted
    label facesMax = 0;      //!< most wall faces one processor held
    label restingAcross = 0; //!< resting networks across processors (own
                             //   parcels with copies), summed: the halo
                             //   leaves the step to the replicated one
    scalar cpuMin = 0;       //!< the model's CPU time, least of one processor
    scalar cpuMax = 0;       //!< the model's CPU time, most of one processor
    scalar exchangeMax = 0;  //!< CPU time in the model's exchanges (waiting
                             //   for the others included), most of one
    scalar cpuMeanMin = 0;   //!< each processor's mean CPU time per step
    scalar cpuMeanMax = 0;   //   in this run (meanCpu): least and most
};


/*---------------------------------------------------------------------------*\
                      Class trajectoryReport Declaration
\*---------------------------------------------------------------------------*/

class trajectoryReport
{
    // Private data

        //- The run's time
        const Time& time_;

        //- The cloud's name, for the output folder
        const word cloudName_;

        //- Counts since the start of this run
        hardSphere::StepStatistics totals_;

        //- This processor's model CPU time summed over this run's steps
        //  after its first, and the steps of this run so far (meanCpu)
        scalar cpuSum_;
        label cpuSteps_;

        //- collisions.dat (master only, opened at the first row)
        autoPtr<OFstream> filePtr_;


    // Private Member Functions

        //- When a column is in the log line
        enum class shown { always, never, resting, gravity, parallel };

        //- One column of collisions.dat: a count, or a real value; in the
        //  log line (when shown) as "label value unit", the value times
        //  logScale
        struct column
        {
            const char* name;
            bool isCount;
            long count;
            scalar value;
            const char* label;
            shown when;
            const char* unit;
            scalar logScale;
        };

        //- Column c with the count of st named field
        //  (hardSphere::StepStatistics::visit): a real value if not whole
        static column statColumn
        (
            const hardSphere::StepStatistics& st,
            const char* field,
            column c
        );

        //- The columns of a row, in their order (the log line's order too)
        std::vector<column> columns
        (
            const hardSphere::StepStatistics& step,
            const scalar cpu,
            const parallelFigures& parallel
        ) const;

        //- Log the step's line from the columns (the resting ones when
        //  resting contacts are on, settled under gravity, the parallel
        //  ones in a decomposed run)
        void logLine
        (
            const std::vector<column>& cols,
            const bool resting,
            const bool gravity,
            const bool parallel
        ) const;

        //- Open collisions.dat on the master and write its header
        void openFile(const std::vector<column>& cols);


public:

    // Constructors

        //- For the cloud of this name
        trajectoryReport(const Time& time, const word& cloudName);

        //- No copy: the file belongs to one report
        trajectoryReport(const trajectoryReport&) = delete;

        //- No copy assignment
        void operator=(const trajectoryReport&) = delete;


    // Member Functions

        //- This processor's mean model CPU time per step in this run,
        //  with this step's cpu added: over the steps after the run's
        //  first (which also builds the model's storage; at the first
        //  step, its cpu)
        scalar meanCpu(const scalar cpu);

        //- Add the step to the totals, log its line (resting contacts and
        //  settled parcels when switched on) and write its row; cpu: the
        //  model's CPU time in the step [s] (this processor's); parallel:
        //  the decomposed step's figures
        void write
        (
            const hardSphere::StepStatistics& step,
            const scalar cpu,
            const bool resting,
            const bool gravity,
            const parallelFigures& parallel
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
