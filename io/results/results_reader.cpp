#include "io/results/results_reader.hpp"

#include "core/error.hpp"
#include "io/results/vtk_frame.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <toml++/toml.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace fs = std::filesystem;

namespace si::io {
namespace {

/// Counts the errors a VTK reader reports: a truncated file reads "successfully" with arrays
/// missing, and only says so through ErrorEvent.
class ErrorCounter : public vtkCommand {
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (++errors == 1 && data) first = static_cast<const char*>(data);
  }
  int errors = 0;
  std::string first;
};

template <class Reader>
vtkSmartPointer<Reader> read_xml(const fs::path& path) {
  if (!fs::is_regular_file(path))
    throw InputError(path.string(), 0, "", "frame file listed in results.pvd is missing");
  auto r = vtkSmartPointer<Reader>::New();
  if (!r->CanReadFile(path.string().c_str()))
    throw InputError(path.string(), 0, "", "not a readable VTK XML file");
  vtkNew<ErrorCounter> errors;
  r->AddObserver(vtkCommand::ErrorEvent, errors);
  r->SetFileName(path.string().c_str());
  r->Update();
  if (r->GetErrorCode() != 0 || !r->GetOutput())
    throw InputError(path.string(), 0, "", "VTK XML reader failed");
  if (errors->errors > 0) {
    // VTK's message ends with a newline and names the reader's address: keep its gist.
    std::string why = errors->first;
    if (const auto colon = why.find("): "); colon != std::string::npos) why = why.substr(colon + 3);
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    throw InputError(path.string(), 0, "", "damaged VTK XML file: " + why);
  }
  return r;
}

void read_time(vtkDataSet* ds, Frame& f) {
  if (auto* c = ds->GetFieldData()->GetArray("cycle"))
    f.cycle = static_cast<long long>(c->GetComponent(0, 0));
}

} // namespace

std::vector<FrameEntry> list_frames(const fs::path& run_dir) {
  const fs::path pvd = run_dir / "results.pvd";
  if (!fs::is_regular_file(pvd))
    throw InputError(pvd.string(), 0, "", "no results.pvd: not a result folder or no frame yet");
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.string().c_str());
  if (parser->Parse() != 1) throw InputError(pvd.string(), 0, "", "results.pvd is not valid XML");
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root || std::string(root->GetName()) != "VTKFile" ||
      std::string(root->GetAttribute("type") ? root->GetAttribute("type") : "") != "Collection")
    throw InputError(pvd.string(), 0, "", "results.pvd is not a VTK Collection");
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  std::map<double, FrameEntry> by_time;
  for (int i = 0; coll && i < coll->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* ds = coll->GetNestedElement(i);
    if (std::string(ds->GetName()) != "DataSet" || !ds->GetAttribute("file")) continue;
    double t = 0;
    ds->GetScalarAttribute("timestep", t);
    FrameEntry& e = by_time[t];
    e.time_s = t;
    const std::string file = ds->GetAttribute("file");
    if (file.ends_with(".vtu"))
      e.shell_file = file;
    else if (file.ends_with(".vti"))
      e.grid_file = file;
  }
  std::vector<FrameEntry> out;
  for (auto& [t, e] : by_time) out.push_back(e);
  return out;
}

ResultReader::ResultReader(fs::path run_dir)
    : dir_(std::move(run_dir)), frames_(list_frames(dir_)) {}

std::size_t ResultReader::nearest(double time_s) const {
  if (frames_.empty()) throw InputError((dir_ / "results.pvd").string(), 0, "", "no frames listed");
  std::size_t best = 0;
  for (std::size_t i = 1; i < frames_.size(); ++i)
    if (std::abs(frames_[i].time_s - time_s) < std::abs(frames_[best].time_s - time_s)) best = i;
  return best;
}

Frame ResultReader::load(std::size_t index) const {
  if (index >= frames_.size())
    throw InputError((dir_ / "results.pvd").string(), 0, "frame",
                     "frame " + std::to_string(index) + " out of range (" +
                         std::to_string(frames_.size()) + " frames)");
  const FrameEntry& e = frames_[index];
  Frame f;
  f.time = e.time_s;
  if (!e.shell_file.empty()) {
    auto r = read_xml<vtkXMLUnstructuredGridReader>(dir_ / e.shell_file);
    f.shell = shell_from_vtk(r->GetOutput());
    read_time(r->GetOutput(), f);
  }
  if (!e.grid_file.empty()) {
    auto r = read_xml<vtkXMLImageDataReader>(dir_ / e.grid_file);
    f.grid = grid_from_vtk(r->GetOutput());
    read_time(r->GetOutput(), f);
  }
  return f;
}

ShellFrame ResultReader::load_shell(std::size_t index) const {
  if (index >= frames_.size()) (void)load(index); // the out-of-range error
  if (frames_[index].shell_file.empty()) return {};
  return shell_from_vtk(
      read_xml<vtkXMLUnstructuredGridReader>(dir_ / frames_[index].shell_file)->GetOutput());
}

RunInfo read_run_info(const fs::path& run_dir) {
  RunInfo info;
  info.case_name = fs::absolute(run_dir).lexically_normal().filename().string();
  if (info.case_name.empty())
    info.case_name = fs::absolute(run_dir).parent_path().filename().string();
  const fs::path toml_path = run_dir / "case.toml";
  if (!fs::is_regular_file(toml_path)) return info;
  try {
    const toml::table t = toml::parse_file(toml_path.string());
    if (auto n = t["run"]["name"].value<std::string>())
      info.case_name = *n;
    else if (auto n2 = t["name"].value<std::string>())
      info.case_name = *n2;
    info.velocity_m_s = t["projectile"]["velocity_m_s"].value_or(info.velocity_m_s);
    info.projectile_length_m = t["projectile"]["length_m"].value_or(info.projectile_length_m);
    info.projectile_density_kg_m3 =
        t["projectile"]["density_kg_m3"].value_or(info.projectile_density_kg_m3);
    info.target_kind = t["target"]["kind"].value_or(std::string{});
    info.symmetry = t["euler"]["symmetry"].value_or(std::string{});
  } catch (const toml::parse_error&) {
    // A damaged case.toml must not stop a user from looking at the frames.
  }
  return info;
}

} // namespace si::io
