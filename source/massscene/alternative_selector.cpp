#include "massscene/alternative_selector.h"

#include <cmath>

namespace massscene {

AlternativeSelector::AlternativeSelector(double value) : value_(value) {}

AlternativeSelector::CaseAction AlternativeSelector::on_case(double probability) {
    ++cases_seen_;
    const double lower = total_;
    total_ += probability;
    if (!branch_ran_ && lower <= value_ && value_ < total_) {
        branch_ran_ = true;
        return CaseAction::Run;
    }
    return CaseAction::Skip;
}

AlternativeSelector::EndAction AlternativeSelector::on_else_or_end() {
    if (branch_ran_ || cases_seen_ == 0) return EndAction::Done;
    const bool last_takes_value =
        value_ == total_ || (total_counts_as_one() && total_ <= value_ && value_ <= 1);
    if (!last_takes_value) return EndAction::Done;
    branch_ran_ = true;
    return EndAction::RunLastBranch;
}

bool AlternativeSelector::else_runs() const {
    if (branch_ran_) return false;
    const double upper = total_counts_as_one() ? 1.0 : total_;
    return !(0 <= value_ && value_ <= upper);
}

bool AlternativeSelector::total_exceeds_one() const { return total_ > 1 + kUnitTolerance; }

bool AlternativeSelector::total_counts_as_one() const { return std::fabs(total_ - 1) <= kUnitTolerance; }

}  // namespace massscene
