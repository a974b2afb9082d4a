// Writes the seed corpus of one interface package's fuzz target: for each type, its
// default message serialized as a DataWriter would, behind the byte that selects the type.
#include <cstdio>
#include <fstream>
#include <string>

#include "package_types.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::vector<FuzzedType>& types = package_types();
  for (size_t index = 0; index < types.size(); ++index) {
    const auto type = types[index].make();
    void* sample = type->createData();
    const auto bytes = serialized(*type, sample);
    type->deleteData(sample);
    if (!bytes) {
      std::fprintf(stderr, "%s: the default message does not serialize\n", types[index].name);
      return 1;
    }
    const std::string path = std::string(argv[1]) + "/default_" + std::to_string(index);
    std::ofstream out(path, std::ios::binary);
    out.put(char(index));
    out.write(reinterpret_cast<const char*>(bytes->data()), std::streamsize(bytes->size()));
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", path.c_str());
      return 1;
    }
  }
  return 0;
}
