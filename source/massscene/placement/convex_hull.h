// Isotropic uniform random lines hitting a convex body: the proposal of
// surface_pieces_sampler.h. An oriented line meeting a convex body K enters
// it exactly once, and the invariant measure of lines, written at the
// entry point, is cos(theta) dA dw; so a point uniform on K's surface and a
// direction cosine-distributed about the inward normal there give a line
// uniform among those meeting K. Their measure is pi S_K (Cauchy: a convex
// body's mean projected area is S_K / 4), and those crossing a surface
// element dA have measure 2 pi dA: a line hits dA with chance 2 dA / S_K.
// For a ball the same lines come from a direction uniform on the sphere and
// an offset uniform on the disc across it.
#ifndef MASSSCENE_PLACEMENT_CONVEX_HULL_H
#define MASSSCENE_PLACEMENT_CONVEX_HULL_H

#include "massscene/geometry.h"
#include "massscene/placement/sampling.h"

namespace massscene {

class LineHull {
  public:
    LineHull() = default;  // empty: to be assigned
    // The box as a parallelepiped.
    static LineHull from_box(const Box& box);
    // Edges must be linearly independent (std::invalid_argument otherwise);
    // a ball needs radius > 0.
    explicit LineHull(const ConvexHull& hull);

    // The same body grown by at least d on every side.
    LineHull grown(double d) const;

    double surface_area() const { return area_; }
    bool contains(const Vec3& p) const;
    // A sphere holding the body.
    Sphere3 bounding_sphere() const;

    // A line meeting the body from five uniforms: a point on it and the unit
    // direction of a line through the body (the point is where it enters).
    void line(double u_face, double u1, double u2, double u3, double u4, Vec3& point, Vec3& dir) const;

  private:
    void finish();

    bool ball_ = false;
    Vec3 corner_, edges_[3];  // parallelepiped
    Vec3 centre_;             // both: the centre
    double radius_ = 0;       // ball
    double faces_[3] = {0, 0, 0};  // area of the faces across edge a (one of each pair)
    Vec3 duals_[3];                // rows of the edges' inverse: local coordinate a = dot(duals_[a], p - corner)
    double area_ = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_CONVEX_HULL_H
