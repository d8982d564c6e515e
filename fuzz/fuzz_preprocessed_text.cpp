// libFuzzer: the preprocessed text reader gives points or an Error::input, never anything else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "io/thesis/preprocessed_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto t = helix::io::read_preprocessed_text_bytes(text, "fuzz.txt");
    std::uint64_t last = 0;
    for (const auto& p : t.points) {
      if (p.order <= last || !(p.amplitude >= 0.0f && p.amplitude <= 255.0f)) __builtin_trap();
      last = p.order;
    }
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
  }
  return 0;
}
