#include "render/renderer.hpp"

#include "render/renderer_impl.hpp"

namespace si::render {

void Image::save_png(const std::string& path) const {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<std::size_t>(width) * height * 4)
    throw std::runtime_error("save_png " + path + ": empty or inconsistent image");
  vtkNew<vtkImageData> img;
  img->SetDimensions(width, height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* dst = static_cast<std::uint8_t*>(img->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) // VTK images are bottom row first
    std::copy_n(rgba.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                dst + static_cast<std::size_t>(y) * row);
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(img);
  w->WriteToMemoryOn();
  w->Write();
  vtkUnsignedCharArray* bytes = w->GetResult();
  if (!bytes || bytes->GetNumberOfTuples() == 0)
    throw std::runtime_error("save_png " + path + ": PNG encoding failed");
  // Atomic and with the errno in the message, like every other result file.
  io::write_file_atomic(path,
                        std::string_view(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                         static_cast<std::size_t>(bytes->GetNumberOfTuples())));
}

Image detail::grab(vtkRenderWindow* window) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  Image out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  const auto* src = static_cast<const std::uint8_t*>(img->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(out.width) * 4;
  for (int y = 0; y < out.height; ++y)
    std::copy_n(src + static_cast<std::size_t>(out.height - 1 - y) * row, row,
                out.rgba.data() + static_cast<std::size_t>(y) * row);
  return out;
}

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : impl_(std::make_unique<Impl>(width, height)) {}
OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::set_frame(const Frame& frame, const SceneOptions& options) {
  Impl& m = *impl_;
  m.shell_actor->VisibilityOff();
  m.gel_actor->VisibilityOff();
  m.bar->VisibilityOff();
  m.slice_actor->VisibilityOff();
  m.shell_pd = nullptr;
  m.range.reset();
  m.set_section(frame, options.view == View::section);
  const bool face_fringe = options.view == View::section && !options.section_field.empty();
  if (frame.shell) {
    SceneOptions plain = options; // a fringe on the cut face: the shell is drawn plain
    if (face_fringe) plain.field.clear();
    m.build_shell(*frame.shell, plain);
  }
  if (frame.grid && (options.show_gelatin || face_fringe)) m.build_gelatin(*frame.grid, options);
  m.build_probes(options);
  m.build_wall(frame, options);
  m.mirror(frame, options);
  m.title->SetInput(options.title.c_str());
  const bool same_view = m.view == options.view && m.framed;
  m.parallel = face_fringe;
  m.view = options.view;
  if (options.keep_camera && same_view) return;
  m.apply_view();
  m.framed = true;
}

void OffscreenRenderer::resize(int width, int height) {
  impl_->set_size(width, height);
}

void OffscreenRenderer::rotate(double azimuth_deg, double elevation_deg) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  cam->Azimuth(azimuth_deg);
  cam->Elevation(elevation_deg);
  cam->OrthogonalizeViewUp();
  impl_->renderer->ResetCameraClippingRange();
}

void OffscreenRenderer::zoom(double factor) {
  if (factor > 0) impl_->renderer->GetActiveCamera()->Zoom(factor);
  impl_->renderer->ResetCameraClippingRange();
}

void OffscreenRenderer::pan(double dx_pixels, double dy_pixels) {
  // Move camera and focal point in the view plane so the scene follows the pointer.
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  double fp[3], pos[3], up[3], dop[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  cam->GetViewUp(up);
  cam->GetDirectionOfProjection(dop);
  const double right[3] = {dop[1] * up[2] - dop[2] * up[1], dop[2] * up[0] - dop[0] * up[2],
                           dop[0] * up[1] - dop[1] * up[0]};
  const double dist = cam->GetDistance();
  const double world_per_pixel =
      2.0 * dist * std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0) / impl_->height;
  for (int k = 0; k < 3; ++k) {
    const double d = world_per_pixel * (-dx_pixels * right[k] + dy_pixels * up[k]);
    fp[k] += d;
    pos[k] += d;
  }
  cam->SetFocalPoint(fp);
  cam->SetPosition(pos);
  impl_->renderer->ResetCameraClippingRange();
}

void OffscreenRenderer::reset_camera() {
  impl_->apply_view();
}

Image OffscreenRenderer::render() {
  Impl& m = *impl_;
  m.window->Render();
  m.rendered = true;
  return detail::grab(m.window);
}

std::optional<int> OffscreenRenderer::pick_element(int x, int y) {
  Impl& m = *impl_;
  if (!m.shell_pd || !m.shell_actor->GetVisibility()) return std::nullopt;
  if (!m.rendered) m.window->Render(); // the picker needs the camera's aspect from a render
  if (!m.picker->Pick(x, m.height - 1 - y, 0, m.renderer)) return std::nullopt;
  if (m.picker->GetActor() != m.shell_actor.Get() || m.picker->GetCellId() < 0) return std::nullopt;
  auto* ids = vtkIdTypeArray::SafeDownCast(m.shell_pd->GetCellData()->GetArray("element_id"));
  if (!ids || m.picker->GetCellId() >= ids->GetNumberOfTuples()) return std::nullopt;
  return static_cast<int>(ids->GetValue(m.picker->GetCellId()));
}

std::array<int, 4> OffscreenRenderer::colour_bar_box() const {
  const Impl& m = *impl_;
  return {
      static_cast<int>(Impl::bar_x0 * m.width), static_cast<int>((1.0 - Impl::bar_y1) * m.height),
      static_cast<int>(Impl::bar_x1 * m.width), static_cast<int>((1.0 - Impl::bar_y0) * m.height)};
}

} // namespace si::render

namespace si::render {

std::optional<std::pair<double, double>> OffscreenRenderer::colour_range() const {
  return impl_->range;
}

std::optional<std::array<double, 6>> OffscreenRenderer::shell_bounds() const {
  const Impl& m = *impl_;
  if (!m.shell_pd || !m.shell_actor->GetVisibility() || m.shell_pd->GetNumberOfCells() == 0)
    return std::nullopt;
  // The cells' points only: the polydata also holds the nodes of eroded (hidden) elements.
  vtkNew<vtkCleanPolyData> used;
  used->SetInputData(m.shell_pd);
  used->PointMergingOff();
  used->Update();
  std::array<double, 6> b{};
  used->GetOutput()->GetBounds(b.data());
  return b;
}

} // namespace si::render
