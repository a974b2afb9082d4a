// Which DDS participant id a new participant of this process takes. Fast DDS 2.9 gives a
// new participant the lowest id whose UDP ports are free, so a process started again after
// a crash (SIGKILL: a respawned component) takes the id of the one that died, and with it
// that one's shared-memory ports, left in /dev/shm. Fast DDS finds such a port a zombie and
// makes it anew, but the other processes keep the port they had opened for the dead one,
// and what they send there can go nowhere: the respawned component heard nothing from some
// of them (about 1 respawn in 10 in tests/launch/test_faults.cpp, issue 12). The lowest id
// whose ports are free and are no dead participant's shared-memory port some live process
// still has open has no such past. (Not every port file left in /dev/shm: tests kill
// processes, and in a domain used before ids skipped for those went past the 4 peers a
// unicast-only profile looks for: the two-host test's rover side at ids 3-6 saw no one.)
//
// Processes started together would all see the same id free and take it: Fast DDS then
// moves the later ones' ports past it, by the participant gain, one port at a time, and the
// ports scatter beyond the peers the others look for (a listener of five started at once
// never matched; the rover's side of a two-host run saw no one). ParticipantIdLock makes
// choosing an id and binding its ports one step across the machine.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <set>

namespace rtgnav {

struct ParticipantPorts {
  uint32_t port_base = 7400, domain_gain = 250, participant_gain = 2;
  uint32_t metatraffic_unicast_offset = 10, user_unicast_offset = 11;
  uint32_t metatraffic_unicast(uint32_t domain, uint32_t id) const {
    return port_base + domain_gain * domain + metatraffic_unicast_offset + participant_gain * id;
  }
  uint32_t user_unicast(uint32_t domain, uint32_t id) const {
    return port_base + domain_gain * domain + user_unicast_offset + participant_gain * id;
  }
};

// The lowest id below `limit`, not in `taken_in_process` (Fast DDS refuses an id a
// participant of the same process has, on any domain), whose two unicast ports can be bound
// on UDP now and are not a Fast DDS shared-memory port (/dev/shm/fastrtps_port<N>) left by
// a participant that died and still mapped by a live process (/proc/<pid>/maps); none:
// leave it to Fast DDS.
std::optional<uint32_t> fresh_participant_id(const ParticipantPorts& ports, uint32_t domain, uint32_t limit,
                                             const std::set<uint32_t>& taken_in_process = {},
                                             const char* shm_directory = "/dev/shm");

// Held from choosing a participant's id to its creation: an exclusive flock on
// <shm_directory>/rtgnav_participant_ids.lock (in /dev/shm: what every process of the
// machine, in any network namespace, shares; the kernel frees it if the process dies).
// Holds nothing, silently, where the file cannot be opened or another process has held it
// for `wait`: ids are then only as fresh as without it.
class ParticipantIdLock {
 public:
  explicit ParticipantIdLock(const char* shm_directory = "/dev/shm",
                             std::chrono::milliseconds wait = std::chrono::seconds(5));
  ~ParticipantIdLock();
  ParticipantIdLock(const ParticipantIdLock&) = delete;
  ParticipantIdLock& operator=(const ParticipantIdLock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace rtgnav
