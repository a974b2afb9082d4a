// remove_dead_shared_memory (dead_shared_memory.hpp): in a directory of the test's own, the
// file sets of dead participants go and the others stay (locked, mapped, too young, without
// a lock, not Fast DDS's); in /dev/shm, the segment of a real participant killed with SIGKILL goes, and
// the live participant's of this process stays.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "rtgnav_core/context.hpp"
#include "rtgnav_core/dead_shared_memory.hpp"
#include "rtgnav_testing/child_process.hpp"
#include "rtgnav_testing/shared_memory_locks.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class DeadSharedMemory : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("rtgnav_dead_shm_" + std::to_string(getpid()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  // A file of `bytes` zeros, last written `age` ago.
  void make(const std::string& name, size_t bytes = 0, std::chrono::seconds age = 60s) {
    std::ofstream(directory_ / name) << std::string(bytes, '\0');
    fs::last_write_time(directory_ / name, fs::file_time_type::clock::now() - age);
  }
  bool exists(const std::string& name) const { return fs::exists(directory_ / name); }
  rtgnav::RemovedSharedMemory sweep(std::chrono::seconds min_age) const {
    return rtgnav::remove_dead_shared_memory(directory_.string(), min_age);
  }

  fs::path directory_;
};

TEST_F(DeadSharedMemory, RemovesTheSetsOfDeadParticipantsAndKeepsThoseInUse) {
  make("fastrtps_0123456789abcdef", 4096);  // a segment and its lock: dead
  make("fastrtps_0123456789abcdef_el");
  make("fastrtps_port7413", 1024);          // a port, its lock and its mutex: dead
  make("fastrtps_port7413_el");
  make("sem.fastrtps_port7413_mutex", 32);
  make("fastrtps_port7415", 1024);          // a dead reader's port a live writer maps
  make("fastrtps_port7415_el");
  make("fastrtps_aaaaaaaaaaaaaaaa", 4096);  // a segment whose owner lives (holds its lock)
  make("fastrtps_aaaaaaaaaaaaaaaa_el");
  make("fastrtps_port7417", 1024);          // a port read shared by a live process (_sl)
  make("fastrtps_port7417_sl");
  make("fastrtps_bbbbbbbbbbbbbbbb", 4096, 0s);  // a segment being made right now
  make("fastrtps_bbbbbbbbbbbbbbbb_el", 0, 0s);
  make("fastrtps_port7419", 1024);          // no lock: a port a writer made (nothing says it is dead)
  make("sem.fastrtps_port7419_mutex", 32);
  make("fast_datasharing_01.0f.78.fd.00.16.db.4b.04.00.00.00_0.0.3.4", 512);  // no lock either
  make("rtgnav_participant_ids.lock");      // not Fast DDS's
  make("other_application_segment", 100);

  const int mapped_fd = open((directory_ / "fastrtps_port7415").c_str(), O_RDWR);
  ASSERT_GE(mapped_fd, 0);
  void* const mapped = mmap(nullptr, 1024, PROT_READ, MAP_SHARED, mapped_fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  // flock locks belong to an open file: the sweep's own open conflicts with these.
  const int owner_lock = open((directory_ / "fastrtps_aaaaaaaaaaaaaaaa_el").c_str(), O_RDONLY);
  ASSERT_EQ(flock(owner_lock, LOCK_EX | LOCK_NB), 0);
  const int reader_lock = open((directory_ / "fastrtps_port7417_sl").c_str(), O_RDONLY);
  ASSERT_EQ(flock(reader_lock, LOCK_SH | LOCK_NB), 0);

  const rtgnav::RemovedSharedMemory removed = sweep(5s);
  EXPECT_EQ(std::set<std::string>(removed.files.begin(), removed.files.end()),
            (std::set<std::string>{"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_port7413",
                                   "fastrtps_port7413_el", "sem.fastrtps_port7413_mutex"}));
  EXPECT_EQ(removed.bytes, 4096u + 1024u + 32u);
  const std::vector<std::string> lockless = {"fastrtps_port7419", "sem.fastrtps_port7419_mutex",
                                             "fast_datasharing_01.0f.78.fd.00.16.db.4b.04.00.00.00_0.0.3.4",
                                             "rtgnav_participant_ids.lock", "other_application_segment"};
  for (const std::string& kept : lockless) EXPECT_TRUE(exists(kept)) << kept;
  for (const char* kept : {"fastrtps_port7415", "fastrtps_port7415_el", "fastrtps_aaaaaaaaaaaaaaaa",
                           "fastrtps_aaaaaaaaaaaaaaaa_el", "fastrtps_port7417", "fastrtps_port7417_sl",
                           "fastrtps_bbbbbbbbbbbbbbbb", "fastrtps_bbbbbbbbbbbbbbbb_el"}) {
    EXPECT_TRUE(exists(kept)) << kept;
  }

  // Their owners gone (the locks let go, the mapping undone), the next sweep takes them too,
  // the young segment once old enough (min_age 0 here); the lockless sets stay.
  close(owner_lock);
  close(reader_lock);
  munmap(mapped, 1024);
  close(mapped_fd);
  const rtgnav::RemovedSharedMemory later = sweep(0s);
  EXPECT_EQ(std::set<std::string>(later.files.begin(), later.files.end()),
            (std::set<std::string>{"fastrtps_port7415", "fastrtps_port7415_el", "fastrtps_aaaaaaaaaaaaaaaa",
                                   "fastrtps_aaaaaaaaaaaaaaaa_el", "fastrtps_port7417", "fastrtps_port7417_sl",
                                   "fastrtps_bbbbbbbbbbbbbbbb", "fastrtps_bbbbbbbbbbbbbbbb_el"}));
  for (const std::string& kept : lockless) EXPECT_TRUE(exists(kept)) << kept;
}

// A participant killed in another process: its segment (its _el lock, found in /proc/locks)
// is left in /dev/shm; sweeps take it (or, where this process's participant read from it,
// Fast DDS's watchdog here does: 4-5 s after the kill when this test ran after the others)
// and keep this process's live one through all of them.
TEST(DeadSharedMemoryOfFastDds, TheSegmentOfAParticipantKilledGoesAndALiveOnesStays) {
  rtgnav_test::isolate_dds();
  auto context = rtgnav::Context::make();  // this process's participant: alive throughout
  const std::set<std::string> ours = rtgnav_test::segment_locks_held_by(getpid());
  ASSERT_FALSE(ours.empty()) << "a Fast DDS participant locks its segment's _el in /dev/shm";

  rtgnav_test::ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "-p", "period_s:=0.05"});
  std::set<std::string> theirs;
  ASSERT_TRUE(rtgnav_test::wait_until([&] { return !(theirs = rtgnav_test::segment_locks_held_by(talker.pid())).empty(); }, 10s))
      << talker.output();
  talker.kill_and_reap(SIGKILL);
  for (const std::string& lock : theirs) EXPECT_TRUE(fs::exists("/dev/shm/" + lock)) << lock << ": left by the killed talker";

  // Swept until it goes: a participant that read from the dead one maps its segment until it
  // lets go of it, and files younger than 1 s are left (the talker's, at first).
  ASSERT_TRUE(rtgnav_test::wait_until([&] {
    rtgnav::remove_dead_shared_memory("/dev/shm", 1s);
    return std::all_of(theirs.begin(), theirs.end(), [](const std::string& lock) { return !fs::exists("/dev/shm/" + lock); });
  }, 10s)) << "still there after 10 s";
  for (const std::string& lock : theirs) {
    const std::string base = lock.substr(0, lock.size() - 3);  // the segment
    EXPECT_FALSE(fs::exists("/dev/shm/" + base)) << base;
  }
  for (const std::string& lock : ours) {
    EXPECT_TRUE(fs::exists("/dev/shm/" + lock)) << lock << ": the live participant's";
    EXPECT_TRUE(fs::exists("/dev/shm/" + lock.substr(0, lock.size() - 3))) << lock;
  }
}

}  // namespace
