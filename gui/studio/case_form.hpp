#pragma once
// The case panel: one input per case key of the key table (io/case_keys.hpp: label, unit, range
// and help come from there), plus the resolved material cards. Every input has objectName = its
// TOML key ("projectile.velocity_m_s"; arrays: "projectile.aim_point_m.x") so tests and the TOML
// round trip address fields by name.
#include "core/case.hpp"

#include <QWidget>

class QDoubleSpinBox;
class QSpinBox;
class QComboBox;
class QLineEdit;
class QCheckBox;
class QFormLayout;
class QVBoxLayout;

namespace si::io {
struct CaseKey;
}

namespace si::studio {

class CaseForm : public QWidget {
  Q_OBJECT
public:
  explicit CaseForm(QWidget* parent = nullptr);

  void set_case(const si::Case& c);
  /// The case described by the form; throws si::InputError (key = field) on text that does not
  /// parse or on inconsistent fields (layer angle count, output interval, ...).
  si::Case to_case() const;
  /// to_case() plus the case reader's own checks when available; false with a message otherwise.
  bool validate(QString& message) const;

  /// Input widget for a TOML key, or nullptr.
  QWidget* field(const QString& key) const;

signals:
  void edited();

private:
  QDoubleSpinBox* add_double(QFormLayout* form, const QString& key, const QString& label,
                             double min, double max, int decimals, double step = 0);
  QSpinBox* add_int(QFormLayout* form, const QString& key, const QString& label, int min, int max);
  QComboBox* add_combo(QFormLayout* form, const QString& key, const QString& label,
                       const QStringList& items);
  QLineEdit* add_text(QFormLayout* form, const QString& key, const QString& label);
  QCheckBox* add_check(QFormLayout* form, const QString& key, const QString& label);
  /// The input(s) of one table key, labelled, ranged and with its help as tooltip.
  void add_key(QFormLayout* form, const si::io::CaseKey& k);
  void set_key(const si::io::CaseKey& k, const si::Case& c);
  void get_key(const si::io::CaseKey& k, si::Case& c) const;

  // Resolved material cards (case_form_materials.cpp): editable, written inline by case_to_toml.
  void build_material_groups(QVBoxLayout* top);
  void set_materials(const si::Case& c);
  void get_materials(si::Case& c) const;

  double d(const QString& key) const;
  int i(const QString& key) const;
  int combo(const QString& key) const;
  QString text(const QString& key) const;
  bool check(const QString& key) const;
  void set_d(const QString& key, double v);
  void set_i(const QString& key, int v);
  void set_combo(const QString& key, int index);
  void set_text(const QString& key, const QString& v);
  void set_check(const QString& key, bool v);

  si::Case base_; ///< keeps what the form does not show (resolved material cards, source file)
};

} // namespace si::studio
