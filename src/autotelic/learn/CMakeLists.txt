add_library(autotelic_learn srn.cpp forward_model.cpp rnd_net.cpp crbp.cpp network_codec.cpp actor_critic.cpp
            reward.cpp curiosity.cpp mlp.cpp ppo.cpp features.cpp icm_net.cpp
            signals/centroid_rule.cpp signals/error_centroid.cpp signals/visual_centroid.cpp signals/scalar_route.cpp
            signals/progress.cpp signals/progress_centroid.cpp signals/prediction_error.cpp signals/learning_progress.cpp
            signals/rnd.cpp signals/external_score.cpp signals/drives.cpp signals/mix.cpp
            signals/icm.cpp signals/e3b.cpp signals/ride.cpp signals/episodic.cpp signals/count.cpp
            signals/re3.cpp signals/disagreement.cpp signals/registry.cpp)
add_library(autotelic::learn ALIAS autotelic_learn)
target_link_libraries(autotelic_learn PUBLIC autotelic::core)
# sqrtf vectorises only without errno; the square root is correctly rounded either way, so no result changes.
set_source_files_properties(rnd_net.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
