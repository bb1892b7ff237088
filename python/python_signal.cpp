#include "python_signal.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <stdexcept>

namespace py = pybind11;

namespace autotelic::python {

namespace {

// A read-only (height, width) float32 view of `data`, keeping `owner` alive; no copy.
py::array view(std::span<const float> data, int width, int height, py::handle owner) {
  py::array a(py::dtype::of<float>(), {height, width},
              {static_cast<py::ssize_t>(width * sizeof(float)), static_cast<py::ssize_t>(sizeof(float))},
              data.data(), owner ? owner : py::none());
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

PythonSignal::PythonSignal(py::object fn, int width, int height, double threshold)
    : fn_(std::move(fn)), width_(width), height_(height), threshold_(threshold) {
  if (py::hasattr(fn_, "reset"))
    reset_ = fn_.attr("reset");
  else
    reset_ = py::none();
}

PythonSignal::~PythonSignal() {
  // The last reference may go while the GIL is released (a Run freed from C++); take it to drop them.
  py::gil_scoped_acquire gil;
  release_views();
  fn_ = py::object();
  reset_ = py::object();
}

void PythonSignal::release_views() {
  for (View* v : {&image_, &map_, &prediction_[0], &prediction_[1]}) *v = View{};
}

py::object PythonSignal::cached(View& v, std::span<const float> data) {
  if (v.data != data.data()) v = {data.data(), view(data, width_, height_, owner_)};
  return v.array;
}

void PythonSignal::reset() {
  if (reset_.is_none()) return;
  py::gil_scoped_acquire gil;
  reset_();
}

learn::Feedback PythonSignal::step(const learn::SignalInput& in, std::span<float> map) {
  const std::span<const float> s = in.s, p_prev = in.p_prev;
  learn::error_map(in, map);  // step 2: E_t = S_t - P_(t-1)
  py::gil_scoped_acquire gil;
  View* pred = prediction_[0].data == p_prev.data()   ? &prediction_[0]
               : prediction_[1].data == p_prev.data() ? &prediction_[1]
                                                      : &prediction_[next_prediction_ ^= 1];
  const py::object out = fn_(cached(image_, s), cached(*pred, p_prev), cached(map_, map));
  py::tuple pair;
  if (!py::isinstance<py::tuple>(out) || (pair = out.cast<py::tuple>()).size() < 2 || pair.size() > 3) {
    throw py::value_error(
        "signal: the callable must return a pair (r, tau) or a triple (r, tau, interest), got " +
        py::repr(out).cast<std::string>());
  }
  learn::Feedback fb;
  if (pair.size() == 3) {
    fb.interest = pair[2].cast<double>();
    if (!std::isfinite(fb.interest)) {
      throw py::value_error("signal: interest must be a finite number, got " +
                            py::repr(pair[2]).cast<std::string>());
    }
  }
  const double r = pair[0].cast<double>();
  fb.tau = pair[1].cast<double>();
  if (r != -1.0 && r != 0.0 && r != 1.0) {
    throw py::value_error("signal: r must be -1, 0 or +1, got " + py::repr(pair[0]).cast<std::string>());
  }
  if (!(fb.tau >= 0.0 && fb.tau <= 100.0)) {
    throw py::value_error("signal: tau must be in [0, 100], got " + py::repr(pair[1]).cast<std::string>());
  }
  fb.r = static_cast<int>(r);
  return fb;
}

void PythonSignal::save(core::ByteWriter&) const { throw std::logic_error(kPythonSignalNoCheckpoint); }

std::string PythonSignal::restore(core::ByteReader&) { return kPythonSignalNoCheckpoint; }

}  // namespace autotelic::python
