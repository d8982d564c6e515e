#include "device/replay/replay_source.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "io/format_detect.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::replay {

namespace {

/// Merges the recording's sample runs and gap records by stream index; indices covered by
/// neither (a damaged or cut region) are lost too. The stream restarts at the first index.
void take_recording(ReplaySource& src, io::RecordingContents& rec) {
  struct Item {
    std::uint64_t first_index;
    std::uint64_t count;
    bool gap;
    std::size_t offset;
  };
  std::vector<Item> items;
  items.reserve(rec.runs.size() + rec.gaps.size());
  for (const auto& r : rec.runs) items.push_back({r.first_index, r.count, false, r.offset});
  for (const auto& g : rec.gaps) items.push_back({g.first_index, g.count, true, 0});
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.first_index < b.first_index; });
  src.samples.reserve(rec.samples.size());
  std::uint64_t pos = items.empty() ? 0 : items.front().first_index;
  std::uint64_t pending = 0;
  for (const Item& it : items) {
    if (it.first_index > pos) pending += it.first_index - pos;  // neither sample nor gap
    if (it.first_index + it.count <= pos) continue;             // overlaps what came before
    const std::uint64_t skip = pos > it.first_index ? pos - it.first_index : 0;
    if (it.gap) {
      pending += it.count - skip;
    } else {
      if (pending > 0) src.losses.push_back({src.samples.size(), pending});
      pending = 0;
      const auto begin = rec.samples.begin() + static_cast<std::ptrdiff_t>(it.offset + skip);
      src.samples.insert(src.samples.end(), begin,
                         begin + static_cast<std::ptrdiff_t>(it.count - skip));
    }
    pos = it.first_index + it.count;
  }
  if (pending > 0) src.losses.push_back({src.samples.size(), pending});
}

}  // namespace

ReplaySource load_replay_source(const std::string& path, const std::optional<RigProfile>& rig) {
  ReplaySource src;
  src.path = path;
  const io::FileFormat format = io::detect_format(path);
  if (format == io::FileFormat::hxs) {
    io::RecordingContents rec = io::read_recording(path);
    src.format = "hxs";
    src.rig = rig ? *rig : rec.header.rig;
    src.recorded = rec.header.acquisition;
    take_recording(src, rec);
    src.has_temperature = std::any_of(src.samples.begin(), src.samples.end(),
                                      [](const Sample& s) { return s.temperature_c != 0.0f; });
  } else if (format == io::FileFormat::thesis_text) {
    src.rig = rig ? *rig : default_rig_profile();
    io::ThesisText text = io::read_thesis_text(path, src.rig);
    src.format = "thesis-text";
    src.samples = std::move(text.samples);
    src.has_temperature = text.has_temperature;
  } else {
    throw Error::input(path, std::string("not a recording (.hxs) or thesis text to replay (") +
                                 io::to_string(format) + ")");
  }
  if (src.samples.empty()) throw Error::input(path, "no samples to replay");
  validate(src.rig, path, ErrorKind::input);
  for (std::size_t i = 1; i < src.samples.size() && !src.timed; ++i)
    src.timed = src.samples[i].time_ns > src.samples[i - 1].time_ns;
  return src;
}

}  // namespace helix::replay
