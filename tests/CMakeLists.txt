include(GoogleTest)

# autotelic_test(NAME LIB...): tests/NAME.cpp linked to the given autotelic libraries.
function(autotelic_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUTOTELIC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             AUTOTELIC_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
  if(TARGET autotelic)
    target_compile_definitions(${name} PRIVATE AUTOTELIC_BIN="$<TARGET_FILE:autotelic>")
    add_dependencies(${name} autotelic)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

autotelic_test(rng_test autotelic::core)
autotelic_test(bytes_test autotelic::core)
autotelic_test(nearest_test autotelic::core)
autotelic_test(keys_test autotelic::core)
autotelic_test(motor_test autotelic::sim)
autotelic_test(arena_test autotelic::sim)
autotelic_test(camera_test autotelic::sim)
autotelic_test(geometry_test autotelic::sim)
autotelic_test(world_test autotelic::sim)
autotelic_test(sonar_test autotelic::sim)
target_sources(sonar_test PRIVATE alloc_counter.cpp)
autotelic_test(heading_test autotelic::sim)
target_sources(heading_test PRIVATE alloc_counter.cpp)
autotelic_test(srn_test autotelic::learn)
target_sources(srn_test PRIVATE alloc_counter.cpp)
autotelic_test(forward_model_test autotelic::learn)
autotelic_test(rnd_net_test autotelic::learn)
target_sources(rnd_net_test PRIVATE alloc_counter.cpp)
autotelic_test(crbp_test autotelic::learn)
autotelic_test(actor_critic_test autotelic::learn)
target_sources(actor_critic_test PRIVATE alloc_counter.cpp)
autotelic_test(reward_test autotelic::learn)
autotelic_test(ppo_test autotelic::learn)
autotelic_test(mlp_test autotelic::learn)
target_sources(mlp_test PRIVATE alloc_counter.cpp)
autotelic_test(icm_net_test autotelic::learn)
target_sources(icm_net_test PRIVATE alloc_counter.cpp)
autotelic_test(features_test autotelic::learn)
target_sources(features_test PRIVATE alloc_counter.cpp)
foreach(signal_test centroid_rule_test error_centroid_test visual_centroid_test registry_test progress_test
                    scalar_route_test progress_centroid_test prediction_error_test learning_progress_test rnd_test)
  autotelic_test(${signal_test} autotelic::learn)
  target_sources(${signal_test} PRIVATE alloc_counter.cpp)
endforeach()
foreach(signal_test icm_test e3b_test ride_test episodic_test count_test re3_test disagreement_test)
  autotelic_test(${signal_test} autotelic::learn)
  target_sources(${signal_test} PRIVATE alloc_counter.cpp)
endforeach()
autotelic_test(external_score_test autotelic::experiment)
target_sources(external_score_test PRIVATE alloc_counter.cpp)
foreach(signal_test drives_test mix_test)
  autotelic_test(${signal_test} autotelic::experiment)
  target_sources(${signal_test} PRIVATE alloc_counter.cpp)
endforeach()
autotelic_test(config_test autotelic::experiment)
autotelic_test(toml_value_test autotelic::experiment)
autotelic_test(tracker_test autotelic::view)
autotelic_test(forager_test autotelic::experiment)
target_sources(forager_test PRIVATE alloc_counter.cpp)
autotelic_test(external_test autotelic::experiment)
autotelic_test(env_test autotelic::experiment)
target_sources(env_test PRIVATE alloc_counter.cpp)
autotelic_test(vector_env_test autotelic::experiment)
target_sources(vector_env_test PRIVATE alloc_counter.cpp)
autotelic_test(curiosity_test autotelic::learn)
target_sources(curiosity_test PRIVATE alloc_counter.cpp)
autotelic_test(cli_test autotelic::view)
autotelic_test(step_test autotelic::io)
target_sources(step_test PRIVATE alloc_counter.cpp)
autotelic_test(checkpoint_test autotelic::view)
autotelic_test(recording_test autotelic::io)
autotelic_test(recording_file_test autotelic::io)
autotelic_test(trial_spec_test autotelic::experiment)
autotelic_test(report_test autotelic::view)
autotelic_test(report_stats_test autotelic::view)
autotelic_test(report_figures_test autotelic::view)
autotelic_test(report_pictures_test autotelic::view)
autotelic_test(report_compare_test autotelic::view)
autotelic_test(run_folder_test autotelic::io)
autotelic_test(agent_run_test autotelic::io)
autotelic_test(learner_test autotelic::agent)
autotelic_test(actor_critic_learner_test autotelic::agent)
autotelic_test(ppo_learner_test autotelic::agent)
target_sources(ppo_learner_test PRIVATE alloc_counter.cpp)
autotelic_test(learners_test autotelic::io)
target_sources(actor_critic_learner_test PRIVATE alloc_counter.cpp)
target_sources(learner_test PRIVATE alloc_counter.cpp)
autotelic_test(measures_test autotelic::experiment)
autotelic_test(senses_test autotelic::experiment)
autotelic_test(atomic_file_test autotelic::io)
autotelic_test(network_codec_test autotelic::learn)
autotelic_test(network_file_test autotelic::io)
autotelic_test(frames_test autotelic::io)
autotelic_test(session_test autotelic::io)
autotelic_test(sweep_test autotelic::io)
autotelic_test(sweep_aggregate_test autotelic::view)
autotelic_test(live_test autotelic::view)
# Opens a report in headless Chromium (scripts/deps installs it); skips when /usr/bin/chromium is absent.
autotelic_test(report_browser_test autotelic::view)

add_test(NAME kill_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_learner.toml 4 7)
set_tests_properties(kill_resume PROPERTIES TIMEOUT 600)

# Includes run one way down the layout (CONTRIBUTING.md); the check itself must catch an upward include.
add_test(NAME layout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_test.sh ${PROJECT_SOURCE_DIR}/scripts/check_layout
                             ${PROJECT_SOURCE_DIR})

# The README's two commands in either order: a build folder configured before pybind11 was installed gains
# the Python module at scripts/build's next configure.
add_test(NAME configure_python COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/configure_python_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(configure_python PROPERTIES TIMEOUT 300)

# scripts/reproduce's verdict beside the paper (scripts/paper_verdict) on run folders with hand-made scores.
add_test(NAME paper_verdict COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_verdict_test.sh
                                    ${PROJECT_SOURCE_DIR}/scripts/paper_verdict $<TARGET_FILE:autotelic>)

# The same with random walkers, a flickering panel and camera noise: their state is in every checkpoint.
add_test(NAME kill_resume_busy_world
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/busy_world.toml 4 7 400)
set_tests_properties(kill_resume_busy_world PROPERTIES TIMEOUT 600)

# The same with the signals that remember most: rnd's networks and image statistics, learning-progress's
# regions and progress-centroid's per-pixel histories, with the scalar route's baseline.
foreach(signal rnd learning_progress progress_centroid)
  add_test(NAME kill_resume_${signal}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/signal_${signal}.toml 4 7 400)
  set_tests_properties(kill_resume_${signal} PROPERTIES TIMEOUT 600)
endforeach()

# The field's curiosity signals, each alone in Release (their networks, memories and visit counts); under the
# sanitizers one short run of a mix of all seven, each part's state in part order.
if(AUTOTELIC_SANITIZE)
  add_test(NAME kill_resume_field_mix
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/signal_field_mix.toml 2 7 12)
  set_tests_properties(kill_resume_field_mix PROPERTIES TIMEOUT 600)
else()
  foreach(signal icm disagreement re3 e3b ride episodic count)
    add_test(NAME kill_resume_${signal}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/signal_${signal}.toml 4 7 200)
    set_tests_properties(kill_resume_${signal} PROPERTIES TIMEOUT 600)
  endforeach()
endif()

# The actor-critic with a scalar and a map signal: its traces, reward scale and value unit are in every
# checkpoint. Shorter runs under the sanitizers (the actor-critic's step is the slowest there).
if(AUTOTELIC_SANITIZE)
  set(ac_trials 60)
else()
  set(ac_trials 400)
endif()
foreach(kind scalar map)
  add_test(NAME kill_resume_ac_${kind}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ac_${kind}.toml 4 7 ${ac_trials})
  set_tests_properties(kill_resume_ac_${kind} PROPERTIES TIMEOUT 600)
endforeach()

# PPO with each policy (the srn on a scalar signal, the mlp on the mobile robot with a mix): its rollout so
# far, Adam's moments, the mlp and the ppo_* columns of trials.csv are in every checkpoint (its records keep
# the PPO group). Killed at random instants (mid-rollout), and at the fault point in the middle of an update.
if(AUTOTELIC_SANITIZE)
  set(ppo_srn_trials 20)
  set(ppo_mlp_trials 6)
  set(ppo_updates 2 5)
else()
  set(ppo_srn_trials 200)
  set(ppo_mlp_trials 60)
  set(ppo_updates 3 40 150)
endif()
foreach(policy srn mlp)
  set(ppo_trials ${ppo_${policy}_trials})
  add_test(NAME kill_resume_ppo_${policy}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ppo_${policy}.toml 4 7 ${ppo_trials})
  set_tests_properties(kill_resume_ppo_${policy} PROPERTIES TIMEOUT 600)
  add_test(NAME kill_in_update_ppo_${policy}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_in_update_test.sh $<TARGET_FILE:autotelic>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ppo_${policy}.toml ${ppo_trials} ${ppo_updates})
  set_tests_properties(kill_in_update_ppo_${policy} PROPERTIES TIMEOUT 600)
  add_test(NAME seeds_jobs_ppo_${policy}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/seeds_jobs_test.sh $<TARGET_FILE:autotelic>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ppo_${policy}.toml ${ppo_${policy}_trials})
endforeach()

# A mix under the actor-critic: each part's state and its running spread are in every checkpoint.
add_test(NAME kill_resume_mix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/signal_mix.toml 4 7 ${ac_trials})
set_tests_properties(kill_resume_mix PROPERTIES TIMEOUT 600)

# Every sense at once, sonar noise on: the world stream's sonar draws and the error bank survive checkpoints.
if(AUTOTELIC_SANITIZE)
  set(senses_trials 60)
else()
  set(senses_trials 300)
endif()
add_test(NAME kill_resume_senses
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/senses_sonar_noise.toml 4 7 ${senses_trials})
set_tests_properties(kill_resume_senses PROPERTIES TIMEOUT 600)

# The mobile robot with food and drives (configs/homeostasis.toml, crbp on the drives signal, its recorded
# trials too), and the same world under the actor-critic with a mix, the pose reset each trial: the pose, the
# drives, the food timers and the world stream's respawn draws survive checkpoints. Shorter under the
# sanitizers, as for the senses and the actor-critic.
add_test(NAME kill_resume_homeostasis
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${PROJECT_SOURCE_DIR}/configs/homeostasis.toml 4 7 ${senses_trials})
set_tests_properties(kill_resume_homeostasis PROPERTIES TIMEOUT 600)
add_test(NAME kill_resume_homeostasis_ac_mix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/homeostasis_ac_mix.toml 4 7 ${ac_trials})
set_tests_properties(kill_resume_homeostasis_ac_mix PROPERTIES TIMEOUT 600)
# The hand-coded forager on the same world: its target, back-off and last two images survive checkpoints.
add_test(NAME kill_resume_forager
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/homeostasis_forager.toml 4 7 1000)
set_tests_properties(kill_resume_forager PROPERTIES TIMEOUT 600)

# Sweeps from the command line: planning, refusals, idempotence, SIGKILL and rerun, two concurrent runs.
add_test(NAME sweep_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_learner.toml ${PROJECT_SOURCE_DIR}/sweeps)
set_tests_properties(sweep_cli PROPERTIES TIMEOUT 600)

# A real one-node Slurm (slurm-wlm, munge; scripts/deps installs them), run as root from the Release suite only:
# the sanitized build would only run the same daemons again. They fail, never skip, where Slurm cannot start.
if(NOT AUTOTELIC_SANITIZE)
  foreach(mode plain requeue)
    add_test(NAME slurm_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:autotelic>
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_learner.toml ${mode})
    set_tests_properties(slurm_${mode} PROPERTIES TIMEOUT 420 LABELS slurm RESOURCE_LOCK slurm)
  endforeach()
  # The PyTorch PPO agent's sweep (sweeps/ppo_python.toml) at a tiny size, where the module is built.
  if(autotelic_build_python)
    add_test(NAME slurm_agent
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:autotelic>
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_learner.toml agent
                     ${PROJECT_SOURCE_DIR}/sweeps/ppo_python.toml ${Python3_EXECUTABLE} ${PROJECT_BINARY_DIR}/python)
    set_tests_properties(slurm_agent PROPERTIES TIMEOUT 420 LABELS slurm RESOURCE_LOCK slurm)
  endif()
endif()

# The browser page of `run --serve` and `serve DIR`: which files it serves, the live feed (no allocation, the
# same bytes), the server end to end through the binary, and the page in headless Chromium (skips when
# /usr/bin/chromium is absent).
find_package(nlohmann_json 3 REQUIRED)
autotelic_test(serve_paths_test autotelic::view)
autotelic_test(serve_feed_test autotelic::view nlohmann_json::nlohmann_json)
target_sources(serve_feed_test PRIVATE alloc_counter.cpp)
autotelic_test(serve_test autotelic::view)
autotelic_test(serve_browser_test autotelic::view)
target_include_directories(serve_browser_test SYSTEM PRIVATE ${STB_INCLUDE_DIR})
