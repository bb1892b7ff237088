#pragma once
// The developing robot: the paper's ten steps over the SRN, CRBP and a reinforcement signal.

#include <memory>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/crbp.hpp"
#include "autotelic/learn/reinforcement.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/run/config.hpp"

namespace autotelic::run {

struct StepInfo;

/// The learner's constant settings, network, signal and the memory of the previous step.
struct Learner {
  LearningParams params;
  bool context_hidden_on_skip = false;  ///< learning.context_on_skip == "hidden"
  bool learning_enabled = true;         ///< learning.enabled: false runs steps 4-6 never (evaluation)
  learn::CrbpParams crbp;
  learn::Srn net;
  std::unique_ptr<learn::Signal> signal;
  core::Rng motor{0};  ///< CRBP sampling stream

  bool has_previous = false;     ///< P_(t-1), S_(t-1), C_(t-1), M_(t-1) exist (false at a leg's first step)
  std::vector<float> s_prev;     ///< S_(t-1)
  std::vector<float> c_prev;     ///< C_(t-1)
  std::vector<float> c;          ///< C_t
  std::vector<float> m_prev;     ///< M_(t-1), bits
  std::vector<float> m;          ///< M_t, bits
  std::vector<float> p_prev;     ///< P_(t-1)
  std::vector<float> target;     ///< Mtarget of step 4
  std::vector<float> error_map;  ///< E_t (or the signal's map)
  int level_prev = 0;            ///< motor level of M_(t-1)
};

/// A learner for `config`, its weights drawn from the run seed's network-init stream.
Learner make_learner(const Config& config);

/// A leg starts: C is reset to 0.5 [paper] and the previous step is forgotten (SPEC.md, first steps).
void begin_leg_learner(Learner& learner);

/// Steps 2 to 8 at time t, given S_t (step 1); returns the motor level of M_t for step 9.
int learner_step(Learner& learner, const core::Image& s, StepInfo& info);

/// Appends what the learner carries across a leg start: its network and the motor stream's state.
void save_learner(const Learner& learner, core::ByteWriter& out);

/// Restores what save_learner wrote into a learner made from the same config; "" or an error.
std::string restore_learner(Learner& learner, core::ByteReader& in);

/// Replaces the learner's weights (and momentum terms) by those of `loaded`, whose sizes must match;
/// "" or an error naming the sizes.
std::string adopt_network(Learner& learner, const learn::Srn& loaded);

}  // namespace autotelic::run
