/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Class
    Foam::trajectoryRestart

Description
    The impulses of the resting contacts (beds, piles) kept across a
    restart: the warm start of the first step after it is the one the
    uninterrupted run would have had, so a restarted bed gives the states
    of the uninterrupted run.

    Written at every write time, by each processor, as
        <time>/uniform/lagrangian/<cloud>/<cloud>RestingContacts
    (processor<N>/<time>/... in a decomposed case), a dictionary with, for
    each carried contact whose first body is one of this processor's
    parcels at the write (decomposed, after a step the halo resolved: of
    its parcels of that step, whose contacts it holds alone, see
    distributedWarmStart.H):
        bodies      (origProc origId of the first body, origProc origId of
                    the second (-1 -1 at a wall), the wall face's identity
                    (-1: a pair), the periodic image), one line a contact
        impulses    (normal impulse, tangential impulse (from the first
                    body)), 17 digits: exact
        faceCentres the wall face's centre ((0 0 0) for a pair)
    At start-up every processor reads its own file (decomposePar copies a
    serial case's file to every processor: duplicates are the same
    contact). Before the first step the contacts go to the processors of
    their parcels through directories (the processor of a parcel
    identity's hash learns where the parcel is and gets its contacts), so
    that each processor ends with its own parcels' contacts only, whatever
    the decomposition was at the write: no processor holds every contact.
    A wall face is found, at the processor of its centre's hash, among
    every processor's faces with that centre: by its identity, or, when
    the faces are numbered otherwise (another decomposition), by its
    centre; a contact whose face is not found is dropped (its warm start
    from zero; the log counts them). No file (a
    first start, an older case): nothing carried.

SourceFiles
    trajectoryRestart.C
    restartRouting.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoryRestart_H
#define trajectoryRestart_H

#include "regIOobject.H"
#include "polyMesh.H"
#include "parcelExchange.H"
#include "warmStart.hpp"
#include "trajectoryWallFaces.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

namespace trajectoryCollisionDetail
{

//- A carried resting contact as a restart reads, routes and writes it:
//  the contact (its record, packedCarried) and its wall face's centre
//  ((0 0 0) for a pair), by which a face is found when another
//  decomposition numbers the faces otherwise
struct restartContact
{
    hardSphere::CarriedContact contact;
    vector faceCentre = Zero;

    template<class Record, class Visitor>
    static void visit(Record& r, Visitor& v)
    {
        packedCarried::visit(r, v);
        v(r.faceCentre);
    }
};

} // End namespace trajectoryCollisionDetail


/*---------------------------------------------------------------------------*\
                      Class trajectoryRestart Declaration
\*---------------------------------------------------------------------------*/

class trajectoryRestart
:
    public regIOobject
{
public:

    //- The identities (origProc, origId) of the parcels whose contacts
    //  this processor writes (its parcels at the write, or those of the
    //  last step when it holds theirs only: distributedWarmStart.H)
    typedef std::function<void(std::vector<hardSphere::BodyId>&)>
        localIdentities;

private:

    //- The resolver whose carried impulses are written and read
    hardSphere::StepResolver& resolver_;

    //- The parcels whose contacts this processor writes
    localIdentities local_;

    //- The wall faces (identities, centres)
    const trajectoryWallFaces& faces_;

    //- Contacts read at start-up (this processor's file), packed
    trajectoryCollisionDetail::packedRecords read_;

    //- Have they gone to their parcels' processors (load)?
    bool loaded_ = false;


    // Private Member Functions

        //- Log the contacts carried (counted: by their first parcels'
        //  directories) and dropped (their wall face not found), summed
        void report(label counted, label dropped) const;

        //- The contacts written: before the first step those read, as they
        //  were, else the carried contacts of this processor's parcels
        std::vector<trajectoryCollisionDetail::restartContact> written() const;


public:

    //- Runtime type information (read and written as a dictionary)
    TypeName("dictionary");


    // Constructors

        //- Construct for the cloud, reading this processor's file if present
        trajectoryRestart
        (
            const polyMesh& mesh,
            const word& cloudName,
            hardSphere::StepResolver& resolver,
            const localIdentities& local,
            const trajectoryWallFaces& faces
        );


    //- Destructor
    virtual ~trajectoryRestart() = default;


    // Member Functions

        //- Have the contacts read at start-up been loaded?
        bool loaded() const
        {
            return loaded_;
        }

        //- Before the first step, on every processor alike (the first nOwn
        //  of bodies are this processor's parcels): the contacts read at
        //  start-up to the processors of their parcels, into the
        //  resolver's carried impulses; log them
        void load(const std::vector<hardSphere::Body>& bodies, label nOwn);

        //- Read this processor's file
        virtual bool readData(Istream& is);

        //- Write this processor's parcels' carried contacts (before the
        //  first step, which loads them: those read, as they were)
        virtual bool writeData(Ostream& os) const;

        //- Always in ASCII, uncompressed: a dictionary's lists written in
        //  binary (writeFormat binary) cannot be read back as a dictionary
        #if OPENFOAM >= 2006
        virtual bool writeObject
        (
            IOstreamOption streamOpt,
            const bool writeOnProc
        ) const;
        #else
        virtual bool writeObject
        (
            IOstream::streamFormat fmt,
            IOstream::versionNumber ver,
            IOstream::compressionType cmp,
            const bool valid
        ) const;
        #endif
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
