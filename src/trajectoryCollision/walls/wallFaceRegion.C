/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See trajectoryWallFaces.H.

  The region of wall faces a processor holds when decomposed: grown to
  cover what its bodies need, shrunk after steps of holding far more, the
  same on every processor in a replicated step; the faces in it fetched
  from their processors (point to point, as requests and answers).
\*---------------------------------------------------------------------------*/

#include "trajectoryWallFaces.H"
#include "foamEigen.H"
#include "parcelExchange.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"

// * * * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;
    using namespace Foam::trajectoryCollisionDetail;

    scalar extent(const hardSphere::Box& b)
    {
        return b.empty() ? 0 : (b.upper - b.lower).sum();
    }

    //- Faces as they travel: the points of each, their count, normal, law
    //  and identity
    struct packedFaces
    {
        Foam::DynamicList<Foam::point> points;
        Foam::DynamicList<label> sizes;
        Foam::DynamicList<Foam::vector> normals;
        Foam::DynamicList<label> laws;
        Foam::DynamicList<label> ids;

        void append(const hardSphere::WallFace& f)
        {
            using Foam::trajectoryCollisionDetail::toFoam;
            for (const hardSphere::Vector& x : f.points)
            {
                points.append(toFoam(x));
            }
            sizes.append(f.points.size());
            normals.append(toFoam(f.normal));
            laws.append(f.law);
            ids.append(label(f.id));
        }

        void write(Foam::Ostream& os) const
        {
            os << points << sizes << normals << laws << ids;
        }

        void read(Foam::Istream& is)
        {
            Foam::List<Foam::point> p;
            Foam::List<Foam::vector> n;
            Foam::labelList s, l, i;
            is >> p >> s >> n >> l >> i;
            points = p;
            sizes = s;
            normals = n;
            laws = l;
            ids = i;
        }

        void unpackTo(std::vector<hardSphere::WallFace>& faces) const
        {
            using Foam::trajectoryCollisionDetail::toEigen;
            label start = 0;
            forAll(sizes, facei)
            {
                std::vector<hardSphere::Vector> polygon;
                for (label k = 0; k < sizes[facei]; ++k)
                {
                    polygon.push_back(toEigen(points[start + k]));
                }
                start += sizes[facei];
                faces.push_back
                (
                    hardSphere::makeWallFace
                    (
                        polygon, toEigen(normals[facei]), laws[facei]
                    )
                );
                faces.back().id = ids[facei];
            }
        }
    };

    //- The region's margin beyond what the bodies need: a tenth of its size
    const scalar regionSlack = 0.1;

    //- A region this many times larger (in its edges' sum) than needed, for
    //  this many steps in a row, is shrunk
    const scalar oversizedFactor = 2;
    const label oversizedSteps = 20;
    //- Ask the processors whose faces lie in the new region (changed) for
    //  them; the sizes of the requests received
    labelList askForFaces
    (
        const bool changed,
        const std::vector<hardSphere::Box>& processorBoxes,
        const hardSphere::Box& region,
        PstreamBuffers& requests
    )
    {
        if (changed)
        {
            for (label proci = 0; proci < label(processorBoxes.size()); ++proci)
            {
                if
                (
                    proci != Pstream::myProcNo()
                 && processorBoxes[proci].meets(region)
                )
                {
                    UOPstream os(proci, requests);
                    os << pack(region);
                }
            }
        }
        labelList sizes;
        {
            exchangeTime timing;
            requests.finishedSends(sizes);
        }
        return sizes;
    }

    //- Answer each request with the own faces in the region asked for
    void answerAsked
    (
        const labelList& sizes,
        const std::vector<hardSphere::WallFace>& own,
        const std::vector<hardSphere::Box>& ownBoxes,
        PstreamBuffers& requests,
        PstreamBuffers& replies
    )
    {
        forAll(sizes, proci)
        {
            if (proci == Pstream::myProcNo() || sizes[proci] == 0) continue;
            packedBox asked;
            {
                UIPstream is(proci, requests);
                is >> asked;
            }
            const hardSphere::Box box = unpackBox(asked);
            packedFaces answer;
            for (std::size_t f = 0; f < own.size(); ++f)
            {
                if (ownBoxes[f].meets(box))
                {
                    answer.append(own[f]);
                }
            }
            UOPstream os(proci, replies);
            answer.write(os);
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::trajectoryWallFaces::fetch
(
    const bool changed,
    hardSphere::StepResolver& resolver
)
{
    using namespace trajectoryCollisionDetail;

    PstreamBuffers requests(Pstream::commsTypes::nonBlocking);
    labelList sizes =
        askForFaces(changed, processorBoxes_, region_, requests);
    PstreamBuffers replies(Pstream::commsTypes::nonBlocking);
    answerAsked(sizes, own_, ownBoxes_, requests, replies);
    {
        exchangeTime timing;
        replies.finishedSends(sizes);
    }

    if (!changed)
    {
        return;
    }
    std::vector<hardSphere::WallFace> faces;
    for (std::size_t f = 0; f < own_.size(); ++f)
    {
        if (ownBoxes_[f].meets(region_))
        {
            faces.push_back(own_[f]);
        }
    }
    forAll(sizes, proci)
    {
        if (proci == Pstream::myProcNo() || sizes[proci] == 0) continue;
        UIPstream is(proci, replies);
        packedFaces theirs;
        theirs.read(is);
        theirs.unpackTo(faces);
    }
    // In the order of their identities (the serial order of a serial run)
    std::sort
    (
        faces.begin(), faces.end(),
        [](const hardSphere::WallFace& a, const hardSphere::WallFace& b)
        {
            return a.id < b.id;
        }
    );
    held_ = faces.size();
    setWalls(resolver, std::move(faces));
    resolver.setWallRegion(&region_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::trajectoryWallFaces::cover
(
    const hardSphere::Box& need,
    const bool replicated,
    hardSphere::StepResolver& resolver
)
{
    if (holdsAll_)
    {
        return;
    }

    hardSphere::Box target = need;
    if (!target.empty())
    {
        target.grow(regionSlack*(target.upper - target.lower).maxCoeff());
    }

    hardSphere::Box next = region_;
    if (replicated)
    {
        // The same region on every processor: the union of all
        next.include(target);
        vector lower = trajectoryCollisionDetail::toFoam(next.lower);
        vector upper = trajectoryCollisionDetail::toFoam(next.upper);
        {
            trajectoryCollisionDetail::exchangeTime timing;
            reduce(lower, minOp<vector>());
            reduce(upper, maxOp<vector>());
        }
        next.lower = trajectoryCollisionDetail::toEigen(lower);
        next.upper = trajectoryCollisionDetail::toEigen(upper);
        oversized_ = 0;
    }
    else if (!need.empty() && !region_.contains(need))
    {
        next = target;
        oversized_ = 0;
    }
    else if (!need.empty() && extent(region_) > oversizedFactor*extent(target))
    {
        if (++oversized_ > oversizedSteps)
        {
            next = target;
            oversized_ = 0;
        }
    }
    else
    {
        oversized_ = 0;
    }

    const bool changed =
        next.lower != region_.lower || next.upper != region_.upper;
    label anyChanged = changed;
    {
        trajectoryCollisionDetail::exchangeTime timing;
        reduce(anyChanged, sumOp<label>());
    }
    if (anyChanged == 0)
    {
        return;
    }
    region_ = next;
    fetch(changed, resolver);
}


void Foam::trajectoryWallFaces::holdAll(hardSphere::StepResolver& resolver)
{
    if (holdsAll_)
    {
        return;
    }
    for (const hardSphere::Box& b : processorBoxes_)
    {
        region_.include(b);
    }
    fetch(true, resolver);
    resolver.setWallRegion(nullptr);
    holdsAll_ = true;
}


// ************************************************************************* //
