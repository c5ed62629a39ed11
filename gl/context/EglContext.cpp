#include "EglContext.h"

#include <EGL/eglext.h>

#include <cstring>
#include <vector>

namespace phongd {

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t length = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
        const bool startsWord = p == list || p[-1] == ' ';
        const bool endsWord = p[length] == ' ' || p[length] == '\0';
        if (startsWord && endsWord) return true;
    }
    return false;
}

std::string eglErrorText(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", eglGetError());
    return std::string("EGL: ") + what + " failed (error " + code + ")";
}

template <typename Proc>
Proc loadEgl(const char* name) {
    return reinterpret_cast<Proc>(eglGetProcAddress(name));
}

// The display of device `index`, or of the first device when index is unset.
EGLDisplay deviceDisplay(std::optional<int> index, std::string& description) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        if (index) throw ContextError("EGL: a device was asked for, but EGL_EXT_platform_device is missing");
        return EGL_NO_DISPLAY;
    }
    auto queryDevices = loadEgl<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto getPlatformDisplay = loadEgl<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    auto queryDeviceString = loadEgl<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    if (!queryDevices || !getPlatformDisplay) return EGL_NO_DISPLAY;

    EGLint count = 0;
    if (!queryDevices(0, nullptr, &count) || count <= 0) {
        if (index) throw ContextError("EGL: a device was asked for, but there is none");
        return EGL_NO_DISPLAY;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    queryDevices(count, devices.data(), &count);
    const int chosen = index.value_or(0);
    if (chosen < 0 || chosen >= count) {
        throw ContextError("EGL: device " + std::to_string(chosen) + " asked for, but there are " +
                           std::to_string(count));
    }
    EGLDeviceEXT device = devices[static_cast<std::size_t>(chosen)];
    const char* deviceExtensions = queryDeviceString ? queryDeviceString(device, EGL_EXTENSIONS) : nullptr;
    description = "egl device " + std::to_string(chosen) + " of " + std::to_string(count);
    if (hasExtension(deviceExtensions, "EGL_MESA_device_software")) description += " (software)";
    return getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
}

EGLDisplay surfacelessDisplay(std::string& description) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
    auto getPlatformDisplay = loadEgl<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!getPlatformDisplay) return EGL_NO_DISPLAY;
    description = "egl surfaceless";
    return getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

}  // namespace

EglContext::EglContext(std::optional<int> deviceIndex) {
    m_display = deviceDisplay(deviceIndex, m_description);
    EGLint major = 0;
    EGLint minor = 0;
    if (m_display != EGL_NO_DISPLAY && !eglInitialize(m_display, &major, &minor)) {
        if (deviceIndex) throw ContextError(eglErrorText("eglInitialize on the device"));
        m_display = EGL_NO_DISPLAY;
    }
    if (m_display == EGL_NO_DISPLAY) {
        m_display = surfacelessDisplay(m_description);
        if (m_display == EGL_NO_DISPLAY) throw ContextError("EGL: neither a device nor a surfaceless display");
        if (!eglInitialize(m_display, &major, &minor)) throw ContextError(eglErrorText("eglInitialize"));
    }
    if (!eglBindAPI(EGL_OPENGL_API)) throw ContextError(eglErrorText("eglBindAPI(EGL_OPENGL_API)"));

    const char* displayExtensions = eglQueryString(m_display, EGL_EXTENSIONS);
    const bool surfaceless = hasExtension(displayExtensions, "EGL_KHR_surfaceless_context");

    const EGLint configAttributes[] = {
        EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
        EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(m_display, configAttributes, &config, 1, &configCount) || configCount == 0) {
        if (!hasExtension(displayExtensions, "EGL_KHR_no_config_context")) {
            throw ContextError(eglErrorText("eglChooseConfig (no OpenGL config)"));
        }
        config = EGL_NO_CONFIG_KHR;
    }

    const EGLint contextAttributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE};
    m_context = {eglCreateContext(m_display, config, EGL_NO_CONTEXT, contextAttributes), DestroyContext{m_display}};
    if (!m_context) throw ContextError(eglErrorText("eglCreateContext (OpenGL 3.3 core)"));

    if (!surfaceless) {
        const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        m_surface = {eglCreatePbufferSurface(m_display, config, pbufferAttributes), DestroySurface{m_display}};
        if (!m_surface) throw ContextError(eglErrorText("eglCreatePbufferSurface"));
    }
    makeCurrent();  // may throw: the members above are destroyed then
}

EglContext::~EglContext() {
    releaseThreadBackend(Backend::Egl);
    // The surface and the context go with their members. No eglTerminate: the
    // display of a device is shared by every context made on it in this
    // process (one per render worker), and terminating it would pull the
    // others' contexts away.
}

void EglContext::makeCurrent() {
    switchThreadBackend(Backend::Egl);
    if (!eglMakeCurrent(m_display, m_surface.get(), m_surface.get(), m_context.get())) {
        throw ContextError(eglErrorText("eglMakeCurrent"));
    }
}

void EglContext::releaseCurrent() {
    const EGLDisplay display = eglGetCurrentDisplay();
    if (display != EGL_NO_DISPLAY) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

GLProc EglContext::procAddress(const char* name) const {
    return reinterpret_cast<GLProc>(eglGetProcAddress(name));
}

}  // namespace phongd
