// The worker thread of a lesson (MuJoCo simulate style): the simulation runs on its own
// thread, the render loop never waits on it, and results cross at one sync point — a
// Latest<T> mailbox the worker publishes into and the UI takes from without blocking.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace bp::gui {

/// The newest value published by one thread, taken by another. publish() replaces the
/// pending value; take() never blocks (try_lock): if the worker holds the lock this frame,
/// the UI keeps its previous copy and tries again next frame.
template <class T>
class Latest {
 public:
  /// Worker side: hand over a new value (moved in).
  void publish(T&& v) {
    std::lock_guard<std::mutex> lock(m_);
    value_ = std::move(v);
    fresh_ = true;
  }
  /// UI side: if a newer value is pending, swap it into `out` and return true.
  bool take(T& out) {
    std::unique_lock<std::mutex> lock(m_, std::try_to_lock);
    if (!lock.owns_lock() || !fresh_) return false;
    std::swap(out, value_);
    fresh_ = false;
    return true;
  }

 private:
  std::mutex m_;
  T value_{};
  bool fresh_ = false;
};

/// Runs `tick` repeatedly on a worker thread while playing; one tick per single-step
/// request while paused. Commands posted from the UI (reset, parameter changes) run on the
/// worker between ticks, so the worker is the only thread that touches the simulation.
class SimThread {
 public:
  using Tick = std::function<void()>;
  using Command = std::function<void()>;
  SimThread() = default;
  ~SimThread() { stop(); }
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  /// Starts the worker (call once).
  void start(Tick tick);
  /// Stops and joins the worker (pending commands are dropped).
  void stop();
  /// Play / pause.
  void setPlaying(bool p);
  bool playing() const { return playing_; }
  /// One tick while paused.
  void requestStep();
  /// Runs `cmd` on the worker before its next tick (FIFO).
  void post(Command cmd);
  /// True while the worker is inside a tick or a command (for a "busy" indicator).
  bool busy() const { return busy_; }

 private:
  void loop();
  Tick tick_;
  std::thread thread_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Command> commands_;
  int stepRequests_ = 0;
  bool quit_ = false;
  std::atomic<bool> playing_{true};
  std::atomic<bool> busy_{false};
};

}  // namespace bp::gui
