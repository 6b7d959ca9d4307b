#include "massscene/placement/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace massscene {

LineHull LineHull::from_box(const Box& box) { return LineHull(parallelepiped(box)); }

LineHull::LineHull(const ConvexHull& hull) {
    if (hull.radius > 0) {
        ball_ = true;
        centre_ = hull.centre;
        radius_ = hull.radius;
    } else {
        corner_ = hull.corner;
        for (int a = 0; a < 3; ++a) edges_[a] = hull.edges[a];
    }
    finish();
}

void LineHull::finish() {
    if (ball_) {
        area_ = 4 * kPi * radius_ * radius_;
        return;
    }
    const double volume = dot(edges_[0], cross(edges_[1], edges_[2]));
    if (!(std::fabs(volume) > 0) || !std::isfinite(volume))
        throw std::invalid_argument("a parallelepiped needs independent edges");
    for (int a = 0; a < 3; ++a) {
        const Vec3 normal = cross(edges_[(a + 1) % 3], edges_[(a + 2) % 3]);
        faces_[a] = length(normal);
        duals_[a] = normal * (1 / volume);
    }
    area_ = 2 * (faces_[0] + faces_[1] + faces_[2]);
    centre_ = corner_ + (edges_[0] + edges_[1] + edges_[2]) * 0.5;
}

LineHull LineHull::grown(double d) const {
    LineHull hull = *this;
    if (ball_) {
        hull.radius_ += d;
    } else {
        // Face pair a is |volume| / faces_[a] apart: d on each side is a fraction of edge a.
        const double volume = std::fabs(dot(edges_[0], cross(edges_[1], edges_[2])));
        for (int a = 0; a < 3; ++a) {
            const double f = d * faces_[a] / volume;
            hull.corner_ = hull.corner_ - edges_[a] * f;
            hull.edges_[a] = edges_[a] * (1 + 2 * f);
        }
    }
    hull.finish();
    return hull;
}

bool LineHull::contains(const Vec3& p) const {
    if (ball_) return dot(p - centre_, p - centre_) <= radius_ * radius_;
    const Vec3 q = p - corner_;
    for (int a = 0; a < 3; ++a) {
        const double c = dot(duals_[a], q);
        if (!(c >= 0 && c <= 1)) return false;
    }
    return true;
}

Sphere3 LineHull::bounding_sphere() const {
    if (ball_) return {centre_, radius_};
    double r = 0;
    for (int corner = 0; corner < 8; ++corner) {
        Vec3 p = corner_;
        for (int a = 0; a < 3; ++a)
            if (corner & (1 << a)) p = p + edges_[a];
        r = std::max(r, length(p - centre_));
    }
    return {centre_, r};
}

void LineHull::line(double u_face, double u1, double u2, double u3, double u4, Vec3& point, Vec3& dir) const {
    if (ball_) {
        // Direction uniform, offset uniform on the disc across the ball: the
        // entry point is where the line comes in.
        dir = uniform_on_unit_sphere(u1, u2);
        Vec3 a, b;
        orthonormal_basis(dir, a, b);
        const Vec3 offset = uniform_on_unit_disc(u3, u4) * radius_;
        const double half = std::sqrt(std::max(0.0, radius_ * radius_ - offset.x * offset.x - offset.y * offset.y));
        point = centre_ + a * offset.x + b * offset.y - dir * half;
        return;
    }
    // A face by area, then its side; a point uniform on the face (a
    // parallelogram); a direction cosine-distributed about the inward normal.
    double f = u_face * (faces_[0] + faces_[1] + faces_[2]);
    int a = 0;
    while (a < 2 && f >= faces_[a]) f -= faces_[a++];
    const bool low_side = f < 0.5 * faces_[a];
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    point = corner_ + (low_side ? Vec3(0, 0, 0) : edges_[a]) + edges_[b] * u1 + edges_[c] * u2;
    // Inward: towards the far face of the pair.
    Vec3 n = normalized(cross(edges_[b], edges_[c]));
    if (dot(n, edges_[a]) < 0) n = -n;
    if (!low_side) n = -n;
    Vec3 t1, t2;
    orthonormal_basis(n, t1, t2);
    const double r = std::sqrt(u3), phi = 2 * kPi * u4;
    dir = normalized(n * std::sqrt(std::max(0.0, 1 - u3)) + t1 * (r * std::cos(phi)) + t2 * (r * std::sin(phi)));
}

}  // namespace massscene
