#include "offscreen.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>

#include "base/atomic_file.h"

namespace oristudio::render::detail {

vtkSmartPointer<vtkRenderWindow> make_offscreen_window(int width, int height, const std::string& what) {
  // 16384 is the common GL_MAX_RENDERBUFFER_SIZE; beyond it the FBO silently fails.
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::runtime_error(what + ": image size " + std::to_string(width) + " x " + std::to_string(height) +
                             " is out of range");
  auto win = vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
  if (!win)
    throw std::runtime_error(what +
                             ": VTK has no render window implementation registered "
                             "(vtk_module_autoinit missing?)");
  // An X build of VTK calls abort() when it cannot open the display, so refuse first. The class
  // name is compared as a string to stay free of X-specific headers.
  const std::string cls = win->GetClassName();
  if (cls.find("XOpenGL") != std::string::npos) {
    const std::string problem = display_problem();
    if (!problem.empty())
      throw std::runtime_error(what + ": " + problem + " (wrap rendering in oristudio::render::DisplayGuard)");
  }
  win->SetOffScreenRendering(1);
  win->SetSize(width, height);
  win->SetMultiSamples(0);  // MSAA FBOs are flaky on llvmpipe; FXAA on the renderer instead
  return win;
}

void capture_png(vtkRenderWindow* win, const std::string& png) {
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();  // off-screen rendering only has a back buffer worth reading
  grab->Update();
  const int* want = win->GetSize();
  int dims[3];
  grab->GetOutput()->GetDimensions(dims);
  if (dims[0] != want[0] || dims[1] != want[1])
    throw std::runtime_error("cannot write '" + png + "': rendered " + std::to_string(dims[0]) + " x " +
                             std::to_string(dims[1]) + " pixels instead of " + std::to_string(want[0]) + " x " +
                             std::to_string(want[1]));

  vtkNew<vtkPNGWriter> w;
  w->SetInputConnection(grab->GetOutputPort());
  w->WriteToMemoryOn();  // the atomic writer owns the file; VTK would leave partial files
  w->Write();
  vtkUnsignedCharArray* bytes = w->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("cannot write '" + png + "': PNG encoding failed");
  write_file_atomic(png, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                     static_cast<size_t>(bytes->GetNumberOfValues())));
}

}  // namespace oristudio::render::detail
