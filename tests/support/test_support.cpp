#include "test_support.hpp"

#include <cstdlib>
#include <filesystem>

namespace deck::test {

std::string DatasetDir() {
  const char* env = std::getenv("DECK_DATASET_DIR");
  if (env != nullptr && *env != '\0') return env;
  return DECK_DEFAULT_DATASET_DIR;
}

bool HaveDataset() {
  std::error_code ec;
  return std::filesystem::is_directory(DatasetDir(), ec) &&
         std::filesystem::exists(std::filesystem::path(DatasetDir()) / "README.md", ec);
}

std::string SourceDir() { return DECK_SOURCE_DIR; }

}  // namespace deck::test
