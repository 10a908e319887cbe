// TensorBoard event files: the CRC-32C check value, the TFRecord framing read back by an
// independent decoder written here (bitwise CRC, no shared code), every Event decoded by
// protoc --decode_raw (field numbers and values), one scalar's round trip, and trimming for
// resumed runs (the trainer's resume test checks the whole log of a killed and resumed trial).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/core/tensorboard.h"

namespace sacher::core {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("sacher_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// CRC-32C one bit at a time (the writer uses a table).
uint32_t bitwise_crc32c(const std::string& bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0x82F63B78u & (0u - (c & 1u)));
  }
  return ~c;
}
uint32_t masked(uint32_t c) { return ((c >> 15) | (c << 17)) + 0xa282ead8u; }

// The records of a TFRecord file, every CRC checked against the bitwise one.
std::vector<std::string> decode_tfrecords(const std::string& path) {
  const std::string bytes = read_file(path);
  std::vector<std::string> records;
  size_t at = 0;
  while (at < bytes.size()) {
    EXPECT_LE(at + 12, bytes.size());
    uint64_t length;
    uint32_t length_crc, data_crc;
    std::memcpy(&length, bytes.data() + at, 8);
    std::memcpy(&length_crc, bytes.data() + at + 8, 4);
    EXPECT_EQ(length_crc, masked(bitwise_crc32c(bytes.substr(at, 8)))) << "record at " << at;
    const std::string data = bytes.substr(at + 12, length);
    std::memcpy(&data_crc, bytes.data() + at + 12 + length, 4);
    EXPECT_EQ(data_crc, masked(bitwise_crc32c(data))) << "record at " << at;
    records.push_back(data);
    at += 12 + length + 4;
  }
  return records;
}

// protoc --decode_raw of one serialised message.
std::string decode_raw(const std::string& message, const std::string& dir) {
  const std::string in = dir + "/message.bin";
  { std::ofstream(in, std::ios::binary) << message; }
  const std::string command = "protoc --decode_raw < " + in + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  EXPECT_TRUE(pipe != nullptr);
  std::string out;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) out.append(buffer, n);
  return out;
}

std::string only_event_file(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("events.out.tfevents.", 0) == 0)
      files.push_back(e.path().string());
  EXPECT_EQ(files.size(), 1u);
  return files.empty() ? "" : files[0];
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(TensorBoard, Crc32cCheckValue) {
  EXPECT_EQ(crc32c("123456789", 9), 0xE3069283u);
  EXPECT_EQ(crc32c("", 0), 0u);
}

TEST(TensorBoard, EventsDecodeWithProtocAndRoundTrip) {
  ASSERT_EQ(std::system("protoc --version > /dev/null 2>&1"), 0)
      << "protoc not found (Debian: protobuf-compiler; scripts/setup.sh installs it)";
  const std::string dir = fresh_dir("tb_events");
  std::string path;
  {
    EventWriter writer(dir + "/tb");
    path = writer.path();
    writer.text(0, "config", "    seed: 3\n");
    writer.scalars(1200, {{"eval/success_rate", 0.25}, {"losses/alpha", -1.5}});
    writer.scalars(2400, {{"eval/success_rate", 0.75}});
    writer.flush();
  }
  EXPECT_EQ(path, only_event_file(dir + "/tb"));
  const std::vector<std::string> records = decode_tfrecords(path);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(read_event_records(path), records);

  const std::string version = decode_raw(records[0], dir);
  EXPECT_CONTAINS(version, "3: \"brain.Event:2\"");
  EXPECT_CONTAINS(version, "1: 0x");  // wall_time, a double
  const std::string text = decode_raw(records[1], dir);
  EXPECT_CONTAINS(text, "2: 0\n");
  EXPECT_CONTAINS(text, "1: \"config\"");
  EXPECT_CONTAINS(text, "1: 7\n");                 // dtype DT_STRING
  EXPECT_CONTAINS(text, "8: \"    seed: 3\\n\"");  // string_val
  EXPECT_CONTAINS(text, "1: \"text\"");            // plugin_name
  const std::string scalars = decode_raw(records[2], dir);
  EXPECT_CONTAINS(scalars, "2: 1200\n");
  EXPECT_CONTAINS(scalars, "1: \"eval/success_rate\"\n    2: 0x3e800000");  // 0.25f
  EXPECT_CONTAINS(scalars, "1: \"losses/alpha\"\n    2: 0xbfc00000");       // -1.5f
  EXPECT_EQ(event_step(records[2]), 1200);
  EXPECT_EQ(event_step(records[3]), 2400);

  // One scalar's bytes by hand: Event.summary (5) > Value (1) > simple_value (2, fixed32).
  const std::string& r = records[3];
  const std::string tag = "eval/success_rate";
  const size_t at = r.find(tag);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(r[at + tag.size()], '\x15');  // key: field 2, wire type 5
  float value;
  std::memcpy(&value, r.data() + at + tag.size() + 1, 4);
  EXPECT_EQ(value, 0.75f);
}

TEST(TensorBoard, SessionStartIsEventSessionLogWithStatusStart) {
  ASSERT_EQ(std::system("protoc --version > /dev/null 2>&1"), 0);
  const std::string dir = fresh_dir("tb_session");
  std::string path;
  {
    EventWriter writer(dir + "/tb");
    path = writer.path();
    writer.session_start(3600);
    writer.flush();
  }
  const std::vector<std::string> records = decode_tfrecords(path);
  ASSERT_EQ(records.size(), 2u);
  // Event { wall_time: 1, step: 2, session_log: 7 { status: 1 = START } }
  const std::string start = decode_raw(records[1], dir);
  EXPECT_CONTAINS(start, "2: 3600\n");
  EXPECT_CONTAINS(start, "7 {\n  1: 1\n}");
  EXPECT_EQ(event_step(records[1]), 3600);
}

TEST(TensorBoard, TrimKeepsTheStepsUpToTheResumePointAndDropsATornTail) {
  const std::string dir = fresh_dir("tb_trim");
  std::string path;
  {
    EventWriter writer(dir);
    path = writer.path();
    for (int step = 1; step <= 5; ++step) writer.scalars(step * 100, {{"x", step}});
  }
  {  // a write cut short by a kill
    std::ofstream out(path, std::ios::binary | std::ios::app);
    out << std::string("\x20\0\0\0\0\0\0\0", 8);
  }
  trim_events(dir, 300);
  const std::vector<std::string> records = decode_tfrecords(path);
  ASSERT_EQ(records.size(), 4u);  // file_version + steps 100, 200, 300
  EXPECT_EQ(event_step(records[3]), 300);
  // A second writer in the same folder opens a new file.
  EventWriter again(dir);
  EXPECT_NE(again.path(), path);
}

TEST(TensorBoard, CorruptRecordsAreNamed) {
  const std::string dir = fresh_dir("tb_corrupt");
  std::string path;
  {
    EventWriter writer(dir);
    path = writer.path();
    writer.scalars(7, {{"x", 1.0}});
  }
  std::string bytes = read_file(path);
  bytes[bytes.size() - 6] ^= 0x40;  // inside the last record's data
  write_file_atomic(path, bytes);
  try {
    read_event_records(path);
    FAIL() << "corrupt record accepted";
  } catch (const Error& e) {
    EXPECT_CONTAINS(std::string(e.what()), "bad data checksum");
    EXPECT_CONTAINS(std::string(e.what()), path);
  }
}

}  // namespace
}  // namespace sacher::core
