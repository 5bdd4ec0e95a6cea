#include "flock2/bullet/demand_chain.hpp"

#include <algorithm>

namespace flock2 {

void DemandChain::resize(std::size_t birds) {
  birds_ = birds;
  if (base_) base_->resize(birds);
  for (TurnDemandTerm* term : terms_) term->resize(birds);
}

void DemandChain::computeDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  if (base_) {
    base_->computeTerms(view, demands);
  } else {
    std::fill(demands.begin(), demands.end(), TurnDemand{});
  }
  for (TurnDemandTerm* term : terms_) term->addDemands(view, demands);
  if (base_) base_->mapTerms(view, demands);
}

}  // namespace flock2
