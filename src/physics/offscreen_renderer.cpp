// Offscreen rendering with EGL (Mesa's surfaceless platform: no display, no GPU) and
// MuJoCo's OpenGL renderer.
#include "viscon/physics/offscreen_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>
#include <link.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>

#include "viscon/common/error.h"
#include "viscon/physics/mujoco_simulation.h"

namespace viscon::physics {

namespace {

struct EglDisplay {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  std::string why;  // empty: usable
};

std::string eglErrorText() {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%04X", static_cast<unsigned>(eglGetError()));
  return buffer;
}

// Keeps the OpenGL driver that EGL loaded (Mesa's *_dri.so, libgallium) mapped until the
// process exits. eglTerminate at exit would otherwise unload it while allocations it made
// are still alive and while MuJoCo's process-wide GL entry points still point into it; a
// leak checker then sees calls from an unmapped module that it can neither name nor
// attribute (and so cannot tell driver allocations from viscon's).
void pinLoadedDrivers() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        const char* name = info->dlpi_name;
        if (!name || !*name) return 0;
        if (std::strstr(name, "_dri.so") || std::strstr(name, "libgallium") ||
            std::strstr(name, "/dri/")) {
          // RTLD_NOLOAD: only promotes an object already loaded to "never unload".
          dlopen(name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
        }
        return 0;
      },
      nullptr);
}

// The process-wide EGL display, initialised once.
const EglDisplay& eglDisplay() {
  static EglDisplay d;
  static std::once_flag once;
  std::call_once(once, [] {
    // Mesa's llvmpipe rasterises on the thread that renders unless told otherwise (the
    // user's LP_NUM_THREADS is kept): its own rasteriser threads save nothing on the
    // physics worlds' small frames (a 640×480 frame takes as long on two cores) and compete
    // with the Monte Carlo's worker threads, each of which renders its own world. Read when
    // the display is initialised, once.
    setenv("LP_NUM_THREADS", "0", 0);
    const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string ext = extensions ? extensions : "";
    auto get_platform = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (ext.find("EGL_MESA_platform_surfaceless") == std::string::npos || !get_platform) {
      d.why = "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); install Mesa's "
              "EGL (Debian: libegl-mesa0 libgl1-mesa-dri)";
      return;
    }
    d.display = get_platform(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (d.display == EGL_NO_DISPLAY || !eglInitialize(d.display, &major, &minor)) {
      d.why = "EGL could not initialise the surfaceless display (error " + eglErrorText() + ")";
      d.display = EGL_NO_DISPLAY;
      return;
    }
    pinLoadedDrivers();
    const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8,
                                 EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                 EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(d.display, attributes, &d.config, 1, &count) || count < 1) {
      d.why = "EGL offers no RGBA8 + depth24 desktop-OpenGL configuration";
      return;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      d.why = "EGL cannot bind the desktop OpenGL API";
      return;
    }
    // Tear EGL down before the drivers' own exit handlers run, not after.
    std::atexit([] {
      eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglTerminate(d.display);
      eglReleaseThread();
    });
  });
  return d;
}

// Makes `context` current on this thread.
void makeCurrent(EGLContext context) {
  if (!eglMakeCurrent(eglDisplay().display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    throw InputError("EGL could not make the offscreen context current (error " +
                     eglErrorText() + ")");
}

// One lock for every use of a render context (make, render, read back, free). MuJoCo 2.2
// itself would allow renderers on several threads: it loads its OpenGL entry points into
// process-wide pointers once per process (mjGladLoadGL keeps the result in a function-local
// static) and keeps every other piece of state in the mjrContext and mjvScene it is given.
// Mesa 22.3's llvmpipe does not: two threads resolving multisampled frames at once
// (mjr_readPixels) crash inside the driver now and then (a segmentation fault in 2 of 12
// Monte Carlo runs of 200 trials on two threads), and it rasterises one scene at a time
// for all contexts of a screen anyway. Frames are small (the planar world renders only the
// robot's columns), so rendering takes turns; converting the pixels does not hold it.
std::mutex& contextMutex() {
  static std::mutex m;
  return m;
}

// Leaves no context current on this thread: a context is current on at most one thread, so
// every call releases it and a renderer may move between threads (a thread pool, the
// destructor on another thread, process exit).
void releaseCurrent() {
  eglMakeCurrent(eglDisplay().display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  // Drop this thread's EGL state too (the dispatch layer keeps per-thread references that
  // would otherwise outlive worker threads of a pool until process exit).
  eglReleaseThread();
}

}  // namespace

bool offscreenAvailable(std::string* why) {
  static std::string reason;
  static std::once_flag once;
  std::call_once(once, [] {
    const EglDisplay& d = eglDisplay();
    if (!d.why.empty()) {
      reason = d.why;
      return;
    }
    eglBindAPI(EGL_OPENGL_API);
    EGLContext c = eglCreateContext(d.display, d.config, EGL_NO_CONTEXT, nullptr);
    if (c == EGL_NO_CONTEXT) {
      reason = "EGL could not create a desktop OpenGL context (error " + eglErrorText() + ")";
      return;
    }
    eglDestroyContext(d.display, c);
  });
  if (why) *why = reason;
  return reason.empty();
}

struct OffscreenRenderer::Impl {
  EGLContext context = EGL_NO_CONTEXT;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext render;
  bool made = false;
  std::vector<float> depth_raw;
  std::vector<std::uint8_t> rgb_raw;
};

OffscreenRenderer::OffscreenRenderer(const Simulation& sim, int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  std::string why;
  if (!offscreenAvailable(&why)) throw InputError("offscreen rendering is unavailable: " + why);
  const mjModel* m = sim.model();
  if (width < 1 || height < 1)
    throw InputError("offscreen frame size " + std::to_string(width) + "x" +
                     std::to_string(height) + ": expected at least 1x1");
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight)
    throw InputError("offscreen frame " + std::to_string(width) + "x" + std::to_string(height) +
                     " exceeds the model's offscreen buffer " +
                     std::to_string(m->vis.global.offwidth) + "x" +
                     std::to_string(m->vis.global.offheight));
  const EglDisplay& d = eglDisplay();
  std::lock_guard<std::mutex> lock(contextMutex());
  eglBindAPI(EGL_OPENGL_API);
  impl_->context = eglCreateContext(d.display, d.config, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT)
    throw InputError("EGL could not create an offscreen context (error " + eglErrorText() + ")");
  makeCurrent(impl_->context);
  mjv_defaultScene(&impl_->scene);
  mjv_defaultCamera(&impl_->camera);
  mjv_defaultOption(&impl_->option);
  mjr_defaultContext(&impl_->render);
  mjv_makeScene(m, &impl_->scene, 2000);
  mjr_makeContext(m, &impl_->render, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->render);
  impl_->made = true;
  const bool offscreen = impl_->render.currentBuffer == mjFB_OFFSCREEN;
  releaseCurrent();
  if (!offscreen) throw InputError("MuJoCo could not use the offscreen framebuffer");
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!impl_) return;
  std::lock_guard<std::mutex> lock(contextMutex());
  if (impl_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(eglDisplay().display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context);
    if (impl_->made) {
      mjr_freeContext(&impl_->render);
      mjv_freeScene(&impl_->scene);
    }
    eglMakeCurrent(eglDisplay().display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(eglDisplay().display, impl_->context);
  }
}

void OffscreenRenderer::render(const Simulation& sim, int camera, Frame& frame, bool with_depth,
                               int rows) {
  renderColumns(sim, camera, 0, width_, frame, with_depth, rows);
}

void OffscreenRenderer::renderColumns(const Simulation& sim, int camera, int first, int count,
                                      Frame& frame, bool with_depth, int rows) {
  const mjModel* m = sim.model();
  if (first < 0 || count < 1 || first + count > width_)
    throw InputError("columns " + std::to_string(first) + " to " +
                     std::to_string(first + count - 1) + ": expected a window of 0 to " +
                     std::to_string(width_ - 1));
  if (camera < 0 || camera >= m->ncam)
    throw InputError("camera id " + std::to_string(camera) + " is not a camera of the model (" +
                     std::to_string(m->ncam) + " cameras)");
  if (rows < 0 || rows > height_)
    throw InputError("rows " + std::to_string(rows) + ": expected 0 to " +
                     std::to_string(height_));
  std::unique_lock<std::mutex> lock(contextMutex());
  makeCurrent(impl_->context);
  impl_->camera.type = mjCAMERA_FIXED;
  impl_->camera.fixedcamid = camera;
  mjv_updateScene(m, const_cast<mjData*>(sim.data()), &impl_->option, nullptr, &impl_->camera,
                  mjCAT_ALL, &impl_->scene);
  // A window of columns is the full frame's frustum cut down to them: MuJoCo sets the
  // frustum's half-width from the viewport's aspect ratio about frustum_center, so with the
  // same height a viewport `count` columns wide and its centre moved to the window's gives
  // the full frame's pixel grid, the same pixels.
  if (count != width_)
    for (mjvGLCamera& c : impl_->scene.camera) {
      const float pixel = (c.frustum_top - c.frustum_bottom) / static_cast<float>(height_);
      c.frustum_center += pixel * (static_cast<float>(first) + 0.5f * static_cast<float>(count) -
                                   0.5f * static_cast<float>(width_));
    }
  const mjrRect viewport{0, 0, count, height_};
  mjr_render(viewport, &impl_->scene, &impl_->render);
  const int n = rows > 0 ? rows : height_;
  const int bottom = (height_ - n) / 2;  // OpenGL rows count from the bottom
  const mjrRect read{0, bottom, count, n};
  const std::size_t pixels = static_cast<std::size_t>(count) * static_cast<std::size_t>(n);
  impl_->rgb_raw.resize(3 * pixels);
  if (with_depth) impl_->depth_raw.resize(pixels);
  mjr_readPixels(impl_->rgb_raw.data(), with_depth ? impl_->depth_raw.data() : nullptr, read,
                 &impl_->render);
  frame.width = count;
  frame.height = n;
  frame.rgb.resize(3 * pixels);
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(count);
  for (int v = 0; v < n; ++v)  // flip: OpenGL's first row is the bottom one
    std::copy_n(impl_->rgb_raw.data() + static_cast<std::size_t>(n - 1 - v) * row_bytes,
                row_bytes, frame.rgb.data() + static_cast<std::size_t>(v) * row_bytes);
  releaseCurrent();
  lock.unlock();
  frame.depth.clear();
  if (with_depth) {
    // Window depth d ∈ [0, 1] of a perspective projection with near/far planes n, f.
    const double zn = m->vis.map.znear * m->stat.extent;
    const double zf = m->vis.map.zfar * m->stat.extent;
    frame.depth.resize(pixels);
    for (int v = 0; v < n; ++v)
      for (int u = 0; u < count; ++u) {
        const double d =
            impl_->depth_raw[static_cast<std::size_t>(n - 1 - v) * static_cast<std::size_t>(count) +
                             static_cast<std::size_t>(u)];
        const double z = d >= 1.0 ? std::numeric_limits<double>::infinity()
                                  : zn * zf / (zf - d * (zf - zn));
        frame.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(count) +
                    static_cast<std::size_t>(u)] = static_cast<float>(z);
      }
  }
}

}  // namespace viscon::physics
