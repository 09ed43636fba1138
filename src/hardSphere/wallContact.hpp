// hardSphere: when does a moving sphere's surface first touch a wall face?
//
// A face is a planar polygon with a unit normal pointing into the domain.
// The sphere touches the face's interior (plane contact whose touching
// point lies inside the polygon), one of its edges (the foot of the contact
// lies on the segment), or one of its corners. The earliest of these is the
// contact; the contact normal points from the sphere centre to the touching
// point, as the closure expects.
#pragma once

#include "contactTime.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace hardSphere {

//- A planar wall face (a mesh boundary face).
struct WallFace
{
    std::vector<Vector> points;        //!< polygon, counter-clockwise seen
                                       //   from the domain side
    Vector centre = Vector::Zero();    //!< a point of its plane (centroid)
    Vector normal = Vector::UnitZ();   //!< unit, pointing into the domain
    Vector velocity = Vector::Zero();  //!< wall surface velocity
    int law = 0;                       //!< index of its ContactLaw
};

//- A face from its points, with its centre taken as the points' mean.
inline WallFace makeWallFace
(
    std::vector<Vector> points,
    const Vector& normal,
    int law,
    const Vector& velocity = Vector::Zero()
)
{
    WallFace face;
    face.points = std::move(points);
    for (const Vector& p : face.points) face.centre += p;
    face.centre /= double(face.points.size());
    face.normal = normal;
    face.velocity = velocity;
    face.law = law;
    return face;
}

//- A predicted touch of a sphere with a face.
struct WallTouch
{
    double time;   //!< from the start of the prediction
    Vector normal; //!< unit, from the sphere centre to the touching point
};

namespace detail {

//- Is p (on the face's plane) inside the polygon, edges included?
inline bool insidePolygon(const WallFace& face, const Vector& p)
{
    const std::size_t n = face.points.size();
    // Scale of the face for an inclusive tolerance on the edges
    double size = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        size = std::max(size, (face.points[(k + 1) % n] - face.points[k]).norm());
    }
    const double tolerance = 1e-12*size*size;
    for (std::size_t k = 0; k < n; ++k)
    {
        const Vector& a = face.points[k];
        const Vector& b = face.points[(k + 1) % n];
        // p must lie on the inner side of every edge (convex face)
        if ((b - a).cross(p - a).dot(face.normal) < -tolerance)
        {
            return false;
        }
    }
    return true;
}

inline void keepEarliest(std::optional<WallTouch>& best, double s, const Vector& n)
{
    if (!best || s < best->time)
    {
        best = WallTouch{s, n};
    }
}

} // namespace detail

//- Earliest touch within [0, horizon] of the sphere (centre x, velocity u,
//  radius r) with the face, or nullopt. Faces are taken as convex (mesh
//  faces of hex/prism/tet meshes are; a non-convex face is still handled
//  correctly through its edges and corners, only its interior test is
//  conservative).
inline std::optional<WallTouch> wallContact
(
    const WallFace& face,
    const Vector& x,
    const Vector& u,
    double r,
    double horizon
)
{
    std::optional<WallTouch> best;
    const Vector v = u - face.velocity;
    const Vector& p0 = face.centre;

    // The face, its edges and corners lie in its plane: a path that stays
    // farther than r from the plane, or runs behind it, touches none of them
    const double heightNow = (x - p0).dot(face.normal);
    const double heightEnd = heightNow + horizon*v.dot(face.normal);
    if (std::min(heightNow, heightEnd) > r || heightNow < 0)
    {
        return std::nullopt;
    }

    if (auto s = spherePlaneContactTime(x, v, r, p0, face.normal, horizon))
    {
        const Vector centre = x + *s*v;
        // Foot of the centre on the plane
        const Vector foot = centre - (centre - p0).dot(face.normal)*face.normal;
        if (detail::insidePolygon(face, foot))
        {
            return WallTouch{*s, -face.normal};
        }
    }

    const std::size_t n = face.points.size();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Vector& a = face.points[k];
        const Vector& b = face.points[(k + 1) % n];
        const double length = (b - a).norm();
        const Vector t = (b - a)/length;
        if (auto s = sphereLineContactTime(x, v, r, a, t, horizon))
        {
            const Vector centre = x + *s*v;
            const double along = (centre - a).dot(t);
            if (along >= 0 && along <= length)
            {
                const Vector touching = a + along*t;
                detail::keepEarliest(best, *s, (touching - centre).normalized());
            }
        }
        if (auto s = spherePointContactTime(x, v, r, a, horizon))
        {
            const Vector centre = x + *s*v;
            detail::keepEarliest(best, *s, (a - centre).normalized());
        }
    }

    // A touch only counts if the sphere approaches the face from its
    // domain side (the centre is in front of the face's plane)
    if (best && (x + best->time*v - p0).dot(face.normal) < 0)
    {
        return std::nullopt;
    }
    return best;
}

//- The point of the face polygon (interior, edges, corners) nearest to x.
inline Vector closestPointOnFace(const WallFace& face, const Vector& x)
{
    const double height = (x - face.centre).dot(face.normal);
    const Vector foot = x - height*face.normal;
    if (detail::insidePolygon(face, foot))
    {
        return foot;
    }
    Vector best = face.points.front();
    double bestDistance = std::numeric_limits<double>::max();
    const std::size_t n = face.points.size();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Vector& a = face.points[k];
        const Vector ab = face.points[(k + 1) % n] - a;
        const double along =
            std::clamp((x - a).dot(ab)/ab.squaredNorm(), 0.0, 1.0);
        const Vector p = a + along*ab;
        const double distance = (x - p).norm();
        if (distance < bestDistance)
        {
            bestDistance = distance;
            best = p;
        }
    }
    return best;
}

//- Distance from point x to the face polygon (interior, edges, corners).
inline double distanceToFace(const WallFace& face, const Vector& x)
{
    const double height = (x - face.centre).dot(face.normal);
    const Vector foot = x - height*face.normal;
    if (detail::insidePolygon(face, foot))
    {
        return std::abs(height);
    }
    return (x - closestPointOnFace(face, x)).norm();
}

} // namespace hardSphere
