#include "deck/core/status.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace deck {
namespace {
void DefaultEnsureHandler(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "deck: %s:%d: check failed: %s: %s\n", file, line, expr, msg);
  std::abort();
}
// The one process-wide setting of the library: how programming errors are reported.
std::atomic<EnsureHandler> g_handler{&DefaultEnsureHandler};
}  // namespace

EnsureHandler SetEnsureHandler(EnsureHandler handler) {
  return g_handler.exchange(handler ? handler : &DefaultEnsureHandler);
}

void EnsureFailed(const char* expr, const char* file, int line, const char* msg) {
  g_handler.load()(expr, file, line, msg);
}

}  // namespace deck
