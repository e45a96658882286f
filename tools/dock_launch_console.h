/**
 * @file dock_launch_console.h
 * @brief dock-launch --console: dock-console beside the stack (issue 13, docs/console.md), started
 *        first so that it sees the whole run, in a process group of its own so that stopping the
 *        stack does not stop it, and stopped after the run (and its --console-linger).
 */
#ifndef DOCK_LAUNCH_CONSOLE_H
#define DOCK_LAUNCH_CONSOLE_H

#include <sys/types.h>

/** dock_launch_console_start's answer when dock-console refused its flags (exit 2: a bad --console-listen). */
#define DOCK_CONSOLE_BAD_INPUT (-2)

/** Start BIN_DIR/dock-console --listen @p listen with the stack's flags @p args (its domain, docking,
 * timing, config); it has 1 s to fail at its start (a bad flag, a port in use), else it runs.
 * @return its pid, DOCK_CONSOLE_BAD_INPUT, or -1 (one line printed by it or here). */
pid_t dock_launch_console_start(const char *bin_dir, const char *listen, const char *const *args, int n_args);

/** SIGTERM, then reap it (SIGKILL after 5 s). */
void dock_launch_console_stop(pid_t pid);

#endif
