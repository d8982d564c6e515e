#include "acquire/recording_sink.hpp"

#include <fstream>

#include "acquire/durable_count.hpp"
#include "core/error.hpp"
#include "io/hxs/hxs_writer.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::acquire {

namespace {

io::WriterOptions writer_options(bool sync_on_close) {
  io::WriterOptions w;
  w.sync_on_close = sync_on_close;
  return w;
}

class HxsSink final : public RecordingSink {
 public:
  HxsSink(const std::string& path, const io::RecordingHeader& header, bool sync_on_close)
      : writer_(writer_options(sync_on_close)) {
    writer_.open(path, header);
    durable_.flushed(writer_.counters().bytes_flushed);
  }
  void append(const SampleBlock& b) override {
    const std::uint64_t offset = writer_.counters().bytes;
    writer_.append(b.first_index, b.lost_before, b.samples);
    durable_.appended(offset, b.lost_before > 0, b.samples.size());
    durable_.flushed(writer_.counters().bytes_flushed);
  }
  void flush() override {
    writer_.flush();
    durable_.flushed(writer_.counters().bytes_flushed);
  }
  void close() override {
    writer_.close();
    durable_.flushed(writer_.counters().bytes);
  }
  void abandon() noexcept override {
    try {
      writer_.close();  // releases the descriptor; throws after a failed write
    } catch (...) {
    }
    // The failed write may have put part of the buffer on disk: every chunk wholly before the
    // file's end counts, exactly what a reader recovers.
    durable_.flushed(writer_.counters().bytes_flushed);
  }
  std::uint64_t gaps() const override { return writer_.counters().gaps; }
  std::uint64_t durable_samples() const override { return durable_.durable(); }
  std::uint64_t bytes_flushed() const override { return writer_.counters().bytes_flushed; }

 private:
  io::RecordingWriter writer_;
  DurableCount durable_;
};

class ThesisTextSink final : public RecordingSink {
 public:
  explicit ThesisTextSink(const std::string& path) : path_(path) {
    out_.open(path, std::ios::binary | std::ios::trunc);
    if (!out_) throw Error::device(path, "cannot create the output file");
  }
  void append(const SampleBlock& b) override {
    io::write_thesis_text(out_, b.samples, /*with_temperature=*/true, /*header=*/appended_ == 0,
                          path_);
    if (!out_) throw Error::device(path_, "writing the thesis text failed");
    appended_ += b.samples.size();
    gaps_ += b.lost_before > 0;
  }
  void flush() override {
    out_.flush();
    if (!out_) throw Error::device(path_, "writing the thesis text failed");
    flushed_ = appended_;
    bytes_ = static_cast<std::uint64_t>(out_.tellp());
  }
  void close() override {
    if (appended_ == 0) io::write_thesis_text(out_, {}, true, true, path_);  // the header at least
    flush();
    out_.close();
    if (!out_) throw Error::device(path_, "closing the thesis text failed");
    flushed_ = appended_;
  }
  void abandon() noexcept override { out_.close(); }
  std::uint64_t gaps() const override { return gaps_; }
  std::uint64_t durable_samples() const override { return flushed_; }
  std::uint64_t bytes_flushed() const override { return bytes_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t appended_ = 0;
  std::uint64_t flushed_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace

const char* to_string(RecordingFormat f) {
  return f == RecordingFormat::hxs ? "hxs" : "thesis_text";
}

std::unique_ptr<RecordingSink> open_recording_sink(RecordingFormat format, const std::string& path,
                                                   const io::RecordingHeader& header,
                                                   bool sync_on_close) {
  if (format == RecordingFormat::hxs) return std::make_unique<HxsSink>(path, header, sync_on_close);
  return std::make_unique<ThesisTextSink>(path);
}

}  // namespace helix::acquire
