// libFuzzer target: any bytes as a scene file. The parser may accept them or
// refuse them with an InputError; anything else (another exception, a crash,
// undefined behaviour under -fsanitize=address,undefined) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "granular/error.hpp"
#include "granular/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    granular::scene_from_text(text, "<fuzz>");
  } catch (const granular::InputError&) {
    // a refusal is a fine answer
  }
  return 0;
}
