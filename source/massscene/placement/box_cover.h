// A union of boxes that holds an object, as a proposal for its points:
// the "space partition with correct probabilities" of the paper's section
// on speed, for objects that fill little of their bounding box.
//
// A candidate is drawn by choosing box i with probability V_i / sum(V)
// (an alias table) and a point p uniform in it, and is kept with probability
// 1 / m(p), m(p) the number of boxes containing p. Its density is then
//
//   sum_i (V_i / sum V) (1[p in B_i] / V_i) / m(p) = 1 / sum(V)
//
// at every p of the union and 0 elsewhere: exactly uniform over the union,
// however the boxes overlap. A candidate that is then kept where the object's
// inside test holds is uniform over the object whenever the object lies in
// the union, just as a point of the bounding box is.
#ifndef MASSSCENE_PLACEMENT_BOX_COVER_H
#define MASSSCENE_PLACEMENT_BOX_COVER_H

#include <cstddef>
#include <vector>

#include "massscene/placement/alias_table.h"
#include "massscene/vec3.h"

namespace massscene {

class BoxCover {
  public:
    // Uniforms a candidate takes: the box, the point (3), the 1/m thinning.
    static constexpr int kUniformsPerDraw = 5;

    // Boxes with min <= max, finite, at least one of positive volume;
    // std::invalid_argument otherwise. Boxes of zero volume are never chosen
    // (they hold no volume) but are not counted in m either.
    explicit BoxCover(std::vector<Box> boxes);

    // Sum of the boxes' volumes, overlaps counted as often as they occur: the
    // measure one draw samples (a draw lands in a piece dV of the union with
    // chance dV / total_volume()).
    double total_volume() const { return choice_.total(); }
    std::size_t size() const { return boxes_.size(); }

    // A point uniform over the union, or false when the 1/m thinning drops it.
    bool draw(double u_box, double u1, double u2, double u3, double u_keep, Vec3& out) const;

    // m(p): the boxes of positive volume containing p (closed boxes).
    int count_containing(const Vec3& p) const;

  private:
    std::vector<Box> boxes_;  // of positive volume
    AliasTable choice_;
    // A grid over the boxes' extent; each cell lists the boxes meeting it.
    Box extent_;
    int cells_[3] = {1, 1, 1};
    std::vector<std::size_t> cell_start_;  // CSR: cell c's boxes are [start[c], start[c+1])
    std::vector<std::size_t> cell_boxes_;
    int cell_of(double v, int axis) const;
};

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_BOX_COVER_H
