#include "sim_thread.h"

#include <chrono>

namespace bp::gui {

void SimThread::start(Tick tick) {
  tick_ = std::move(tick);
  thread_ = std::thread([this] { loop(); });
}

void SimThread::stop() {
  {
    std::lock_guard<std::mutex> lock(m_);
    quit_ = true;
    commands_.clear();
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimThread::setPlaying(bool p) {
  playing_ = p;
  cv_.notify_all();
}

void SimThread::requestStep() {
  {
    std::lock_guard<std::mutex> lock(m_);
    ++stepRequests_;
  }
  cv_.notify_all();
}

void SimThread::post(Command cmd) {
  {
    std::lock_guard<std::mutex> lock(m_);
    commands_.push_back(std::move(cmd));
  }
  cv_.notify_all();
}

void SimThread::loop() {
  for (;;) {
    std::deque<Command> cmds;
    bool doTick = false;
    {
      std::unique_lock<std::mutex> lock(m_);
      // Paused and idle: sleep until something happens (the timeout only guards against a
      // missed notification; it costs nothing).
      cv_.wait_for(lock, std::chrono::milliseconds(100),
                   [&] { return quit_ || !commands_.empty() || stepRequests_ > 0 || playing_; });
      if (quit_) return;
      cmds.swap(commands_);
      if (playing_) {
        doTick = true;
        stepRequests_ = 0;
      } else if (stepRequests_ > 0) {
        doTick = true;
        --stepRequests_;
      }
    }
    busy_ = true;
    for (auto& c : cmds) c();
    if (doTick) tick_();
    busy_ = false;
  }
}

}  // namespace bp::gui
