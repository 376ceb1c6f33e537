#pragma once
// Bitwise comparison of two shell states, field by field (every field of ShellState and its
// fabric history, independent of any list of fields kept elsewhere). Header only: the shell and
// coupling tests both include it.
#include "shell/shell_state.hpp"

#include <array>
#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <utility>

namespace si::shell::test {

/// Bitwise equality of two contiguous ranges (vectors, spans, arrays).
template <class A, class B>
bool same_bits(const A& a, const B& b) {
  const std::span sa(a), sb(b);
  return sa.size() == sb.size() &&
         (sa.empty() || !std::memcmp(sa.data(), sb.data(), sa.size_bytes()));
}
inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Every field of two states, bit for bit; names the fields that differ.
inline std::string state_difference(const ShellState& a, const ShellState& b) {
  std::string d;
  using Get = std::span<const double> (ShellState::*)() const;
  const std::pair<const char*, Get> fields[] = {{"x", &ShellState::x},
                                                {"y", &ShellState::y},
                                                {"z", &ShellState::z},
                                                {"vx", &ShellState::vx},
                                                {"vy", &ShellState::vy},
                                                {"vz", &ShellState::vz},
                                                {"wx", &ShellState::wx},
                                                {"wy", &ShellState::wy},
                                                {"wz", &ShellState::wz},
                                                {"internal_forces", &ShellState::internal_forces},
                                                {"external_forces", &ShellState::external_forces},
                                                {"spring_forces", &ShellState::spring_forces},
                                                {"reactions", &ShellState::reactions},
                                                {"element_forces", &ShellState::element_forces},
                                                {"element_loads", &ShellState::element_loads},
                                                {"resultants", &ShellState::resultants},
                                                {"hourglass_forces", &ShellState::hourglass_forces},
                                                {"shear_strains", &ShellState::shear_strains},
                                                {"internal_energy", &ShellState::internal_energy},
                                                {"hourglass_energy", &ShellState::hourglass_energy},
                                                {"external_work", &ShellState::external_work},
                                                {"critical_dt", &ShellState::critical_dt},
                                                {"point_strains", &ShellState::point_strains},
                                                {"spring_slip", &ShellState::spring_slip},
                                                {"spring_force", &ShellState::spring_force}};
  for (const auto& [name, get] : fields)
    if (!same_bits((a.*get)(), (b.*get)())) d += std::string(" ") + name;
  if (!same_bits(a.eroded(), b.eroded())) d += " eroded";
  if (!same_bits(a.point_failed(), b.point_failed())) d += " point_failed";
  const Fabric58State &fa = a.fabric(), &fb = b.fabric();
  const std::pair<const char*, const std::vector<double> Fabric58State::*> fabric[] = {
      {"wa", &Fabric58State::wa},         {"wb", &Fabric58State::wb},
      {"ws", &Fabric58State::ws},         {"eps_eff", &Fabric58State::eps_eff},
      {"eps_nl", &Fabric58State::eps_nl}, {"wa_t", &Fabric58State::wa_t},
      {"wa_c", &Fabric58State::wa_c},     {"wb_t", &Fabric58State::wb_t},
      {"wb_c", &Fabric58State::wb_c},     {"ka_t", &Fabric58State::ka_t},
      {"ka_c", &Fabric58State::ka_c},     {"kb_t", &Fabric58State::kb_t},
      {"kb_c", &Fabric58State::kb_c},     {"ks", &Fabric58State::ks},
      {"band", &Fabric58State::band}};
  for (const auto& [name, m] : fabric)
    if (!same_bits(fa.*m, fb.*m)) d += std::string(" fabric.") + name;
  if (!same_bits(fa.failed, fb.failed)) d += " fabric.failed";
  const auto scalars = [](const ShellState& s) {
    const Energies& e = s.acc;
    return std::array<double, 12>{s.time,    s.dt_prev,  s.dt_next,       s.kinetic_prev,
                                  e.kinetic, e.internal, e.hourglass,     e.eroded,
                                  e.spring,  e.damping,  e.external_work, e.initial_kinetic};
  };
  const auto sa = scalars(a), sb = scalars(b);
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (!same_bits(sa[i], sb[i])) d += " scalar" + std::to_string(i);
  if (a.cycle != b.cycle || a.started != b.started) d += " cycle/started";
  return d;
}

} // namespace si::shell::test
