// Analytic Geometry implementations for the engine's tests: exact hits and
// inside tests, and known areas and volumes to compare samples against.
#ifndef MASSSCENE_TESTING_TEST_SHAPES_H
#define MASSSCENE_TESTING_TEST_SHAPES_H

#include "massscene/geometry.h"

namespace massscene::testing {

// Shared plumbing: first_hit from all_hits, a constant colour.
class TestShape : public Geometry {
  public:
    bool first_hit(const Vec3& origin, const Vec3& unit_dir, double t_max, Hit& out) const override;
    Colour colour(const Vec3&, const void*) const override { return {1, 1, 1, 0, 0}; }
};

class Sphere : public TestShape {
  public:
    Sphere(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
    Box bounds() const override;
    bool inside(const Vec3& p) const override;
    void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const override;
    // Appends this sphere's hits, unsorted; for composite shapes.
    void append_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const;
    const Vec3& centre() const { return centre_; }
    double radius() const { return radius_; }

  private:
    Vec3 centre_;
    double radius_;
};

class AxisBox : public TestShape {
  public:
    explicit AxisBox(const Box& box) : box_(box) {}
    Box bounds() const override { return box_; }
    bool inside(const Vec3& p) const override;
    void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const override;

  private:
    Box box_;
};

// union { sphere a, sphere b } with overlapping members: all_hits reports
// the members' hits inside each other too (the hidden seam), as POV-Ray does.
class SphereUnion : public TestShape {
  public:
    SphereUnion(const Sphere& a, const Sphere& b) : a_(a), b_(b) {}
    Box bounds() const override;
    bool inside(const Vec3& p) const override { return a_.inside(p) || b_.inside(p); }
    void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const override;
    const Sphere& a() const { return a_; }
    const Sphere& b() const { return b_; }

  private:
    Sphere a_, b_;
};

// A solid cup standing on y = 0, axis along y: a wall between radii inner
// and outer up to `height`, on a base of thickness `base`; open at the top.
// Its boundary has five patches with known areas.
class OpenCup : public TestShape {
  public:
    enum class Patch { OuterWall, InnerWall, Rim, Bottom, Floor };
    static constexpr int kPatches = 5;

    OpenCup(double inner, double outer, double height, double base)
        : inner_(inner), outer_(outer), height_(height), base_(base) {}
    Box bounds() const override;
    bool inside(const Vec3& p) const override;
    void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const override;

    double area(Patch patch) const;
    double total_area() const;
    // The patch a boundary point lies on, judged by its position.
    Patch patch_of(const Vec3& p) const;

    double inner() const { return inner_; }
    double outer() const { return outer_; }
    double height() const { return height_; }
    double base() const { return base_; }

  private:
    double inner_, outer_, height_, base_;
};

// A disc in the plane y = centre.y: an open surface without an inside.
class Disc : public TestShape {
  public:
    Disc(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
    Box bounds() const override;
    bool inside(const Vec3&) const override { return false; }
    void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const override;

  private:
    Vec3 centre_;
    double radius_;
};

// Another shape with every raw normal reversed, to check that nothing relies
// on the sign a shape happens to give its normals.
class FlippedNormals : public TestShape {
  public:
    explicit FlippedNormals(const Geometry& shape) : shape_(shape) {}
    Box bounds() const override { return shape_.bounds(); }
    bool inside(const Vec3& p) const override { return shape_.inside(p); }
    void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const override;

  private:
    const Geometry& shape_;
};

}  // namespace massscene::testing

#endif  // MASSSCENE_TESTING_TEST_SHAPES_H
