// ReplayStorage::save / load: one binary file in native byte order.
//
// Layout: a fixed header (magic, version, byte-order mark, dims, counters), then the
// arrays of slots [0, filled) one after the other, then a 64-bit checksum of everything
// before it. The file is written to a temporary name, flushed and renamed over the target.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <utility>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/core/replay_storage.h"

namespace sacher::core {

namespace {

constexpr char kMagic[8] = {'S', 'A', 'C', 'H', 'E', 'R', 'R', 'B'};
constexpr uint32_t kVersion = 1;
constexpr uint32_t kByteOrderMark = 0x01020304u;

struct Header {
  char magic[8];
  uint32_t version;
  uint32_t byte_order;
  int32_t obs_dim, goal_dim, action_dim, rows_per_step;
  int64_t capacity, filled, pos, oldest_start, live_size, live_episodes, episodes_added,
      transitions_added;
};
static_assert(sizeof(Header) == 96, "the replay file header has no padding");

// A 64-bit checksum over blocks (FNV-1a style over 8-byte words, then the tail bytes).
// Any change of a single word changes the result, since each step is a bijection.
class Checksum {
 public:
  void add(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      uint64_t word;
      std::memcpy(&word, p + i, 8);
      mix(word);
    }
    for (; i < bytes; ++i) mix(p[i]);
    mix(bytes);
  }
  uint64_t value() const { return h_; }

 private:
  void mix(uint64_t word) {
    h_ = (h_ ^ word) * 0x100000001b3ull;
    h_ ^= h_ >> 29;
  }
  uint64_t h_ = 0xcbf29ce484222325ull;
};

// Writes `path` through a temporary file in the same folder, renamed over it on commit().
class AtomicWriter {
 public:
  explicit AtomicWriter(const std::string& path) : path_(path), tmp_(temporary_path(path)) {
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    SACHER_CHECK(fd_ >= 0,
                 path_ << ": cannot write the replay file (" << std::strerror(errno) << ")");
  }
  ~AtomicWriter() {
    if (fd_ >= 0) {
      ::close(fd_);
      ::unlink(tmp_.c_str());
    }
  }
  AtomicWriter(const AtomicWriter&) = delete;
  AtomicWriter& operator=(const AtomicWriter&) = delete;

  void write(const void* data, size_t bytes) {
    checksum_.add(data, bytes);
    write_raw(data, bytes);
  }
  void commit() {
    const uint64_t sum = checksum_.value();
    write_raw(&sum, sizeof(sum));
    const bool synced = ::fsync(fd_) == 0;
    const int sync_error = errno;
    ::close(fd_);
    fd_ = -1;
    if (!synced || ::rename(tmp_.c_str(), path_.c_str()) != 0) {
      const int err = synced ? errno : sync_error;
      ::unlink(tmp_.c_str());
      SACHER_CHECK(false,
                   path_ << ": cannot replace the replay file (" << std::strerror(err) << ")");
    }
  }

 private:
  void write_raw(const void* data, size_t bytes) {
    const auto* p = static_cast<const char*>(data);
    size_t done = 0;
    while (done < bytes) {
      const ssize_t n = ::write(fd_, p + done, bytes - done);
      if (n < 0 && errno == EINTR) continue;
      SACHER_CHECK(n > 0, path_ << ": write failed (" << std::strerror(errno) << ")");
      done += static_cast<size_t>(n);
    }
  }

  std::string path_, tmp_;
  int fd_ = -1;
  Checksum checksum_;
};

}  // namespace

template <class Self, class F>
void ReplayStorage::for_each_array(Self& self, F&& f) {
  f(self.records_, self.record_width_);
  f(self.slot_episode_, 1);
  f(self.episode_id_, 1);
}

void ReplayStorage::save(const std::string& path) const {
  Header header{};
  std::memcpy(header.magic, kMagic, sizeof(kMagic));
  header.version = kVersion;
  header.byte_order = kByteOrderMark;
  header.obs_dim = dims_.obs_dim;
  header.goal_dim = dims_.goal_dim;
  header.action_dim = dims_.action_dim;
  header.rows_per_step = rows_per_step_;
  header.capacity = capacity_;
  header.filled = filled_;
  header.pos = pos_;
  header.oldest_start = oldest_start_;
  header.live_size = live_size_;
  header.live_episodes = live_episodes_;
  header.episodes_added = episodes_added_;
  header.transitions_added = transitions_added_;

  AtomicWriter out(path);
  out.write(&header, sizeof(header));
  for_each_array(*this, [&](const auto& array, int width) {
    out.write(array.data(), static_cast<size_t>(filled_) * width * sizeof(array[0]));
  });
  out.commit();
}

void ReplayStorage::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  SACHER_CHECK(in.good(), path << ": cannot read the replay file (missing or unreadable)");
  in.seekg(0, std::ios::end);
  const int64_t file_bytes = static_cast<int64_t>(in.tellg());
  in.seekg(0, std::ios::beg);

  Header h{};
  SACHER_CHECK(file_bytes >= static_cast<int64_t>(sizeof(h)),
               path << ": not a sacher replay file or truncated (" << file_bytes << " bytes)");
  in.read(reinterpret_cast<char*>(&h), sizeof(h));
  SACHER_CHECK(in.good() && std::memcmp(h.magic, kMagic, sizeof(kMagic)) == 0,
               path << ": not a sacher replay file (bad magic)");
  SACHER_CHECK(h.version == kVersion, path << ": replay file version " << h.version
                                           << ", this build reads version " << kVersion);
  SACHER_CHECK(h.byte_order == kByteOrderMark,
               path << ": replay file written with another byte order");
  SACHER_CHECK(h.obs_dim == dims_.obs_dim && h.goal_dim == dims_.goal_dim &&
                   h.action_dim == dims_.action_dim,
               path << ": replay file has dims obs " << h.obs_dim << ", goal " << h.goal_dim
                    << ", action " << h.action_dim << "; this storage has obs " << dims_.obs_dim
                    << ", goal " << dims_.goal_dim << ", action " << dims_.action_dim);
  SACHER_CHECK(h.capacity == capacity_, path << ": replay file has capacity " << h.capacity
                                             << ", this storage has " << capacity_);
  SACHER_CHECK(0 <= h.filled && h.filled <= h.capacity && 0 <= h.pos && h.pos < h.capacity &&
                   0 <= h.oldest_start && h.oldest_start < h.capacity && 0 <= h.live_size &&
                   h.live_size <= h.filled && 0 <= h.live_episodes &&
                   h.live_episodes <= h.live_size && h.live_episodes <= h.episodes_added &&
                   h.live_size <= h.transitions_added && 0 <= h.rows_per_step,
               path << ": replay file header is corrupted (inconsistent counters)");

  ReplayStorage loaded(dims_, capacity_);
  loaded.grow_to(h.filled);
  int64_t expected_bytes = static_cast<int64_t>(sizeof(h) + sizeof(uint64_t));
  for_each_array(loaded, [&](const auto& array, int width) {
    expected_bytes += h.filled * width * static_cast<int64_t>(sizeof(array[0]));
  });
  SACHER_CHECK(file_bytes == expected_bytes, path << ": replay file is truncated or damaged ("
                                                  << file_bytes << " bytes, expected "
                                                  << expected_bytes << ")");

  Checksum checksum;
  checksum.add(&h, sizeof(h));
  for_each_array(loaded, [&](auto& array, int width) {
    const size_t bytes = static_cast<size_t>(h.filled) * width * sizeof(array[0]);
    in.read(reinterpret_cast<char*>(array.data()), static_cast<std::streamsize>(bytes));
    checksum.add(array.data(), bytes);
  });
  uint64_t stored_sum = 0;
  in.read(reinterpret_cast<char*>(&stored_sum), sizeof(stored_sum));
  SACHER_CHECK(in.good(), path << ": replay file could not be read to its end");
  SACHER_CHECK(stored_sum == checksum.value(),
               path << ": replay file is corrupted (checksum mismatch)");

  loaded.pos_ = h.pos;
  loaded.oldest_start_ = h.oldest_start;
  loaded.live_size_ = h.live_size;
  loaded.live_episodes_ = h.live_episodes;
  loaded.episodes_added_ = h.episodes_added;
  loaded.transitions_added_ = h.transitions_added;
  loaded.rows_per_step_ = h.rows_per_step;
  *this = std::move(loaded);
}

}  // namespace sacher::core
