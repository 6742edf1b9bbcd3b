// tests/backends.h — one GL and one Vulkan backend per test process.
#pragma once
#include <cstdlib>
#include <memory>
#include <string>

#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"

namespace lockstep::tests {

struct Backends {
    std::unique_ptr<backend_gl::GlBackend> gl;
    std::unique_ptr<backend_vk::VkBackend> vk;
    core::Status glStatus, vkStatus;
    std::string glDriver;
};

// The GL driver comes from LOCKSTEP_GL_DRIVER (default osmesa); validation layers are on.
inline Backends& backends() {
    static Backends b = [] {
        Backends r;
        const char* env = std::getenv("LOCKSTEP_GL_DRIVER");
        r.glDriver = env && *env ? env : "osmesa";
        backend_gl::GlDriver d;
        if (!backend_gl::parseGlDriver(r.glDriver, d)) r.glStatus = core::Status::error("LOCKSTEP_GL_DRIVER=" + r.glDriver + ": unknown driver");
        else r.glStatus = backend_gl::createGlBackend(d, r.gl);
        backend_vk::VkOptions opt;
        opt.validation = true;
        r.vkStatus = backend_vk::createVkBackend(opt, r.vk);
        return r;
    }();
    return b;
}

}  // namespace lockstep::tests
