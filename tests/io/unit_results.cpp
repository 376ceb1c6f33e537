// A run folder written by ResultWriter, reread with VTK's own XML readers (the ones ParaView uses)
// and with our ResultReader: every array is checked for name, size, components and values, and a
// writer killed with SIGKILL mid-run leaves a .pvd that lists only complete, readable frames.
#include "../render/synthetic_frames.hpp"
#include "core/error.hpp"
#include "io/results/results_reader.hpp"
#include "io/results/results_writer.hpp"
#include "io/results/vtk_frame.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace fs = std::filesystem;
using namespace si;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SI_BINARY_DIR) / "test_output" / "io" / name;
  fs::remove_all(d);
  return d;
}

/// Checks a VTK array against a FieldArray: name, tuples, components, every value bit-exact.
void expect_array(vtkDataSetAttributes* attrs, const FieldArray& f, std::size_t count) {
  vtkDataArray* a = attrs->GetArray(f.name.c_str());
  ASSERT_NE(a, nullptr) << "array " << f.name << " missing";
  ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(count)) << f.name;
  ASSERT_EQ(a->GetNumberOfComponents(), f.components) << f.name;
  std::size_t bad = 0;
  for (std::size_t t = 0; t < count; ++t)
    for (int c = 0; c < f.components; ++c)
      bad += a->GetComponent(static_cast<vtkIdType>(t), c) != f.values[t * f.components + c];
  EXPECT_EQ(bad, 0u) << f.name;
}

void expect_same_fields(const std::vector<FieldArray>& a, const std::vector<FieldArray>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].unit, b[i].unit) << a[i].name;
    EXPECT_EQ(a[i].components, b[i].components) << a[i].name;
    EXPECT_EQ(a[i].values, b[i].values) << a[i].name;
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

} // namespace

TEST(Results, FolderRereadWithVtkXmlReadersArrayByArray) {
  const fs::path dir = fresh_dir("reread");
  io::ResultWriter w(dir);
  std::vector<Frame> frames;
  for (int i = 0; i < 3; ++i) {
    Frame f = test::synthetic_frame(1e-4 * i);
    f.shell->x[0] += 1e-3 * i; // frames differ
    frames.push_back(f);
    const auto stats = w.write_frame(f);
    EXPECT_GT(stats.shell_bytes, 0u);
    EXPECT_GT(stats.grid_bytes, 0u);
  }
  EXPECT_EQ(w.frames_written(), 3u);
  EXPECT_TRUE(fs::exists(dir / "shell_0002.vtu"));
  EXPECT_TRUE(fs::exists(dir / "euler_0002.vti"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left over " << e.path();

  // The collection: one DataSet per part per frame, with the times.
  const std::string pvd = slurp(dir / "results.pvd");
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"0.0002\" group=\"\" part=\"0\" name=\"shell\" "
                     "file=\"shell_0002.vtu\""),
            std::string::npos)
      << pvd;

  const Frame& f = frames[2];
  const ShellFrame& s = *f.shell;
  vtkNew<vtkXMLUnstructuredGridReader> ur;
  ur->SetFileName((dir / "shell_0002.vtu").c_str());
  ur->Update();
  ASSERT_EQ(ur->GetErrorCode(), 0);
  vtkUnstructuredGrid* ug = ur->GetOutput();
  ASSERT_EQ(ug->GetNumberOfPoints(), static_cast<vtkIdType>(s.x.size()));
  ASSERT_EQ(ug->GetNumberOfCells(), static_cast<vtkIdType>(s.quads.size()));
  double p[3];
  ug->GetPoint(0, p);
  EXPECT_EQ(p[0], s.x[0]);
  EXPECT_EQ(p[2], s.z[0]);
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); c += 37) {
    EXPECT_EQ(ug->GetCellType(c), 9 /* VTK_QUAD */);
    EXPECT_EQ(ug->GetCell(c)->GetPointId(2), s.quads[c][2]);
  }
  for (const auto& fa : s.point_fields) expect_array(ug->GetPointData(), fa, s.x.size());
  for (const auto& fa : s.cell_fields) expect_array(ug->GetCellData(), fa, s.quads.size());
  // eroded and the ghost array ParaView uses to hide cells.
  vtkDataArray* er = ug->GetCellData()->GetArray("eroded");
  vtkDataArray* gh = ug->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  ASSERT_NE(er, nullptr);
  ASSERT_NE(gh, nullptr);
  int n_eroded = 0;
  for (std::size_t e = 0; e < s.quads.size(); ++e) {
    EXPECT_EQ(er->GetComponent(e, 0), s.eroded[e]);
    EXPECT_EQ(gh->GetComponent(e, 0), s.eroded[e] ? vtkDataSetAttributes::HIDDENCELL : 0);
    n_eroded += s.eroded[e];
  }
  EXPECT_GT(n_eroded, 0);
  EXPECT_EQ(ug->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), f.time);
  EXPECT_EQ(io::unit_of(ug, "membrane_force"), "N/m");
  EXPECT_EQ(io::unit_of(ug, "velocity"), "m/s");

  const GridFrame& g = *f.grid;
  vtkNew<vtkXMLImageDataReader> ir;
  ir->SetFileName((dir / "euler_0002.vti").c_str());
  ir->Update();
  ASSERT_EQ(ir->GetErrorCode(), 0);
  vtkImageData* im = ir->GetOutput();
  int dims[3];
  im->GetDimensions(dims);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(dims[a], g.cells[a] + 1);
    EXPECT_EQ(im->GetOrigin()[a], g.origin[a]);
    EXPECT_EQ(im->GetSpacing()[a], g.spacing[a]);
  }
  const std::size_t ncells = static_cast<std::size_t>(g.cells[0]) * g.cells[1] * g.cells[2];
  for (const auto& fa : g.cell_fields) expect_array(im->GetCellData(), fa, ncells);
  const std::size_t npts = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  for (const auto& fa : g.point_fields) expect_array(im->GetPointData(), fa, npts);
  EXPECT_EQ(io::unit_of(im, "pressure"), "Pa");

  // Our reader gives back the very frames that were written.
  io::ResultReader rr(dir);
  ASSERT_EQ(rr.frames().size(), 3u);
  EXPECT_EQ(rr.nearest(1.4e-4), 1u);
  EXPECT_EQ(rr.nearest(1.0), 2u);
  const Frame back = rr.load(2);
  EXPECT_EQ(back.time, f.time);
  EXPECT_EQ(back.cycle, f.cycle);
  ASSERT_TRUE(back.shell && back.grid);
  EXPECT_EQ(back.shell->x, s.x);
  EXPECT_EQ(back.shell->z, s.z);
  EXPECT_EQ(back.shell->quads, s.quads);
  EXPECT_EQ(back.shell->eroded, s.eroded);
  expect_same_fields(back.shell->point_fields, s.point_fields);
  expect_same_fields(back.shell->cell_fields, s.cell_fields);
  EXPECT_EQ(back.grid->cells, g.cells);
  expect_same_fields(back.grid->cell_fields, g.cell_fields);
  expect_same_fields(back.grid->point_fields, g.point_fields);
  EXPECT_THROW(rr.load(3), InputError);
}

// The shell solver reports `eroded` as a double cell field too; the file must hold one `eroded`
// (the uint8 flag ParaView's Threshold uses) and `si_units` must name every array once.
TEST(Results, SolverArrayNamedErodedIsWrittenOnceAsTheFlag) {
  const fs::path dir = fresh_dir("eroded_once");
  Frame f = test::synthetic_frame(0.0);
  ShellFrame& s = *f.shell;
  FieldArray dup{"eroded", "1", 1, {}};
  for (std::size_t e = 0; e < s.quads.size(); ++e) dup.values.push_back(s.eroded[e] ? 1.0 : 0.0);
  s.cell_fields.push_back(dup);
  io::ResultWriter w(dir);
  w.write_frame(f);
  vtkNew<vtkXMLUnstructuredGridReader> ur;
  ur->SetFileName((dir / "shell_0000.vtu").c_str());
  ur->Update();
  ASSERT_EQ(ur->GetErrorCode(), 0);
  vtkUnstructuredGrid* ug = ur->GetOutput();
  vtkDataArray* er = ug->GetCellData()->GetArray("eroded");
  ASSERT_NE(er, nullptr);
  EXPECT_EQ(er->GetDataType(), VTK_UNSIGNED_CHAR);
  int named = 0;
  for (int a = 0; a < ug->GetCellData()->GetNumberOfArrays(); ++a)
    named += std::string(ug->GetCellData()->GetArrayName(a)) == "eroded";
  EXPECT_EQ(named, 1);
  auto* units = vtkStringArray::SafeDownCast(ug->GetFieldData()->GetAbstractArray("si_units"));
  ASSERT_NE(units, nullptr);
  std::set<std::string> seen;
  for (vtkIdType i = 0; i + 1 < units->GetNumberOfValues(); i += 2)
    EXPECT_TRUE(seen.insert(units->GetValue(i)).second)
        << "si_units names " << units->GetValue(i) << " twice";
}

TEST(Results, ShellOnlyFramesAndUncompressedOutput) {
  const fs::path dir = fresh_dir("shell_only");
  io::ResultWriter w(dir, {.compress = false});
  Frame f = test::synthetic_frame(0.0, false);
  w.write_frame(f);
  EXPECT_FALSE(fs::exists(dir / "euler_0000.vti"));
  io::ResultReader rr(dir);
  ASSERT_EQ(rr.frames().size(), 1u);
  EXPECT_TRUE(rr.frames()[0].grid_file.empty());
  const Frame back = rr.load(0);
  EXPECT_FALSE(back.grid.has_value());
  expect_same_fields(back.shell->cell_fields, f.shell->cell_fields);
}

TEST(Results, NewWriterCleansAnEarlierRunInTheSameFolder) {
  const fs::path dir = fresh_dir("clean");
  {
    io::ResultWriter w(dir);
    for (int i = 0; i < 3; ++i) w.write_frame(test::synthetic_frame(1e-4 * i, false));
  }
  io::ResultWriter w(dir);
  w.write_frame(test::synthetic_frame(0.0, false));
  EXPECT_FALSE(fs::exists(dir / "shell_0002.vtu"));
  EXPECT_EQ(io::list_frames(dir).size(), 1u);
}

TEST(Results, WriteErrorNamesThePath) {
  // A non-empty folder where the frame file should go makes the final rename fail, even as root.
  const fs::path dir = fresh_dir("blocked");
  fs::create_directories(dir / "shell_0000.vtu");
  std::ofstream(dir / "shell_0000.vtu" / "keep") << "x";
  io::ResultWriter w(dir);
  try {
    w.write_frame(test::synthetic_frame(0.0, false));
    ADD_FAILURE() << "expected a WriteError";
  } catch (const io::WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("shell_0000.vtu"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "results.pvd")) << "a failed frame must not be listed";
}

TEST(Results, MissingCollectionIsAnInputError) {
  const fs::path dir = fresh_dir("empty");
  fs::create_directories(dir);
  EXPECT_THROW(io::ResultReader{dir}, InputError);
  std::ofstream(dir / "results.pvd") << "<VTKFile type=\"PolyData\"></VTKFile>";
  EXPECT_THROW(io::ResultReader{dir}, InputError);
}

TEST(Results, KilledRunLeavesOnlyCompleteReadableFrames) {
  const fs::path dir = fresh_dir("killed");
  fs::create_directories(dir);
  // A bigger grid makes each frame take a while, so the kill lands inside a frame's write.
  test::GridSpec gs;
  gs.nx = gs.ny = 60;
  gs.nz = 80;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    io::ResultWriter w(dir);
    Frame f;
    f.shell = test::synthetic_plate();
    f.grid = test::synthetic_grid(gs);
    for (int i = 0; i < 1000; ++i) {
      f.time = 1e-5 * i;
      w.write_frame(f);
    }
    ::_exit(0);
  }
  // Wait until a few frames are listed, then kill at an arbitrary moment.
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (fs::exists(dir / "euler_0003.vti")) break;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(37));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before it was killed";

  io::ResultReader rr(dir);
  ASSERT_GE(rr.frames().size(), 3u);
  for (std::size_t i = 0; i < rr.frames().size(); ++i) {
    const Frame f = rr.load(i); // throws if a listed file is partial
    ASSERT_TRUE(f.shell && f.grid) << "frame " << i;
    EXPECT_EQ(f.grid->cell_fields.at(0).values.size(),
              f.grid->cells[0] * f.grid->cells[1] * static_cast<std::size_t>(f.grid->cells[2]));
    EXPECT_DOUBLE_EQ(f.time, 1e-5 * i);
  }
}

// Frame sizes and write times quoted in docs/results.md (10,000-shell plate, 10^6-cell grid).
// Not a check: run with --gtest_also_run_disabled_tests --gtest_filter='*MeasureFrameSizes*'.
TEST(Results, DISABLED_MeasureFrameSizes) {
  const fs::path dir = fresh_dir("measure");
  Frame smooth;
  test::PlateSpec ps;
  ps.n = 100;
  smooth.shell = test::synthetic_plate(ps);
  test::GridSpec gs;
  gs.nx = gs.ny = gs.nz = 100;
  smooth.grid = test::synthetic_grid(gs);
  // Worst case for compression: every value random (a real frame lies between the two).
  Frame noisy = smooth;
  std::uint64_t state = 12345;
  auto rnd = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (auto* list : {&noisy.shell->point_fields, &noisy.shell->cell_fields,
                     &noisy.grid->cell_fields, &noisy.grid->point_fields})
    for (auto& fa : *list)
      for (auto& v : fa.values) v = rnd();
  for (bool compress : {true, false})
    for (const Frame* f : {&smooth, &noisy}) {
      io::ResultWriter w(dir, {.compress = compress});
      io::FrameWriteStats best;
      best.shell_seconds = best.grid_seconds = 1e9;
      for (int rep = 0; rep < 3; ++rep) {
        const auto s = w.write_frame(*f);
        best.shell_bytes = s.shell_bytes;
        best.grid_bytes = s.grid_bytes;
        best.shell_seconds = std::min(best.shell_seconds, s.shell_seconds);
        best.grid_seconds = std::min(best.grid_seconds, s.grid_seconds);
      }
      const auto t0 = std::chrono::steady_clock::now();
      const Frame back = io::ResultReader(dir).load(0);
      const double read_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s %s: shell %zu elements %.2f MB %.3f s | grid %zu cells %.2f MB %.3f s | "
                  "read both %.3f s\n",
                  compress ? "zlib" : "raw ", f == &smooth ? "smooth" : "random",
                  f->shell->quads.size(), best.shell_bytes / 1e6, best.shell_seconds,
                  back.grid->cell_fields[0].values.size(), best.grid_bytes / 1e6, best.grid_seconds,
                  read_s);
    }
}
