#pragma once
// The particle belief's settings (target_belief.hpp), apart so that the scenario can carry
// them without the belief's dependencies.

namespace trackcover::sim {

struct BeliefSettings {
  int particles = 2000;             // N per target
  double resample_threshold = 0.5;  // resample when ESS < threshold * N
};

}  // namespace trackcover::sim
