/**
 * @file dock_exit.h
 * @brief The exit statuses of every program of the project, in one place.
 *
 * 0 the run (or the command) ended cleanly; 1 a failure, with one line saying what; 2 bad input
 * (a flag, a scenario, a file: the line names it); 3 stopped by SIGINT or SIGTERM before the end
 * (systemd units list it as a success: SuccessExitStatus=3). dock-explore alone exits 130 when
 * SIGINT stops a study (a shell's 128 + SIGINT, as its --help and docs/explore.md have always said):
 * its finished rows are written, so the status tells a partial study from a complete one.
 */
#ifndef DOCK_EXIT_H
#define DOCK_EXIT_H

#define DOCK_EXIT_OK 0
#define DOCK_EXIT_FAILURE 1
#define DOCK_EXIT_BAD_INPUT 2
#define DOCK_EXIT_STOPPED 3
#define DOCK_EXIT_STUDY_INTERRUPTED 130
/* A forked child whose exec failed (the shell's 127 for a program it cannot run): its parent
 * reports the program it could not start. */
#define DOCK_EXIT_EXEC_FAILED 127

#endif
