/* dock-launch --console (dock_launch_console.h). */
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "dock_exit.h"
#include "dock_launch_console.h"

#define MAX_ARGS 300
/* [s] dock-console checks its flags, joins the domain and binds its port well within this */
#define CONSOLE_START_S 1.0

static void nap_ms(long ms)
{
  struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, NULL);
}

pid_t dock_launch_console_start(const char *bin_dir, const char *listen, const char *const *args, int n_args)
{
  char path[PATH_MAX + 32];
  snprintf(path, sizeof path, "%s/dock-console", bin_dir);
  const char *argv[MAX_ARGS + 4];
  int n = 0;
  argv[n++] = path;
  argv[n++] = "--listen";
  argv[n++] = listen;
  for (int i = 0; i < n_args && n < MAX_ARGS; i++) argv[n++] = args[i];
  argv[n] = NULL;
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) {
    fprintf(stderr, "dock-launch: cannot start dock-console: %s\n", strerror(errno));
    return -1;
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM); /* never outlives the launcher */
    if (getppid() != parent) _exit(DOCK_EXIT_EXEC_FAILED);
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(path, (char *const *)argv);
    fprintf(stderr, "dock-launch: cannot run %s: %s\n", path, strerror(errno));
    _exit(DOCK_EXIT_EXEC_FAILED);
  }
  for (int ms = 0; ms < CONSOLE_START_S * 1000; ms += 50) {
    int st;
    if (waitpid(pid, &st, WNOHANG) == pid) {
      fprintf(stderr, "dock-launch: dock-console ended at its start (status %d; its line above says why)\n",
              WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st));
      return WIFEXITED(st) && WEXITSTATUS(st) == 2 ? DOCK_CONSOLE_BAD_INPUT : -1;
    }
    nap_ms(50);
  }
  return pid;
}

void dock_launch_console_stop(pid_t pid)
{
  if (pid <= 0 || kill(pid, SIGTERM) != 0) return;
  for (int ms = 0; ms < 5000; ms += 20) {
    if (waitpid(pid, NULL, WNOHANG) != 0) return; /* reaped, or no longer ours */
    nap_ms(20);
  }
  fprintf(stderr, "dock-launch: dock-console did not stop within 5 s of SIGTERM; killing it\n");
  kill(pid, SIGKILL);
  waitpid(pid, NULL, 0);
}
