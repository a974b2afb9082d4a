// Composable components, as rclcpp_components: a class derived from rtgnav::Node with a
// `Class(const rtgnav::NodeOptions&)` constructor, registered by name with
//
//   RTGNAV_REGISTER_COMPONENT(my_pkg::MyComponent)
//
// in its .cpp, and built into a shared library with the CMake helper
// rtgnav_register_components(TARGET lib CLASSES my_pkg::MyComponent), which records
// "my_pkg::MyComponent -> lib" in the installed component index so that the
// component_container (and tests) can load it by class name.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_core/node.hpp"

namespace rtgnav {

using ComponentFactory = std::function<std::shared_ptr<Node>(const NodeOptions&)>;

// Thrown when a class name is in no registry and no index; what() says where it looked.
struct ComponentNotFoundError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The classes registered by every component library loaded into this process. Process-wide
// by nature: a library registers its classes while it is being loaded.
class ComponentRegistry {
 public:
  static ComponentRegistry& instance();
  void add(const std::string& class_name, ComponentFactory factory);
  bool contains(const std::string& class_name) const;
  std::vector<std::string> class_names() const;
  std::shared_ptr<Node> create(const std::string& class_name, const NodeOptions& options) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, ComponentFactory> factories_;
};

// One entry of the installed component index: share/rtgnav_components/<package> holds lines
// "<class name>;<library path relative to the install prefix>".
struct ComponentIndexEntry {
  std::string class_name;
  std::string library_path;  // absolute
  std::string package;
};

// Every entry of every index under the prefixes of RTGNAV_COMPONENT_PATH, AMENT_PREFIX_PATH
// and CMAKE_PREFIX_PATH (colon-separated, searched in that order).
std::vector<ComponentIndexEntry> find_component_index_entries();

// Creates a component by class name: from the registry, else by loading the library the
// index names for it (dlopen) and trying again. Throws ComponentNotFoundError.
std::shared_ptr<Node> load_component(const std::string& class_name, const NodeOptions& options);

template <typename Component>
struct ComponentRegistrar {
  explicit ComponentRegistrar(const char* class_name) {
    ComponentRegistry::instance().add(class_name, [](const NodeOptions& options) {
      return std::static_pointer_cast<Node>(std::make_shared<Component>(options));
    });
  }
};

// Runs one component as its own process: parses --ros-args, spins it, returns the exit code.
int run_component_main(const std::string& class_name, int argc, char** argv);

}  // namespace rtgnav

#define RTGNAV_COMPONENT_CONCAT_(a, b) a##b
#define RTGNAV_COMPONENT_NAME_(line) RTGNAV_COMPONENT_CONCAT_(rtgnav_component_registrar_, line)
#define RTGNAV_REGISTER_COMPONENT(Class)                                   \
  namespace {                                                              \
  const ::rtgnav::ComponentRegistrar<Class> RTGNAV_COMPONENT_NAME_(__LINE__)(#Class); \
  }
