// libFuzzer: any bytes, fed to the CoLa-B frame decoder in two pieces, give frames, checksum
// errors, skipped bytes or a refused length — never a crash — and every frame decodes as a scan
// telegram or is refused with a reason; a decoded telegram's channels hold what they announce.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "io/sensors/sick_cola_frame.hpp"
#include "io/sensors/sick_scan_telegram.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  helix::sick::FrameDecoder decoder(1u << 16);
  helix::sick::ScanTelegram t;
  std::string why;
  for (const auto piece : {bytes.first(cut), bytes.subspan(cut)}) {
    decoder.feed(piece);
    for (int guard = 0; guard < 1 << 16; ++guard) {
      const helix::sick::FrameResult r = decoder.next();
      if (r == helix::sick::FrameResult::need_more || r == helix::sick::FrameResult::too_long) break;
      if (r != helix::sick::FrameResult::frame) continue;
      why.clear();
      if (!helix::sick::decode_scan_telegram(decoder.payload(), t, why)) {
        if (why.empty()) __builtin_trap();
        continue;
      }
      for (const auto* list : {&t.channels16, &t.channels8})
        for (const auto& c : *list)
          if (c.name.size() != 5 || (c.bits != 8 && c.bits != 16)) __builtin_trap();
    }
  }
  if (decoder.pending_bytes() > size) __builtin_trap();
  return 0;
}
