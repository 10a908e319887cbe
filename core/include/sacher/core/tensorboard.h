#pragma once
// TensorBoard event files (torch-free, no protobuf library): the TFRecord framing
// (uint64 length, masked CRC-32C of the length, data, masked CRC-32C of the data) around
// tensorflow.Event messages encoded by hand: wall_time (field 1, double), step (2, int64),
// file_version (3, "brain.Event:2"), summary (5) of values with a tag (1) and either a
// simple_value (2, float) or, for text, a string tensor (8) with the "text" plugin's metadata
// (9). That is what TensorBoard's scalar and text dashboards read.
//
// One writer per file, named events.out.tfevents.<unix seconds>.<host>.<nnnn> in its folder
// (nnnn: the event files already there), so that name order is the order they were written.
// A resumed run opens a new file in the same folder after trim_events() has cut every earlier
// file back to the steps it keeps, so the log has no duplicate and no missing step.
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace sacher::core {

/// CRC-32C (Castagnoli) of `size` bytes, and TFRecord's masked form of it.
uint32_t crc32c(const void* data, size_t size);
uint32_t masked_crc32c(const void* data, size_t size);

/// Appends events to a new file in `dir` (created if needed). Throws Error naming the path
/// when the file cannot be written.
class EventWriter {
 public:
  explicit EventWriter(const std::string& dir);
  ~EventWriter();
  EventWriter(const EventWriter&) = delete;
  EventWriter& operator=(const EventWriter&) = delete;

  /// One event with scalar values {tag, value} at `step`.
  void scalars(int64_t step, const std::vector<std::pair<std::string, double>>& values);
  /// One event with a text value (TensorBoard's text dashboard; markdown) at `step`.
  void text(int64_t step, const std::string& tag, const std::string& markdown);
  /// A SessionLog START event at `step` (Event.session_log, status START): TensorBoard drops
  /// the points at and after `step` that earlier files of the run wrote, so a resumed run's
  /// curve shows no orphaned points of the attempt that was killed.
  void session_start(int64_t step);
  /// Pushes written events to the file (and the disk's cache) so a live TensorBoard sees them.
  void flush();
  const std::string& path() const { return path_; }

 private:
  void write_record(const std::string& data);
  std::string path_;
  std::FILE* file_ = nullptr;
};

/// The serialised records of an event file (framing and both CRCs checked); throws Error
/// naming the file and offset of a bad record. A truncated last record (a write cut short by
/// a kill) is dropped, not an error.
std::vector<std::string> read_event_records(const std::string& path);

/// The step field of a serialised Event (0 when absent).
int64_t event_step(const std::string& record);

/// Rewrites every events.out.tfevents.* file in `dir` atomically without the events whose
/// step is greater than `last_step`, so a resumed run can continue from it.
void trim_events(const std::string& dir, int64_t last_step);

}  // namespace sacher::core
