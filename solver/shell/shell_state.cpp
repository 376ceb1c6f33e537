// ShellState: the layout of its two blocks.
#include "shell/shell_state.hpp"

#include <algorithm>

namespace si::shell {

namespace {

/// Rounds a field's length up to 64 bytes so that every field starts on a cache-line multiple.
template <class T>
std::size_t padded(std::size_t n) {
  constexpr std::size_t line = 64 / sizeof(T);
  return (n + line - 1) / line * line;
}

/// Lays `len` out in a new block, copying what each field held before (up to its new length).
template <class T, std::size_t N>
void relayout(std::vector<T>& block, std::array<std::size_t, N>& off,
              std::array<std::size_t, N>& len, const std::array<std::size_t, N>& new_len) {
  std::array<std::size_t, N> new_off{};
  std::size_t total = 0;
  for (std::size_t f = 0; f < N; ++f) new_off[f] = total, total += padded<T>(new_len[f]);
  std::vector<T> next(total, T{});
  for (std::size_t f = 0; f < N; ++f) {
    const std::size_t keep = std::min(len[f], new_len[f]);
    std::copy_n(block.begin() + static_cast<std::ptrdiff_t>(off[f]), keep,
                next.begin() + static_cast<std::ptrdiff_t>(new_off[f]));
  }
  block = std::move(next);
  off = new_off;
  len = new_len;
}

} // namespace

void ShellState::resize(std::size_t nodes, std::size_t elements, std::size_t points,
                        std::size_t springs) {
  const std::size_t n = nodes, e = elements, p = points, s = springs;
  const std::array<std::size_t, kNumReal> rl{
      n,      n,      n,     n,     n,     n, n, n, n, 6 * n, 3 * n, 3 * n, 3 * n,
      24 * e, 12 * e, 8 * e, 5 * e, 2 * e, e, e, e, e, 3 * p, s,     s};
  relayout(real_, roff_, rlen_, rl);
  relayout(flag_, foff_, flen_, std::array<std::size_t, kNumFlag>{e, p});
  nodes_ = n, elements_ = e, points_ = p, springs_ = s;
}

} // namespace si::shell
