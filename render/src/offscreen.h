#pragma once
// Shared off-screen plumbing for snapshots and plots.
#include <vtkSmartPointer.h>

#include <string>

class vtkRenderWindow;

namespace oristudio::render::detail {

/// Why an X display cannot be used right now ("" when it looks usable). Only local displays
/// (":N", "unix:N") are probed, by connecting to their socket; remote ones are trusted.
std::string display_problem();

/// An off-screen window of exactly `width` x `height` pixels, created through the generic
/// vtkRenderWindow factory so that OSMesa/EGL builds of VTK need no X server.
/// Throws std::runtime_error instead of letting VTK abort() when an X build has no display.
vtkSmartPointer<vtkRenderWindow> make_offscreen_window(int width, int height, const std::string& what);

/// Renders `win`, checks the image size and writes it as PNG atomically.
void capture_png(vtkRenderWindow* win, const std::string& png);

}  // namespace oristudio::render::detail
