// Gathering every rank's text on rank 0: a collective of a ProcessGroup's processes beside
// broadcast and minimum (distribution.hpp), for what is computed apart and reported once (a
// batch's runs, batch_ranks.hpp). Collectives that can gather implement this interface; the
// PETSc layer's do.
#pragma once

#include "tvsolve/distribution.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve {

class GatheringCollectives : public ProcessCollectives {
 public:
  // Every rank's text, by rank, on rank 0; empty on the others. Collective.
  virtual std::vector<std::string> gather(const std::string& text) const = 0;
};

// Through `processes`' collectives; in one process, {text}. Throws std::logic_error where
// they cannot gather.
inline std::vector<std::string> gather(const ProcessGroup& processes, const std::string& text) {
  if (!processes.collectives) return {text};
  const auto* gathering = dynamic_cast<const GatheringCollectives*>(processes.collectives);
  if (!gathering) throw std::logic_error("these processes' collectives cannot gather");
  return gathering->gather(text);
}

}  // namespace tvsolve
