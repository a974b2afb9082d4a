// The participant id a new participant takes: the lowest not taken in the process, whose
// ports are free and are no dead participant's Fast DDS shared-memory port still open (fresh_participant_id.hpp), on domain 200 (ports from
// 57,410: no test's participants) with a shared-memory directory of the test's own; and
// processes started together, each choosing under ParticipantIdLock, take one id each.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "fresh_participant_id.hpp"

namespace {

// A socket bound to the UDP port on loopback, or -1.
int bound_udp(uint32_t port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) return fd;
  close(fd);
  return -1;
}

TEST(FreshParticipantId, SkipsIdsWhoseLeftSharedMemoryPortsAreOpenAndIdsWhosePortsAreBound) {
  const rtgnav::ParticipantPorts ports;
  const uint32_t domain = 200;
  EXPECT_EQ(ports.metatraffic_unicast(domain, 0), 57410u);  // the RTPS spec's default mapping
  EXPECT_EQ(ports.user_unicast(domain, 3), 57417u);
  const auto shm = std::filesystem::temp_directory_path() / ("rtgnav_shm_" + std::to_string(getpid()));
  std::filesystem::create_directories(shm);
  EXPECT_EQ(rtgnav::fresh_participant_id(ports, domain, 120, {}, shm.c_str()), 0u);

  // Id 0's user port left behind by a participant that died (its shared-memory port file):
  // no live process has it open, so it is no one's any more (Fast DDS makes it anew).
  const auto left_file = shm / ("fastrtps_port" + std::to_string(ports.user_unicast(domain, 0)));
  std::ofstream(left_file) << std::string(4096, '\0');
  EXPECT_EQ(rtgnav::fresh_participant_id(ports, domain, 120, {}, shm.c_str()), 0u);
  // Mapped by a live process (this one, as the writers to a dead participant keep it): id 0
  // is skipped.
  const int left_fd = open(left_file.c_str(), O_RDWR);
  ASSERT_GE(left_fd, 0);
  void* const mapped = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, left_fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  EXPECT_EQ(rtgnav::fresh_participant_id(ports, domain, 120, {}, shm.c_str()), 1u);

  // Id 1's metatraffic port bound by a live one.
  const int fd = bound_udp(ports.metatraffic_unicast(domain, 1));
  ASSERT_GE(fd, 0);
  EXPECT_EQ(rtgnav::fresh_participant_id(ports, domain, 120, {}, shm.c_str()), 2u);
  EXPECT_EQ(rtgnav::fresh_participant_id(ports, domain, 2, {}, shm.c_str()), std::nullopt) << "none below the limit";
  EXPECT_EQ(rtgnav::fresh_participant_id(ports, domain, 120, {2, 3}, shm.c_str()), 4u) << "ids of this process skipped";
  close(fd);
  munmap(mapped, 4096);
  close(left_fd);
  std::filesystem::remove_all(shm);
}

// Six processes let go at once, each choosing an id under the lock and binding its two
// ports 20 ms later (a participant's creation in between): each takes one id of 0-5 and
// binds both its ports. Without the lock all six see id 0 free in those 20 ms.
TEST(FreshParticipantId, ProcessesStartedTogetherEachTakeTheirOwnIdUnderTheLock) {
  const rtgnav::ParticipantPorts ports;
  const uint32_t domain = 200;
  const auto shm = std::filesystem::temp_directory_path() / ("rtgnav_shm_lock_" + std::to_string(getpid()));
  std::filesystem::create_directories(shm);
  constexpr int kProcesses = 6;
  int start[2], results[2];
  ASSERT_EQ(pipe(start), 0);
  ASSERT_EQ(pipe(results), 0);
  std::vector<pid_t> children;
  for (int i = 0; i < kProcesses; ++i) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(start[1]);
      char go;
      if (read(start[0], &go, 1) != 0) _exit(2);  // returns 0 when the parent closes its end
      int result = -1, meta = -1, user = -1;
      {
        rtgnav::ParticipantIdLock lock(shm.c_str());
        if (!lock.held()) _exit(3);
        const auto id = rtgnav::fresh_participant_id(ports, domain, 120, {}, shm.c_str());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (id) {
          meta = bound_udp(ports.metatraffic_unicast(domain, *id));
          user = bound_udp(ports.user_unicast(domain, *id));
          if (meta >= 0 && user >= 0) result = static_cast<int>(*id);
        }
      }
      if (write(results[1], &result, sizeof result) != sizeof result) _exit(4);
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the ports held while the others choose
      _exit(0);
    }
    children.push_back(child);
  }
  close(start[0]);
  close(start[1]);  // let them go
  close(results[1]);
  std::set<int> ids;
  int id;
  while (read(results[0], &id, sizeof id) == sizeof id) ids.insert(id);
  close(results[0]);
  for (const pid_t child : children) {
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a child exited with status " << status;
  }
  EXPECT_EQ(ids, (std::set<int>{0, 1, 2, 3, 4, 5})) << "-1: a process whose id's ports were bound by another";
  std::filesystem::remove_all(shm);
}

// A process stuck with the lock holds up the others only for their wait: then they go on
// without it.
TEST(FreshParticipantId, TheLockIsGivenUpOnAfterItsWait) {
  const auto shm = std::filesystem::temp_directory_path() / ("rtgnav_shm_wait_" + std::to_string(getpid()));
  std::filesystem::create_directories(shm);
  {
    auto stuck = std::make_unique<rtgnav::ParticipantIdLock>(shm.c_str());
    ASSERT_TRUE(stuck->held());
    // flock locks belong to the open file: a second one blocks even in this process.
    const rtgnav::ParticipantIdLock waiting(shm.c_str(), std::chrono::milliseconds(50));
    EXPECT_FALSE(waiting.held());
    stuck.reset();
    const rtgnav::ParticipantIdLock after(shm.c_str(), std::chrono::milliseconds(50));
    EXPECT_TRUE(after.held());
  }
  std::filesystem::remove_all(shm);
}

}  // namespace
