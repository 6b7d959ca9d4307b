// Walker's alias method (Vose's construction, 1991): draws index i with
// probability w_i / sum(w) from one uniform in O(1), whatever the number of
// weights. The proposal regions of sparse objects choose a region with it.
#ifndef MASSSCENE_PLACEMENT_ALIAS_TABLE_H
#define MASSSCENE_PLACEMENT_ALIAS_TABLE_H

#include <cstddef>
#include <vector>

namespace massscene {

class AliasTable {
  public:
    AliasTable() = default;
    // Weights >= 0 and finite, at least one positive; throws std::invalid_argument otherwise.
    explicit AliasTable(const std::vector<double>& weights);

    std::size_t size() const { return alias_.size(); }
    double total() const { return total_; }
    // Index i with probability w_i / total() from u in [0, 1] (u = 1 allowed):
    // u picks a column uniformly, its fractional part decides between the
    // column and its alias. A weight of 0 is never drawn.
    std::size_t draw(double u) const;

  private:
    std::vector<double> keep_;          // chance of keeping the column, in [0, 1]
    std::vector<std::size_t> alias_;
    double total_ = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_ALIAS_TABLE_H
