#include "src/gl/egl_context.h"

#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "src/gl/scene_draw.h"

namespace shadelab::gl {
namespace {

bool hasWord(const char* list, const char* word) {
  if (!list) return false;
  const std::size_t n = std::strlen(word);
  for (const char* p = std::strstr(list, word); p; p = std::strstr(p + n, word))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(e);
  }
}

}  // namespace

bool parseEglPlatform(const std::string& text, EglPlatform* out) {
  if (text == "auto") *out = EglPlatform::Auto;
  else if (text == "surfaceless") *out = EglPlatform::Surfaceless;
  else if (text == "device") *out = EglPlatform::Device;
  else if (text == "default") *out = EglPlatform::Default;
  else return false;
  return true;
}

const char* eglPlatformName(EglPlatform p) {
  switch (p) {
    case EglPlatform::Auto: return "auto";
    case EglPlatform::Surfaceless: return "surfaceless";
    case EglPlatform::Device: return "device";
    case EglPlatform::Default: return "default";
  }
  return "auto";
}

// The EGL entry points, from the library loaded at run time.
struct EglContext::Impl {
  void* library = nullptr;
  decltype(&eglGetProcAddress) getProcAddress = nullptr;
  decltype(&eglGetError) getError = nullptr;
  decltype(&eglQueryString) queryString = nullptr;
  decltype(&eglGetDisplay) getDisplay = nullptr;
  decltype(&eglInitialize) initialize = nullptr;
  decltype(&eglTerminate) terminate = nullptr;
  decltype(&eglBindAPI) bindAPI = nullptr;
  decltype(&eglChooseConfig) chooseConfig = nullptr;
  decltype(&eglCreateContext) createContext = nullptr;
  decltype(&eglDestroyContext) destroyContext = nullptr;
  decltype(&eglMakeCurrent) makeCurrent = nullptr;
  decltype(&eglReleaseThread) releaseThread = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;

  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;

  // Framebuffer-object entry points (core or EXT names), through eglGetProcAddress.
  PFNGLGENFRAMEBUFFERSPROC genFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers = nullptr;
  PFNGLGENRENDERBUFFERSPROC genRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = nullptr;
  PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus = nullptr;
  GLuint framebuffer = 0, colorBuffer = 0, depthBuffer = 0;

  template <class F>
  void symbol(F& f, const char* name) {
    f = reinterpret_cast<F>(dlsym(library, name));
    if (!f) throw EglUnavailable(std::string("the EGL library has no ") + name + " (is it EGL 1.4 or newer?)");
  }

  void load() {
    const char* override = std::getenv("SHADELAB_EGL_LIBRARY");
    const std::string name = override && *override ? override : "libEGL.so.1";
    library = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library)
      throw EglUnavailable("no EGL: cannot load " + name + " (install libegl1 and a driver's EGL, e.g. " +
                           "libegl-mesa0 on Debian)");
    symbol(getProcAddress, "eglGetProcAddress");
    symbol(getError, "eglGetError");
    symbol(queryString, "eglQueryString");
    symbol(getDisplay, "eglGetDisplay");
    symbol(initialize, "eglInitialize");
    symbol(terminate, "eglTerminate");
    symbol(bindAPI, "eglBindAPI");
    symbol(chooseConfig, "eglChooseConfig");
    symbol(createContext, "eglCreateContext");
    symbol(destroyContext, "eglDestroyContext");
    symbol(makeCurrent, "eglMakeCurrent");
    symbol(releaseThread, "eglReleaseThread");
    const char* client = queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);  // null without client extensions
    if (hasWord(client, "EGL_EXT_platform_base"))
      getPlatformDisplay =
          reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(getProcAddress("eglGetPlatformDisplayEXT"));
    if (hasWord(client, "EGL_EXT_device_enumeration") || hasWord(client, "EGL_EXT_device_base"))
      queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(getProcAddress("eglQueryDevicesEXT"));
  }

  std::string clientExtensions() const {
    const char* s = queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    return s ? s : "";
  }

  bool tryInitialize(EGLDisplay d) {
    if (d == EGL_NO_DISPLAY) return false;
    EGLint major = 0, minor = 0;
    if (!initialize(d, &major, &minor)) return false;
    display = d;
    return true;
  }

  // The display of one platform, or an empty string with `display` set; else why not.
  std::string open(EglPlatform platform, std::string* description) {
    const std::string client = clientExtensions();
    switch (platform) {
      case EglPlatform::Surfaceless:
        if (!getPlatformDisplay || !hasWord(client.c_str(), "EGL_MESA_platform_surfaceless"))
          return "the EGL library has no surfaceless platform (EGL_MESA_platform_surfaceless)";
        if (!tryInitialize(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)))
          return "the surfaceless platform did not initialise (" + eglErrorName(getError()) + ")";
        *description = "surfaceless";
        return "";
      case EglPlatform::Device: {
        if (!getPlatformDisplay || !queryDevices || !hasWord(client.c_str(), "EGL_EXT_platform_device"))
          return "the EGL library has no device platform (EGL_EXT_device_enumeration, EGL_EXT_platform_device)";
        EGLint count = 0;
        if (!queryDevices(0, nullptr, &count) || count <= 0) return "EGL lists no device";
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
        queryDevices(count, devices.data(), &count);
        for (EGLint i = 0; i < count; ++i)
          if (tryInitialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], nullptr))) {
            *description = "device " + std::to_string(i);
            return "";
          }
        return "none of EGL's " + std::to_string(count) + " devices initialised";
      }
      case EglPlatform::Default:
        if (!tryInitialize(getDisplay(EGL_DEFAULT_DISPLAY)))
          return "the default EGL display did not initialise (" + eglErrorName(getError()) + ")";
        *description = "default";
        return "";
      case EglPlatform::Auto: {
        std::string why;
        for (EglPlatform p : {EglPlatform::Surfaceless, EglPlatform::Device, EglPlatform::Default}) {
          const std::string w = open(p, description);
          if (w.empty()) return "";
          why += (why.empty() ? "" : "; ") + w;
        }
        return why;
      }
    }
    return "unknown platform";
  }

  void createGlContext() {
    if (!bindAPI(EGL_OPENGL_API))
      throw EglUnavailable("no EGL: this EGL cannot bind desktop OpenGL (eglBindAPI(EGL_OPENGL_API): " +
                           eglErrorName(getError()) + ")");
    const char* extensions = queryString(display, EGL_EXTENSIONS);
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!chooseConfig(display, configAttributes, &config, 1, &configs) || configs < 1) {
      if (!hasWord(extensions, "EGL_KHR_no_config_context"))
        throw EglUnavailable("no EGL: the display has no desktop-OpenGL configuration");
      config = nullptr;  // EGL_NO_CONFIG_KHR
    }
    // A compatibility profile (fixed function): GL 2.1 asked, the driver's newest compatibility given.
    const bool createContextKhr = hasWord(extensions, "EGL_KHR_create_context");
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION_KHR, 2, EGL_CONTEXT_MINOR_VERSION_KHR, 1,
                                        EGL_NONE};
    context = createContext(display, config, EGL_NO_CONTEXT, createContextKhr ? contextAttributes : nullptr);
    if (context == EGL_NO_CONTEXT)
      throw EglUnavailable("no EGL: no desktop-OpenGL context (" + eglErrorName(getError()) + ")");
    if (!makeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      throw EglUnavailable("no EGL: the context cannot be made current without a surface "
                           "(EGL_KHR_surfaceless_context: " +
                           eglErrorName(getError()) + ")");
  }

  template <class F>
  bool glProc(F& f, const char* core, const char* ext) {
    f = reinterpret_cast<F>(getProcAddress(core));
    if (!f) f = reinterpret_cast<F>(getProcAddress(ext));
    return f != nullptr;
  }

  void createFramebuffer(Viewport size) {
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const bool core = version && std::atoi(version) >= 3;
    const bool arb = gl::hasExtension("GL_ARB_framebuffer_object");
    const bool ext = gl::hasExtension("GL_EXT_framebuffer_object");
    if (!core && !arb && !ext)
      throw EglUnavailable(std::string("no framebuffer objects: GL ") + (version ? version : "?") +
                           " has neither GL 3.0, GL_ARB_framebuffer_object nor GL_EXT_framebuffer_object");
    const bool ok = glProc(genFramebuffers, "glGenFramebuffers", "glGenFramebuffersEXT") &&
                    glProc(bindFramebuffer, "glBindFramebuffer", "glBindFramebufferEXT") &&
                    glProc(deleteFramebuffers, "glDeleteFramebuffers", "glDeleteFramebuffersEXT") &&
                    glProc(genRenderbuffers, "glGenRenderbuffers", "glGenRenderbuffersEXT") &&
                    glProc(bindRenderbuffer, "glBindRenderbuffer", "glBindRenderbufferEXT") &&
                    glProc(deleteRenderbuffers, "glDeleteRenderbuffers", "glDeleteRenderbuffersEXT") &&
                    glProc(renderbufferStorage, "glRenderbufferStorage", "glRenderbufferStorageEXT") &&
                    glProc(framebufferRenderbuffer, "glFramebufferRenderbuffer", "glFramebufferRenderbufferEXT") &&
                    glProc(checkFramebufferStatus, "glCheckFramebufferStatus", "glCheckFramebufferStatusEXT");
    if (!ok) throw EglUnavailable("no framebuffer objects: the driver does not give their entry points");
    genFramebuffers(1, &framebuffer);
    genRenderbuffers(1, &colorBuffer);
    genRenderbuffers(1, &depthBuffer);
    bindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    storage(size);
    framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer);
    framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    const GLenum status = checkFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw EglUnavailable("the RGBA8 + DEPTH24 framebuffer object is incomplete (status 0x" +
                           [status] {
                             char b[16];
                             std::snprintf(b, sizeof b, "%x", unsigned(status));
                             return std::string(b);
                           }() +
                           ")");
    throwOnGlError("creating the framebuffer object");
  }

  void storage(Viewport size) {
    bindRenderbuffer(GL_RENDERBUFFER, colorBuffer);
    renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.width, size.height);
    bindRenderbuffer(GL_RENDERBUFFER, depthBuffer);
    renderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.width, size.height);
    bindRenderbuffer(GL_RENDERBUFFER, 0);
  }

  ~Impl() {
    if (context != EGL_NO_CONTEXT) {
      if (framebuffer) {
        bindFramebuffer(GL_FRAMEBUFFER, 0);
        deleteFramebuffers(1, &framebuffer);
        const GLuint buffers[2] = {colorBuffer, depthBuffer};
        deleteRenderbuffers(2, buffers);
      }
      makeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      destroyContext(display, context);
    }
    if (display != EGL_NO_DISPLAY) terminate(display);
    if (releaseThread) releaseThread();
    // The library stays loaded: drivers register exit handlers that would run after dlclose.
  }
};

EglContext::EglContext(EglPlatform platform, Viewport size) : impl_(std::make_unique<Impl>()), size_(size) {
  impl_->load();
  const std::string why = impl_->open(platform, &platformDescription_);
  if (!why.empty())
    throw EglUnavailable(std::string("no EGL display on the ") + eglPlatformName(platform) + " platform: " + why);
  impl_->createGlContext();
  impl_->createFramebuffer(size);
  glViewport(0, 0, size.width, size.height);
}

EglContext::~EglContext() = default;

void EglContext::resize(Viewport size) {
  if (size.width == size_.width && size.height == size_.height) return;
  impl_->storage(size);
  size_ = size;
  throwOnGlError("resizing the framebuffer object");
}

}  // namespace shadelab::gl
