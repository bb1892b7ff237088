// AgentRunWriter: io::AgentRunWriter (io/agent_run.hpp) for autotelic.RunRecorder. A row comes in as an
// episode's info["measures"] (a mapping of trials.csv's column names to values, as the env's core makes it,
// env_core.cpp) and goes out through the C++ writer of trials.csv, so that the two cannot disagree.

#include "agent_run.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/trial_columns.hpp"
#include "autotelic/io/agent_run.hpp"
#include "autotelic/io/run_folder.hpp"

namespace py = pybind11;

namespace autotelic::python {
namespace {

// The row of `measures` in the world of `set`: every column but trial, by its name. A missing key or a value
// that is not a number raises ValueError naming it.
experiment::TrialRecord row_of(const py::dict& measures, const experiment::TrialColumnSet& set) {
  experiment::TrialRecord r;
  for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
    if (g->flag) r.*g->flag = g->repeats(set) > 0;
    if (g->count) r.*g->count = g->repeats(set);
    for (int item = 0; item < g->repeats(set); ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        if (c.name == "trial") continue;
        const std::string name = g->column_name(c, set, item);
        const py::str key(name);
        if (!measures.contains(key)) {
          throw py::value_error("measures: no \"" + name +
                                "\" (expected an episode's info[\"measures\"] of the env's world)");
        }
        PyObject* f = PyNumber_Float(measures[key].ptr());
        if (f == nullptr) {
          PyErr_Clear();
          throw py::value_error("measures: \"" + name + "\": expected a number, got " +
                                py::repr(measures[key]).cast<std::string>());
        }
        const double v = PyFloat_AsDouble(f);
        Py_DECREF(f);
        if (c.kind == experiment::ColumnKind::kInt) {
          if (!std::isfinite(v) || v != std::floor(v))
            throw py::value_error("measures: \"" + name + "\": expected an integer, got " +
                                  std::to_string(v));
          c.int_at(r, item) = static_cast<int>(v);
        } else {
          c.real_at(r, item) = v;
        }
      }
    }
  }
  if (r.steps < 1)
    throw py::value_error("measures: \"steps\": expected 1 or more, got " + std::to_string(r.steps));
  return r;
}

// trials.csv's header names of `set`, in order.
std::vector<std::string> column_names(const experiment::TrialColumnSet& set) {
  std::vector<std::string> names;
  for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
    for (int item = 0; item < g->repeats(set); ++item) {
      for (const experiment::TrialColumn& c : g->columns) names.push_back(g->column_name(c, set, item));
    }
  }
  return names;
}

}  // namespace

void bind_agent_run(py::module_& m) {
  py::class_<io::AgentRunWriter>(m, "AgentRunWriter",
                                 "An agent run's folder, open for rows (io/agent_run.hpp): RunRecorder's.")
      .def(py::init<>())
      .def(
          "open",
          [](io::AgentRunWriter& w, const std::string& dir, const experiment::Config& config,
             const std::string& agent, const std::string& reward, const std::string& reward_scale,
             int num_envs, const std::vector<std::string>& columns,
             const std::vector<std::pair<std::string, std::string>>& settings) {
            const io::AgentInfo info{agent, reward, reward_scale, num_envs, columns, settings};
            if (std::string e = w.open(dir, config, info); !e.empty()) throw py::value_error(e);
          },
          py::arg("dir"), py::arg("config"), py::arg("agent"), py::arg("reward"), py::arg("reward_scale"),
          py::arg("num_envs"), py::arg("columns"), py::arg("settings"),
          "A new folder, or an unfinished one of the same config and agent to append to; ValueError naming "
          "what is wrong, with nothing written.")
      .def(
          "append",
          [](io::AgentRunWriter& w, const py::dict& measures, int env, long long global_step,
             const std::vector<double>& values) {
            const experiment::TrialRecord row = row_of(measures, w.columns());
            if (std::string e = w.append(row, env, global_step, values); !e.empty()) throw py::value_error(e);
          },
          py::arg("measures"), py::arg("env"), py::arg("global_step"), py::arg("values"),
          "One finished episode's row, written whole.")
      .def(
          "close",
          [](io::AgentRunWriter& w) {
            if (std::string e = w.close(); !e.empty()) throw py::value_error(e);
          },
          "config.toml's run.trials, then summary.json: the folder is finished.")
      .def_property_readonly("is_open", &io::AgentRunWriter::is_open)
      .def_property_readonly("rows", &io::AgentRunWriter::rows)
      .def_property_readonly("last_global_step", &io::AgentRunWriter::last_global_step)
      .def_property_readonly("world_columns",
                             [](const io::AgentRunWriter& w) { return column_names(w.columns()); });
  m.def(
      "agent_world_columns",
      [](const experiment::Config& config) { return column_names(io::agent_column_set(config)); },
      py::arg("config"), "The world's columns of an agent run's trials.csv in `config`'s world, in order.");
}

}  // namespace autotelic::python
