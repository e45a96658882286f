/**
 * @file dock_launch_console.h
 * @brief dock-launch --console: dock-console beside the stack (issue 13, docs/console.md), started
 *        first so that it sees the whole run, in a process group of its own so that stopping the
 *        stack does not stop it, and stopped after the run (and its --console-linger).
 */
#ifndef DOCK_LAUNCH_CONSOLE_H
#define DOCK_LAUNCH_CONSOLE_H

#include <sys/types.h>

/** Start BIN_DIR/dock-console --listen @p listen with the stack's flags @p args (its domain, docking,
 * timing, config) and wait until it serves. @return its pid, or -1 (one line printed). */
pid_t dock_launch_console_start(const char *bin_dir, const char *listen, const char *const *args, int n_args);

/** SIGTERM, then reap it (SIGKILL after 5 s). */
void dock_launch_console_stop(pid_t pid);

#endif
