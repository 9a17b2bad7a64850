#include "cli/interrupt.h"

#include <csignal>

namespace vkmorph::cli {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void onSignal(int signal) { received = signal; }

} // namespace

void installInterruptHandlers() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

int interruptSignal() { return received; }

} // namespace vkmorph::cli
