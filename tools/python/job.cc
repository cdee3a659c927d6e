/// @file
/// Long calls (binding.h): the worker posts, the caller supervises.

#include <chrono>

#include "tools/python/binding.h"

namespace bifurc::python {

void Job::Post(nlohmann::json event) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(event));
  }
  cv_.notify_all();
}

void Job::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
}

bool Job::Wait(int ms, std::deque<nlohmann::json>* events) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::milliseconds(ms), [&] { return done_ || !events_.empty(); });
  events->swap(events_);
  events_.clear();
  return done_;
}

void Supervise(Job* job, const py::object& progress) {
  std::optional<py::error_already_set> pending;
  while (true) {
    std::deque<nlohmann::json> events;
    bool done = false;
    {
      py::gil_scoped_release release;
      done = job->Wait(50, &events);
    }
    // Events first (the last stage's is delivered even when the work just ended).
    for (const nlohmann::json& e : events) {
      if (pending || progress.is_none()) break;
      try {
        progress(JsonToPython(e));
      } catch (py::error_already_set& err) {
        pending.emplace(std::move(err));
      }
    }
    // Ctrl-C: Python's own handler has set a flag that only this thread (the main one, with the
    // GIL) can turn into KeyboardInterrupt.
    if (!pending && PyErr_CheckSignals() != 0) pending.emplace();
    if (pending) {
      job->cancel = true;
      throw std::move(*pending);
    }
    if (done) return;
  }
}

}  // namespace bifurc::python
