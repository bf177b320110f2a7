// src/batch/pool.cpp
#include "batch/pool.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace categorize::batch {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
void restore_interrupt_handlers() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
bool interrupted() { return g_stop.load(); }

int job_count(int requested, std::size_t work) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int wanted = requested > 0 ? requested : cores;
  return std::max(1, std::min<int>(wanted, static_cast<int>(std::max<std::size_t>(1, work))));
}

void run_trials(const experiment::Experiment& e, const std::vector<std::int64_t>& indices, int jobs,
                Progress& progress, const std::function<void(experiment::TrialResult&&)>& on_finished) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed_internally{false};
  std::mutex error_mutex;
  std::string internal_error;
  auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= indices.size() || g_stop.load() || failed_internally.load()) return;
      progress.running.fetch_add(1);
      try {
        auto r = experiment::run_trial(e, indices[k], g_stop, progress.steps);
        const bool ok = r.status == "ok";
        progress.finished_steps.fetch_add(r.steps);
        on_finished(std::move(r));
        progress.failed.fetch_add(!ok);
        progress.done.fetch_add(1);
      } catch (const std::exception& ex) {
        if (!g_stop.load()) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (internal_error.empty()) internal_error = ex.what();
          failed_internally.store(true);
        }
      }
      progress.running.fetch_sub(1);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!internal_error.empty()) throw std::runtime_error(internal_error);
}

std::string format_duration(double s) {
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{}m{:02d}s", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return fmt::format("{}h{:02d}m", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
}

double eta_seconds(const Progress& p, double elapsed) {
  const int done = p.done.load();
  const long steps = p.steps.load();
  if (done == 0 || steps == 0) return -1;
  const double mean = static_cast<double>(p.finished_steps.load()) / done;
  const double left = std::max(0.0, mean * static_cast<double>(p.total - p.already) - static_cast<double>(steps));
  return left * elapsed / static_cast<double>(steps);
}

ProgressLine::ProgressLine(const Progress& p, bool quiet, std::string label) : p_(p), label_(std::move(label)) {
  if (quiet) return;
  thread_ = std::thread([this] {
    const bool tty = ::isatty(STDERR_FILENO);
    const auto period = std::chrono::milliseconds(tty ? 500 : 5000);
    auto last = std::chrono::steady_clock::now();
    bool printed = false;
    while (!finished_.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const auto now = std::chrono::steady_clock::now();
      if (now - last < period) continue;
      last = now;
      const double elapsed = std::chrono::duration<double>(now - p_.start).count();
      const int d = p_.done.load();
      const double left = eta_seconds(p_, elapsed);
      const std::string eta = left >= 0 ? format_duration(left) : "?";
      const std::string line =
          fmt::format("{}trials {}/{} done, {} running, {} failed | {} elapsed, ETA {} | {:.0f} steps/s", label_,
                      p_.already + d, p_.total, p_.running.load(), p_.failed.load(), format_duration(elapsed), eta,
                      elapsed > 0 ? p_.steps.load() / elapsed : 0.0);
      std::fprintf(stderr, tty ? "\r%s\x1b[K" : "%s\n", line.c_str());
      printed = true;
    }
    if (tty && printed) std::fputc('\n', stderr);
  });
}

ProgressLine::~ProgressLine() {
  finished_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace categorize::batch
