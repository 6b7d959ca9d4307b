// The decision logic of #alternative, fed one #case at a time because the
// parser learns each probability only when it reaches that clause.
//
// With C_0 = 0 and C_i = P_1 + ... + P_i, branch i runs when
// C_(i-1) <= V < C_i; the last branch also takes V = C_n, and a total within
// kUnitTolerance of 1 counts as exactly 1, so V in [C_n, 1] goes to it too.
// "The last branch" is the last #case as written, as the contract says, even
// one of probability 0 (it then takes exactly V = C_n).
#ifndef MASSSCENE_ALTERNATIVE_SELECTOR_H
#define MASSSCENE_ALTERNATIVE_SELECTOR_H

namespace massscene {

class AlternativeSelector {
  public:
    static constexpr double kUnitTolerance = 1e-9;

    explicit AlternativeSelector(double value);

    enum class CaseAction { Run, Skip };
    // Precondition: probability >= 0 (the parser reports negative ones).
    CaseAction on_case(double probability);

    enum class EndAction { Done, RunLastBranch };
    // At the first #else or #end reached without a branch having run:
    // RunLastBranch when the last #case takes V after all; the parser then
    // rewinds to that case's body. Done when no #case was seen.
    EndAction on_else_or_end();

    // True when #else must run: no branch ran and V lies outside [0, T],
    // T being 1 for a total that counts as 1 and C_n otherwise (NaN too).
    bool else_runs() const;

    // C_n > 1 + kUnitTolerance: the parser warns.
    bool total_exceeds_one() const;

    double total() const { return total_; }
    bool branch_ran() const { return branch_ran_; }
    int cases_seen() const { return cases_seen_; }

  private:
    bool total_counts_as_one() const;

    double value_;
    double total_ = 0;
    bool branch_ran_ = false;
    int cases_seen_ = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_ALTERNATIVE_SELECTOR_H
