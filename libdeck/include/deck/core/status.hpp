/// \file
/// \brief Status codes and the assertion macro for programming errors.
///
/// Three kinds of failure, three answers: a programming error trips `DECK_ENSURE` (pluggable
/// handler, default prints and aborts); a bad frame yields an empty result with a status; a
/// bad file or argument yields a `Status` whose message names it.
#pragma once

#include <string>
#include <utility>

namespace deck {

/// Result of an operation that can fail on bad input (files, arguments).
class Status {
 public:
  Status() = default;
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }
  bool ok() const { return !has_error_; }
  const std::string& message() const { return message_; }
  explicit operator bool() const { return ok(); }

 private:
  explicit Status(std::string m) : has_error_(true), message_(std::move(m)) {}
  bool has_error_ = false;
  std::string message_;
};

/// Handler invoked by DECK_ENSURE on a violated precondition. Must not return normally if the
/// program cannot continue; the default prints the message and calls std::abort().
using EnsureHandler = void (*)(const char* expr, const char* file, int line, const char* msg);
/// Installs a handler; returns the previous one. Not thread-safe; set once at start-up.
EnsureHandler SetEnsureHandler(EnsureHandler handler);
void EnsureFailed(const char* expr, const char* file, int line, const char* msg);

}  // namespace deck

#define DECK_ENSURE(expr, msg)                                         \
  do {                                                                 \
    if (!(expr)) ::deck::EnsureFailed(#expr, __FILE__, __LINE__, msg); \
  } while (0)
