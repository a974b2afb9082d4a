#include "rtgnav_core/component.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rtgnav_core/executor.hpp"
#include "rtgnav_core/heap_policy.hpp"
#include "rtgnav_core/install_prefixes.hpp"

namespace rtgnav {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

std::vector<std::string> search_prefixes() { return install_prefixes("RTGNAV_COMPONENT_PATH"); }

}  // namespace

ComponentRegistry& ComponentRegistry::instance() {
  static ComponentRegistry registry;
  return registry;
}

void ComponentRegistry::add(const std::string& class_name, ComponentFactory factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  factories_[class_name] = std::move(factory);
}

bool ComponentRegistry::contains(const std::string& class_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return factories_.count(class_name) > 0;
}

std::vector<std::string> ComponentRegistry::class_names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& entry : factories_) names.push_back(entry.first);
  return names;
}

std::shared_ptr<Node> ComponentRegistry::create(const std::string& class_name,
                                                const NodeOptions& options) const {
  ComponentFactory factory;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto found = factories_.find(class_name);
    if (found == factories_.end()) throw ComponentNotFoundError("component '" + class_name + "' is not registered");
    factory = found->second;
  }
  std::shared_ptr<Node> node = factory(options);
  for (const auto& name : node->parameters().undeclared_overrides()) {
    RTGNAV_WARN(node->get_logger(), "parameter %s is not a parameter of %s: ignored", name.c_str(), class_name.c_str());
  }
  return node;
}

std::vector<ComponentIndexEntry> find_component_index_entries() {
  std::vector<ComponentIndexEntry> entries;
  for (const auto& prefix : search_prefixes()) {
    const std::filesystem::path index_dir = std::filesystem::path(prefix) / "share" / "rtgnav_components";
    std::error_code error;
    if (!std::filesystem::is_directory(index_dir, error)) continue;
    for (const auto& file : std::filesystem::directory_iterator(index_dir, error)) {
      std::ifstream in(file.path());
      std::string line;
      while (std::getline(in, line)) {
        const auto parts = split(line, ';');
        if (parts.size() != 2) continue;
        entries.push_back({parts[0], (std::filesystem::path(prefix) / parts[1]).string(),
                           file.path().filename().string()});
      }
    }
  }
  return entries;
}

std::shared_ptr<Node> load_component(const std::string& class_name, const NodeOptions& options) {
  auto& registry = ComponentRegistry::instance();
  if (registry.contains(class_name)) return registry.create(class_name, options);
  const auto entries = find_component_index_entries();
  std::string known;
  for (const auto& entry : entries) {
    known += (known.empty() ? "" : ", ") + entry.class_name;
    if (entry.class_name != class_name) continue;
    // The library stays loaded for the life of the process, as class_loader keeps it.
    if (dlopen(entry.library_path.c_str(), RTLD_NOW | RTLD_GLOBAL) == nullptr) {
      throw ComponentNotFoundError("component '" + class_name + "': cannot load " + entry.library_path +
                                   ": " + dlerror());
    }
    if (!registry.contains(class_name)) {
      throw ComponentNotFoundError("component '" + class_name + "': " + entry.library_path +
                                   " loaded but does not register it (RTGNAV_REGISTER_COMPONENT)");
    }
    return registry.create(class_name, options);
  }
  throw ComponentNotFoundError(
      "component '" + class_name + "' not found in the component index of " +
      std::to_string(search_prefixes().size()) +
      " prefixes (RTGNAV_COMPONENT_PATH, AMENT_PREFIX_PATH, CMAKE_PREFIX_PATH; did you source "
      "install/setup.bash?); known: " + (known.empty() ? "none" : known));
}

int run_component_main(const std::string& class_name, int argc, char** argv) {
  keep_freed_heap_memory();
  try {
    ContextOptions context_options;
    context_options.arguments.assign(argv + 1, argv + argc);
    context_options.install_signal_handlers = true;
    auto context = Context::make(context_options);
    auto node = load_component(class_name, NodeOptions().with_context(context));
    SingleThreadedExecutor executor;
    executor.add_node(node);
    executor.spin();
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "[FATAL] %s: %s\n", class_name.c_str(), error.what());
    return 1;
  }
}

}  // namespace rtgnav
