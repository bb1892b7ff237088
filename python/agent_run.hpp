#pragma once
// The run folder of an agent written elsewhere (agent_run.cpp): io::AgentRunWriter as autotelic._core's
// AgentRunWriter, under autotelic.RunRecorder.

#include <pybind11/pybind11.h>

namespace autotelic::python {

/// Adds AgentRunWriter and agent_world_columns to the module.
void bind_agent_run(pybind11::module_& m);

}  // namespace autotelic::python
