#pragma once
// Errors at three levels: SACHER_CHECK throws sacher::core::Error (bad user or config
// input, with file:line of the check); SACHER_DEMAND aborts on a broken invariant;
// plain assert() is for debug builds only.
#include <sstream>
#include <stdexcept>
#include <string>

namespace sacher::core {

/// The error type for every bad input the user can fix (config, files, arguments).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
[[noreturn]] void throw_error(const char* file, int line, const std::string& message);
[[noreturn]] void abort_invariant(const char* file, int line, const char* condition,
                                  const std::string& message);
}  // namespace detail

}  // namespace sacher::core

/// Throws sacher::core::Error("<message> [at file:line]") when `cond` is false; `msg` is a
/// stream expression, e.g. SACHER_CHECK(n > 0, "batch size must be > 0, got " << n).
#define SACHER_CHECK(cond, msg)                                                            \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::ostringstream sacher_check_stream_;                                             \
      sacher_check_stream_ << msg;                                                         \
      ::sacher::core::detail::throw_error(__FILE__, __LINE__, sacher_check_stream_.str()); \
    }                                                                                      \
  } while (false)

/// Aborts with a message when an internal invariant is broken (a bug, not bad input).
#define SACHER_DEMAND(cond, msg)                                           \
  do {                                                                     \
    if (!(cond)) {                                                         \
      std::ostringstream sacher_check_stream_;                             \
      sacher_check_stream_ << msg;                                         \
      ::sacher::core::detail::abort_invariant(__FILE__, __LINE__, #cond,   \
                                              sacher_check_stream_.str()); \
    }                                                                      \
  } while (false)
