#pragma once
// A turn-demand source built from a base source and extra terms (obstacles, predators, ...).

#include <span>
#include <vector>

#include "flock2/social/perception_interfaces.hpp"

namespace flock2 {

/// The base source's demands plus each term's, in the order the terms were added. The terms join
/// the base's summed terms before the base maps them (TurnDemandSource::computeTerms/mapTerms):
/// under Flock2's integrating reading an obstacle or predator turn is an increment of the
/// bird's targets like the social terms, as in the author's program; under the literal reading
/// the demand is the plain sum.
class DemandChain final : public TurnDemandSource {
 public:
  /// `base` (not owned) writes the demands first; null starts every bird from zero.
  explicit DemandChain(TurnDemandSource* base) : base_(base) {}
  /// Appends a term (not owned; must outlive the chain's use), sized to the chain's birds.
  /// Set-up only.
  void add(TurnDemandTerm* term) {
    terms_.push_back(term);
    term->resize(birds_);
  }

  /// Sizes the base and every term.
  void resize(std::size_t birds) override;
  void computeDemands(const SubstepView& view, std::span<TurnDemand> demands) override;
  /// Checkpoints: the base source's state, then each term's, in the order they were added.
  void saveState(StateWriter& out) const override;
  /// See saveState().
  void loadState(StateReader& in) override;

 private:
  TurnDemandSource* base_;
  std::vector<TurnDemandTerm*> terms_;
  std::size_t birds_ = 0;
};

}  // namespace flock2
