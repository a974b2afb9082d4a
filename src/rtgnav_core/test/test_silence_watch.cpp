// SilenceWatch: silent only once heard and then quiet for longer than its timeout.
#include <gtest/gtest.h>

#include "rtgnav_core/silence_watch.hpp"

TEST(SilenceWatch, SilentOnlyAfterTheTimeoutSinceLastHeard) {
  const auto at = [](double s) { return rtgnav::Time(int64_t(s * 1e9)); };
  rtgnav::SilenceWatch watch(1.0);
  EXPECT_FALSE(watch.silent(at(100.0))) << "never heard: nothing to miss";
  EXPECT_EQ(watch.silent_for_s(at(100.0)), 0.0);
  watch.heard(at(10.0));
  EXPECT_FALSE(watch.silent(at(11.0))) << "exactly the timeout is not over it";
  EXPECT_TRUE(watch.silent(at(11.5)));
  EXPECT_DOUBLE_EQ(watch.silent_for_s(at(11.5)), 1.5);
  watch.heard(at(11.6));
  EXPECT_FALSE(watch.silent(at(12.0))) << "heard again";
}
