// libFuzzer target: power_budget's books file (books_file), read back when it restarts.
#include "rtgnav_power/power_books.hpp"
#include "text_file_fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rtgnav_fuzz::read_as_file("books.yaml", data, size, rtgnav::power::load_power_books);
  return 0;
}
