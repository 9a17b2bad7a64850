// SIGINT and SIGTERM during a long render: the handler only records the signal; the frame loop checks it between
// frames, so every file already written is whole and no temporary file is left behind.
#pragma once

namespace vkmorph::cli {

void installInterruptHandlers();
// The signal that asked the process to stop, or 0.
int interruptSignal();

} // namespace vkmorph::cli
