// Shared helpers for the test suite.
#pragma once

#include <cstdlib>
#include <string>

namespace deck::test {

/// Folder of the real MBZIRC frames: $DECK_DATASET_DIR, else the configured default.
std::string DatasetDir();
/// True when DatasetDir() holds the frames. When it does not, a test that needs them calls
/// DECK_REQUIRE_DATASET(), which fails in CI (CI=1 set) and skips with a plain message elsewhere.
bool HaveDataset();
/// The repository's root folder.
std::string SourceDir();

}  // namespace deck::test

#define DECK_REQUIRE_DATASET()                                                           \
  do {                                                                                   \
    if (!::deck::test::HaveDataset()) {                                                  \
      if (std::getenv("CI") != nullptr) {                                                \
        FAIL() << "real frames not found at " << ::deck::test::DatasetDir()              \
               << " (set DECK_DATASET_DIR); they are required in CI";                    \
      } else {                                                                           \
        GTEST_SKIP() << "real frames not found at " << ::deck::test::DatasetDir()        \
                     << " (set DECK_DATASET_DIR to the MBZIRC folder to run this test)"; \
      }                                                                                  \
    }                                                                                    \
  } while (0)
