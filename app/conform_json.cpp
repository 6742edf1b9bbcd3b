// app/conform_json.cpp
#include "app/conform_json.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lockstep::app {

using Json = nlohmann::json;

namespace {

// Records where the parser stopped: the DOM parser throws without a position for number overflow.
struct WhereItFailed : nlohmann::json_sax<Json> {
    std::size_t byte = 0;
    std::string what;
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& e) override {
        byte = pos;
        what = e.what();
        return false;
    }
};

}  // namespace

core::Status readRegularFile(const std::string& path, std::string& out, std::uintmax_t limit) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return core::Status::error(path + ": cannot read (" + std::strerror(errno) + ")");
    if (S_ISDIR(st.st_mode)) return core::Status::error(path + ": is a folder, expected a file");
    if (!S_ISREG(st.st_mode)) return core::Status::error(path + ": not a regular file (a pipe, socket or device is not read)");
    if (std::uintmax_t(st.st_size) > limit) return core::Status::error(path + ": too large (" + std::to_string(st.st_size) + " bytes, limit " + std::to_string(limit) + ")");
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return core::Status::error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::string text;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) { const int e = errno; ::close(fd); return core::Status::error(path + ": read failed (" + std::strerror(e) + ")"); }
        if (n == 0) break;
        text.append(buf, std::size_t(n));
        if (text.size() > limit) { ::close(fd); return core::Status::error(path + ": too large (limit " + std::to_string(limit) + " bytes)"); }
    }
    ::close(fd);
    out = std::move(text);
    return {};
}

core::Status parseJsonText(const std::string& text, const std::string& name, Json& out) {
    try {
        out = Json::parse(text);
        return {};
    } catch (const Json::exception&) {
    }
    WhereItFailed w;
    try {
        Json::sax_parse(text, &w);
    } catch (const std::exception& e) {
        w.what = e.what();
    }
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < w.byte && i < text.size(); i++) {
        if (text[i] == '\n') { line++; col = 1; } else col++;
    }
    std::string why = w.what;
    if (const auto p = why.find("] "); p != std::string::npos) why = why.substr(p + 2);  // drop "[json.exception.x.y] "
    return core::Status::error(name + ":" + std::to_string(line) + ":" + std::to_string(col) + ": not valid JSON (" + why + ")");
}

core::Status readJsonFile(const std::string& path, Json& out, std::uintmax_t limit) {
    std::string text;
    LOCKSTEP_TRY(readRegularFile(path, text, limit));
    return parseJsonText(text, path, out);
}

}  // namespace lockstep::app
