#pragma once
// A persistent helper thread that runs one posted job at a time: the trainer's learner beside its
// actor, and the second shard of the native update beside the first. Each post() must be followed
// by a wait() before the next post(): a second post is refused (std::logic_error) rather than
// replacing a job that has not run, and the destructor runs a posted job to its end before the
// thread stops.
#include <torch/torch.h>

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace fb {

class Worker {
 public:
  Worker() : thread_([this] { loop(); }) {}
  ~Worker() {
    {
      std::lock_guard<std::mutex> l(m_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void post(std::function<void()> job) {
    {
      std::lock_guard<std::mutex> l(m_);
      if (posted_) throw std::logic_error("Worker::post: the last job was not waited for");
      if (!job) throw std::logic_error("Worker::post: an empty job");
      job_ = std::move(job);
      busy_ = posted_ = true;
    }
    cv_.notify_all();
  }
  void wait() {
    std::unique_lock<std::mutex> l(m_);
    done_cv_.wait(l, [&] { return !busy_; });
    posted_ = false;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void loop() {
    configureThread();
    std::unique_lock<std::mutex> l(m_);
    for (;;) {
      cv_.wait(l, [&] { return quit_ || (busy_ && job_); });
      if (!(busy_ && job_)) return;  // quitting, with no job left to run
      auto job = std::move(job_);
      job_ = nullptr;
      l.unlock();
      try {
        job();
      } catch (...) {
        l.lock();
        error_ = std::current_exception();
        l.unlock();
      }
      l.lock();
      busy_ = false;
      done_cv_.notify_all();
    }
  }
  static void configureThread() { torch::set_num_threads(1); }
  std::mutex m_;
  std::condition_variable cv_, done_cv_;
  std::function<void()> job_;
  bool busy_ = false, posted_ = false, quit_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace fb
