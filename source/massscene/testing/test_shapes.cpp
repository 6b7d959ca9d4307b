#include "massscene/testing/test_shapes.h"

#include <algorithm>
#include <cmath>

namespace massscene::testing {

namespace {

constexpr double kPi = 3.14159265358979323846;

void sort_by_t(std::vector<Hit>& hits) {
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
}

double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

Vec3 unit_axis(int axis, double sign) {
    return {axis == 0 ? sign : 0.0, axis == 1 ? sign : 0.0, axis == 2 ? sign : 0.0};
}

double radial(const Vec3& p) { return std::sqrt(p.x * p.x + p.z * p.z); }

// Hits of the line with the infinite cylinder x^2 + z^2 = r^2, y in [y0, y1].
void cylinder_hits(const Vec3& o, const Vec3& d, double t_max, double r, double y0, double y1, const void* part,
                   std::vector<Hit>& out) {
    const double a = d.x * d.x + d.z * d.z;
    if (a == 0) return;
    const double b = o.x * d.x + o.z * d.z;
    const double c = o.x * o.x + o.z * o.z - r * r;
    const double disc = b * b - a * c;
    if (disc < 0) return;
    const double root = std::sqrt(disc);
    // Stable pair of roots.
    const double q = b >= 0 ? -(b + root) : -(b - root);
    for (double t : {q / a, q != 0 ? c / q : -b / a}) {
        if (!(t > 0 && t <= t_max)) continue;
        const Vec3 p = o + d * t;
        if (p.y < y0 || p.y > y1) continue;
        out.push_back({t, p, Vec3(p.x, 0, p.z) * (1 / r), part});
    }
}

// Hits of the line with the plane y = y0 where the radius lies in [r0, r1].
void annulus_hit(const Vec3& o, const Vec3& d, double t_max, double y0, double r0, double r1, const void* part,
                 std::vector<Hit>& out) {
    if (d.y == 0) return;
    const double t = (y0 - o.y) / d.y;
    if (!(t > 0 && t <= t_max)) return;
    Vec3 p = o + d * t;
    p.y = y0;
    const double rho = radial(p);
    if (rho < r0 || rho > r1) return;
    out.push_back({t, p, Vec3(0, 1, 0), part});
}

}  // namespace

// TestShape

bool TestShape::first_hit(const Vec3& origin, const Vec3& unit_dir, double t_max, Hit& out) const {
    std::vector<Hit> hits;
    all_hits(origin, unit_dir, t_max, hits);
    if (hits.empty()) return false;
    out = hits.front();
    return true;
}

// Sphere

Box Sphere::bounds() const {
    const Vec3 r(radius_, radius_, radius_);
    return {centre_ - r, centre_ + r};
}

bool Sphere::inside(const Vec3& p) const { return dot(p - centre_, p - centre_) <= radius_ * radius_; }

void Sphere::append_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    const Vec3 oc = origin - centre_;
    const double b = dot(oc, unit_dir);
    const double c = dot(oc, oc) - radius_ * radius_;
    const double disc = b * b - c;
    if (disc < 0) return;
    const double root = std::sqrt(disc);
    const double q = b >= 0 ? -(b + root) : -(b - root);
    const double t0 = q, t1 = q != 0 ? c / q : -b;
    for (double t : {std::min(t0, t1), std::max(t0, t1)}) {
        if (!(t > 0 && t <= t_max)) continue;
        const Vec3 p = origin + unit_dir * t;
        out.push_back({t, p, (p - centre_) * (1 / radius_), this});
    }
}

void Sphere::all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    out.clear();
    append_hits(origin, unit_dir, t_max, out);
}

// AxisBox

bool AxisBox::inside(const Vec3& p) const {
    return p.x >= box_.min.x && p.x <= box_.max.x && p.y >= box_.min.y && p.y <= box_.max.y &&
           p.z >= box_.min.z && p.z <= box_.max.z;
}

void AxisBox::all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    out.clear();
    for (int axis = 0; axis < 3; ++axis) {
        const double d = component(unit_dir, axis);
        if (d == 0) continue;
        for (double sign : {-1.0, 1.0}) {
            const double plane = component(sign < 0 ? box_.min : box_.max, axis);
            const double t = (plane - component(origin, axis)) / d;
            if (!(t > 0 && t <= t_max)) continue;
            const Vec3 p = origin + unit_dir * t;
            bool on_face = true;
            for (int other = 0; other < 3; ++other) {
                if (other == axis) continue;
                const double c = component(p, other);
                on_face = on_face && c >= component(box_.min, other) && c <= component(box_.max, other);
            }
            if (on_face) out.push_back({t, p, unit_axis(axis, sign), this});
        }
    }
    sort_by_t(out);
}

// SphereUnion

Box SphereUnion::bounds() const {
    const Box a = a_.bounds(), b = b_.bounds();
    return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y), std::min(a.min.z, b.min.z)},
            {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y), std::max(a.max.z, b.max.z)}};
}

void SphereUnion::all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    out.clear();
    a_.append_hits(origin, unit_dir, t_max, out);
    b_.append_hits(origin, unit_dir, t_max, out);
    sort_by_t(out);
}

// OpenCup

Box OpenCup::bounds() const { return {{-outer_, 0, -outer_}, {outer_, height_, outer_}}; }

bool OpenCup::inside(const Vec3& p) const {
    if (p.y < 0 || p.y > height_) return false;
    const double rho = radial(p);
    return rho <= outer_ && (rho >= inner_ || p.y <= base_);
}

void OpenCup::all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    out.clear();
    cylinder_hits(origin, unit_dir, t_max, outer_, 0, height_, this, out);
    cylinder_hits(origin, unit_dir, t_max, inner_, base_, height_, this, out);
    annulus_hit(origin, unit_dir, t_max, height_, inner_, outer_, this, out);
    annulus_hit(origin, unit_dir, t_max, 0, 0, outer_, this, out);
    annulus_hit(origin, unit_dir, t_max, base_, 0, inner_, this, out);
    sort_by_t(out);
}

double OpenCup::area(Patch patch) const {
    switch (patch) {
        case Patch::OuterWall: return 2 * kPi * outer_ * height_;
        case Patch::InnerWall: return 2 * kPi * inner_ * (height_ - base_);
        case Patch::Rim: return kPi * (outer_ * outer_ - inner_ * inner_);
        case Patch::Bottom: return kPi * outer_ * outer_;
        case Patch::Floor: return kPi * inner_ * inner_;
    }
    return 0;
}

double OpenCup::total_area() const {
    double sum = 0;
    for (int i = 0; i < kPatches; ++i) sum += area(static_cast<Patch>(i));
    return sum;
}

OpenCup::Patch OpenCup::patch_of(const Vec3& p) const {
    const double tolerance = 1e-9 * (outer_ + height_);
    if (std::fabs(p.y - height_) <= tolerance) return Patch::Rim;
    if (std::fabs(p.y) <= tolerance) return Patch::Bottom;
    if (std::fabs(p.y - base_) <= tolerance && radial(p) < inner_ - tolerance) return Patch::Floor;
    return std::fabs(radial(p) - outer_) <= std::fabs(radial(p) - inner_) ? Patch::OuterWall : Patch::InnerWall;
}

// Disc

Box Disc::bounds() const { return {centre_ - Vec3(radius_, 0, radius_), centre_ + Vec3(radius_, 0, radius_)}; }

void Disc::all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    out.clear();
    annulus_hit(origin - Vec3(centre_.x, 0, centre_.z), unit_dir, t_max, centre_.y, 0, radius_, this, out);
    for (Hit& h : out) h.point = h.point + Vec3(centre_.x, 0, centre_.z);
}

// FlippedNormals

void FlippedNormals::all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const {
    shape_.all_hits(origin, unit_dir, t_max, out);
    for (Hit& h : out) h.normal = -h.normal;
}

}  // namespace massscene::testing
