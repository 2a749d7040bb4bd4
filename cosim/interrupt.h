#pragma once
// Ctrl-C and SIGTERM end a run cleanly: the handlers only raise a flag, the control loop polls
// it once per step and throws Interrupted, and unwinding removes the staging folder, so an
// interrupted run leaves its output folder as it found it.
namespace standoff::cosim {

// Installs SIGINT and SIGTERM handlers that set the flag (a second signal kills at once).
void installInterruptHandlers();
bool runInterrupted();

}  // namespace standoff::cosim
