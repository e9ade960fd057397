// Every input of the fuzz corpus and every input the fuzzer once crashed on
// (tests/fuzz/regressions): the parser accepts it or refuses it with an
// InputError, never anything else. Runs with the GCC build, clang or not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "granular/error.hpp"
#include "granular/scene.hpp"

namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryKeptInputIsAcceptedOrRefusedCleanly) {
  int inputs = 0;
  for (const char* folder : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(GRANULAR_SOURCE_DIR) / "tests" / "fuzz" / folder;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      ++inputs;
      try {
        granular::scene_from_text(text, entry.path().filename().string());
      } catch (const granular::InputError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << entry.path() << ": " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": not an InputError: " << e.what();
      }
    }
  }
  EXPECT_GE(inputs, 3);
}
