// pthread_mutex_clocklock for ThreadSanitizer, preloaded by launch_scripts/test_sanitized.sh
// when RTGNAV_SANITIZE=thread.
//
// Fast DDS 2.9 locks its timed mutexes with pthread_mutex_clocklock (std::timed_mutex's
// try_lock_for on the steady clock), which neither GCC 12's nor Clang 14's ThreadSanitizer
// runtime intercepts: it saw their unlocks and none of their locks, and so none of the
// ordering they give (README, "Sanitizers"). This one locks through glibc's and tells the
// runtime about each lock with its mutex annotations, as its own interceptor of
// pthread_mutex_timedlock does: a try-lock (it may time out), recursive where the mutex is
// (a std::recursive_timed_mutex is initialised statically, so the runtime never saw its
// type in a pthread_mutex_init). Built uninstrumented, with the runtime's annotations as
// weak symbols: in a process without ThreadSanitizer (colcon, CMake, Python, all under the
// same LD_PRELOAD) they are null and it only forwards to glibc.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <pthread.h>
#include <sanitizer/tsan_interface.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#pragma weak __tsan_mutex_pre_lock
#pragma weak __tsan_mutex_post_lock

typedef int (*ClockLock)(pthread_mutex_t*, clockid_t, const struct timespec*);

// Looked up once, at load, before any thread can lock (a lazy lookup on the first call was
// written by whichever threads got there first: a race of its own).
static ClockLock glibc_clocklock;

__attribute__((constructor)) static void find_glibc_clocklock(void) {
  glibc_clocklock = (ClockLock)dlsym(RTLD_NEXT, "pthread_mutex_clocklock");
  if (!glibc_clocklock) {
    fprintf(stderr, "tsan_clocklock: no pthread_mutex_clocklock after this library\n");
    abort();
  }
}

int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const struct timespec* abstime) {
  if (!__tsan_mutex_pre_lock || !__tsan_mutex_post_lock) return glibc_clocklock(mutex, clock, abstime);
  // glibc keeps the type in the mutex's kind (its low bits: PTHREAD_MUTEX_KIND_MASK_NP).
  const unsigned recursive = (mutex->__data.__kind & 3) == PTHREAD_MUTEX_RECURSIVE_NP ? __tsan_mutex_write_reentrant : 0;
  __tsan_mutex_pre_lock(mutex, __tsan_mutex_try_lock | recursive);
  const int result = glibc_clocklock(mutex, clock, abstime);
  __tsan_mutex_post_lock(mutex, __tsan_mutex_try_lock | recursive | (result == 0 ? 0 : __tsan_mutex_try_lock_failed), 0);
  return result;
}
