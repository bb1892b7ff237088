#pragma once
// A curiosity module beside a world, for any agent: the paper's forward model, the prediction
// half of the SRN (Min, S, C -> H -> P, trained by step 6 on every step from the agent's own actions), and
// the registry's signals reading its predictions, each as one weighted part of a reward. An environment
// owns one and keeps it across its resets, as ICM's and RND's modules are kept; only a leg start makes it
// forget the leg (its context, its previous prediction and the signals' per-leg memory).
//
// A part's reward is what the actor-critic takes from its signal (docs/how-to/learners.md, learn/reward.hpp's
// signal_reward): a map-route signal's r (+1, 0, -1), a scalar-route signal's interest, unscaled by default
// (the agent may normalise it) or over its own running spread ("interest-std", as the actor-critic and the
// mix scale it).
//
// Several senses (docs/how-to/senses.md): the network reads all of S and predicts P, the predicted banks; the
// target and what the signals compare are S's predicted banks, gathered into P's layout (as the learner's).

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bank.hpp"
#include "autotelic/learn/reward.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::learn {

/// One weighted part of a reward: a registered signal.
struct CuriosityTerm {
  std::string signal;  ///< a name of the signal registry
  double weight = 1.0;
};

/// What the module gave for one transition S_t -> S_(t+1).
struct CuriosityStep {
  bool compared = false;  ///< a prediction of S_(t+1) existed (false on a leg's first transition)
  double reward = 0.0;    ///< sum over parts of weight * (r or interest)
  double interest = 0.0;  ///< sum over parts of weight * interest
  double tss = 0.0;       ///< sum over P of (S_(t+1) - P_t)^2
};

/// The forward model, its signals and the memory of the last transition. Sized when made; no call
/// below allocates.
struct Curiosity {
  Srn net;                                       ///< the SRN (its motor output is never trained or read)
  float eta_predict = 0.1f;                      ///< step 6's rate (learning.eta_predict)
  std::vector<std::unique_ptr<Signal>> signals;  ///< one per part
  std::vector<double> weights;                   ///< one per part
  std::vector<double> part_reward;               ///< the last transition's reward of each part (unweighted)
  RewardScaling scaling = RewardScaling::kNone;  ///< how a scalar-route part's interest is scaled
  RewardScaleParams scale_params;                ///< its rate
  std::vector<RewardScale> scales;               ///< one per part: the running spread of its interest
  std::vector<float> c;                          ///< C_t
  core::BankLayout banks;                        ///< S's banks and P's; empty: the camera alone (S is P)
  std::vector<float> s_prev;                     ///< S_t while the transition to S_(t+1) is made
  std::vector<float> s_prev_p;                   ///< S_t's predicted banks (empty when P is S)
  std::vector<float> s_next_p;                   ///< S_(t+1)'s predicted banks, the target (or empty)
  std::vector<float> error;                      ///< E_(t+1) = S_(t+1) - P_t, the last comparison's
  std::vector<float> map;                        ///< the signals' scratch map
  std::array<float, kMaxMotorIn> min_prev{};     ///< Min of M_t (its first net.params.motor_in values)
  int level_prev = 4;                            ///< M_t's motor level
  bool predicted = false;                        ///< predict() made P_t since the leg started
};

/// A module whose SRN has `network`'s shape and is drawn from run seed `seed`'s network-init stream (the
/// weights a learner of that seed starts from); the parts' signals draw from that seed's signal stream.
/// Every term must name a registered signal (checked by the caller). `banks` is S's layout (the config's
/// learning.banks): network.state must be its s_size and network.prediction its p_size; empty is the
/// camera alone.
Curiosity make_curiosity(const SrnParams& network, float eta_predict, const SignalParams& signal,
                         std::span<const CuriosityTerm> terms, std::uint64_t seed,
                         const core::BankLayout& banks = core::BankLayout{});

/// A trial (the env's episode) starts, before its first leg's begin_leg_curiosity: every signal's
/// begin_trial().
void begin_trial_curiosity(Curiosity& cur);

/// A leg starts (or the world was reset): C = 0.5 [paper], no prediction, every signal reset.
void begin_leg_curiosity(Curiosity& cur);

/// Step 8 before the action: P_t from M_t (its input `min`, net.params.motor_in values: a mobile robot's
/// turn and drive, docs/how-to/drives.md; and its turn level), S_t (every bank) and C_t.
void predict(Curiosity& cur, std::span<const float> min, int level, std::span<const float> s);

/// The same for the paper's single Min unit.
inline void predict(Curiosity& cur, float min, int level, std::span<const float> s) {
  predict(cur, std::span<const float>(&min, 1), level, s);
}

/// After the action, S_(t+1) is seen: steps 2 and 3 of every part on S_(t+1) against P_t, then step 6
/// (the prediction pass of M_t, S_t, C_t toward S_(t+1)), whose hidden pattern becomes C_(t+1).
/// `s_next` is all of S_(t+1); `external_score` its score (external-score's interest). Without a P_t it
/// compares nothing (and `error` keeps the last comparison's). `wellbeing` is W_(t+1), what the drives
/// signal reads (docs/how-to/drives.md; 0 with the drives off).
CuriosityStep observe(Curiosity& cur, std::span<const float> s_next, double external_score,
                      double wellbeing = 0.0);

}  // namespace autotelic::learn
