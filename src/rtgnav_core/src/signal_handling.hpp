// SIGINT / SIGTERM shut down the contexts that asked for it (internal header).
#pragma once

#include <memory>

namespace rtgnav {
class Context;
void install_shutdown_signal_handlers(const std::shared_ptr<Context>& context);
void uninstall_shutdown_signal_handlers(const Context* context);
}  // namespace rtgnav
