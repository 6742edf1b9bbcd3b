// core/status.h — error values that cross every Lockstep interface (no exceptions across them).
#pragma once
#include <string>
#include <utility>

namespace lockstep::core {

// A Status is either ok or carries a message that names the file/object and what was wrong.
class Status {
public:
    Status() = default;                                   // ok
    static Status error(std::string message) { Status s; s.ok_ = false; s.message_ = std::move(message); return s; }
    bool ok() const { return ok_; }
    explicit operator bool() const { return ok_; }
    const std::string& message() const { return message_; }
private:
    bool ok_ = true;
    std::string message_;
};

#define LOCKSTEP_TRY(expr)                                   \
    do {                                                      \
        ::lockstep::core::Status status_ = (expr);            \
        if (!status_.ok()) return status_;                    \
    } while (0)

}  // namespace lockstep::core
