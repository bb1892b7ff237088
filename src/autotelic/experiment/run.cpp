#include "autotelic/experiment/run.hpp"

namespace autotelic::experiment {

Run::Run(const Config& config)
    : state(start_run(config)),
      recording(make_recording(config)),
      recorder(recording),
      frames(config.run.frames, config.camera.width, config.camera.height) {
  state.observers.push_back(&recorder);
  state.observers.push_back(&frames);
}

}  // namespace autotelic::experiment
