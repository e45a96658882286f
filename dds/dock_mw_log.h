/**
 * @file dock_mw_log.h
 * @brief The middleware's own log lines, rate-limited (issue 10). Cyclone writes a line for every
 *        datagram it cannot send: a cut link gave 333 lines in 1.5 s, burying the node's own
 *        lines. Installed once per process (Cyclone's log sink is per process), it passes at most
 *        DOCK_MW_LOG_PER_S lines a second, each as "NAME: cyclone: TEXT" at its level, and says
 *        how many it held back when it passes the next one.
 */
#ifndef DOCK_MW_LOG_H
#define DOCK_MW_LOG_H

/** [1/s] Cyclone log lines passed per second at most */
#define DOCK_MW_LOG_PER_S 5

/** Route Cyclone's log through the limiter, lines named @p name (the first call wins). */
void dock_mw_log_install(const char *name);

/** Say how many lines were held back since the last one passed, if any. */
void dock_mw_log_flush(void);

#endif
