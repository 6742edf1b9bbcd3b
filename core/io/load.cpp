// core/io/load.cpp
#include "core/io/load.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/gltf.h"
#include "core/models.h"

namespace lockstep::core::io {

namespace {
std::string lowerExtension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

std::string kindOf(mode_t m) {
    if (S_ISDIR(m)) return "is a directory, not a regular file";
    if (S_ISFIFO(m)) return "is a named pipe (FIFO), not a regular file";
    if (S_ISSOCK(m)) return "is a socket, not a regular file";
    if (S_ISCHR(m) || S_ISBLK(m)) return "is a device, not a regular file";
    return "is not a regular file";
}
}  // namespace

Status checkInputFile(const std::string& path, std::uint64_t maxBytes, std::uint64_t& size) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int e = errno;
        if (e == ELOOP) return Status::error(path + ": symbolic link loop (" + std::strerror(e) + ")");
        struct stat lst {};
        if (e == ENOENT && ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
            return Status::error(path + ": dangling symbolic link (its target does not exist)");
        if (e == ENOENT) return Status::error(path + ": file not found");
        return Status::error(path + ": cannot open (" + std::strerror(e) + ")");
    }
    if (!S_ISREG(st.st_mode)) return Status::error(path + ": " + kindOf(st.st_mode));
    size = std::uint64_t(st.st_size);
    if (size > maxBytes)
        return Status::error(path + ": " + std::to_string(size) + " bytes, more than the file size limit of " + describeBytes(maxBytes) +
                             " (raise it with --limit file-size=SIZE)");
    return {};
}

Status readInputFile(const std::string& path, std::uint64_t maxBytes, std::vector<unsigned char>& out) {
    std::uint64_t size = 0;
    LOCKSTEP_TRY(checkInputFile(path, maxBytes, size));
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Status::error(path + ": cannot open (" + std::strerror(errno) + ")");
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {  // swapped for something else after the check
        ::close(fd);
        return Status::error(path + ": " + kindOf(st.st_mode));
    }
    std::vector<unsigned char> bytes(std::size_t(std::min<std::uint64_t>(size, maxBytes)));
    std::size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t r = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) {
            const int e = errno;
            ::close(fd);
            return Status::error(path + ": read error (" + std::strerror(e) + ")");
        }
        if (r == 0) break;  // shrank since the check: take what is there
        got += std::size_t(r);
    }
    ::close(fd);
    bytes.resize(got);
    out = std::move(bytes);
    return {};
}

void printWarnings(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

Status loadModel(const std::string& model, Scene& out, const LoadOptions& options) {
    if (const ModelInfo* m = findModel(model)) {
        out = m->build();
        return {};
    }
    const std::string ext = lowerExtension(model);
    std::vector<std::string> local;
    LoadOptions o = options;
    if (!o.warnings) o.warnings = &local;
    Status s;
    if (ext == "gltf" || ext == "glb") {
        GltfImportOptions g;
        g.limits = o.limits;
        g.warnings = o.warnings;
        s = importGltf(model, out, g);
    } else if (ext == "3ds") {
        s = import3ds(model, out, o);
    } else {
        std::string names;
        for (const ModelInfo& m : builtinModels()) names += (names.empty() ? "" : ", ") + m.name;
        return Status::error("'" + model + "': not a built-in model (" + names + ") nor a .gltf, .glb or .3ds file");
    }
    if (!options.warnings && s) printWarnings(local);
    return s;
}

Status loadModel(const std::string& model, Scene& out) { return loadModel(model, out, LoadOptions{}); }

}  // namespace lockstep::core::io
