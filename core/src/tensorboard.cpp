// TensorBoard event files: TFRecord framing and hand-encoded tensorflow.Event messages.
#include "sacher/core/tensorboard.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "sacher/core/check.h"
#include "sacher/core/files.h"

namespace sacher::core {

namespace {

// CRC-32C, reflected polynomial 0x82F63B78, one table lookup per byte.
const std::array<uint32_t, 256>& crc_table() {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

// Protocol-buffer wire format: a key is (field << 3) | wire type.
enum Wire : uint32_t { kVarint = 0, kFixed64 = 1, kBytes = 2, kFixed32 = 5 };

void put_varint(std::string& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7F) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}
void put_key(std::string& out, uint32_t field, Wire wire) { put_varint(out, (field << 3) | wire); }
void put_bytes(std::string& out, uint32_t field, const std::string& bytes) {
  put_key(out, field, kBytes);
  put_varint(out, bytes.size());
  out += bytes;
}
template <class T>
void put_fixed(std::string& out, uint32_t field, Wire wire, T value) {
  put_key(out, field, wire);
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // little-endian hosts (x86-64, aarch64)
  out.append(raw, sizeof(T));
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// An Event with wall time, step and one payload field already encoded.
std::string event(int64_t step, uint32_t payload_field, const std::string& payload) {
  std::string e;
  put_fixed(e, 1, kFixed64, unix_seconds());  // wall_time
  put_key(e, 2, kVarint);                     // step
  put_varint(e, static_cast<uint64_t>(step));
  put_bytes(e, payload_field, payload);
  return e;
}

std::string scalar_value(const std::string& tag, double value) {
  std::string v;
  put_bytes(v, 1, tag);                                  // Summary.Value.tag
  put_fixed(v, 2, kFixed32, static_cast<float>(value));  // simple_value
  return v;
}

std::string text_value(const std::string& tag, const std::string& text) {
  std::string plugin, metadata, tensor, v;
  put_bytes(plugin, 1, "text");    // PluginData.plugin_name
  put_bytes(metadata, 1, plugin);  // SummaryMetadata.plugin_data
  put_key(tensor, 1, kVarint);     // TensorProto.dtype = DT_STRING
  put_varint(tensor, 7);
  put_bytes(tensor, 2, std::string());  // tensor_shape: a scalar
  put_bytes(tensor, 8, text);           // string_val
  put_bytes(v, 1, tag);
  put_bytes(v, 8, tensor);    // Summary.Value.tensor
  put_bytes(v, 9, metadata);  // Summary.Value.metadata
  return v;
}

uint64_t read_varint(const std::string& data, size_t& at) {
  uint64_t v = 0;
  for (int shift = 0; at < data.size() && shift < 64; shift += 7) {
    const uint8_t byte = static_cast<uint8_t>(data[at++]);
    v |= static_cast<uint64_t>(byte & 0x7F) << shift;
    if (!(byte & 0x80)) return v;
  }
  SACHER_CHECK(false, "event record: malformed varint");
}

bool is_event_file(const std::filesystem::path& p) {
  return p.filename().string().rfind("events.out.tfevents.", 0) == 0;
}

std::string framed(const std::string& data) {
  std::string out;
  const uint64_t length = data.size();
  char raw[8];
  std::memcpy(raw, &length, 8);
  out.append(raw, 8);
  const uint32_t length_crc = masked_crc32c(raw, 8);
  out.append(reinterpret_cast<const char*>(&length_crc), 4);
  out += data;
  const uint32_t data_crc = masked_crc32c(data.data(), data.size());
  out.append(reinterpret_cast<const char*>(&data_crc), 4);
  return out;
}

}  // namespace

uint32_t crc32c(const void* data, size_t size) {
  const auto& table = crc_table();
  const auto* p = static_cast<const uint8_t*>(data);
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

uint32_t masked_crc32c(const void* data, size_t size) {
  const uint32_t c = crc32c(data, size);
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

EventWriter::EventWriter(const std::string& dir) {
  make_dirs(dir);
  char host[256] = "host";
  ::gethostname(host, sizeof host - 1);
  // TensorBoard reads the files of a folder in name order: the time, then a sequence number
  // (files already there), so a resumed run's file sorts after the earlier ones.
  int earlier = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (is_event_file(entry.path())) ++earlier;
  char sequence[16];
  std::snprintf(sequence, sizeof sequence, "%04d", earlier);
  path_ = dir + "/events.out.tfevents." + std::to_string(static_cast<int64_t>(unix_seconds())) +
          "." + host + "." + sequence;
  file_ = std::fopen(path_.c_str(), "wb");
  SACHER_CHECK(file_ != nullptr, path_ << ": cannot write the TensorBoard event file");
  std::string first;
  put_fixed(first, 1, kFixed64, unix_seconds());
  put_bytes(first, 3, "brain.Event:2");  // file_version
  write_record(first);
  flush();
}

EventWriter::~EventWriter() {
  if (file_) std::fclose(file_);
}

void EventWriter::scalars(int64_t step, const std::vector<std::pair<std::string, double>>& values) {
  std::string summary;
  for (const auto& [tag, value] : values) put_bytes(summary, 1, scalar_value(tag, value));
  write_record(event(step, 5, summary));
}

void EventWriter::text(int64_t step, const std::string& tag, const std::string& markdown) {
  std::string summary;
  put_bytes(summary, 1, text_value(tag, markdown));
  write_record(event(step, 5, summary));
}

void EventWriter::session_start(int64_t step) {
  std::string session_log;
  put_key(session_log, 1, kVarint);           // SessionLog.status
  put_varint(session_log, 1);                 // START
  write_record(event(step, 7, session_log));  // Event.session_log
}

void EventWriter::flush() {
  SACHER_CHECK(std::fflush(file_) == 0, path_ << ": cannot write the TensorBoard event file");
}

void EventWriter::write_record(const std::string& data) {
  const std::string record = framed(data);
  SACHER_CHECK(std::fwrite(record.data(), 1, record.size(), file_) == record.size(),
               path_ << ": cannot write the TensorBoard event file");
}

std::vector<std::string> read_event_records(const std::string& path) {
  const std::string bytes = read_file(path);
  std::vector<std::string> records;
  size_t at = 0;
  while (at + 12 <= bytes.size()) {
    uint64_t length;
    uint32_t length_crc, data_crc;
    std::memcpy(&length, bytes.data() + at, 8);
    std::memcpy(&length_crc, bytes.data() + at + 8, 4);
    SACHER_CHECK(length_crc == masked_crc32c(bytes.data() + at, 8),
                 path << ": event record at byte " << at << ": bad length checksum");
    if (at + 12 + length + 4 > bytes.size()) break;  // cut short by a kill: dropped
    const std::string data = bytes.substr(at + 12, length);
    std::memcpy(&data_crc, bytes.data() + at + 12 + length, 4);
    SACHER_CHECK(data_crc == masked_crc32c(data.data(), data.size()),
                 path << ": event record at byte " << at << ": bad data checksum");
    records.push_back(data);
    at += 12 + length + 4;
  }
  return records;
}

int64_t event_step(const std::string& record) {
  size_t at = 0;
  while (at < record.size()) {
    const uint64_t key = read_varint(record, at);
    const uint32_t field = static_cast<uint32_t>(key >> 3);
    switch (key & 7) {
      case kVarint: {
        const uint64_t v = read_varint(record, at);
        if (field == 2) return static_cast<int64_t>(v);
        break;
      }
      case kFixed64:
        at += 8;
        break;
      case kFixed32:
        at += 4;
        break;
      case kBytes:
        at += read_varint(record, at);
        break;
      default:
        SACHER_CHECK(false, "event record: unknown wire type " << (key & 7));
    }
  }
  return 0;
}

void trim_events(const std::string& dir, int64_t last_step) {
  if (!path_exists(dir)) return;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file() || !is_event_file(entry.path())) continue;
    const std::string path = entry.path().string();
    std::string kept;
    bool dropped = false;
    for (const std::string& record : read_event_records(path)) {
      if (event_step(record) > last_step) {
        dropped = true;
        continue;
      }
      kept += framed(record);
    }
    // Also rewrite when only a torn tail record was dropped.
    if (dropped || kept.size() != std::filesystem::file_size(entry.path()))
      write_file_atomic(path, kept);
  }
}

}  // namespace sacher::core
