#pragma once
// The environments' cores (env_core.cpp): EnvCore under autotelic.ArenaEnv and VectorEnvCore under
// autotelic.VectorArenaEnv, both over experiment/env.hpp.

#include <pybind11/pybind11.h>

namespace autotelic::python {

/// Adds EnvCore and VectorEnvCore to the module.
void bind_envs(pybind11::module_& m);

}  // namespace autotelic::python
