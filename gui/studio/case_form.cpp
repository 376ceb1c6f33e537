#include "studio/case_form.hpp"

#include "core/error.hpp"
#include "io/case/case_keys.hpp"
#include "studio/case_io.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>
#include <variant>

namespace si::studio {
namespace {

using si::io::CaseKey;
using si::io::FieldRef;

// Display scale per spin box: lengths and times are edited in mm and ms, stored in SI.
constexpr const char* kScale = "si_scale";
constexpr double kMaxDouble = 1e13; // spin box limit where the table has no bound
constexpr int kMaxInt = 2000000000;

/// How a number of the table is shown: the SI unit scaled for editing, and its decimals.
struct Display {
  double scale = 1;
  QString unit; ///< "" = none in the label
  int decimals = 3;
  double step = 0; ///< 0 = the spin box's default
};

Display display_of(const CaseKey& k) {
  static const std::map<std::string_view, Display> by_unit = {
      {"m", {1e3, "mm", 2}},       {"s", {1e3, "ms", 4}},  {"1", {1, "-", 3}},
      {"kg/m^3", {1, "kg/m³", 1}}, {"m/s", {1, "m/s", 2}}, {"deg", {1, "°", 2}},
      {"N/m", {1, "N/m", 0}},      {"N", {1, "N", 1}},     {"-", {1, "", 0}}};
  // Where the unit's rule does not fit the usual size of the value.
  static const std::map<std::string_view, Display> by_key = {
      {"run.dt_safety", {1, "-", 3, 0.01}},
      {"run.dt_min_fraction", {1, "-", 9}},
      {"projectile.standoff_m", {1e3, "mm", 3}},
      {"target.thickness_m", {1e3, "mm", 3}},
      {"target.springs.clamp_line_load_N_m", {1e-3, "kN/m", 2}},
      {"target.springs.slip_at_yield_m", {1e3, "mm", 4}},
      {"euler.cell_size_m", {1e3, "mm", 3}}};
  if (const auto it = by_key.find(k.dotted()); it != by_key.end()) return it->second;
  const auto it = by_unit.find(k.unit);
  return it != by_unit.end() ? it->second
                             : Display{1, QString::fromUtf8(k.unit.data(), int(k.unit.size())), 3};
}

QString qstr(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<int>(s.size()));
}

/// The table's label with the axis and unit put in before its note: "Cells x (0 = auto)".
QString label_of(const CaseKey& k, const QString& axis, const QString& unit) {
  QString name = qstr(k.label), note;
  if (const int at = name.indexOf(" ("); at >= 0) {
    note = name.mid(at);
    name.truncate(at);
  }
  if (!axis.isEmpty()) name += " " + axis;
  if (!unit.isEmpty()) name += " [" + unit + "]";
  return name + note;
}

/// The choices in the order of their values (the combo index), as the enums declare them.
std::vector<si::io::KeyChoice> by_value(const CaseKey& k) {
  std::vector<si::io::KeyChoice> v(k.choices.begin(), k.choices.end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
  return v;
}

std::vector<double> parse_list(const QString& s, const std::string& key) {
  std::vector<double> out;
  const auto parts = s.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts);
  for (const auto& p : parts) {
    bool ok = false;
    const double v = p.toDouble(&ok);
    if (!ok) throw si::InputError("", 0, key, "'" + p.toStdString() + "' is not a number");
    out.push_back(v);
  }
  return out;
}

QString join_list(const std::vector<double>& v) {
  QStringList s;
  for (double x : v) s << QString::number(x);
  return s.join(", ");
}

const QStringList kAxes = {"x", "y", "z"};

} // namespace

CaseForm::CaseForm(QWidget* parent) : QWidget(parent) {
  setObjectName("caseForm");
  auto* top = new QVBoxLayout(this);
  // The table's sections, grouped (the springs go with the target).
  struct Group {
    QString title;
    const char* name;
    std::vector<std::string_view> sections;
  };
  const Group groups[] = {{tr("Run"), "groupRun", {"run"}},
                          {tr("Projectile (gelatin cylinder)"), "groupProjectile", {"projectile"}},
                          {tr("Target"), "groupTarget", {"target", "target.springs"}},
                          {tr("Coupling (gelatin - shell penalty)"), "groupCoupling", {"coupling"}},
                          {tr("Euler grid"), "groupEuler", {"euler"}},
                          {tr("Output"), "groupOutput", {"output"}}};
  for (const Group& g : groups) {
    auto* box = new QGroupBox(g.title, this);
    box->setObjectName(g.name);
    auto* form = new QFormLayout(box);
    top->addWidget(box);
    for (const std::string_view section : g.sections)
      for (const CaseKey* k : si::io::section_keys(section)) add_key(form, *k);
  }
  build_material_groups(top);
  top->addStretch();
  // A new material name loads that material's card into the form.
  for (const char* k : {"projectile.material", "target.material"})
    connect(findChild<QLineEdit*>(k), &QLineEdit::editingFinished, this, [this] {
      try {
        set_case(to_case());
      } catch (const std::exception&) {
        // reported when the case is validated (Run / Save)
      }
    });

  set_case(default_case());
}

void CaseForm::add_key(QFormLayout* form, const CaseKey& k) {
  const QString key = QString::fromStdString(k.dotted());
  const Display disp = display_of(k);
  // Spin box limits: the table's range in display units, an open end one display step inside.
  const double step = std::pow(10.0, -disp.decimals);
  const double lo = std::isfinite(k.range.lo)
                        ? k.range.lo * disp.scale + (k.range.lo_open ? step : 0)
                        : -kMaxDouble;
  const double hi = std::isfinite(k.range.hi)
                        ? k.range.hi * disp.scale - (k.range.hi_open ? step : 0)
                        : kMaxDouble;
  const auto int_limit = [](double v) {
    return static_cast<int>(std::clamp(v, -double(kMaxInt), double(kMaxInt)));
  };
  std::vector<QWidget*> inputs;
  const auto add_number = [&](const QString& name, const QString& axis, bool integer) {
    const QString label = label_of(k, axis, disp.unit);
    if (integer) {
      inputs.push_back(add_int(form, name, label, int_limit(lo), int_limit(hi)));
      return;
    }
    auto* w = add_double(form, name, label, lo, hi, disp.decimals, disp.step);
    w->setProperty(kScale, disp.scale);
    inputs.push_back(w);
  };
  std::visit(si::io::Overload{[&](const FieldRef<double>&) { add_number(key, "", false); },
                              [&](const FieldRef<int>&) { add_number(key, "", true); },
                              [&](const FieldRef<long long>&) { add_number(key, "", true); },
                              [&](const FieldRef<std::array<double, 2>>&) {
                                for (int a = 0; a < 2; ++a)
                                  add_number(key + "." + kAxes[a], kAxes[a], false);
                              },
                              [&](const FieldRef<std::array<int, 3>>&) {
                                for (int a = 0; a < 3; ++a)
                                  add_number(key + "." + kAxes[a], kAxes[a], true);
                              },
                              [&](const FieldRef<bool>&) {
                                inputs.push_back(add_check(form, key, qstr(k.label)));
                              },
                              [&](const auto&) {
                                const QString label = label_of(k, "", disp.unit);
                                if (k.choices.empty()) {
                                  inputs.push_back(add_text(form, key, label));
                                  return;
                                }
                                QStringList items;
                                for (const auto& ch : by_value(k)) items << qstr(ch.name);
                                inputs.push_back(add_combo(form, key, label, items));
                              }},
             k.field);
  QString tip = key;
  if (k.unit != "-") tip += " [" + qstr(k.unit) + "]";
  tip += ": " + qstr(k.help) + ". " +
         tr("Accepted: %1").arg(QString::fromStdString(si::io::accepted_text(k)));
  for (QWidget* w : inputs) w->setToolTip(tip);
}

QDoubleSpinBox* CaseForm::add_double(QFormLayout* form, const QString& key, const QString& label,
                                     double min, double max, int decimals, double step) {
  auto* w = new QDoubleSpinBox(this);
  w->setObjectName(key);
  w->setDecimals(decimals);
  w->setRange(min, max);
  if (step > 0) w->setSingleStep(step);
  w->setProperty(kScale, 1.0);
  w->setToolTip(key);
  connect(w, &QDoubleSpinBox::valueChanged, this, &CaseForm::edited);
  form->addRow(label, w);
  return w;
}

QSpinBox* CaseForm::add_int(QFormLayout* form, const QString& key, const QString& label, int min,
                            int max) {
  auto* w = new QSpinBox(this);
  w->setObjectName(key);
  w->setRange(min, max);
  w->setToolTip(key);
  connect(w, &QSpinBox::valueChanged, this, &CaseForm::edited);
  form->addRow(label, w);
  return w;
}

QComboBox* CaseForm::add_combo(QFormLayout* form, const QString& key, const QString& label,
                               const QStringList& items) {
  auto* w = new QComboBox(this);
  w->setObjectName(key);
  w->addItems(items);
  w->setToolTip(key);
  connect(w, &QComboBox::currentIndexChanged, this, &CaseForm::edited);
  form->addRow(label, w);
  return w;
}

QLineEdit* CaseForm::add_text(QFormLayout* form, const QString& key, const QString& label) {
  auto* w = new QLineEdit(this);
  w->setObjectName(key);
  w->setToolTip(key);
  connect(w, &QLineEdit::textEdited, this, &CaseForm::edited);
  form->addRow(label, w);
  return w;
}

QCheckBox* CaseForm::add_check(QFormLayout* form, const QString& key, const QString& label) {
  auto* w = new QCheckBox(this);
  w->setObjectName(key);
  w->setToolTip(key);
  connect(w, &QCheckBox::toggled, this, &CaseForm::edited);
  form->addRow(label, w);
  return w;
}

QWidget* CaseForm::field(const QString& key) const {
  return findChild<QWidget*>(key);
}

double CaseForm::d(const QString& key) const {
  auto* w = findChild<QDoubleSpinBox*>(key);
  // An untouched field gives back the exact SI value it was set to (the display rounds it).
  if (w->value() == w->property("si_shown").toDouble()) return w->property("si_value").toDouble();
  return w->value() / w->property(kScale).toDouble();
}
int CaseForm::i(const QString& key) const {
  return findChild<QSpinBox*>(key)->value();
}
int CaseForm::combo(const QString& key) const {
  return findChild<QComboBox*>(key)->currentIndex();
}
QString CaseForm::text(const QString& key) const {
  return findChild<QLineEdit*>(key)->text().trimmed();
}
bool CaseForm::check(const QString& key) const {
  return findChild<QCheckBox*>(key)->isChecked();
}
void CaseForm::set_d(const QString& key, double v) {
  auto* w = findChild<QDoubleSpinBox*>(key);
  w->setValue(v * w->property(kScale).toDouble());
  w->setProperty("si_value", v);
  w->setProperty("si_shown", w->value());
}
void CaseForm::set_i(const QString& key, int v) {
  findChild<QSpinBox*>(key)->setValue(v);
}
void CaseForm::set_combo(const QString& key, int index) {
  findChild<QComboBox*>(key)->setCurrentIndex(index);
}
void CaseForm::set_text(const QString& key, const QString& v) {
  findChild<QLineEdit*>(key)->setText(v);
}
void CaseForm::set_check(const QString& key, bool v) {
  findChild<QCheckBox*>(key)->setChecked(v);
}

void CaseForm::set_key(const CaseKey& k, const si::Case& c) {
  const QString key = QString::fromStdString(k.dotted());
  std::visit(si::io::Overload{[&](const FieldRef<double>& f) { set_d(key, f.cget(c)); },
                              [&](const FieldRef<int>& f) { set_i(key, f.cget(c)); },
                              [&](const FieldRef<long long>& f) {
                                set_i(key,
                                      static_cast<int>(std::min<long long>(f.cget(c), kMaxInt)));
                              },
                              [&](const FieldRef<bool>& f) { set_check(key, f.cget(c)); },
                              [&](const FieldRef<std::string>& f) {
                                if (k.choices.empty())
                                  return set_text(key, QString::fromStdString(f.cget(c)));
                                const auto choices = by_value(k);
                                int index = 0; // an unknown value shows as the first choice
                                for (std::size_t i = 0; i < choices.size(); ++i)
                                  if (choices[i].name == f.cget(c)) index = static_cast<int>(i);
                                set_combo(key, index);
                              },
                              [&](const si::io::EnumRef& f) {
                                const auto choices = by_value(k);
                                for (std::size_t i = 0; i < choices.size(); ++i)
                                  if (choices[i].value == f.get(c))
                                    set_combo(key, static_cast<int>(i));
                              },
                              [&](const FieldRef<std::array<double, 2>>& f) {
                                for (int a = 0; a < 2; ++a)
                                  set_d(key + "." + kAxes[a], f.cget(c)[a]);
                              },
                              [&](const FieldRef<std::array<int, 3>>& f) {
                                for (int a = 0; a < 3; ++a)
                                  set_i(key + "." + kAxes[a], f.cget(c)[a]);
                              },
                              [&](const FieldRef<std::vector<double>>& f) {
                                set_text(key, join_list(f.cget(c)));
                              },
                              [&](const FieldRef<std::vector<std::string>>& f) {
                                QStringList items;
                                for (const auto& s : f.cget(c)) items << QString::fromStdString(s);
                                set_text(key, items.join(", "));
                              }},
             k.field);
}

void CaseForm::get_key(const CaseKey& k, si::Case& c) const {
  const std::string dotted = k.dotted();
  const QString key = QString::fromStdString(dotted);
  std::visit(
      si::io::Overload{
          [&](const FieldRef<double>& f) { f.get(c) = d(key); },
          [&](const FieldRef<int>& f) { f.get(c) = i(key); },
          [&](const FieldRef<long long>& f) { f.get(c) = i(key); },
          [&](const FieldRef<bool>& f) { f.get(c) = check(key); },
          [&](const FieldRef<std::string>& f) {
            if (!k.choices.empty()) {
              f.get(c) = std::string(by_value(k).at(static_cast<std::size_t>(combo(key))).name);
              return;
            }
            f.get(c) = text(key).toStdString();
            if (f.get(c).empty() && !k.empty_ok)
              throw si::InputError("", 0, dotted, "must not be empty");
          },
          [&](const si::io::EnumRef& f) {
            f.set(c, by_value(k).at(static_cast<std::size_t>(combo(key))).value);
          },
          [&](const FieldRef<std::array<double, 2>>& f) {
            for (int a = 0; a < 2; ++a) f.get(c)[a] = d(key + "." + kAxes[a]);
          },
          [&](const FieldRef<std::array<int, 3>>& f) {
            for (int a = 0; a < 3; ++a) f.get(c)[a] = i(key + "." + kAxes[a]);
          },
          [&](const FieldRef<std::vector<double>>& f) { f.get(c) = parse_list(text(key), dotted); },
          [&](const FieldRef<std::vector<std::string>>& f) {
            f.get(c).clear();
            for (const auto& s :
                 text(key).split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts))
              f.get(c).push_back(s.toStdString());
          }},
      k.field);
}

void CaseForm::set_case(const si::Case& c) {
  base_ = c;
  const QSignalBlocker block(this);
  for (const CaseKey& k : si::io::case_keys()) set_key(k, c);
  set_materials(c);
}

si::Case CaseForm::to_case() const {
  si::Case c = base_;
  for (const CaseKey& k : si::io::case_keys()) get_key(k, c);
  // Checks across keys, as the case reader makes them (it names the same keys).
  if (c.run.output_interval_s > c.run.end_time_s)
    throw si::InputError("", 0, "run.output_interval_s", "must not exceed run.end_time_s");
  auto& p = c.projectile;
  get_materials(c); // the cards as edited...
  // ...unless the material name changed: then its card comes fresh from the material file.
  if (p.material != base_.projectile.material) resolve_projectile_material(c);
  p.resolved.density_kg_m3 = p.density_kg_m3; // one density: the EOS reference density
  auto& t = c.target;
  if (static_cast<int>(t.layer_angles_deg.size()) != t.layers)
    throw si::InputError("", 0, "target.layer_angles_deg",
                         "needs one angle per layer (" + std::to_string(t.layers) + "), got " +
                             std::to_string(t.layer_angles_deg.size()));
  if (t.material != base_.target.material) resolve_target_material(c);
  return c;
}

bool CaseForm::validate(QString& message) const {
  try {
    check_case(to_case());
    message.clear();
    return true;
  } catch (const std::exception& e) {
    message = QString::fromStdString(e.what());
    return false;
  }
}

} // namespace si::studio
