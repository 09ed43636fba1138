// hardSphere: a wall face (a mesh boundary face) as the contact search
// sees it: its polygon, plane and law; a non-convex or warped face (snappy-
// HexMesh and polyhedral meshes make them) split into triangles by ear
// clipping in its mean plane, each triangle with its own plane.
#pragma once

#include "inputCheck.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
    std::int64_t id = -1;              //!< identity (the same in every
                                       //   resolver that holds the face);
                                       //   -1: its index

    //- Triangles (point indices, counter-clockwise seen from the domain) of
    //  a non-convex or warped face; empty for a convex planar face
    std::vector<std::array<int, 3>> triangles;

    //- Largest distance of a point from the plane (centre, normal)
    double warp = 0;
};

namespace detail {

//- Twice the signed area of the triangle abc seen along n
inline double signedArea(const Vector& a, const Vector& b, const Vector& c, const Vector& n)
{
    return (b - a).cross(c - a).dot(n);
}

//- Is the face convex seen along its normal (every turn to the left)?
inline bool isConvex(const std::vector<Vector>& points, const Vector& n, double tolerance)
{
    const std::size_t m = points.size();
    for (std::size_t k = 0; k < m; ++k)
    {
        const Vector& a = points[(k + m - 1) % m];
        const Vector& b = points[k];
        const Vector& c = points[(k + 1) % m];
        if (signedArea(a, b, c, n) < -tolerance)
        {
            return false;
        }
    }
    return true;
}

//- Is p inside the triangle abc seen along n (edges included)?
inline bool insideTriangle
(
    const Vector& a, const Vector& b, const Vector& c,
    const Vector& p, const Vector& n, double tolerance
)
{
    return signedArea(a, b, p, n) >= -tolerance
        && signedArea(b, c, p, n) >= -tolerance
        && signedArea(c, a, p, n) >= -tolerance;
}

//- Ear clipping of a simple polygon, counter-clockwise seen along n; a
//  polygon with no ear left (degenerate) is closed by a fan.
inline std::vector<std::array<int, 3>> earClip
(
    const std::vector<Vector>& points,
    const Vector& n,
    double tolerance
)
{
    std::vector<int> left(points.size());
    for (std::size_t k = 0; k < left.size(); ++k) left[k] = int(k);

    std::vector<std::array<int, 3>> triangles;
    while (left.size() > 3)
    {
        const std::size_t m = left.size();
        bool clipped = false;
        for (std::size_t k = 0; k < m && !clipped; ++k)
        {
            const int ia = left[(k + m - 1) % m], ib = left[k], ic = left[(k + 1) % m];
            const Vector& a = points[ia];
            const Vector& b = points[ib];
            const Vector& c = points[ic];
            if (!(signedArea(a, b, c, n) > tolerance))
            {
                continue;   // a reflex or flat corner is no ear
            }
            bool empty = true;
            for (const int j : left)
            {
                // a point on the ear's boundary also blocks it: the
                // diagonal would pass through it
                if (j != ia && j != ib && j != ic
                 && insideTriangle(a, b, c, points[j], n, tolerance))
                {
                    empty = false;
                    break;
                }
            }
            if (empty)
            {
                triangles.push_back({ia, ib, ic});
                left.erase(left.begin() + k);
                clipped = true;
            }
        }
        if (!clipped)
        {
            for (std::size_t k = 1; k + 1 < left.size(); ++k)
            {
                triangles.push_back({left[0], left[k], left[k + 1]});
            }
            return triangles;
        }
    }
    triangles.push_back({left[0], left[1], left[2]});
    return triangles;
}

} // namespace detail

//- A face from its points, with its centre taken as the points' mean. A
//  non-convex or warped face is split into triangles.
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

    double size = 0;
    for (const Vector& p : face.points)
    {
        face.warp = std::max(face.warp, std::abs((p - face.centre).dot(normal)));
        size = std::max(size, (p - face.centre).norm());
    }
    // Round-off of the mesh points: relative 1e-12 of the face's size
    const bool planar = face.warp <= 1e-12*size;
    if (!planar || !detail::isConvex(face.points, normal, 1e-12*size*size))
    {
        face.triangles = detail::earClip(face.points, normal, 1e-14*size*size);
    }
    return face;
}

//- The six inward-facing walls of the box [lower, upper].
inline std::vector<WallFace> boxWalls(const Vector& lower, const Vector& upper, int law = 0)
{
    std::vector<WallFace> faces;
    for (int axis = 0; axis < 3; ++axis)
    {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        for (const int side : {0, 1})
        {
            const double c = side ? upper[axis] : lower[axis];
            Vector normal = Vector::Zero();
            normal[axis] = side ? -1 : 1;
            auto corner = [&](double u, double v)
            {
                Vector p;
                p[axis] = c; p[a1] = u; p[a2] = v;
                return p;
            };
            std::vector<Vector> points = {
                corner(lower[a1], lower[a2]), corner(upper[a1], lower[a2]),
                corner(upper[a1], upper[a2]), corner(lower[a1], upper[a2])};
            // counter-clockwise seen from the domain
            if ((points[1] - points[0]).cross(points[2] - points[0]).dot(normal) < 0)
            {
                std::swap(points[1], points[3]);
            }
            faces.push_back(makeWallFace(points, normal, law));
        }
    }
    return faces;
}

} // namespace hardSphere
