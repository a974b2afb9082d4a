// CallbackList: what its users (a context's shutdown, the sim-time source) rely on when an
// executor removes its callbacks in its destructor while another thread calls them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "rtgnav_core/callback_list.hpp"

using namespace std::chrono_literals;

TEST(CallbackList, RemoveWaitsForACallInFlightOnAnotherThread) {
  rtgnav::CallbackList list;
  std::atomic<bool> started{false}, finished{false};
  const size_t id = list.add([&] {
    started = true;
    std::this_thread::sleep_for(200ms);
    finished = true;
  });
  std::thread caller([&] { list.call_all(); });
  while (!started) std::this_thread::yield();
  list.remove(id);
  EXPECT_TRUE(finished) << "remove() returned while its callback still ran: what it captured may be gone";
  caller.join();
  int calls = 0;
  list.add([&] { ++calls; });
  list.call_all();
  EXPECT_EQ(calls, 1) << "the removed callback was not called again, the other once";
}

TEST(CallbackList, ACallbackMayRemoveItselfAndOthersAndAdd) {
  rtgnav::CallbackList list;
  std::vector<std::string> calls;
  size_t first = 0, second = 0;
  first = list.add([&] {
    calls.push_back("first");
    list.remove(first);
    list.remove(second);
    list.add([&] { calls.push_back("added"); });
  });
  second = list.add([&] { calls.push_back("second"); });
  list.call_all();
  EXPECT_EQ(calls, std::vector<std::string>({"first"})) << "second was removed before its turn; added came after the call began";
  list.call_all();
  EXPECT_EQ(calls, std::vector<std::string>({"first", "added"}));
}
