#include "io/results/frame_set.hpp"

#include <algorithm>
#include <cmath>
#include <list>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace si::io {

struct FrameSet::State {
  std::optional<ResultReader> reader; ///< lazy sets
  std::vector<std::shared_ptr<const Frame>> held;
  std::vector<double> times;
  std::size_t capacity = 4;
  std::list<std::pair<std::size_t, std::shared_ptr<const Frame>>> cache; ///< most recent first
  std::size_t reads = 0;
  std::mutex mutex;
};

FrameSet::FrameSet() : s_(std::make_shared<State>()) {}

FrameSet::FrameSet(std::vector<std::shared_ptr<const Frame>> held) : FrameSet() {
  for (auto& f : held) push_back(std::move(f));
}

FrameSet FrameSet::open(const std::filesystem::path& run_dir, std::size_t cache) {
  FrameSet f;
  f.s_->reader.emplace(run_dir);
  f.s_->capacity = std::max<std::size_t>(1, cache);
  for (const auto& e : f.s_->reader->frames()) f.s_->times.push_back(e.time_s);
  return f;
}

std::size_t FrameSet::size() const {
  return s_->times.size();
}

double FrameSet::time(std::size_t i) const {
  return s_->times.at(i);
}

std::size_t FrameSet::nearest(double time_s) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < s_->times.size(); ++i)
    if (std::abs(s_->times[i] - time_s) < std::abs(s_->times[best] - time_s)) best = i;
  return best;
}

std::shared_ptr<const Frame> FrameSet::at(std::size_t i) const {
  if (i >= size())
    throw std::out_of_range("frame " + std::to_string(i) + " of " + std::to_string(size()));
  if (!s_->reader) return s_->held[i];
  std::lock_guard lock(s_->mutex);
  auto& c = s_->cache;
  const auto hit = std::find_if(c.begin(), c.end(), [i](const auto& e) { return e.first == i; });
  if (hit != c.end()) {
    c.splice(c.begin(), c, hit); // most recently used first
    return c.front().second;
  }
  auto f = std::make_shared<const Frame>(s_->reader->load(i));
  ++s_->reads;
  c.emplace_front(i, f);
  while (c.size() > s_->capacity) c.pop_back();
  return f;
}

void FrameSet::push_back(std::shared_ptr<const Frame> frame) {
  if (s_->reader) throw std::logic_error("FrameSet::push_back on a set read from a folder");
  s_->times.push_back(frame->time);
  s_->held.push_back(std::move(frame));
}

bool FrameSet::lazy() const {
  return s_->reader.has_value();
}

const ResultReader* FrameSet::reader() const {
  return s_->reader ? &*s_->reader : nullptr;
}

std::size_t FrameSet::reads() const {
  std::lock_guard lock(s_->mutex);
  return s_->reads;
}

std::size_t FrameSet::resident() const {
  std::lock_guard lock(s_->mutex);
  return s_->reader ? s_->cache.size() : s_->held.size();
}

} // namespace si::io
