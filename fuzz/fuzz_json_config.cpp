// libFuzzer: the JSON configuration inputs — rig profiles, pipeline files, Ouster sensor
// metadata — from hostile bytes, each through core/json_read like the files are. The first byte
// picks the reader; every input ends in the value or a helix::Error, never a crash, a deep
// recursion (nesting is limited) or another exception.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "core/error.hpp"
#include "core/json_read.hpp"
#include "core/rig_profile.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "process/pipeline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: {
        const helix::RigProfile rig =
            helix::rig_profile_from_json(helix::parse_json(text, "fuzz-rig.json"), "fuzz-rig.json");
        helix::validate(rig, "fuzz-rig.json", helix::ErrorKind::input);
        break;
      }
      case 1:
        helix::process::parse_pipeline(
            helix::parse_json(text, "fuzz-pipeline.json", "", helix::ErrorKind::usage),
            "fuzz-pipeline.json");
        break;
      default:
        helix::io::parse_ouster_metadata(text, "fuzz-ouster.json");
        break;
    }
  } catch (const helix::Error&) {
  }
  return 0;
}
