#include "fresh_participant_id.hpp"

#include "mapped_files.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include <filesystem>
#include <string>

namespace rtgnav {
namespace {

// Can a UDP socket be bound to the port on every address now? (Fast DDS binds its unicast
// ports without address reuse: one bound by a live participant fails here.)
bool udp_port_free(uint32_t port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<uint16_t>(port));
  const bool bound = bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  close(fd);
  return bound;
}

// The Fast DDS shared-memory ports (/dev/shm/fastrtps_port<N>) some live process has mapped.
std::set<uint32_t> shm_ports_mapped(const std::string& shm_directory) {
  std::set<uint32_t> ports;
  const std::string prefix = shm_directory + "/fastrtps_port";
  for (const std::string& path : files_mapped_under(shm_directory)) {
    if (path.rfind(prefix, 0) != 0) continue;
    const std::string digits = path.substr(prefix.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;  // fastrtps_port<N>_el and such
    ports.insert(static_cast<uint32_t>(std::stoul(digits)));
  }
  return ports;
}

bool shm_port_file_exists(const std::string& shm_directory, uint32_t port) {
  std::error_code ignored;
  return std::filesystem::exists(std::filesystem::path(shm_directory) / ("fastrtps_port" + std::to_string(port)), ignored);
}

}  // namespace

std::optional<uint32_t> fresh_participant_id(const ParticipantPorts& ports, uint32_t domain, uint32_t limit,
                                             const std::set<uint32_t>& taken_in_process, const char* shm_directory) {
  const std::set<uint32_t> mapped = shm_ports_mapped(shm_directory);
  // A port a dead participant left that a live process still has open.
  auto held_for_the_dead = [&](uint32_t port) { return mapped.count(port) && shm_port_file_exists(shm_directory, port); };
  for (uint32_t id = 0; id < limit; ++id) {
    if (taken_in_process.count(id)) continue;
    const uint32_t meta = ports.metatraffic_unicast(domain, id), user = ports.user_unicast(domain, id);
    if (user > 65535) break;
    if (held_for_the_dead(meta) || held_for_the_dead(user)) continue;
    if (udp_port_free(meta) && udp_port_free(user)) return id;
  }
  return std::nullopt;
}

ParticipantIdLock::ParticipantIdLock(const char* shm_directory, std::chrono::milliseconds wait) {
  const std::string path = std::string(shm_directory) + "/rtgnav_participant_ids.lock";
  // Every user's processes share the one lock: the file readable by all (flock needs no
  // write access), whatever the creator's umask; fchmod fails harmlessly on another's file.
  fd_ = open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return;
  (void)fchmod(fd_, 0644);
  // A process stuck with the lock (Fast DDS waited over 8 s on a shared-memory port file it
  // could not read, here) must not stop every participant of the machine: after the wait,
  // on without it.
  const auto give_up = std::chrono::steady_clock::now() + wait;
  while (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if ((errno != EWOULDBLOCK && errno != EINTR) || std::chrono::steady_clock::now() > give_up) {
      close(fd_);
      fd_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

ParticipantIdLock::~ParticipantIdLock() {
  if (fd_ >= 0) close(fd_);  // closing the only descriptor releases the flock
}

}  // namespace rtgnav
