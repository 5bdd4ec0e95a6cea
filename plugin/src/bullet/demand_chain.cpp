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

void DemandChain::saveState(StateWriter& out) const {
  if (base_) base_->saveState(out);
  for (const TurnDemandTerm* term : terms_) term->saveState(out);
}

void DemandChain::loadState(StateReader& in) {
  if (base_) base_->loadState(in);
  for (TurnDemandTerm* term : terms_) term->loadState(in);
}

}  // namespace flock2
